#pragma once
// map-fuse as a function of its command line: main.cpp calls it, and so does the fuzz target
// tests/fuzz/map_fuse.cpp, which runs the tool on hostile streams in-process.

namespace stride::mapfuse {

// Parses argv, runs map-fuse on its inputs (stdin or the FILEs named) and returns the exit status.
int toolMain(int argc, char** argv);

}  // namespace stride::mapfuse
