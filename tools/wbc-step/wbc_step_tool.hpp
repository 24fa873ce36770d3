#pragma once
// wbc-step as a function of its command line: main.cpp calls it, and so does the fuzz target
// tests/fuzz/wbc_step.cpp, which runs the tool on hostile streams in-process.

namespace stride::wbcstep {

// Parses argv, runs wbc-step on its inputs (stdin or the FILEs named) and returns the exit status.
int toolMain(int argc, char** argv);

}  // namespace stride::wbcstep
