#pragma once
// The subcommands of `frames`, one file each; main.cpp registers them.
#include "common/tool.hpp"

namespace stride::frames {

void addCat(tool::Tool& t);
void addSelect(tool::Tool& t);
void addStats(tool::Tool& t);
void addCsv(tool::Tool& t);
void addMake(tool::Tool& t);
void addReport(tool::Tool& t);
void addMcap(tool::Tool& t);
void addView(tool::Tool& t);
void addRobot(tool::Tool& t);

// Parses "T[,T...]" payload type names; throws UsageError naming the unknown one.
std::vector<fb::Payload> parseTypes(const std::vector<std::string>& names, const char* flag);

}  // namespace stride::frames
