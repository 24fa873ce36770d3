// map-fuse's entry point; the tool is map-fuse/map_fuse_tool.cpp.
#include "map-fuse/map_fuse_tool.hpp"

int main(int argc, char** argv) {
  return stride::mapfuse::toolMain(argc, argv);
}
