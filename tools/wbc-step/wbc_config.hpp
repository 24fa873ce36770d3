#pragma once
// wbc-step --config FILE: the whole-body controller's parameters (lib/wbc WbcConfig, the
// thesis' Table 5.1) from YAML, each key optional, every default as in lib/wbc and
// wbc-step(1):
//
//   torso_linear:  {priority, weight, kp: [x, y, z], kd: [x, y, z]}
//   torso_angular: {priority, weight, kp, kd}
//   swing_foot:    {priority, weight, kp, kd}
//   contact_force: {priority, weight}
//   friction:      {mu, facets, inscribed, min_normal_force, max_normal_force}
//   contact:       {early_touchdown_phase, use_measured_contact, late_touchdown_speed}
//   torque_limit_scale
//   joint:         {kp, kd}
//   safe:          {hold_previous_ticks, kp, kd}
//   ho:            {regularization, polish_rounds, rank_tolerance}
#include <string>

#include "stride/wbc/whole_body_controller.hpp"

namespace stride::wbcstep {

// Reads the file into config (absent keys keep their values). mu_given is set when the file
// gives friction.mu (otherwise the robot config's friction coefficient is used). Throws
// ToolError(66) when the file can't be read and UsageError on an unknown key, a wrong type or a
// value out of range.
void readConfig(const std::string& path, wbc::WbcConfig& config, bool& mu_given);

}  // namespace stride::wbcstep
