#include "footholds/planner_config.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/config_file.hpp"
#include "stride/gait/gait_scheduler.hpp"

namespace stride::footholds {

namespace {
// A key the file does not give keeps this (read() leaves the value alone).
constexpr double kNotGiven = std::numeric_limits<double>::quiet_NaN();
}  // namespace

void readConfig(const std::string& path, ToolConfig& config) {
  tool::YamlSection root = tool::loadConfig(path);
  root.read("horizon", config.planner.horizon);
  if (!(config.planner.horizon > 0.0 && config.planner.horizon <= gait::kMaxHorizon))
    root.fail("horizon", "must be > 0 and <= 4 s (gait::kMaxHorizon)");

  tool::YamlSection fh = root.section("footholds");
  foothold::FootholdParams& p = config.planner.footholds;
  fh.read("feedforward_scale", p.feedforward_scale);
  fh.read("feedback_gain", p.feedback_gain);
  fh.read("predict_hip", p.predict_hip);
  fh.read("edge_weight", p.edge_weight);
  fh.read("edge_sigma", p.edge_sigma);
  fh.read("critical_distance", p.critical_distance);
  fh.read("safety_margin", p.safety_margin);
  fh.read("step_over_search", p.step_over_search);
  fh.read("unknown_is_unsafe", p.unknown_is_unsafe);
  fh.read("unknown_after_known_is_unsafe", p.unknown_after_known_is_unsafe);
  fh.read("min_edge_width", p.min_edge_width);
  double reach_radius = kNotGiven;
  fh.read("reach_radius", reach_radius);
  if (!std::isnan(reach_radius)) config.reach_radius = reach_radius;
  std::string stance = config.nominal_stance ? "nominal" : "hip";
  fh.read("default_stance", stance);
  if (stance != "nominal" && stance != "hip") {
    fh.fail("default_stance", "expected nominal or hip, got '" + stance + "'");
  }
  config.nominal_stance = stance == "nominal";
  if (config.reach_radius && !(*config.reach_radius > 0.0)) fh.fail("reach_radius", "must be > 0");
  tool::YamlSection w = fh.section("weights");
  w.read("corrected_x", p.weights.corrected.x());
  w.read("corrected_y", p.weights.corrected.y());
  w.read("previous_x", p.weights.previous.x());
  w.read("previous_y", p.weights.previous.y());
  w.finish();
  // Leg names are the robot's, known only once the stream's RobotModel arrives: keys here
  // are checked against it then (an unknown leg name is a usage error then).
  {
    tool::YamlSection off = fh.section("default_offset");
    for (const std::string& leg : off.keys()) {
      tool::YamlSection one = off.section(leg);
      Position xy = Position::Zero();
      one.read("x", xy.x());
      one.read("y", xy.y());
      one.finish();
      config.default_offset[leg] = xy;
    }
    off.finish();
  }
  fh.finish();

  tool::YamlSection sw = root.section("swing");
  foothold::SwingParams& s = config.planner.swing;
  double apex = kNotGiven, max_apex = kNotGiven;
  sw.read("apex_height", apex);
  sw.read("max_apex_height", max_apex);
  if (!std::isnan(apex)) config.apex_height = s.apex_height = apex;
  if (!std::isnan(max_apex)) config.max_apex_height = s.max_apex_height = max_apex;
  sw.read("clearance", s.clearance);
  sw.read("normal_offset", s.normal_offset);
  sw.read("normal_fraction", s.normal_fraction);
  sw.read("max_samples", s.max_samples);
  sw.finish();

  root.finish();
}

void finishConfig(ToolConfig& config) {
  foothold::PlannerConfig& c = config.planner;
  if (!(c.horizon > 0.0)) throw tool::UsageError("config: horizon must be > 0 s");
  c.footholds.reach_polygon = foothold::octagonReachPolygon(config.reach_radius.value_or(0.2));
  try {
    const foothold::FootholdGenerator check_footholds(1, c.footholds);
    const foothold::SwingPlanner check_swing(c.swing);
  } catch (const std::invalid_argument& e) {
    throw tool::UsageError(std::string("config: ") + e.what());
  }
}

foothold::PlannerConfig plannerConfigFor(const ToolConfig& config, const robot::RobotModel& model) {
  foothold::PlannerConfig pc = config.planner;
  const robot::RobotParameters& p = model.parameters();
  if (!config.reach_radius) {
    pc.footholds.leg_reach_polygons.clear();
    for (const robot::LegParameters& leg : p.legs) {
      pc.footholds.leg_reach_polygons.push_back(leg.reach_polygon);
    }
  }
  if (!config.apex_height) pc.swing.apex_height = p.swing_apex_height;
  if (!config.max_apex_height) pc.swing.max_apex_height = p.max_swing_apex_height;
  pc.swing.max_apex_height = std::max(pc.swing.max_apex_height, pc.swing.apex_height);
  return pc;
}

}  // namespace stride::footholds
