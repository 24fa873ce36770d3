// wbc-step's entry point; the tool is wbc-step/wbc_step_tool.cpp.
#include "wbc-step/wbc_step_tool.hpp"

int main(int argc, char** argv) {
  return stride::wbcstep::toolMain(argc, argv);
}
