#include "stride/robot/robot_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "stride/robot/robot_error.hpp"

namespace stride::robot {
namespace {

[[noreturn]] void fail(const std::string& message) {
  throw RobotModelError(RobotModelError::Kind::kInvalidConfig, "robot config: " + message);
}

// A complex key (`? [a, b]: 1`) has no name: as<std::string>() on it throws yaml-cpp's bad
// conversion, which a tool would take for an internal error instead of a bad config.
std::string keyName(const YAML::Node& key) {
  if (!key.IsScalar()) fail("a key must be a plain name, not a sequence or a mapping");
  return key.Scalar();
}

double positive(const YAML::Node& node, const std::string& key) {
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    fail("'" + key + "' must be a number");
  }
  if (!std::isfinite(value) || value <= 0.0) fail("'" + key + "' must be positive");
  return value;
}

std::string footOf(const YAML::Node& entry, const std::string& leg) {
  // `LF: LF_FOOT` and `LF: {foot: LF_FOOT}` are both accepted.
  if (entry.IsScalar()) return entry.Scalar();
  if (entry.IsMap()) {
    for (const auto& kv : entry) {
      if (keyName(kv.first) != "foot") {
        fail("unknown key 'legs." + leg + "." + keyName(kv.first) + "' (expected foot)");
      }
    }
    if (entry["foot"] && entry["foot"].IsScalar()) return entry["foot"].Scalar();
  }
  fail("'legs." + leg + "' must name a foot link");
}

}  // namespace

RobotConfig parseRobotConfig(std::string_view yaml_text) {
  RobotConfig config;
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    fail(std::string("not valid YAML: ") + e.what());
  }
  if (root.IsNull()) return config;
  if (!root.IsMap()) fail("the top level must be a map");

  for (const auto& kv : root) {
    const std::string key = keyName(kv.first);
    const YAML::Node& value = kv.second;
    if (key == "legs") {
      if (!value.IsMap()) fail("'legs' must map leg names to foot links");
      for (const auto& leg : value) {
        const std::string name = keyName(leg.first);
        config.legs.push_back({name, footOf(leg.second, name)});
      }
    } else if (key == "nominal_stance") {
      if (!value.IsMap()) fail("'nominal_stance' must map leg names to joint lists");
      for (const auto& leg : value) {
        const std::string name = keyName(leg.first);
        if (!leg.second.IsSequence()) fail("'nominal_stance." + name + "' must be a list");
        std::vector<double> q;
        for (const auto& x : leg.second) {
          try {
            q.push_back(x.as<double>());
          } catch (const YAML::Exception&) {
            fail("'nominal_stance." + name + "' must list numbers (rad)");
          }
          // NaN would pass every later range check (the joint limits) unnoticed.
          if (!std::isfinite(q.back()))
            fail("'nominal_stance." + name + "' must list finite numbers (rad), got " + x.Scalar());
        }
        config.nominal_stance[name] = q;
      }
    } else if (key == "leg_extension") {
      if (!value.IsMap()) fail("'leg_extension' must be a map with d_min and d_max");
      for (const auto& item : value) {
        const std::string sub = keyName(item.first);
        if (sub == "d_min") {
          config.d_min = positive(item.second, "leg_extension.d_min");
        } else if (sub == "d_max") {
          config.d_max = positive(item.second, "leg_extension.d_max");
        } else {
          fail("unknown key 'leg_extension." + sub + "' (expected d_min, d_max)");
        }
      }
      if (config.d_min && config.d_max && *config.d_min >= *config.d_max) {
        fail("leg_extension.d_min must be smaller than d_max");
      }
    } else if (key == "torque_limits") {
      if (!value.IsMap()) fail("'torque_limits' must map joint names (or default) to N m");
      for (const auto& item : value) {
        const std::string joint = keyName(item.first);
        const double limit = positive(item.second, "torque_limits." + joint);
        if (joint == "default") {
          config.default_torque_limit = limit;
        } else {
          config.torque_limits[joint] = limit;
        }
      }
    } else if (key == "friction_coefficient") {
      config.friction_coefficient = positive(value, "friction_coefficient");
    } else {
      fail("unknown key '" + key +
           "' (expected legs, nominal_stance, leg_extension, torque_limits, "
           "friction_coefficient)");
    }
  }
  return config;
}

}  // namespace stride::robot
