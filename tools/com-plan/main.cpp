// com-plan's entry point; the tool is com-plan/com_plan_tool.cpp.
#include "com-plan/com_plan_tool.hpp"

int main(int argc, char** argv) {
  return stride::complan::toolMain(argc, argv);
}
