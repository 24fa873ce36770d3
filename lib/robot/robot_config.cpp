#include "stride/robot/robot_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <optional>
#include <string>

#include "stride/common/yaml_section.hpp"
#include "stride/robot/robot_error.hpp"

namespace stride::robot {
namespace {

[[noreturn]] void fail(const std::string& message) {
  throw RobotModelError(RobotModelError::Kind::kInvalidConfig, "robot config: " + message);
}

std::string keyName(const YAML::Node& key) {
  if (std::optional<std::string> name = plainKeyName(key)) return *name;
  fail(kComplexKeyMessage);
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
      const std::string key = keyName(kv.first);
      if (key != "foot") fail("unknown key 'legs." + leg + "." + key + "' (expected foot)");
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
