// footholds' entry point; the tool is footholds/footholds_tool.cpp.
#include "footholds/footholds_tool.hpp"

int main(int argc, char** argv) {
  return stride::footholds::toolMain(argc, argv);
}
