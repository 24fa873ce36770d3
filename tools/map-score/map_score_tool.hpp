#pragma once
// map-score as a function of its command line: main.cpp calls it, and so does the fuzz target
// tests/fuzz/map_score.cpp, which runs the tool on hostile streams in-process.

namespace stride::mapscore {

// Parses argv, runs map-score on its inputs (stdin or the FILEs named) and returns the exit status.
int toolMain(int argc, char** argv);

}  // namespace stride::mapscore
