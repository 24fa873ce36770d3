// map-score's entry point; the tool is map-score/map_score_tool.cpp.
#include "map-score/map_score_tool.hpp"

int main(int argc, char** argv) {
  return stride::mapscore::toolMain(argc, argv);
}
