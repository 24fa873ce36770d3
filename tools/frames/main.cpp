// frames: look at, convert, cut and make stride streams, with the same decode code the
// tools use (as PDAL's `info` is built from ordinary stages).
#include "frames.hpp"

int main(int argc, char** argv) {
  stride::tool::Tool t("frames", "Look at, convert, cut and make stride streams.");
  stride::frames::addCat(t);
  stride::frames::addSelect(t);
  stride::frames::addStats(t);
  stride::frames::addCsv(t);
  stride::frames::addMake(t);
  stride::frames::addReport(t);
  stride::frames::addMcap(t);
  stride::frames::addView(t);
  stride::frames::addRobot(t);
  return t.run(argc, argv);
}
