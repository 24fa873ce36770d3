// wbc-step: the whole-body controller of thesis chapter 5 on the stream. Reads RobotModel,
// RobotState, MotionPlan, SwingTrajectories, ContactSchedule and ElevationMap (its normal
// layers); on every RobotState it solves the hierarchical optimization of lib/wbc (equations of
// motion, torque limits, friction pyramids about the terrain normal at each stance foot,
// stance feet fixed; torso and swing-foot tracking; contact-force minimization) and writes a
// JointCommand with the state's seq before forwarding the state. Without a MotionPlan and a
// ContactSchedule it stands: every leg in stance, the base held at its first pose. A failed
// solve is an Event and a safe command, never NaN.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "common/robot_source.hpp"
#include "common/tool.hpp"
#include "stride/wbc/whole_body_controller.hpp"
#include "wbc-step/stream_input.hpp"
#include "wbc-step/wbc_config.hpp"
#include "wbc-step/wbc_step_tool.hpp"

namespace {

using namespace stride;

struct Flags {
  std::string config;
  std::string friction_normal = "map";
  bool stats = false;
};

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// What --stats prints at the end of input.
struct Stats {
  std::uint64_t ticks = 0;
  std::uint64_t status[4] = {0, 0, 0, 0};  // by WbcStatus
  std::uint64_t planned = 0;               // ticks with a MotionPlan reference
  std::vector<double> wall_us, cpu_us;
  std::vector<int> qp_variables, qp_inequalities;  // per HO level, of the last tick
  static double quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
  }
};

}  // namespace

