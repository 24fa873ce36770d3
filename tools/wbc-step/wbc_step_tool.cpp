// wbc-step: the whole-body controller of thesis chapter 5 on the stream. Reads RobotModel,
// RobotState, MotionPlan, SwingTrajectories, ContactSchedule and ElevationMap (its normal
// layers); on every RobotState it solves the hierarchical optimization of lib/wbc (equations of
// motion, torque limits, friction pyramids about the terrain normal at each stance foot,
// stance feet fixed; torso and swing-foot tracking; contact-force minimization) and writes a
// JointCommand with the state's seq before forwarding the state. Without a MotionPlan and a
// ContactSchedule it stands: every leg in stance, the base held at its first pose. A failed
// solve is an Event and a safe command, never NaN.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "common/robot_source.hpp"
#include "common/stopwatch.hpp"
#include "common/tool.hpp"
#include "stride/wbc/whole_body_controller.hpp"
#include "wbc-step/run_stats.hpp"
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

void addOptions(tool::Tool& t, Flags& flags) {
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
}

// The controller's parameters for a robot: the defaults with their gains scaled to the robot
// (lib/robot's task_frequency_scale, joint_gain_scale), then the --config file's values as
// they are, then the robot's friction coefficient unless the file gives one.
wbc::WbcConfig configFor(const Flags& flags, const robot::RobotModel* model) {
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
}

// The semantic check of a consumed frame against the robot.
void checkConsumed(const wbcstep::StreamInput& stream, const io::Frame& f) {
  switch (f.type()) {
    case fb::Payload::MotionPlan:
      stream.checkPlan(f);
      break;
    case fb::Payload::SwingTrajectories:
      stream.checkSwings(f);
      break;
    case fb::Payload::ContactSchedule:
      stream.checkSchedule(f);
      break;
    case fb::Payload::ElevationMap:
      stream.checkMap(f);
      break;
    default:
      break;
  }
}

// One Event when the status changes (not one per tick of a long failure).
void reportStatus(const wbc::WbcOutput& r, double stamp, wbc::WbcStatus& last_status,
                  tool::Emitter& out) {
  if (r.status == last_status) return;
  const fb::EventLevel level = r.status == wbc::WbcStatus::kOk     ? fb::EventLevel::Info
                               : r.status == wbc::WbcStatus::kSafe ? fb::EventLevel::Error
                                                                   : fb::EventLevel::Warning;
  std::string text =
      std::string("wbc-step: ") + wbc::toString(r.status) + " at t = " + std::to_string(stamp);
  if (r.failed_priority > 0) text += " (priority " + std::to_string(r.failed_priority) + " failed)";
  if (r.status == wbc::WbcStatus::kSafe) text += ": safe command (held torques, damped stand)";
  if (r.status == wbc::WbcStatus::kOk) text += ": solved again";
  out.event(level, wbc::toString(r.status), text);
  last_status = r.status;
}

}  // namespace

int stride::wbcstep::toolMain(int argc, char** argv) {
  tool::Tool t("wbc-step",
               "Whole-body controller (thesis ch. 5): hierarchical optimization with friction "
               "pyramids about the measured terrain normal; writes a JointCommand on every "
               "RobotState.");
  Flags flags;
  addOptions(t, flags);
  tool::RobotSource robot(t);
  t.onStart([&] {
    configFor(flags, nullptr);  // a bad --config fails before any I/O
    robot.loadFromFlags();
  });

  t.consume<fb::MotionPlan>();
  t.consume<fb::SwingTrajectories>();
  t.consume<fb::ContactSchedule>();
  t.consume<fb::ElevationMap>();

  std::unique_ptr<wbcstep::StreamInput> stream;
  std::unique_ptr<wbc::WholeBodyController> controller;
  std::unique_ptr<wbc::WbcInput> input;
  wbcstep::RunStats stats;
  wbc::WbcStatus last_status = wbc::WbcStatus::kOk;
  // Checked once the robot is known (the latest frames are re-checked then).
  t.onFrame([&](const io::Frame& f, tool::Emitter&) {
    if (stream) checkConsumed(*stream, f);
  });
  t.onTick([&](const tool::Tick& tick, tool::Emitter& out) {
    const robot::RobotModel& model = robot.require(tick);
    if (robot.changed() || !stream) {
      const wbc::WbcConfig c = configFor(flags, &model);
      stream = std::make_unique<wbcstep::StreamInput>(model);
      controller = std::make_unique<wbc::WholeBodyController>(model.numJoints(), model.numLegs(),
                                                              model.torqueLimits(), c);
      input = std::make_unique<wbc::WbcInput>(model.numJoints(), model.numLegs());
      for (fb::Payload type : {fb::Payload::MotionPlan, fb::Payload::SwingTrajectories,
                               fb::Payload::ContactSchedule, fb::Payload::ElevationMap}) {
        if (const io::Frame* f = tick.latestFrame(type)) checkConsumed(*stream, *f);
      }
    }
    stream->checkState(tick.state());

    const tool::Stopwatch stopwatch;
    stream->build(tick, *input);
    const wbc::WbcOutput& r = controller->step(*input);
    const tool::Stopwatch::Elapsed time = stopwatch.elapsed();

    out.emit(wbcstep::buildJointCommand(out.fbb(), r));
    reportStatus(r, tick.stamp(), last_status, out);
    stats.add(r, stream->sources().plan, time, *controller, flags.stats);
  });
  t.onEnd([&](tool::Emitter&) {
    if (flags.stats) stats.print(t.name(), controller.get());
  });
  return t.run(argc, argv);
}
