// The com-plan binary run as a child process on streams made here (the example ANYmal-class robot,
// lib/gait's scheduler and support polygons, feet placed by hand): a standing schedule gives
// plans that hold the CoM where forward kinematics (lib/robot) puts it; a trot at 0.3 m/s gives
// one MotionPlan per due tick (seq a multiple of N), written before the tick's RobotState, whose
// junctions are C2 to 1e-9 and which start at the measured CoM; every input frame is passed on
// byte for byte and the output is the same bytes on a second run; torso mode writes the path
// regularizer; SLSQP agrees with the SQP; a solver that runs out of time keeps a finite plan and
// says so in an Event; and bad input exits 65 (64 for bad flags or config) with one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "../io/stream_buffers.hpp"
#include "common/robot_source.hpp"
#include "run_process.hpp"
#include "stride/gait/gait_pattern.hpp"
#include "stride/gait/gait_scheduler.hpp"
#include "stride/gait/support_polygon.hpp"
#include "stride/io/frame_builder.hpp"
#include "stride/robot/configuration.hpp"
#include "stride/robot/kinematics.hpp"
#include "stride/robot/urdf_loader.hpp"
#include "tool_contract.hpp"

namespace stride {
namespace {

using test::expectMalformed;
using test::ProcessResult;

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kExamples = std::string(STRIDE_SOURCE_DIR) + "/examples/";

std::string binaryStream(const std::vector<io::Frame>& frames) {
  return test::encode(frames, io::Encoding::Binary);
}
std::string jsonStream(const std::vector<io::Frame>& frames) {
  return test::encode(frames, io::Encoding::Json);
}

ProcessResult comPlan(std::vector<std::string> args, const std::string& input) {
  args.insert(args.begin(), COM_PLAN_BINARY);
  return test::runProcess(args, input, std::size_t{1} << 30);
}

// The example robot and its nominal stance.
struct Robot {
  std::string urdf = readText(kExamples + "robots/anymal_class.urdf");
  std::string config = readText(kExamples + "robots/anymal_class.yaml");
  robot::RobotModel model = robot::loadRobotModel(urdf, config);
  VectorX q0 = robot::nominalConfiguration(model);
  Matrix3X p_w_foot0;  // feet at the nominal stance, base at q0
  Vector3 p_w_com0;    // CoM at the nominal stance
  Robot() {
    robot::KinematicsWorkspace kin(model);
    robot::computeForwardKinematics(model, kin, q0);
    p_w_foot0.resize(3, model.numLegs());
    for (int l = 0; l < model.numLegs(); ++l) {
      p_w_foot0.col(l) = robot::getFootPositionWorld(model, kin, l);
    }
    p_w_com0 = robot::getCenterOfMassWorld(model, kin);
  }
};

const Robot& exampleRobot() {
  static const Robot r;
  return r;
}

io::Frame robotModelFrame() {
  const Robot& r = exampleRobot();
  io::FrameBuilder b;
  return b.finish(tool::buildRobotModelPayload(b.fbb(), r.model, r.urdf, r.config),
                  {0.0, 0, "frames"});
}

fb::Vec3 v3(const Vector3& v) {
  return fb::Vec3(v.x(), v.y(), v.z());
}

// A robot walking forward at `speed` with `gait`: per tick a ContactSchedule (lib/gait), the
// Footholds of every leg's next touch-down and the RobotState, base moving at the speed, each
// foot on its stance spot (a touch-down lands under its hip at mid-stance) or on a straight
// line with a 5 cm arc between two of them.
struct WalkSpec {
  std::string gait = "stand";
  double speed = 0.0;
  int ticks = 40;
  double tick_rate = 400.0;
  double horizon = 0.0;  // 0: the gait's cycle
};

std::vector<io::Frame> walk(const WalkSpec& spec, bool with_footholds = true) {
  const Robot& r = exampleRobot();
  const int legs = r.model.numLegs();
  gait::GaitPattern pattern =
      gait::parseGaitPattern(readText(kExamples + "gaits/" + spec.gait + ".yaml"));
  const double horizon = spec.horizon > 0.0 ? spec.horizon : pattern.cycle_time;
  gait::GaitScheduler scheduler({pattern}, pattern.name, 0.0, horizon);
  gait::SupportPolygons polygons(legs, 64);
  Matrix3X stance = r.p_w_foot0, target = r.p_w_foot0;
  std::vector<bool> was_contact(legs, true);
  std::vector<io::Frame> frames = {robotModelFrame()};
  io::FrameBuilder b;
  frames.push_back(
      b.finish(fb::CreateVelocityCommandDirect(b.fbb(), spec.speed, 0.0, 0.0, spec.gait.c_str()),
               {0.0, 0, "frames"}));
  const auto footholdAt = [&](int l, double touchdown) {
    const double liftoff = scheduler.nextLiftoff(l, touchdown);
    const double mid = std::isnan(liftoff) ? touchdown : 0.5 * (touchdown + liftoff);
    Vector3 p = r.p_w_foot0.col(l);
    p.x() += spec.speed * mid;
    return p;
  };
  for (int k = 0; k < spec.ticks; ++k) {
    const double t = k / spec.tick_rate;
    const gait::ContactSchedule& s = scheduler.update(t);
    Matrix3X p_w_foot(3, legs);
    for (int l = 0; l < legs; ++l) {
      const gait::SwingTiming swing = scheduler.currentOrNextSwing(l, t);
      const bool contact = s.legs[l].contact;
      if (contact && !was_contact[l]) stance.col(l) = target.col(l);  // touched down
      was_contact[l] = contact;
      if (swing.valid()) target.col(l) = footholdAt(l, swing.touchdown);
      if (contact) {
        p_w_foot.col(l) = stance.col(l);
      } else {
        const double a = s.legs[l].phase;
        p_w_foot.col(l) = (1.0 - a) * stance.col(l) + a * target.col(l);
        p_w_foot(2, l) += 0.05 * std::sin(M_PI * a);
      }
    }
    const auto& support = polygons.compute(s, stance, target);

    // ContactSchedule.
    std::vector<flatbuffers::Offset<fb::LegSchedule>> leg_schedules;
    for (int l = 0; l < legs; ++l) {
      std::vector<fb::Interval> contacts;
      for (const gait::Interval& c : s.legs[l].contacts) contacts.emplace_back(c.start, c.end);
      leg_schedules.push_back(
          fb::CreateLegScheduleDirect(b.fbb(), s.legs[l].contact, s.legs[l].phase, &contacts));
    }
    std::vector<flatbuffers::Offset<fb::SupportPolygon>> phases;
    for (int p = 0; p < polygons.count(); ++p) {
      const gait::SupportPolygon& sp = support[p];
      std::vector<std::uint8_t> on(sp.legs.begin(), sp.legs.end());
      std::vector<fb::Vec3> vertices;
      for (int v = 0; v < sp.vertex_count; ++v) vertices.push_back(v3(sp.vertices.col(v)));
      const fb::Interval interval(sp.interval.start, sp.interval.end);
      phases.push_back(fb::CreateSupportPolygonDirect(b.fbb(), &interval, &on, &vertices));
    }
    frames.push_back(
        b.finish(fb::CreateContactScheduleDirect(b.fbb(), pattern.name.c_str(), s.cycle_time,
                                                 s.phase, s.horizon, &leg_schedules, &phases),
                 {t, std::uint64_t(k), "footholds"}));

    if (with_footholds) {
      std::vector<flatbuffers::Offset<fb::LegFoothold>> footholds;
      for (int l = 0; l < legs; ++l) {
        // Footholds are ground points: a radius below the centre of a foot standing there.
        const fb::Vec3 p = v3(target.col(l) - r.model.leg(l).foot_radius * Vector3::UnitZ());
        const fb::Vec3 none(std::nan(""), std::nan(""), std::nan(""));
        const gait::SwingTiming swing = scheduler.currentOrNextSwing(l, t);
        footholds.push_back(fb::CreateLegFoothold(b.fbb(), swing.valid() ? swing.touchdown : t, &p,
                                                  &p, &none, &p, &p, false));
      }
      const Vector3 base = r.q0.head<3>() + Vector3(spec.speed * t, 0.0, 0.0);
      const fb::Pose plane(fb::Vec3(base.x(), base.y(), 0.0), fb::Quat(1, 0, 0, 0));
      frames.push_back(b.finish(fb::CreateFootholdsDirect(b.fbb(), &plane, &footholds, 0, true),
                                {t, std::uint64_t(k), "footholds"}));
    }

    // RobotState: the nominal joints, the base at the speed, the feet as above.
    const Vector3 base = r.q0.head<3>() + Vector3(spec.speed * t, 0.0, 0.0);
    const fb::Pose pose(v3(base), fb::Quat(1, 0, 0, 0));
    const fb::Twist twist(fb::Vec3(spec.speed, 0, 0), fb::Vec3(0, 0, 0));
    const VectorX q_j = r.model.nominalJointPositions();
    std::vector<double> jp(q_j.data(), q_j.data() + q_j.size()), zeros(q_j.size(), 0.0);
    std::vector<flatbuffers::Offset<fb::FootState>> feet;
    for (int l = 0; l < legs; ++l) {
      const fb::Vec3 p = v3(p_w_foot.col(l));
      const fb::Vec3 f(0, 0, s.legs[l].contact ? 80.0 : 0.0);
      const fb::Vec3 n(0, 0, s.legs[l].contact ? 1.0 : 0.0);
      feet.push_back(fb::CreateFootState(b.fbb(), s.legs[l].contact, &p, &f, &n));
    }
    frames.push_back(
        b.finish(fb::CreateRobotStateDirect(b.fbb(), &pose, &twist, &jp, &zeros, &zeros, &feet),
                 {t, std::uint64_t(k), "simulate"}));
  }
  return frames;
}

// The CoM of the walk's RobotState at time t (nominal joints, base moving at the speed).
Vector3 measuredCom(const WalkSpec& spec, double t) {
  return exampleRobot().p_w_com0 + Vector3(spec.speed * t, 0.0, 0.0);
}

struct Plan {
  io::Frame frame;
  const fb::MotionPlan& plan() const { return *frame.payload<fb::MotionPlan>(); }
  // State of coordinate d at absolute time t: derivative order 0, 1, 2.
  double eval(int d, double t, int order = 0) const {
    const auto* segments = plan().trajectory()->segments();
    const fb::PolynomialSegment* s = segments->Get(0);
    for (const fb::PolynomialSegment* x : *segments) {
      if (t >= x->start()) s = x;
    }
    const double tau = t - s->start();
    double v = 0.0;
    for (int j = 0; j < 6; ++j) {
      const int power = 5 - j;
      if (power < order) continue;
      double c = s->coefficients()->Get(d * 6 + j);
      for (int o = 0; o < order; ++o) c *= power - o;
      v += c * std::pow(tau, power - order);
    }
    return v;
  }
  double start() const { return plan().trajectory()->segments()->Get(0)->start(); }
  double end() const {
    const auto* s = plan().trajectory()->segments();
    return s->Get(s->size() - 1)->start() + s->Get(s->size() - 1)->duration();
  }
};

std::vector<Plan> plansOf(const std::vector<io::Frame>& frames) {
  std::vector<Plan> plans;
  for (const io::Frame& f : frames) {
    if (f.type() == fb::Payload::MotionPlan) plans.push_back({f});
  }
  return plans;
}

int countOf(const std::vector<io::Frame>& frames, fb::Payload type) {
  return static_cast<int>(std::count_if(frames.begin(), frames.end(),
                                        [&](const io::Frame& f) { return f.type() == type; }));
}

// Every input frame comes out unchanged and in order, with the tool's own frames of tick k
// (MotionPlan, Event) right before the RobotState of tick k.
void expectPassedOnWithPlansBeforeTheirState(const std::vector<io::Frame>& in,
                                             const std::vector<io::Frame>& out) {
  std::size_t j = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const io::Frame& f = out[i];
    if (f.source() == "com-plan") {
      ASSERT_TRUE(f.type() == fb::Payload::MotionPlan || f.type() == fb::Payload::Event);
      ASSERT_LT(j, in.size());
      // The next input frame still to come is the RobotState of the tool frame's tick.
      std::size_t k = j;
      while (k < in.size() && in[k].type() != fb::Payload::RobotState) ++k;
      ASSERT_LT(k, in.size());
      EXPECT_EQ(in[k].seq(), f.seq());
      EXPECT_EQ(in[k].stamp(), f.stamp());
      continue;
    }
    ASSERT_LT(j, in.size());
    EXPECT_EQ(test::bytesOf(f), test::bytesOf(in[j])) << "frame " << i;
    ++j;
  }
  EXPECT_EQ(j, in.size());
}

TEST(ComPlan, StandingScheduleHoldsTheCom) {
  const WalkSpec spec{"stand", 0.0, 24};
  const std::vector<io::Frame> in = walk(spec);
  const ProcessResult r = comPlan({"--rate", "100"}, binaryStream(in));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto out = test::decode(r.out);
  expectPassedOnWithPlansBeforeTheirState(in, out);
  const auto plans = plansOf(out);
  ASSERT_EQ(plans.size(), 6u);  // seq 0, 4, ..., 20
  EXPECT_EQ(countOf(out, fb::Payload::Event), 0);
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const Plan& p = plans[i];
    EXPECT_EQ(p.frame.seq(), 4 * i);
    EXPECT_EQ(p.plan().mode()->str(), "optimization");
    EXPECT_EQ(p.plan().solve()->status(), fb::SolveStatus::Optimal);
    EXPECT_EQ(p.plan().solve()->solver()->str(), "sqp");
    EXPECT_EQ(p.plan().trajectory()->dimensions(), 6);
    EXPECT_EQ(p.plan().trajectory()->degree(), 5);
    EXPECT_DOUBLE_EQ(p.start(), p.frame.stamp());
    EXPECT_NEAR(p.end() - p.start(), 0.5, 1e-9);  // the stand gait's cycle
    ASSERT_EQ(p.plan().support()->size(), 1u);
    EXPECT_EQ(p.plan().support()->Get(0)->vertices()->size(), 4u);
    // The CoM stays where forward kinematics has it, level, at rest, over the whole plan.
    const Vector3 com = measuredCom(spec, p.frame.stamp());
    for (double t = p.start(); t <= p.end(); t += 0.01) {
      for (int d = 0; d < 3; ++d) {
        EXPECT_NEAR(p.eval(d, t), com(d), 2e-3) << "dof " << d << " t " << t;
        EXPECT_NEAR(p.eval(d, t, 1), 0.0, 1e-2) << "dof " << d << " t " << t;
      }
      for (int d = 3; d < 6; ++d) EXPECT_NEAR(p.eval(d, t), 0.0, 5e-3) << d;
    }
  }
  // Deterministic: the same input gives the same bytes.
  const ProcessResult again = comPlan({"--rate", "100"}, binaryStream(in));
  EXPECT_EQ(again.out, r.out);
}

