#include "stride/motion/motion_planner.hpp"

#include <cmath>
#include <numbers>

#include "stride/motion/horizon.hpp"
#include "stride/motion/path_regularizer.hpp"
#include "stride/motion/slsqp_solver.hpp"
#include "stride/motion/storage_reuse.hpp"

namespace stride::motion {

namespace {

// The angle equal to `angle` modulo 2 pi closest to `near`.
double unwrapNear(double angle, double near) {
  const double two_pi = 2.0 * std::numbers::pi;
  return angle - two_pi * std::round((angle - near) / two_pi);
}

bool covers(const PiecewiseQuintic& p, double t) {
  return !p.empty() && t >= p.startTime() - 1e-9 && t <= p.endTime() + 1e-9;
}

}  // namespace

MotionPlanner::MotionPlanner(const MotionModel& model, const MotionConfig& config)
    : model_(model), config_(config), torso_(config.torso) {}

void MotionPlanner::setConfig(const MotionConfig& config) {
  const State s = state();
  config_ = config;
  torso_ = TorsoControl(config.torso);
  setState(s);
}

MotionPlanner::State MotionPlanner::state() const {
  State s;
  s.previous = previous_;
  s.torso_plane = torso_.plane();
  s.torso_initialized = torso_.initialized();
  s.last_time = last_time_;
  s.has_last_time = has_last_time_;
  return s;
}

void MotionPlanner::setState(const State& s) {
  previous_.segments().assign(s.previous.segments().begin(), s.previous.segments().end());
  if (s.torso_initialized) {
    torso_.setPlane(s.torso_plane);
  } else {
    torso_.reset();
  }
  last_time_ = s.last_time;
  has_last_time_ = s.has_last_time;
}

void MotionPlanner::reset() {
  setState(State{});
}

const MotionResult& MotionPlanner::plan(const MotionInput& input) {
  MotionResult& r = result_;
  r.solve = SolveInfo{};
  r.kept_previous = false;
  segmentHorizon(input.phases, config_.max_segment_duration, config_.min_phase_duration, segments_);
  const std::vector<Segment>& segments = segments_;

  // The support the plan uses, in absolute time (storage kept from tick to tick).
  resizeKeepingStorage(r.support, spare_support_, input.phases.size());
  double t = input.time;
  for (std::size_t p = 0; p < input.phases.size(); ++p) {
    const SupportPhase& phase = input.phases[p];
    PlannedSupport& s = r.support[p];
    s.start = t;
    s.end = t + phase.duration;
    s.legs.clear();
    for (const StanceFoot& f : phase.stance) s.legs.push_back(f.leg);
    s.vertices = phase.polygon;
    t += phase.duration;
  }
  if (segments.empty()) {
    r.solve.status = SolveStatus::kFailed;
    r.solve.solver = config_.mode == PlanMode::kTorso ? "torso" : "sqp";
    r.trajectory = previous_;
    r.trajectory.dropBefore(input.time);
    r.kept_previous = true;
    return r;
  }

  // Torso control's filter advances to the plan start (4.1.2).
  const double dt = has_last_time_ ? input.time - last_time_ : 0.0;
  torso_.update(adaptedPlaneAt(input, 0.0), dt);
  last_time_ = input.time;
  has_last_time_ = true;

  // Eq. 4.11: zeta_0 blends the measured state with the previous plan at this time.
  Vector6 zeta_0 = input.zeta, zeta_dot_0 = input.zeta_dot;
  const bool have_previous = covers(previous_, input.time);
  if (have_previous) {
    const MotionState prev = previous_.evaluate(input.time);
    for (int d = kYaw; d <= kRoll; ++d) zeta_0(d) = unwrapNear(zeta_0(d), prev.position(d));
    const double mu = config_.initial_blend;
    zeta_0 = (1.0 - mu) * zeta_0 + mu * prev.position;
    zeta_dot_0 = (1.0 - mu) * zeta_dot_0 + mu * prev.velocity;
  }

  buildPathRegularizer(input, segments, torso_, zeta_0, regularizer_);
  const PathRegularizer& regularizer = regularizer_;
  r.regularizer = regularizer.path;

  if (config_.mode == PlanMode::kTorso) {
    r.trajectory = regularizer.path;
    r.solve.solver = "torso";
    r.solve.status = SolveStatus::kNotRun;
    previous_ = r.trajectory;
    return r;
  }

  const VariableSpace space =
      config_.solver == SolverKind::kSlsqp && config_.slsqp_coefficient_space
          ? VariableSpace::kCoefficients
          : VariableSpace::kKnotStates;
  problem_.build(input, model_, config_, segments, regularizer,
                 have_previous ? &previous_ : nullptr, zeta_0, zeta_dot_0, space);
  // Warm start: the previous plan at the new knots (the regularizer beyond its end).
  problem_.initialPoint(have_previous && config_.warm_start ? &previous_ : nullptr, x_);
  r.solve = config_.solver == SolverKind::kSqp ? sqp_.solve(problem_, x_, config_)
                                               : solveSlsqp(problem_, x_, config_);

  // An iteration or time limit leaves the last iterate, usable when at least one iteration ran
  // and it is feasible; a relaxed solve is the least violation the constraints allow, better
  // than a previous plan made for another state; anything else keeps the previous plan.
  const bool usable =
      r.solve.status == SolveStatus::kOptimal || r.solve.status == SolveStatus::kRelaxed ||
      ((r.solve.status == SolveStatus::kMaxIterations ||
        r.solve.status == SolveStatus::kTimeLimit) &&
       r.solve.iterations > 0 && r.solve.max_violation <= 1e3 * config_.feasibility_tolerance);
  if (usable) {
    problem_.trajectory(x_, r.trajectory);
    previous_ = r.trajectory;
  } else {
    // Keep the previous plan from now on (a failing solver is not an error). With
    // none, the path regularizer is the plan, and the one kept by the next failure: what was
    // written last stays the motion until a solve succeeds.
    if (have_previous) {
      r.trajectory = previous_;
      r.trajectory.dropBefore(input.time);
    } else {
      r.trajectory = regularizer.path;
      previous_ = r.trajectory;
    }
    r.kept_previous = true;
  }
  return r;
}

}  // namespace stride::motion
