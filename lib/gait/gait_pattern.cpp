#include "stride/gait/gait_pattern.hpp"

#include <cmath>

#include <yaml-cpp/yaml.h>

namespace stride::gait {

namespace {

double wrapPhase(double phase) {
  const double wrapped = phase - std::floor(phase);
  return wrapped >= 1.0 ? 0.0 : wrapped;  // floor rounding can give exactly 1 for tiny negatives
}

double readNumber(const YAML::Node& node, const std::string& what) {
  if (!node || !node.IsScalar()) throw GaitFormatError(what + ": missing or not a number");
  try {
    return node.as<double>();
  } catch (const YAML::Exception&) {
    throw GaitFormatError(what + ": not a number ('" + node.Scalar() + "')");
  }
}

}  // namespace

double GaitPattern::swingFraction(int leg) const {
  const LegPhases& phases = legs.at(static_cast<std::size_t>(leg));
  if (!phases.swings) return 0.0;
  return wrapPhase(phases.touchdown - phases.liftoff);
}

bool GaitPattern::inContactAtPhase(int leg, double phase) const {
  const LegPhases& phases = legs.at(static_cast<std::size_t>(leg));
  if (!phases.swings) return true;
  // Phase elapsed since lift-off, modulo the cycle: the leg swings while it is below the swing
  // fraction. One formula for wrapping and non-wrapping swings.
  return wrapPhase(phase - phases.liftoff) >= swingFraction(leg);
}

void GaitPattern::validate() const {
  if (!(cycle_time > 0.0) || !std::isfinite(cycle_time)) {
    throw GaitFormatError("gait '" + name + "': cycle_time must be a positive number of seconds");
  }
  if (cycle_time < kMinCycleTime || cycle_time > kMaxCycleTime) {
    throw GaitFormatError("gait '" + name + "': cycle_time must be between 0.1 and 10 s, got " +
                          std::to_string(cycle_time));
  }
  if (legs.empty()) throw GaitFormatError("gait '" + name + "': legs: at least one leg expected");
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const LegPhases& leg = legs[i];
    if (!leg.swings) continue;
    const std::string where = "gait '" + name + "': legs[" + std::to_string(i) + "]";
    if (!(leg.liftoff >= 0.0 && leg.liftoff < 1.0)) {
      throw GaitFormatError(where + ".liftoff must be in [0, 1)");
    }
    if (!(leg.touchdown >= 0.0 && leg.touchdown < 1.0)) {
      throw GaitFormatError(where +
                            ".touchdown must be in [0, 1) (the file may write the cycle end as 1)");
    }
    if (leg.touchdown == leg.liftoff) {
      throw GaitFormatError(where + ": touchdown equals liftoff (a swing of zero length)");
    }
  }
}

GaitPattern parseGaitPattern(std::string_view yaml_text) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    throw GaitFormatError(std::string("not valid YAML: ") + e.what());
  }
  if (!root.IsMap())
    throw GaitFormatError("a gait file is a YAML mapping (name, cycle_time, legs)");

  GaitPattern gait;
  if (!root["name"] || !root["name"].IsScalar()) throw GaitFormatError("name: missing");
  gait.name = root["name"].Scalar();
  if (gait.name.empty()) throw GaitFormatError("name: empty");
  gait.cycle_time = readNumber(root["cycle_time"], "cycle_time");

  const YAML::Node legs = root["legs"];
  if (!legs || !legs.IsSequence()) throw GaitFormatError("legs: missing or not a list");
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const YAML::Node leg = legs[i];
    const std::string where = "legs[" + std::to_string(i) + "]";
    if (!leg.IsMap())
      throw GaitFormatError(where + ": expected a mapping {leg, liftoff, touchdown}");
    for (const auto& entry : leg) {
      const std::string key = entry.first.Scalar();
      if (key != "leg" && key != "liftoff" && key != "touchdown") {
        throw GaitFormatError(where + ": unknown field '" + key + "'");
      }
    }
    gait.leg_names.push_back(leg["leg"] ? leg["leg"].Scalar() : std::string());
    LegPhases phases;
    const bool has_liftoff = static_cast<bool>(leg["liftoff"]);
    const bool has_touchdown = static_cast<bool>(leg["touchdown"]);
    if (has_liftoff != has_touchdown) {
      throw GaitFormatError(where +
                            ": liftoff and touchdown go together (neither = always stance)");
    }
    if (has_liftoff) {
      phases.swings = true;
      phases.liftoff = readNumber(leg["liftoff"], where + ".liftoff");
      phases.touchdown = readNumber(leg["touchdown"], where + ".touchdown");
      // 1.0 is the end of the cycle, the same instant as phase 0 of the next one.
      if (phases.touchdown == 1.0) phases.touchdown = 0.0;
    }
    gait.legs.push_back(phases);
  }
  for (const auto& entry : root) {
    const std::string key = entry.first.Scalar();
    if (key != "name" && key != "cycle_time" && key != "legs") {
      throw GaitFormatError("unknown field '" + key + "'");
    }
  }
  gait.validate();
  return gait;
}

}  // namespace stride::gait
