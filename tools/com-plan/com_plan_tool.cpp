// com-plan: the CoM motion planner of thesis chapter 4. Reads RobotModel, RobotState,
// VelocityCommand, ContactSchedule and Footholds; on every tick it is due (a function of seq
// only) it plans the 6-DoF base motion over the schedule's horizon from the tick's RobotState,
// warm-started from its previous plan, and writes a MotionPlan before forwarding the state.
// --mode torso plans by torso control alone (4.1), the thesis' baseline. A failed solve keeps
// the previous plan (from the tick on) and says so in an Event.

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "com-plan/plan_config.hpp"
#include "com-plan/plan_input.hpp"
#include "common/robot_source.hpp"
#include "common/stopwatch.hpp"
#include "common/tool.hpp"
#include "stride/common/sample_statistics.hpp"
#include "stride/motion/motion_planner.hpp"
#include "com-plan/com_plan_tool.hpp"

namespace {

using namespace stride;

struct Flags {
  std::string mode = "motion";
  std::string solver = "sqp";
  std::string dofs = "all";
  std::string kinematic = "full";
  double rate = 50.0;
  double tick_rate = 400.0;
  std::string config;
  bool stats = false;
};

const char* statusName(motion::SolveStatus s) {
  switch (s) {
    case motion::SolveStatus::kNotRun:
      return "not run";
    case motion::SolveStatus::kOptimal:
      return "optimal";
    case motion::SolveStatus::kMaxIterations:
      return "iteration limit";
    case motion::SolveStatus::kTimeLimit:
      return "time limit";
    case motion::SolveStatus::kInfeasible:
      return "infeasible";
    case motion::SolveStatus::kFailed:
      return "failed";
    case motion::SolveStatus::kRelaxed:
      return "relaxed";
  }
  return "unknown";
}

// What --stats prints at the end of input.
struct Stats {
  int plans = 0;
  int optimal = 0;
  int kept = 0;
  std::vector<double> wall_ms, cpu_ms, iterations;
};

}  // namespace