TEST(ComPlan, TrotPlansOnDueTicksWithContinuousJunctions) {
  const WalkSpec spec{"trot", 0.3, 34};
  const std::vector<io::Frame> in = walk(spec);
  const ProcessResult r = comPlan({"--stats"}, binaryStream(in));  // 50 Hz of 400 Hz
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = r.errLines();
  ASSERT_EQ(lines.size(), 2u) << r.err;
  EXPECT_EQ(lines[0], "com-plan: 5 plans (sqp, motion), 5 optimal, 0 kept the previous");
  EXPECT_EQ(lines[1].rfind("com-plan: iterations median", 0), 0u) << lines[1];
  const auto out = test::decode(r.out);
  expectPassedOnWithPlansBeforeTheirState(in, out);
  const auto plans = plansOf(out);
  ASSERT_EQ(plans.size(), 5u);  // seq 0, 8, 16, 24, 32
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const Plan& p = plans[i];
    const double now = p.frame.stamp();
    EXPECT_EQ(p.frame.seq(), 8 * i);
    EXPECT_EQ(p.plan().solve()->status(), fb::SolveStatus::Optimal);
    EXPECT_DOUBLE_EQ(p.start(), now);
    // The horizon is the cycle, less a last phase shorter than min_phase_duration (0.04 s).
    EXPECT_LE(p.end() - now, 0.8 + 1e-9);
    EXPECT_GE(p.end() - now, 0.8 - 0.04);
    // Line support (diagonal pairs) in every phase.
    for (const fb::SupportPolygon* s : *p.plan().support()) {
      EXPECT_EQ(s->legs()->size(), 2u);
      EXPECT_EQ(s->vertices()->size(), 2u);
    }
    // Junctions: position, velocity and acceleration continuous to 1e-9.
    const auto* segments = p.plan().trajectory()->segments();
    ASSERT_GE(segments->size(), 4u);
    for (unsigned k = 1; k < segments->size(); ++k) {
      const double t = segments->Get(k)->start();
      EXPECT_NEAR(t, segments->Get(k - 1)->start() + segments->Get(k - 1)->duration(), 1e-12);
      Plan before = p;
      for (int d = 0; d < 6; ++d) {
        // The left limit: the previous segment at its end.
        const fb::PolynomialSegment* s = segments->Get(k - 1);
        for (int order = 0; order < 3; ++order) {
          double left = 0.0;
          for (int j = 0; j < 6; ++j) {
            const int power = 5 - j;
            if (power < order) continue;
            double c = s->coefficients()->Get(d * 6 + j);
            for (int o = 0; o < order; ++o) c *= power - o;
            left += c * std::pow(s->duration(), power - order);
          }
          EXPECT_NEAR(left, p.eval(d, t, order), 1e-9) << "segment " << k << " dof " << d;
        }
      }
    }
    // The plan starts at the measured CoM (Eq. 4.11 blends it with the previous plan, which
    // started there too), moves forward at about the commanded speed and stays level.
    const Vector3 com = measuredCom(spec, now);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(p.eval(d, now), com(d), 0.01) << d;
    EXPECT_NEAR(p.eval(0, p.end()) - p.eval(0, now), 0.3 * 0.8, 0.08);
    for (double t = now; t <= p.end(); t += 0.02) {
      EXPECT_NEAR(p.eval(2, t), com.z(), 0.03) << t;
      for (int d = 3; d < 6; ++d) EXPECT_NEAR(p.eval(d, t), 0.0, 0.05) << d;
    }
  }
}

