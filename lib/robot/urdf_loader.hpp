#pragma once
// Building the RobotModel from URDF text and optional robot-config text (both travel in the
// RobotModel frame of a stream, so the loader takes strings; robot_files.hpp reads them from
// files for tools and tests).
//
// What the loader does (README.md has the details):
// - parses the URDF with urdfdom and checks it is a tree (a link with two parent joints or links
//   unreachable from the root are a loop);
// - merges every fixed joint into its parent, so each body is moved by one revolute, continuous
//   or prismatic joint; a root link without inertia attached by a floating joint (a "world"
//   link) is skipped;
// - requires every body to have an inertia with positive mass and a positive definite tensor;
// - finds the legs: from the config's `legs` if given, else from the feet (links whose names end
//   in foot or toe, any case) named by the tokens LF/RF/LH/RH, FL/FR/RL/RR or HL/HR in their
//   or their joints' names, and orders them LF, RF, LH, RH;
// - applies the config (stance, limits of Eq. 4.22, torque limits, friction coefficient).
// Any problem throws RobotModelError (robot_error.hpp) naming the link, joint or key.
#include <string_view>

#include "stride/common/friction.hpp"
#include "stride/robot/robot_model.hpp"

namespace stride::robot {

RobotModel loadRobotModel(std::string_view urdf_text, std::string_view config_text = {});

// Defaults used when the config doesn't give them (documented in README.md).
inline constexpr double kDefaultFrictionCoefficient = stride::kDefaultFrictionCoefficient;
inline constexpr double kDefaultExtensionMaxFraction = 0.9;  // of the leg's length at q = 0
inline constexpr double kDefaultExtensionMinFraction = 0.3;

}  // namespace stride::robot