int stride::complan::toolMain(int argc, char** argv) {
  tool::Tool t("com-plan",
               "Plans the 6-DoF CoM motion over the contact schedule's horizon (thesis ch. 4): "
               "ZMP-based motion optimization with kinematic constraints, or torso control "
               "alone; writes a MotionPlan on every tick it is due.");
  Flags flags;
  auto& o = t.options();
  o.add("--mode", flags.mode,
        "motion: the motion optimization of 4.2-4.3; torso: torso control alone (4.1), the "
        "baseline",
        "", {"motion", "torso"});
  o.add("--solver", flags.solver,
        "sqp: the SQP on lib/qp (real-time path); slsqp: NLopt's SLSQP on the same problem "
        "(reference)",
        "", {"sqp", "slsqp"});
  o.add("--dofs", flags.dofs,
        "Optimized DoFs: xyz = CoM position only (orientation from torso control), all = "
        "x, y, z, yaw, pitch, roll (Table 6.2)",
        "", {"xyz", "all"});
  o.add("--kinematic", flags.kinematic,
        "Leg-extension constraints (Eq. 4.22-4.28): none, translational (Eq. 4.27 only), full "
        "(Eq. 4.27 and 4.28) (Table 6.2)",
        "", {"none", "translational", "full"});
  o.add("--rate", flags.rate,
        "Plans per second: due on the ticks whose seq is a multiple of round(tick-rate / "
        "rate); 0 = every tick",
        "Hz");
  o.add("--tick-rate", flags.tick_rate,
        "Control tick rate of the stream (simulate's rates.control), to turn --rate into ticks",
        "Hz");
  o.add("--config", flags.config,
        "YAML file with the planner's other parameters: horizon, costs, constraints, torso "
        "control, solver (com-plan(1), CONFIGURATION)")
      ->type_name("FILE");
  o.flag("--stats", flags.stats,
         "At the end of input, print plan counts, iterations and plan times (wall and CPU, "
         "median and max) on stderr");
  tool::RobotSource robot(t);

  constexpr double kMaxTickRate = 100000.0;  // Hz
  constexpr double kMinPlanRate = 0.01;      // Hz: one plan per 100 s
  complan::PlanSettings settings;
  std::uint64_t period = 1;
  t.onStart([&] {
    if (!(flags.rate >= 0.0) || !std::isfinite(flags.rate)) {
      throw tool::UsageError("--rate must be >= 0");
    }
    if (!(flags.tick_rate > 0.0) || !std::isfinite(flags.tick_rate)) {
      throw tool::UsageError("--tick-rate must be > 0");
    }
    // round(tick-rate / rate) is a tick count: bounded so that it fits one.
    if (flags.tick_rate > kMaxTickRate) {
      throw tool::UsageError("--tick-rate must be <= 100000 Hz (simulate's physics limit)");
    }
    if (flags.rate != 0.0 && flags.rate < kMinPlanRate) {
      throw tool::UsageError("--rate must be 0 (every tick) or >= 0.01 Hz");
    }
    if (flags.rate > flags.tick_rate) {
      throw tool::UsageError("--rate must not exceed --tick-rate");
    }
    if (!flags.config.empty()) complan::readConfig(flags.config, settings);
    motion::MotionConfig& c = settings.motion;
    c.mode = flags.mode == "torso" ? motion::PlanMode::kTorso : motion::PlanMode::kOptimization;
    c.solver = flags.solver == "slsqp" ? motion::SolverKind::kSlsqp : motion::SolverKind::kSqp;
    c.dofs = flags.dofs == "xyz" ? motion::DofSelection::kTranslation : motion::DofSelection::kFull;
    c.kinematics = flags.kinematic == "none" ? motion::KinematicConstraints::kNone
                   : flags.kinematic == "translational"
                       ? motion::KinematicConstraints::kTranslational
                       : motion::KinematicConstraints::kFull;
    if (flags.rate > 0.0) {
      period = std::max<std::uint64_t>(
          1, static_cast<std::uint64_t>(std::llround(flags.tick_rate / flags.rate)));
    }
    robot.loadFromFlags();
  });

  t.consume<fb::ContactSchedule>();
  t.consume<fb::Footholds>();
  t.consume<fb::VelocityCommand>();

  std::unique_ptr<complan::PlanInputBuilder> builder;
  std::unique_ptr<motion::MotionPlanner> planner;
  motion::MotionInput input;
  Stats stats;
  t.onTick([&](const tool::Tick& tick, tool::Emitter& out) {
    const robot::RobotModel& model = robot.require(tick);
    const bool new_robot = robot.changed() || !builder;
    if (new_robot) {
      builder = std::make_unique<complan::PlanInputBuilder>(model);
      motion::MotionConfig c = settings.motion;
      if (!settings.nominal_height_given) {
        c.torso.nominal_height = builder->geometry().nominal_height;
      }
      planner = std::make_unique<motion::MotionPlanner>(builder->geometry().model, c);
    }
    builder->checkState(tick.state());
    const io::Frame* schedule = tick.latestFrame(fb::Payload::ContactSchedule);
    const io::Frame* footholds = tick.latestFrame(fb::Payload::Footholds);
    // Each frame is checked when it arrives, and again against a new robot.
    if (schedule != nullptr && (new_robot || tick.isNew<fb::ContactSchedule>())) {
      builder->checkSchedule(*schedule);
    }
    if (footholds != nullptr && (new_robot || tick.isNew<fb::Footholds>())) {
      builder->checkFootholds(*footholds);
    }
    // Due ticks depend on seq alone; before the first ContactSchedule there is nothing to plan.
    if (tick.seq() % period != 0 || schedule == nullptr) return;

    builder->build(tick.state(), *schedule, footholds, tick.latest<fb::VelocityCommand>(), input);
    const tool::Stopwatch stopwatch;
    const motion::MotionResult& r = planner->plan(input);
    const auto [wall, cpu] = stopwatch.elapsed();

    ++stats.plans;
    stats.wall_ms.push_back(1e3 * wall);
    stats.cpu_ms.push_back(1e3 * cpu);
    stats.iterations.push_back(r.solve.iterations);
    if (r.solve.status == motion::SolveStatus::kOptimal) ++stats.optimal;
    if (r.trajectory.empty() || !complan::isFinite(r.trajectory)) {
      // Never a NaN on the wire: no plan at all is said, not written.
      ++stats.kept;
      out.event(fb::EventLevel::Warning, "no_plan",
                std::string("com-plan: no plan at t = ") + std::to_string(tick.stamp()) + " (" +
                    statusName(r.solve.status) + ", no previous plan)");
      return;
    }
    out.emit(complan::buildMotionPlan(out.fbb(), r, flags.mode == "torso"));
    if (r.kept_previous) {
      ++stats.kept;
      out.event(fb::EventLevel::Warning, "solver_failed",
                "com-plan: " + r.solve.solver + " " + statusName(r.solve.status) +
                    " at t = " + std::to_string(tick.stamp()) + ": kept the previous plan");
    }
  });
  t.onEnd([&](tool::Emitter&) {
    if (!flags.stats) return;
    tool::diagnostic(t.name(), std::to_string(stats.plans) + " plans (" + flags.solver + ", " +
                                   flags.mode + "), " + std::to_string(stats.optimal) +
                                   " optimal, " + std::to_string(stats.kept) +
                                   " kept the previous");
    char line[256];
    std::snprintf(line, sizeof line,
                  "iterations median %.1f max %.0f; plan time wall median %.3f max %.3f ms, CPU "
                  "median %.3f max %.3f ms",
                  median(stats.iterations), maximum(stats.iterations), median(stats.wall_ms),
                  maximum(stats.wall_ms), median(stats.cpu_ms), maximum(stats.cpu_ms));
    tool::diagnostic(t.name(), line);
  });
  return t.run(argc, argv);
}