TEST(ComPlan, TorsoModeWritesThePathRegularizer) {
  const WalkSpec spec{"trot", 0.3, 9};
  const ProcessResult r = comPlan({"--mode", "torso", "--rate", "0"}, binaryStream(walk(spec)));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto plans = plansOf(test::decode(r.out));
  ASSERT_EQ(plans.size(), 9u);  // every tick
  for (const Plan& p : plans) {
    EXPECT_EQ(p.plan().mode()->str(), "torso");
    EXPECT_EQ(p.plan().solve()->status(), fb::SolveStatus::NotRun);
    EXPECT_EQ(p.plan().solve()->solver()->str(), "torso");
    EXPECT_DOUBLE_EQ(p.start(), p.frame.stamp());
    // Torso control's pitch on flat ground is zero, and so is its roll.
    for (double t = p.start(); t <= p.end(); t += 0.05) {
      EXPECT_NEAR(p.eval(4, t), 0.0, 1e-9);
      EXPECT_NEAR(p.eval(5, t), 0.0, 1e-12);
    }
  }
}

TEST(ComPlan, SlsqpAgreesWithTheSqp) {
  // Both solvers on the first trot tick (cold start, the same problem): the same optimum.
  const WalkSpec spec{"trot", 0.3, 1};
  const std::string in = binaryStream(walk(spec));
  const ProcessResult a = comPlan({"--dofs", "xyz"}, in);
  const ProcessResult b = comPlan({"--dofs", "xyz", "--solver", "slsqp"}, in);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const auto pa = plansOf(test::decode(a.out)), pb = plansOf(test::decode(b.out));
  ASSERT_EQ(pa.size(), 1u);
  ASSERT_EQ(pb.size(), 1u);
  EXPECT_EQ(pb[0].plan().solve()->solver()->str(), "slsqp");
  EXPECT_EQ(pb[0].plan().solve()->status(), fb::SolveStatus::Optimal);
  EXPECT_NEAR(pa[0].plan().solve()->cost(), pb[0].plan().solve()->cost(),
              1e-4 * std::abs(pb[0].plan().solve()->cost()) + 1e-8);
  for (double t = pa[0].start(); t <= pa[0].end(); t += 0.02) {
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(pa[0].eval(d, t), pb[0].eval(d, t), 1e-3) << d << t;
  }
}

