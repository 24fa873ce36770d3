#include "com-plan/plan_config.hpp"

#include <array>
#include <cmath>
#include <limits>

#include "common/config_file.hpp"

namespace stride::complan {

namespace {

using tool::YamlSection;

constexpr std::array<const char*, 6> kDofKeys = {"x", "y", "z", "yaw", "pitch", "roll"};

// A per-DoF mapping {x, y, z, yaw, pitch, roll}; every value must be >= 0.
void readDofs(YamlSection& parent, const std::string& key, Vector6& value) {
  YamlSection s = parent.section(key);
  for (int d = 0; d < 6; ++d) {
    s.read(kDofKeys[d], value(d));
    if (!(value(d) >= 0.0)) s.fail(kDofKeys[d], "must be >= 0");
  }
  s.finish();
}

void readTracking(YamlSection& parent, const std::string& key, motion::TrackingWeights& w) {
  YamlSection s = parent.section(key);
  readDofs(s, "position", w.position);
  readDofs(s, "velocity", w.velocity);
  s.finish();
}

void positive(YamlSection& s, const std::string& key, double& value) {
  s.read(key, value);
  if (!(value > 0.0)) s.fail(key, "must be > 0");
}

// The finest sample grids accepted: a 4 s horizon then has 400 cost samples and 800 ZMP
// samples, a QP that still fits in memory and solves in seconds, where 1e-9 s would not.
constexpr double kMinSampleInterval = 0.01;      // s
constexpr double kMinZmpSampleInterval = 0.005;  // s

void atLeast(YamlSection& s, const std::string& key, double& value, double least) {
  s.read(key, value);
  if (!(value >= least)) s.fail(key, "must be >= " + std::to_string(least).substr(0, 5) + " s");
}

void nonNegative(YamlSection& s, const std::string& key, double& value) {
  s.read(key, value);
  if (!(value >= 0.0)) s.fail(key, "must be >= 0");
}

void unit(YamlSection& s, const std::string& key, double& value) {
  s.read(key, value);
  if (!(value >= 0.0 && value <= 1.0)) s.fail(key, "must be in [0, 1]");
}

}  // namespace

void readConfig(const std::string& path, PlanSettings& settings) {
  motion::MotionConfig& c = settings.motion;
  YamlSection root = tool::loadConfig(path);

  YamlSection horizon = root.section("horizon");
  positive(horizon, "max_segment_duration", c.max_segment_duration);
  nonNegative(horizon, "min_phase_duration", c.min_phase_duration);
  atLeast(horizon, "sample_interval", c.sample_interval, kMinSampleInterval);
  atLeast(horizon, "zmp_sample_interval", c.zmp_sample_interval, kMinZmpSampleInterval);
  horizon.finish();

  YamlSection costs = root.section("costs");
  readDofs(costs, "acceleration", c.acceleration_weight);
  readTracking(costs, "previous", c.previous);
  readTracking(costs, "initial", c.initial);
  unit(costs, "initial_blend", c.initial_blend);
  readTracking(costs, "final", c.final_state);
  readTracking(costs, "regularizer", c.regularizer);
  costs.finish();

  YamlSection constraints = root.section("constraints");
  readDofs(constraints, "final_box", c.final_box);
  nonNegative(constraints, "regularizer_slack_linear", c.regularizer_slack_linear);
  nonNegative(constraints, "regularizer_slack_quadratic", c.regularizer_slack_quadratic);
  nonNegative(constraints, "zmp_margin", c.zmp_margin);
  nonNegative(constraints, "min_normal_force", c.min_normal_force);
  nonNegative(constraints, "zmp_sample_margin", c.zmp_sample_margin);
  positive(constraints, "zmp_soft_weight", c.zmp_soft_weight);
  nonNegative(constraints, "zmp_line_band", c.zmp_line_band);
  constraints.read("kinematic_soft_samples", c.kinematic_soft_samples);
  if (c.kinematic_soft_samples < 0) constraints.fail("kinematic_soft_samples", "must be >= 0");
  positive(constraints, "kinematic_soft_weight", c.kinematic_soft_weight);
  nonNegative(constraints, "kinematic_margin", c.kinematic_margin);
  readDofs(constraints, "kinematic_gradient_weight", c.kinematic_gradient_weight);
  constraints.finish();

  YamlSection torso = root.section("torso");
  nonNegative(torso, "filter_time_constant", c.torso.filter_time_constant);
  unit(torso, "pitch_scale", c.torso.pitch_scale);
  torso.read("limit_leg_extension", c.torso.limit_leg_extension);
  double height = std::numeric_limits<double>::quiet_NaN();  // stays NaN when absent
  torso.read("nominal_height", height);
  if (!std::isnan(height)) {
    if (!(height > 0.0)) torso.fail("nominal_height", "must be > 0");
    c.torso.nominal_height = height;
    settings.nominal_height_given = true;
  }
  torso.finish();

  YamlSection solver = root.section("solver");
  solver.read("warm_start", c.warm_start);
  solver.read("max_iterations", c.max_iterations);
  if (c.max_iterations < 1) solver.fail("max_iterations", "must be >= 1");
  nonNegative(solver, "time_limit", c.time_limit);
  positive(solver, "tolerance", c.tolerance);
  positive(solver, "feasibility_tolerance", c.feasibility_tolerance);
  nonNegative(solver, "elastic_weight", c.elastic_weight);
  solver.read("slsqp_coefficient_space", c.slsqp_coefficient_space);
  solver.read("slsqp_max_evaluations", c.slsqp_max_evaluations);
  if (c.slsqp_max_evaluations < 1) solver.fail("slsqp_max_evaluations", "must be >= 1");
  positive(solver, "slsqp_tolerance", c.slsqp_tolerance);
  solver.finish();

  root.finish();
}

}  // namespace stride::complan