int stride::wbcstep::toolMain(int argc, char** argv) {
  tool::Tool t("wbc-step",
               "Whole-body controller (thesis ch. 5): hierarchical optimization with friction "
               "pyramids about the measured terrain normal; writes a JointCommand on every "
               "RobotState.");
  Flags flags;
  auto& o = t.options();
  o.add("--config", flags.config,
        "YAML file with the task priorities, weights and gains (Table 5.1), friction, contact "
        "logic, safe command and solver settings (wbc-step(1), CONFIGURATION)")
      ->type_name("FILE");
  o.add("--friction-normal", flags.friction_normal,
        "Normal of each stance foot's friction pyramid: map = the ElevationMap's normal layers "
        "at the foot (thesis 5.2; the plane normal where the map has none), plane = the normal "
        "of the plane through the feet (the thesis' comparison)",
        "", {"map", "plane"});
  o.flag("--stats", flags.stats,
         "At the end of input, print tick counts by status, the QP sizes per priority and the "
         "control time per tick (wall and CPU, median, 99th percentile and max) on stderr");
  tool::RobotSource robot(t);

  // The controller's parameters for a robot: the defaults with their gains scaled to the robot
  // (lib/robot's task_frequency_scale, joint_gain_scale), then the --config file's values as
  // they are, then the robot's friction coefficient unless the file gives one.
  const auto configFor = [&](const robot::RobotModel* model) {
    wbc::WbcConfig c;
    if (model != nullptr) {
      c = wbc::withGainsScaled(c, model->parameters().task_frequency_scale,
                               model->parameters().joint_gain_scale);
    }
    bool mu_given = false;
    if (!flags.config.empty()) wbcstep::readConfig(flags.config, c, mu_given);
    c.normal_source =
        flags.friction_normal == "plane" ? wbc::NormalSource::kPlane : wbc::NormalSource::kMeasured;
    if (!mu_given && model != nullptr) c.friction.mu = model->frictionCoefficient();
    return c;
  };
  t.onStart([&] {
    configFor(nullptr);  // a bad --config fails before any I/O
    robot.loadFromFlags();
  });

  t.consume<fb::MotionPlan>();
  t.consume<fb::SwingTrajectories>();
  t.consume<fb::ContactSchedule>();
  t.consume<fb::ElevationMap>();

  std::unique_ptr<wbcstep::StreamInput> stream;
  std::unique_ptr<wbc::WholeBodyController> controller;
  std::unique_ptr<wbc::WbcInput> input;
  Stats stats;
  wbc::WbcStatus last_status = wbc::WbcStatus::kOk;
  const auto check = [&](const io::Frame& f) {
    if (!stream) return;  // checked once the robot is known (latest frames are re-checked then)
    switch (f.type()) {
      case fb::Payload::MotionPlan:
        stream->checkPlan(f);
        break;
      case fb::Payload::SwingTrajectories:
        stream->checkSwings(f);
        break;
      case fb::Payload::ContactSchedule:
        stream->checkSchedule(f);
        break;
      case fb::Payload::ElevationMap:
        stream->checkMap(f);
        break;
      default:
        break;
    }
  };
  t.onFrame([&](const io::Frame& f, tool::Emitter&) { check(f); });
  t.onTick([&](const tool::Tick& tick, tool::Emitter& out) {
    const robot::RobotModel& model = robot.require(tick);
    if (robot.changed() || !stream) {
      const wbc::WbcConfig c = configFor(&model);
      stream = std::make_unique<wbcstep::StreamInput>(model);
      controller = std::make_unique<wbc::WholeBodyController>(model.numJoints(), model.numLegs(),
                                                              model.torqueLimits(), c);
      input = std::make_unique<wbc::WbcInput>(model.numJoints(), model.numLegs());
      for (fb::Payload type : {fb::Payload::MotionPlan, fb::Payload::SwingTrajectories,
                               fb::Payload::ContactSchedule, fb::Payload::ElevationMap}) {
        if (const io::Frame* f = tick.latestFrame(type)) check(*f);
      }
    }
    stream->checkState(tick.state());

    const auto wall_start = std::chrono::steady_clock::now();
    const double cpu_start = cpuSeconds();
    stream->build(tick, *input);
    const wbc::WbcOutput& r = controller->step(*input);
    const double cpu = cpuSeconds() - cpu_start;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

    out.emit(wbcstep::buildJointCommand(out.fbb(), r));
    // One Event when the status changes (not one per tick of a long failure).
    if (r.status != last_status) {
      const fb::EventLevel level = r.status == wbc::WbcStatus::kOk     ? fb::EventLevel::Info
                                   : r.status == wbc::WbcStatus::kSafe ? fb::EventLevel::Error
                                                                       : fb::EventLevel::Warning;
      std::string text = std::string("wbc-step: ") + wbc::toString(r.status) +
                         " at t = " + std::to_string(tick.stamp());
      if (r.failed_priority > 0)
        text += " (priority " + std::to_string(r.failed_priority) + " failed)";
      if (r.status == wbc::WbcStatus::kSafe) text += ": safe command (held torques, damped stand)";
      if (r.status == wbc::WbcStatus::kOk) text += ": solved again";
      out.event(level, wbc::toString(r.status), text);
      last_status = r.status;
    }

    ++stats.ticks;
    ++stats.status[static_cast<int>(r.status)];
    if (stream->sources().plan) ++stats.planned;
    if (flags.stats) {
      stats.wall_us.push_back(1e6 * wall);
      stats.cpu_us.push_back(1e6 * cpu);
      const wbc::HierarchicalOptimization& ho = controller->optimization();
      stats.qp_variables.assign(static_cast<std::size_t>(controller->levels()), 0);
      stats.qp_inequalities.assign(static_cast<std::size_t>(controller->levels()), 0);
      for (int l = 0; l < controller->levels(); ++l) {
        stats.qp_variables[static_cast<std::size_t>(l)] = ho.report(l).qp_variables;
        stats.qp_inequalities[static_cast<std::size_t>(l)] = ho.report(l).qp_inequalities;
      }
    }
  });
  t.onEnd([&](tool::Emitter&) {
    if (!flags.stats) return;
    char line[512];
    std::snprintf(line, sizeof line,
                  "%llu ticks (%llu with a MotionPlan): %llu ok, %llu relaxed, %llu degraded, "
                  "%llu safe",
                  static_cast<unsigned long long>(stats.ticks),
                  static_cast<unsigned long long>(stats.planned),
                  static_cast<unsigned long long>(stats.status[0]),
                  static_cast<unsigned long long>(stats.status[1]),
                  static_cast<unsigned long long>(stats.status[2]),
                  static_cast<unsigned long long>(stats.status[3]));
    tool::diagnostic(t.name(), line);
    if (stats.ticks == 0) return;
    std::string sizes = "last tick QP sizes (variables / inequalities):";
    for (std::size_t l = 0; l < stats.qp_variables.size(); ++l) {
      sizes += " priority " +
               std::to_string(l == 0 ? 1 : controller->levelPriority(static_cast<int>(l))) + " " +
               std::to_string(stats.qp_variables[l]) + "/" +
               std::to_string(stats.qp_inequalities[l]);
    }
    tool::diagnostic(t.name(), sizes);
    std::snprintf(line, sizeof line,
                  "control time per tick: wall median %.1f p99 %.1f max %.1f us, CPU median %.1f "
                  "p99 %.1f max %.1f us",
                  Stats::quantile(stats.wall_us, 0.5), Stats::quantile(stats.wall_us, 0.99),
                  Stats::quantile(stats.wall_us, 1.0), Stats::quantile(stats.cpu_us, 0.5),
                  Stats::quantile(stats.cpu_us, 0.99), Stats::quantile(stats.cpu_us, 1.0));
    tool::diagnostic(t.name(), line);
  });
  return t.run(argc, argv);
}
