#pragma once
// The scalar keys of a whole-body controller config (wbc-step --config) as one table: the key,
// the WbcConfig field it sets, its unit and its range. The defaults written in wbc-step(1)'s
// CONFIGURATION and in lib/wbc/README.md are checked against it and against WbcConfig{}
// (tests/tools/config_defaults_test.cpp), so a default changed in one place and not the others
// fails a test.
#include <array>
#include <string_view>

#include "stride/wbc/whole_body_controller.hpp"

namespace stride::wbc {

struct WbcConfigKey {
  std::string_view key;    // path in the YAML file, e.g. "friction.mu"
  std::string_view unit;   // "" for a number without unit
  std::string_view range;  // as the man page's "Ranges" states it
  double (*field)(const WbcConfig&);
};

inline const std::array<WbcConfigKey, 13>& wbcConfigKeys() {
  static const std::array<WbcConfigKey, 13> keys = {{
      {"friction.mu", "", "> 0", [](const WbcConfig& c) { return c.friction.mu; }},
      {"friction.facets", "", "3..64",
       [](const WbcConfig& c) { return static_cast<double>(c.friction.facets); }},
      {"friction.min_normal_force", "N", ">= 0",
       [](const WbcConfig& c) { return c.friction.min_normal_force; }},
      {"friction.max_normal_force", "N", "0 or >= min_normal_force",
       [](const WbcConfig& c) { return c.friction.max_normal_force; }},
      {"contact.early_touchdown_phase", "", "[0, 1]",
       [](const WbcConfig& c) { return c.contact.early_touchdown_phase; }},
      {"contact.late_touchdown_speed", "m/s", ">= 0",
       [](const WbcConfig& c) { return c.late_touchdown_speed; }},
      {"torque_limit_scale", "", "> 0", [](const WbcConfig& c) { return c.torque_limit_scale; }},
      {"joint.kp", "N m/rad", ">= 0", [](const WbcConfig& c) { return c.joint_kp; }},
      {"joint.kd", "N m s/rad", ">= 0", [](const WbcConfig& c) { return c.joint_kd; }},
      {"safe.hold_previous_ticks", "", ">= 0",
       [](const WbcConfig& c) { return static_cast<double>(c.hold_previous_ticks); }},
      {"safe.kp", "N m/rad", ">= 0", [](const WbcConfig& c) { return c.safe_kp; }},
      {"safe.kd", "N m s/rad", ">= 0", [](const WbcConfig& c) { return c.safe_kd; }},
      {"ho.polish_rounds", "", ">= 0",
       [](const WbcConfig& c) { return static_cast<double>(c.ho.polish_rounds); }},
  }};
  return keys;
}

}  // namespace stride::wbc
