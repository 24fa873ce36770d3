#pragma once
// A tool's --config FILE, read strictly (lib/common/yaml_section.hpp: unknown keys and
// mistyped values are errors naming the file and the key's path). An unreadable file exits 66,
// anything else wrong with it 64 (formats/README.md, "Exit status"; Tool::run maps a
// ConfigError to 64).
#include <fstream>
#include <sstream>
#include <string>

#include "common/tool.hpp"
#include "stride/common/yaml_section.hpp"

namespace stride::tool {

using stride::YamlSection;

// The top level of the file; throws ToolError(66) when it can't be read, ConfigError on invalid
// YAML or a top level that is not a mapping. An empty file is an empty mapping.
inline YamlSection loadConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ToolError(kExitNoInput, "cannot read config " + path);
  std::stringstream text;
  text << in.rdbuf();
  return YamlSection::parse(text.str(), "config " + path);
}

}  // namespace stride::tool
