#pragma once
// The gaits footholds can run: every gait file (*.yaml) of the gait directory, plus a file
// named by --gait. lib/gait parses the text; reading files is the tool's job.
#include <string>
#include <vector>

#include "stride/gait/gait_pattern.hpp"
#include "stride/robot/robot_parameters.hpp"

namespace stride::footholds {

struct GaitLibrary {
  std::vector<gait::GaitPattern> gaits;
  std::string initial;  // name of the gait that runs from the first tick
};

// The directory searched when --gait-dir is not given: the installed examples/gaits, else the
// source tree's (a build that is not installed); empty when neither exists.
std::string defaultGaitDirectory();

// Loads every *.yaml of `directory` (sorted by name) and resolves `gait`: a path to a file
// (it contains a '/' or ends in .yaml) is loaded too and replaces a gait of the same name;
// anything else names a gait of the directory. Throws ToolError(66) for files that can't be
// read and UsageError for malformed gait files, an unknown gait name or duplicated names.
GaitLibrary loadGaits(const std::string& directory, const std::string& gait);

// The gaits with `legs` legs (others are left out), their cycle times scaled to the robot by
// Froude similarity (lib/robot's scaledCycleTime); ToolError(65) when the initial gait has
// another leg count than the robot of the stream.
std::vector<gait::GaitPattern> gaitsForLegs(const GaitLibrary& library, int legs,
                                            const robot::RobotParameters& robot);

}  // namespace stride::footholds
