#pragma once
// The CoM motion planner of `com-plan` (thesis chapter 4): per planning tick it updates torso
// control's filtered plane, builds the path regularizer over the horizon of the support phases,
// and either returns it (`--mode torso`, the 4.1 baseline) or transcribes and solves the motion
// optimization of 4.2-4.3 with the SQP (default) or NLopt's SLSQP (reference). The previous plan
// warm-starts the next solve (time-shifted: it is evaluated at the new knot times) and enters
// Eq. 4.10 and 4.11. When a solve fails, the previous plan stays and the status says why.
//
// Usage (the tool's main):
//   MotionPlanner planner(model, config);
//   for each tick: const MotionResult& r = planner.plan(input);  // write r as a MotionPlan
#include <memory>

#include "stride/motion/horizon.hpp"
#include "stride/motion/motion_problem.hpp"
#include "stride/motion/motion_types.hpp"
#include "stride/motion/path_regularizer.hpp"
#include "stride/motion/sqp_solver.hpp"
#include "stride/motion/torso_control.hpp"

namespace stride::motion {

class MotionPlanner {
 public:
  MotionPlanner(const MotionModel& model, const MotionConfig& config);

  // Plans from input.time over input.phases. The returned reference stays valid until the
  // next call.
  const MotionResult& plan(const MotionInput& input);

  // What carries over between ticks: the last accepted plan and torso control's filter.
  struct State {
    PiecewiseQuintic previous;
    TerrainPlane torso_plane;
    bool torso_initialized = false;
    double last_time = 0.0;
    bool has_last_time = false;
  };
  State state() const;
  void setState(const State& state);
  void reset();

  const MotionConfig& config() const { return config_; }
  void setConfig(const MotionConfig& config);
  const MotionModel& model() const { return model_; }
  // The problem of the last optimizing plan() (for tests and diagnostics).
  const MotionProblem& problem() const { return problem_; }

 private:
  MotionModel model_;
  MotionConfig config_;
  TorsoControl torso_;
  PiecewiseQuintic previous_;
  double last_time_ = 0.0;
  bool has_last_time_ = false;
  MotionProblem problem_;
  SqpSolver sqp_;
  MotionResult result_;
  VectorX x_;
  // Per-tick storage, kept so that a tick allocates as little as it can.
  std::vector<Segment> segments_;
  PathRegularizer regularizer_;
  std::vector<PlannedSupport> spare_support_;
};

}  // namespace stride::motion
