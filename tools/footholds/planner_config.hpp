#pragma once
// footholds --config FILE: every FootholdPlanner parameter of lib/foothold from YAML, each key
// optional, every default as in lib/foothold and footholds(1):
//
//   horizon
//   footholds: {feedforward_scale, feedback_gain, predict_hip, edge_weight, edge_sigma,
//   critical_distance,
//               safety_margin, step_over_search, unknown_is_unsafe,
//               unknown_after_known_is_unsafe, reach_radius,
//               default_stance: nominal | hip,
//               weights: {corrected_x, corrected_y, previous_x, previous_y},
//               default_offset: {<leg name>: {x, y}, ...}}
//   swing:     {apex_height, clearance, normal_offset, normal_fraction, max_apex_height,
//               max_samples}
//
// The gait (--gait) and terrain use (--no-terrain) are flags, not keys.
#include <map>
#include <optional>
#include <string>

#include "stride/common/types.hpp"
#include "stride/foothold/foothold_planner.hpp"
#include "stride/robot/robot_model.hpp"

namespace stride::footholds {

struct ToolConfig {
  foothold::PlannerConfig planner;
  // m, inner radius of an octagonal reach polygon for every leg; absent: each leg's reach
  // polygon of the robot (lib/robot's RobotParameters).
  std::optional<double> reach_radius;
  // m; absent: the robot's (scaled by its leg length).
  std::optional<double> apex_height;
  std::optional<double> max_apex_height;
  // Default footholds: the robot's nominal stance (true) or right under the hips (false).
  bool nominal_stance = true;
  // Per leg name, offset (P, m) of the default foothold from the projected hip; replaces the
  // nominal stance's for that leg.
  std::map<std::string, Position> default_offset;
};

// Reads the file into config (keys absent from the file keep their values). Throws
// ToolError(66) when the file can't be read and UsageError on an unknown key or a wrong type.
void readConfig(const std::string& path, ToolConfig& config);

// Checks every parameter by building the planner's parts once (UsageError naming the problem),
// and sets planner.footholds.reach_polygon from reach_radius.
void finishConfig(ToolConfig& config);

// The planner's configuration for `model`: the robot's parameters (reach polygons, swing apex,
// gait cycle times scaled by Froude similarity) wherever the config file gives none.
foothold::PlannerConfig plannerConfigFor(const ToolConfig& config, const robot::RobotModel& model);

}  // namespace stride::footholds
