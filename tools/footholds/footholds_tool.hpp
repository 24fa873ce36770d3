#pragma once
// footholds as a function of its command line: main.cpp calls it, and so does the fuzz target
// tests/fuzz/footholds.cpp, which runs the tool on hostile streams in-process.

namespace stride::footholds {

// Parses argv, runs footholds on its inputs (stdin or the FILEs named) and returns the exit status.
int toolMain(int argc, char** argv);

}  // namespace stride::footholds