TEST(ComPlan, AFailingSolverKeepsAFinitePlanAndSaysSo) {
  // A time limit no solve can meet: every solve stops before its first iteration. The first
  // tick has no previous plan (the path regularizer is written), the others keep it; each due
  // tick has its MotionPlan, starting at the tick, and a solver_failed Event.
  test::ScratchDir dir;
  const std::string config = dir.file("late.yaml");
  std::ofstream(config) << "solver: {time_limit: 1e-12}\n";
  const WalkSpec spec{"trot", 0.3, 17};
  const ProcessResult r = comPlan({"--config", config}, binaryStream(walk(spec)));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto out = test::decode(r.out);
  const auto plans = plansOf(out);
  ASSERT_EQ(plans.size(), 3u);
  int events = 0;
  for (const io::Frame& f : out) {
    if (f.type() != fb::Payload::Event) continue;
    ++events;
    EXPECT_EQ(f.payload<fb::Event>()->code()->str(), "solver_failed");
    EXPECT_EQ(f.payload<fb::Event>()->level(), fb::EventLevel::Warning);
  }
  EXPECT_EQ(events, 3);
  for (const Plan& p : plans) {
    EXPECT_EQ(p.plan().solve()->status(), fb::SolveStatus::TimeLimit);
    EXPECT_DOUBLE_EQ(p.start(), p.frame.stamp());
    for (double t = p.start(); t <= p.end(); t += 0.01) {
      for (int d = 0; d < 6; ++d) EXPECT_TRUE(std::isfinite(p.eval(d, t)));
    }
  }
  // The kept plan is the first one, from the later tick on.
  for (double t = plans[2].start(); t <= plans[0].end(); t += 0.01) {
    for (int d = 0; d < 6; ++d) EXPECT_NEAR(plans[2].eval(d, t), plans[0].eval(d, t), 1e-9);
  }
}

