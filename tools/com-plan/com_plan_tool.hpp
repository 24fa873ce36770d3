#pragma once
// com-plan as a function of its command line: main.cpp calls it, and so does the fuzz target
// tests/fuzz/com_plan.cpp, which runs the tool on hostile streams in-process.

namespace stride::complan {

// Parses argv, runs com-plan on its inputs (stdin or the FILEs named) and returns the exit status.
int toolMain(int argc, char** argv);

}  // namespace stride::complan
