#pragma once
// com-plan --config FILE: every MotionConfig parameter of lib/motion that no flag sets, from
// YAML, each key optional, every default as in lib/motion and com-plan(1), CONFIGURATION:
//
//   horizon:     {max_segment_duration, min_phase_duration, sample_interval, zmp_sample_interval}
//   costs:       {acceleration: DOFS, previous: {position: DOFS, velocity: DOFS}, initial: ...,
//                 initial_blend, final: ..., regularizer: ...}
//   constraints: {final_box: DOFS, regularizer_slack_linear, regularizer_slack_quadratic,
//                 zmp_margin, zmp_sample_margin, zmp_soft_weight, kinematic_soft_samples,
//                 kinematic_soft_weight, kinematic_margin, kinematic_gradient_weight: DOFS,
//                 min_normal_force}
//   torso:       {filter_time_constant, pitch_scale, limit_leg_extension, nominal_height}
//   solver:      {warm_start, max_iterations, time_limit, tolerance, feasibility_tolerance,
//                 slsqp_coefficient_space, slsqp_max_evaluations, slsqp_tolerance}
//
// DOFS is a mapping with any of the keys x, y, z, yaw, pitch, roll (absent keys keep their
// default).
#include <string>

#include "stride/motion/motion_types.hpp"

namespace stride::complan {

struct PlanSettings {
  motion::MotionConfig motion;
  // torso.nominal_height was given; otherwise the robot's nominal stance sets it.
  bool nominal_height_given = false;
};

// Reads the file into settings (keys absent from the file keep their values). Throws
// ToolError(66) when the file can't be read and UsageError on an unknown key, a wrong type or
// a value out of range.
void readConfig(const std::string& path, PlanSettings& settings);

}  // namespace stride::complan