TEST(ComPlan, NothingIsPlannedBeforeTheFirstScheduleAndFootholdsAreOptional) {
  const WalkSpec spec{"trot", 0.3, 9};
  std::vector<io::Frame> in = walk(spec, /*with_footholds=*/false);
  // Drop the schedules of the first 8 ticks: seq 0 is due but has nothing to plan.
  std::vector<io::Frame> late;
  for (const io::Frame& f : in) {
    if (f.type() == fb::Payload::ContactSchedule && f.seq() < 8) continue;
    late.push_back(f);
  }
  const ProcessResult r = comPlan({}, binaryStream(late));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto out = test::decode(r.out);
  expectPassedOnWithPlansBeforeTheirState(late, out);
  const auto plans = plansOf(out);
  ASSERT_EQ(plans.size(), 1u);
  EXPECT_EQ(plans[0].frame.seq(), 8u);
  EXPECT_EQ(plans[0].plan().solve()->status(), fb::SolveStatus::Optimal);
}

void expectOneLine(const ProcessResult& r, int status, const std::string& reason) {
  EXPECT_EQ(r.status, status) << r.err;
  const auto lines = r.errLines();
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind("com-plan: ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(reason), std::string::npos) << lines[0];
}

// The walk as JSON Lines with the first match of `pattern` on the first line of a `type` frame
// replaced by `replacement`.
std::string withEdited(const std::vector<io::Frame>& frames, fb::Payload type,
                       const std::string& pattern, const std::string& replacement) {
  std::string out;
  bool done = false;
  for (const io::Frame& f : frames) {
    std::string line = jsonStream({f});
    if (!done && f.type() == type) {
      const std::string edited = std::regex_replace(line, std::regex(pattern), replacement,
                                                    std::regex_constants::format_first_only);
      EXPECT_NE(edited, line) << pattern;
      line = edited;
      done = true;
    }
    out += line;
  }
  EXPECT_TRUE(done);
  return out;
}

TEST(ComPlanBadInput, EveryMalformedInputExitsWithOneLine) {
  const WalkSpec spec{"trot", 0.3, 2};
  const std::vector<io::Frame> in = walk(spec);
  // A schedule for three legs, a support phase naming leg 7, footholds for two legs.
  {
    std::vector<io::Frame> frames = in;
    io::FrameBuilder b;
    std::vector<flatbuffers::Offset<fb::LegSchedule>> legs;
    for (int l = 0; l < 3; ++l) legs.push_back(fb::CreateLegScheduleDirect(b.fbb(), true, 0.0));
    frames.insert(frames.begin() + 2,
                  b.finish(fb::CreateContactScheduleDirect(b.fbb(), "trot", 0.8, 0.0, 0.8, &legs),
                           {0.0, 0, "footholds"}));
    frames.erase(frames.begin() + 3);  // the walk's own schedule of tick 0, which would replace it
    expectMalformed("com-plan", comPlan({}, binaryStream(frames)), "ContactSchedule has 3 legs");
  }
  {
    io::FrameBuilder b;
    std::vector<flatbuffers::Offset<fb::LegSchedule>> legs;
    for (int l = 0; l < 4; ++l) legs.push_back(fb::CreateLegScheduleDirect(b.fbb(), true, 0.0));
    const fb::Interval interval(0.0, 0.5);
    const std::vector<std::uint8_t> on = {0, 7};
    std::vector<flatbuffers::Offset<fb::SupportPolygon>> support = {
        fb::CreateSupportPolygonDirect(b.fbb(), &interval, &on)};
    std::vector<io::Frame> frames = {in[0], in[1]};
    frames.push_back(
        b.finish(fb::CreateContactScheduleDirect(b.fbb(), "trot", 0.8, 0.0, 0.8, &legs, &support),
                 {0.0, 0, "footholds"}));
    frames.push_back(in[4]);  // tick 0's RobotState
    ASSERT_EQ(in[4].type(), fb::Payload::RobotState);
    expectMalformed("com-plan", comPlan({}, binaryStream(frames)), "names leg 7");
  }
  {
    io::FrameBuilder b;
    std::vector<flatbuffers::Offset<fb::LegFoothold>> legs;
    const fb::Vec3 p(0, 0, 0);
    for (int l = 0; l < 2; ++l) {
      legs.push_back(fb::CreateLegFoothold(b.fbb(), 0.0, &p, &p, &p, &p, &p, false));
    }
    std::vector<io::Frame> frames = {in[0], in[1], in[2]};
    frames.push_back(
        b.finish(fb::CreateFootholdsDirect(b.fbb(), nullptr, &legs), {0.0, 0, "footholds"}));
    frames.push_back(in[4]);
    expectMalformed("com-plan", comPlan({}, binaryStream(frames)), "Footholds has 2 legs");
  }
  // A RobotState with 5 joint positions.
  {
    io::FrameBuilder b;
    const fb::Pose pose(fb::Vec3(0, 0, 0.5), fb::Quat(1, 0, 0, 0));
    const std::vector<double> jp(5, 0.0);
    std::vector<io::Frame> frames = {in[0], in[1], in[2], in[3]};
    frames.push_back(
        b.finish(fb::CreateRobotStateDirect(b.fbb(), &pose, nullptr, &jp), {0.0, 0, "simulate"}));
    expectMalformed("com-plan", comPlan({}, binaryStream(frames)), "5 joint positions");
  }
  // A NaN in a finite field: the optimized foothold, the robot's base position.
  expectMalformed("com-plan",
                  comPlan({}, withEdited(in, fb::Payload::Footholds, R"("optimized":\{"x":[^,]+)",
                                         R"("optimized":{"x":NaN)")),
                  "NaN at payload.legs[0].optimized.x");
  expectMalformed("com-plan",
                  comPlan({}, withEdited(in, fb::Payload::RobotState, R"("position":\{"x":[^,]+)",
                                         R"("position":{"x":NaN)")),
                  "NaN at payload.base_pose.position.x");
  // No robot at all.
  {
    std::vector<io::Frame> frames(in.begin() + 1, in.end());
    expectOneLine(comPlan({}, binaryStream(frames)), 65, "RobotModel");
  }
  // Bad flags and config.
  expectOneLine(comPlan({"--rate", "500"}, ""), 64, "--rate");
  expectOneLine(comPlan({"--dofs", "xy"}, ""), 64, "--dofs");
  test::ScratchDir dir;
  const std::string config = dir.file("bad.yaml");
  std::ofstream(config) << "costs: {initial_blend: 2}\n";
  expectOneLine(comPlan({"--config", config}, ""), 64, "costs.initial_blend");
  std::ofstream(config) << "solver: {max_iteration: 3}\n";
  expectOneLine(comPlan({"--config", config}, ""), 64, "solver.max_iteration: unknown key");
  expectOneLine(comPlan({"--config", dir.file("none.yaml")}, ""), 66, "none.yaml");
}

}  // namespace
}  // namespace stride
