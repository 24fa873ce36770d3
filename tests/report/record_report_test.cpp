// Checks every measure of the record evaluator on analytic records built frame by frame: known
// velocities give the known vel_rms, a foot sliding with the base the known slip and a rolling
// foot sphere none, a dropping base fell = true, a leg of a prismatic robot (hip-to-foot
// distance = 0.4 m + q exactly) the known limit violations, a constantly accelerating base the
// ZMP of the LIP formula, plans whose ZMP (with L-dot of a pitching base) or normal force
// leaves the support the known zmp_violations, equal foot forces the centre of the stance;
// success from simulate's Events and from a scenario's goal.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "stride/io/frame_builder.hpp"
#include "stride/report/record_report.hpp"
#include "stride/robot/urdf_loader.hpp"

namespace stride::report {
namespace {

// Four legs, each one prismatic joint at the hip pushing the foot down along -z: the foot
// point is 0.4 m + q below the hip. With `revolute`, the joints turn about y instead (the foot
// 0.4 m below the hip at q = 0) and the feet are spheres of radius kFootRadius.
constexpr double kFootRadius = 0.05;
std::string prismaticUrdf(bool revolute = false) {
  std::string u = R"(<robot name="stilts">
  <link name="base"><inertial><mass value="10"/><origin xyz="0 0 0"/>
    <inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>)";
  const char* legs[] = {"LF", "RF", "LH", "RH"};
  const double x[] = {0.3, 0.3, -0.3, -0.3}, y[] = {0.2, -0.2, 0.2, -0.2};
  const std::string joint = revolute ? R"(type="revolute"><axis xyz="0 1 0"/>)"
                                     : R"(type="prismatic"><axis xyz="0 0 -1"/>)";
  const std::string sphere = revolute
                                 ? "<collision><geometry><sphere radius=\"" +
                                       std::to_string(kFootRadius) + "\"/></geometry></collision>"
                                 : "";
  for (int i = 0; i < 4; ++i) {
    const std::string n = legs[i];
    u += "<joint name=\"" + n + "_SLIDE\" " + joint + "<parent link=\"base\"/><child link=\"" + n +
         "_leg\"/><origin xyz=\"" + std::to_string(x[i]) + " " + std::to_string(y[i]) +
         " 0\"/><limit lower=\"-0.3\" upper=\"0.3\" effort=\"100\" "
         "velocity=\"1\"/></joint>";
    u += "<link name=\"" + n +
         "_leg\"><inertial><mass value=\"1\"/><origin xyz=\"0 0 -0.2\"/>"
         "<inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
         "</inertial></link>";
    u += "<joint name=\"" + n + "_FOOT_FIXED\" type=\"fixed\"><parent link=\"" + n +
         "_leg\"/><child link=\"" + n + "_FOOT\"/><origin xyz=\"0 0 -0.4\"/></joint>";
    u += "<link name=\"" + n +
         "_FOOT\"><inertial><mass value=\"0.1\"/><origin xyz=\"0 0 0\"/>"
         "<inertia ixx=\"0.001\" iyy=\"0.001\" izz=\"0.001\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
         "</inertial>" +
         sphere + "</link>";
  }
  return u + "</robot>";
}

// The stilts' centre of mass below the base origin and composite inertia about y at q = 0,
// by hand: base 10 kg at 0; legs 1 kg at z = -0.2; feet 0.1 kg at z = -0.4, all at x = +-0.3.
constexpr double kMass = 14.4;
constexpr double kComZ = (4 * 1.0 * -0.2 + 4 * 0.1 * -0.4) / kMass;
constexpr double kIyy = 1.0 + 10 * kComZ * kComZ +
                        4 * (0.01 + 1.0 * (0.09 + (-0.2 - kComZ) * (-0.2 - kComZ))) +
                        4 * (0.001 + 0.1 * (0.09 + (-0.4 - kComZ) * (-0.4 - kComZ)));

constexpr const char* kConfig = "leg_extension: {d_min: 0.3, d_max: 0.5}\n";

struct Foot {
  bool contact = true;
  Vector3 p = Vector3::Zero();
  Vector3 f = Vector3(0, 0, 25);
};

class Record {
 public:
  io::FrameBuilder b;
  std::vector<io::Frame> frames;
  double rate = 100.0;  // Hz

  void robotModel(bool revolute = false) {
    auto& f = b.fbb();
    const auto urdf = f.CreateString(prismaticUrdf(revolute));
    const auto config = f.CreateString(kConfig);
    frames.push_back(b.finish(fb::CreateRobotModel(f, 0, urdf, config), {0.0, 0, "simulate"}));
  }
  void state(std::uint64_t k, const Vector3& base, double yaw, const Vector3& w_v,
             const std::vector<Foot>& feet, const std::vector<double>& q = {0, 0, 0, 0},
             std::optional<double> compute_time = {}, const std::vector<double>& qd = {}) {
    auto& f = b.fbb();
    std::vector<flatbuffers::Offset<fb::FootState>> fs;
    for (const Foot& ft : feet) {
      const fb::Vec3 p(ft.p.x(), ft.p.y(), ft.p.z());
      const fb::Vec3 force =
          ft.contact ? fb::Vec3(ft.f.x(), ft.f.y(), ft.f.z()) : fb::Vec3(0, 0, 0);
      const fb::Vec3 n = ft.contact ? fb::Vec3(0, 0, 1) : fb::Vec3(0, 0, 0);
      fs.push_back(fb::CreateFootState(f, ft.contact, &p, &force, &n));
    }
    const fb::Pose pose(fb::Vec3(base.x(), base.y(), base.z()),
                        fb::Quat(std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)));
    const fb::Twist twist(fb::Vec3(w_v.x(), w_v.y(), w_v.z()), fb::Vec3(0, 0, 0));
    const auto qv = f.CreateVector(q);
    const auto zero = f.CreateVector(std::vector<double>(q.size(), 0.0));
    const auto qdv = qd.empty() ? zero : f.CreateVector(qd);
    const auto feet_v = f.CreateVector(fs);
    frames.push_back(b.finish(fb::CreateRobotState(f, &pose, &twist, qv, qdv, zero, feet_v),
                              {k / rate, k, "simulate", compute_time}));
  }
  void command(std::uint64_t k, double vx, double vy) {
    frames.push_back(
        b.finish(fb::CreateVelocityCommand(b.fbb(), vx, vy, 0.0), {k / rate, k, "simulate"}));
  }
  void event(std::uint64_t k, const char* code, const char* text = "") {
    frames.push_back(b.finish(fb::CreateEventDirect(b.fbb(), fb::EventLevel::Info, code, text),
                              {k / rate, k, "simulate"}));
  }
  Report evaluate(ReportOptions o = {}) {
    RecordEvaluator e(std::move(o));
    for (const io::Frame& f : frames) e.add(f);
    return e.finish();
  }
};

// The four feet of the stilts robot under their hips, standing (base at z = 0.4 + foot).
std::vector<Foot> stance(const Vector3& base) {
  std::vector<Foot> feet(4);
  const double x[] = {0.3, 0.3, -0.3, -0.3}, y[] = {0.2, -0.2, 0.2, -0.2};
  for (int i = 0; i < 4; ++i) feet[i].p = base + Vector3(x[i], y[i], -0.4);
  return feet;
}

TEST(RecordReport, VelocityRmsInTheHeadingFrame) {
  Record r;
  r.command(0, 0.5, 0.0);
  // The base faces +y (yaw 90 deg): its heading-frame forward speed is W's y speed. During the
  // 1 s settle time (ticks 0-99) it stands still (error 0.5, ignored); then it alternates 0.4
  // and 0.6 m/s forward with 0.1 m/s sideways (W's -x): error^2 = 0.01 + 0.01 every tick.
  const double yaw = std::numbers::pi / 2;
  for (int k = 0; k < 300; ++k) {
    const double fwd = k < 100 ? 0.0 : (k % 2 == 0 ? 0.4 : 0.6);
    const double side = k < 100 ? 0.0 : 0.1;
    const Vector3 base(0, 0, 0.5);
    r.state(k, base, yaw, Vector3(-side, fwd, 0), stance(base));
  }
  const Report rep = r.evaluate();
  ASSERT_TRUE(rep.vel_rms.has_value());
  EXPECT_NEAR(*rep.vel_rms, std::sqrt(0.02), 1e-12);
  EXPECT_NEAR(*rep.yaw_rate_rms, 0.0, 1e-12);
  EXPECT_EQ(rep.ticks, 300u);
  EXPECT_NEAR(rep.sim_time, 2.99, 1e-12);

  ReportOptions no_settle;
  no_settle.settle_time = 0.0;
  // 100 ticks with error 0.5, 200 with 0.02 (squared).
  EXPECT_NEAR(*r.evaluate(no_settle).vel_rms, std::sqrt((100 * 0.25 + 200 * 0.02) / 300.0), 1e-12);
}

TEST(RecordReport, NoCommandNoVelocityRms) {
  Record r;
  const Vector3 base(0, 0, 0.5);
  for (int k = 0; k < 10; ++k) r.state(k, base, 0, Vector3::Zero(), stance(base));
  EXPECT_FALSE(r.evaluate().vel_rms.has_value());
}

TEST(RecordReport, SlipOfAFootInContact) {
  // The stilts slide along x at 0.2 m/s and y at 0.15 m/s with all feet down while the legs
  // extend at 0.1 m/s (along the contact normal: not slip): every contact point slips at
  // 0.25 m/s. RH is in the air: not counted. No robot model: no slip.
  Record r;
  r.robotModel();
  Record no_model;
  for (int k = 0; k < 50; ++k) {
    const Vector3 base = Vector3(0.2, 0.15, 0.0) * (k / r.rate) + Vector3(0, 0, 0.5);
    std::vector<Foot> feet = stance(base);
    feet[3].contact = false;
    r.state(k, base, 0, Vector3(0.2, 0.15, 0), feet, {0, 0, 0, 0}, {}, {0.1, 0.1, 0.1, 3.0});
    no_model.state(k, base, 0, Vector3(0.2, 0.15, 0), feet);
  }
  const Report rep = r.evaluate();
  ASSERT_TRUE(rep.slip_max.has_value());
  EXPECT_NEAR(*rep.slip_max, 0.25, 1e-9);
  EXPECT_FALSE(no_model.evaluate().slip_max.has_value());
}

TEST(RecordReport, UnloadedContactDoesNotSlip) {
  // simulate flags a foot within 1 mm of the ground as in contact before it carries any force
  // (the start-up drop, a touch-down): such a foot moving is not slip.
  // The same feet pushing slip at the base's 0.3 m/s. Both after startup_time (0.1 s).
  for (const double fz : {0.0, 25.0}) {
    Record r;
    r.robotModel();
    for (int k = 0; k < 30; ++k) {
      const Vector3 base(0, 0, 0.5);
      std::vector<Foot> feet = stance(base);
      for (Foot& f : feet) f.f = Vector3(5, 0, fz);
      r.state(k, base, 0, Vector3(0.3, 0, 0), feet);
    }
    const Report rep = r.evaluate();
    EXPECT_EQ(rep.slip_max.has_value(), fz > 0);
    if (fz > 0) {
      EXPECT_NEAR(*rep.slip_max, 0.3, 1e-9);
    }
  }
}

TEST(RecordReport, SlipLeavesOutTheLanding) {
  // Sliding only during the first 0.1 s (simulate's drop and landing): no slip; with
  // startup_time 0 it counts.
  Record r;
  r.robotModel();
  for (int k = 0; k < 30; ++k) {
    const Vector3 base(0, 0, 0.5);
    r.state(k, base, 0, Vector3(k < 10 ? 0.3 : 0.0, 0, 0), stance(base));
  }
  EXPECT_NEAR(*r.evaluate().slip_max, 0.0, 1e-12);
  ReportOptions o;
  o.startup_time = 0.0;
  EXPECT_NEAR(*r.evaluate(o).slip_max, 0.3, 1e-9);
}

TEST(RecordReport, RollingFootSphereDoesNotSlip) {
  // Pendulum legs (revolute about y, foot sphere of radius r 0.4 m below the hip) under a base
  // moving at v along x. The contact point's velocity is v - qdot (0.4 + r) along x: zero when
  // the legs turn at qdot = v / (0.4 + r), though the sphere centres move at v r / (0.4 + r)
  // (what a foot-centre slip measure reports); with the legs still, the feet slide at v. The
  // record repeats the instant the legs are vertical (q = 0), where this holds exactly.
  const double v = 0.3, rolling = v / (0.4 + kFootRadius);
  for (const double qdot : {rolling, 0.0}) {
    Record r;
    r.robotModel(true);
    for (int k = 0; k < 20; ++k) {
      const Vector3 base(0, 0, 0.4 + kFootRadius);
      r.state(k, base, 0, Vector3(v, 0, 0), stance(base), {0, 0, 0, 0}, {},
              {qdot, qdot, qdot, qdot});
    }
    const Report rep = r.evaluate();
    ASSERT_TRUE(rep.slip_max.has_value());
    EXPECT_NEAR(*rep.slip_max, qdot > 0 ? 0.0 : v, 1e-9) << "qdot " << qdot;
  }
}

TEST(RecordReport, DroppingBaseFell) {
  Record r;
  // The base sinks at 0.5 m/s from 0.5 m above the feet (at z = 0): it passes 0.15 m at
  // t = 0.7 s, tick 70.
  for (int k = 0; k < 100; ++k) {
    const Vector3 base(0, 0, 0.5 - 0.5 * k / r.rate);
    std::vector<Foot> feet = stance(Vector3(0, 0, 0.4));
    r.state(k, base, 0, Vector3(0, 0, -0.5), feet);
  }
  const Report rep = r.evaluate();
  EXPECT_TRUE(rep.fell);
  EXPECT_NEAR(*rep.fell_time, 0.71, 1e-9);  // first tick strictly below 0.15 m
  EXPECT_EQ(rep.success, false);

  ReportOptions lower;
  lower.fall_min_height = 0.0;
  EXPECT_FALSE(r.evaluate(lower).fell);
}

TEST(RecordReport, TiltedBaseFell) {
  Record r;
  const Vector3 base(0, 0, 0.5);
  r.state(0, base, 0, Vector3::Zero(), stance(base));
  // Rolled by 1.2 rad about x: tilt 1.2 rad > 1.0.
  auto& f = r.b.fbb();
  const fb::Pose pose(fb::Vec3(0, 0, 0.5), fb::Quat(std::cos(0.6), std::sin(0.6), 0, 0));
  const fb::Twist twist(fb::Vec3(0, 0, 0), fb::Vec3(0, 0, 0));
  const auto q = f.CreateVector(std::vector<double>(4, 0.0));
  r.frames.push_back(
      r.b.finish(fb::CreateRobotState(f, &pose, &twist, q, q, q, 0), {0.01, 1, "simulate"}));
  const Report rep = r.evaluate();
  EXPECT_TRUE(rep.fell);
  EXPECT_NEAR(*rep.fell_time, 0.01, 1e-12);
}

// Ten standing ticks.
void standing(Record& r) {
  const Vector3 base(0, 0, 0.5);
  for (int k = 0; k < 10; ++k) r.state(k, base, 0, Vector3::Zero(), stance(base));
}

TEST(RecordReport, FallEventAndVerdicts) {
  Record r;
  standing(r);
  EXPECT_FALSE(r.evaluate().success.has_value());  // nothing tells
  EXPECT_FALSE(r.evaluate().fell);
  Record done;
  standing(done);
  done.event(10, "goal_reached");
  EXPECT_EQ(done.evaluate().success, true);
  Record missed;
  standing(missed);
  missed.event(10, "goal_missed");
  EXPECT_EQ(missed.evaluate().success, false);
  Record fell;
  standing(fell);
  fell.event(9, "fell", "fell at t = 0.090 s");
  fell.event(9, "goal_reached");  // cannot happen, but a fall wins
  const Report rep = fell.evaluate();
  EXPECT_TRUE(rep.fell);
  EXPECT_EQ(rep.fell_reason, "fell at t = 0.090 s");
  EXPECT_EQ(rep.success, false);
  EXPECT_EQ(rep.events.at("goal_reached"), 1u);
}

TEST(RecordReport, SuccessFromTheScenarioGoal) {
  Record r;
  for (int k = 0; k <= 100; ++k) {
    const Vector3 base(0.03 * k, 0.0, 0.5);  // ends at x = 3
    r.state(k, base, 0, Vector3(3, 0, 0), stance(base));
  }
  ReportOptions o;
  o.scenario = parseScenarioEvent("name=walk duration=1 goal_x=2.5,inf goal_y=-0.5,0.5");
  Report rep = r.evaluate(o);
  EXPECT_EQ(rep.scenario, "walk");
  EXPECT_EQ(rep.success, true);
  EXPECT_NEAR(rep.distance, 3.0, 1e-12);
  o.scenario = parseScenarioEvent("name=walk duration=1 goal_x=3.5,inf");
  EXPECT_EQ(r.evaluate(o).success, false);
  o.scenario = parseScenarioEvent("name=walk duration=2 goal_x=2.5,inf");  // record cut short
  EXPECT_EQ(r.evaluate(o).success, false);
  // A record that broke before its first RobotState reached nothing.
  Record empty;
  empty.robotModel();
  EXPECT_EQ(empty.evaluate(o).success, false);
  EXPECT_FALSE(empty.evaluate().success.has_value());
  // The record's own scenario Event wins over the option.
  Record with_event;
  with_event.event(0, "scenario", "name=from-record goal_x=0,1");
  with_event.frames.insert(with_event.frames.end(), r.frames.begin(), r.frames.end());
  rep = with_event.evaluate(o);
  EXPECT_EQ(rep.scenario, "from-record");
  EXPECT_EQ(rep.success, false);  // x = 3 is outside [0, 1)
}

TEST(RecordReport, HipFootDistancesAgainstTheLimits) {
  Record r;
  r.robotModel();
  const Vector3 base(0, 0, 0.5);
  for (int k = 0; k < 20; ++k) {
    std::vector<Foot> feet = stance(base);
    std::vector<double> q = {0.15, -0.05, 0.0, -0.2};  // d = 0.55, 0.35, 0.40, 0.20
    feet[3].contact = k < 5;  // RH (d = 0.20 < d_min) in contact for 5 ticks only
    r.state(k, base, 0.3, Vector3::Zero(), feet, q);
  }
  ReportOptions o;
  o.keep_series = true;
  RecordEvaluator e(o);
  for (const io::Frame& f : r.frames) e.add(f);
  const Report rep = e.finish();
  EXPECT_NEAR(*rep.hip_foot_min, 0.20, 1e-12);
  EXPECT_NEAR(*rep.hip_foot_max, 0.55, 1e-12);
  EXPECT_EQ(rep.hip_foot_violations, 20u + 5u);  // LF every tick, RH while in contact
  EXPECT_DOUBLE_EQ(*rep.d_min, 0.3);
  EXPECT_DOUBLE_EQ(*rep.d_max, 0.5);
  ASSERT_EQ(e.series().size(), 20u);
  EXPECT_NEAR(e.series()[10].hip_foot[1], 0.35, 1e-12);
  EXPECT_FALSE(e.series()[10].contact[3]);
  EXPECT_EQ(e.legNames(), (std::vector<std::string>{"LF", "RF", "LH", "RH"}));
  EXPECT_NEAR(e.series()[0].yaw, 0.3, 1e-12);
}

TEST(RecordReport, StateThatDisagreesWithTheModelIsRejected) {
  Record r;
  r.robotModel();
  const Vector3 base(0, 0, 0.5);
  r.state(0, base, 0, Vector3::Zero(), stance(base), {0.0, 0.0});
  RecordEvaluator e;
  e.add(r.frames[0]);
  EXPECT_THROW(e.add(r.frames[1]), std::invalid_argument);
}

TEST(RecordReport, CentreOfPressureOfEqualForces) {
  Record r;
  const Vector3 base(0, 0, 0.5);
  std::vector<Foot> feet = stance(base);
  r.state(0, base, 0, Vector3::Zero(), feet);  // centre: margin 0.2 (half the 0.4 m width)
  feet[0].f.z() = 75;                          // LF pushes 3x: CoP (0.1, 1/15)
  r.state(1, base, 0, Vector3::Zero(), feet);
  const Report rep = r.evaluate();
  // Against the lines y = 0.2 and x = 0.3: min(0.2 - 1/15, 0.3 - 0.1) = 2/15.
  EXPECT_NEAR(*rep.cop_margin_min, 0.2 - 1.0 / 15.0, 1e-12);
}

TEST(RecordReport, ExecutedZmpOfAnAcceleratingBase) {
  // The stilts stand on the square [-0.3, 0.3] x [-0.2, 0.2] around the base and accelerate
  // along x at a = 4 m/s^2 (feet and base together: a record, not physics). Their CoM is
  // kComZ below the base, h = 0.4 + kComZ above the feet, so the ZMP (no rotation: L-dot = 0)
  // is h a / g behind the CoM: the margin to the rear edge is 0.3 - h a / g (< 0.2, the sides).
  Record r;
  r.robotModel();
  const double a = 4.0;
  for (int k = 0; k <= 40; ++k) {
    const double t = k / r.rate;
    const Vector3 base(0.5 * a * t * t, 0, 0.5);
    r.state(k, base, 0, Vector3(a * t, 0, 0), stance(base));
  }
  const Report rep = r.evaluate();
  ASSERT_TRUE(rep.zmp_margin_min.has_value());
  EXPECT_NEAR(*rep.zmp_margin_min, 0.3 - (0.4 + kComZ) * a / kGravity, 1e-9);
  EXPECT_EQ(rep.motion_plans, 0u);
  EXPECT_EQ(rep.zmp_violations, 0u);
}

// A MotionPlan of one quintic segment over [0, 1] s: CoM x = 0.5 ax t^2, y = y0, z = 0.5 +
// 0.5 az t^2; pitch theta = 0.5 alpha t^2; with support polygons `support` over [0, 1] s
// (or `duration`) in equal parts.
void plan(Record& r, double ax, double az, double alpha, double y0,
          const std::vector<std::vector<fb::Vec3>>& support, double duration = 1.0) {
  auto& g = r.b.fbb();
  std::vector<double> c(36, 0.0);  // 6 dimensions x 6 coefficients, highest power first
  c[0 * 6 + 3] = 0.5 * ax;
  c[1 * 6 + 5] = y0;
  c[2 * 6 + 3] = 0.5 * az;
  c[2 * 6 + 5] = 0.5;
  c[4 * 6 + 3] = 0.5 * alpha;
  std::vector<flatbuffers::Offset<fb::PolynomialSegment>> segs = {
      fb::CreatePolynomialSegmentDirect(g, 0.0, duration, &c)};
  const auto traj = fb::CreatePiecewisePolynomialDirect(g, 6, 5, &segs);
  std::vector<flatbuffers::Offset<fb::SupportPolygon>> polys;
  const double n = static_cast<double>(support.size());
  for (std::size_t i = 0; i < support.size(); ++i) {
    const fb::Interval span(duration * i / n, duration * (i + 1) / n);
    polys.push_back(fb::CreateSupportPolygonDirect(g, &span, nullptr, &support[i]));
  }
  r.frames.push_back(r.b.finish(fb::CreateMotionPlanDirect(g, "optimization", traj, &polys),
                                {0.0, 0, "com-plan"}));
}

TEST(RecordReport, PlansWhoseZmpLeavesTheSupport) {
  // The square [-0.3, 0.3] x [-0.2, 0.2] on the ground. The ZMP is x - 0.5 ax / g behind the
  // CoM at t (z - z_ground = 0.5 while az = 0): with ax = g the ZMP at t = 0 is 0.5 m behind,
  // 0.2 m outside; the CoM catches up (x = 0.5 g t^2), so the plan violates once, counted once.
  const std::vector<fb::Vec3> square = {
      {-0.3, -0.2, 0.0}, {0.3, -0.2, 0.0}, {0.3, 0.2, 0.0}, {-0.3, 0.2, 0.0}};
  Record r;
  r.robotModel();
  plan(r, kGravity, 0, 0, 0, {square});  // violates from t = 0
  plan(r, 0.5, 0, 0, 0, {square});       // ZMP at most 0.025 m behind, x <= 0.25: inside
  // Falling faster than g: no normal force.
  plan(r, 0, -kGravity - 1.0, 0, 0, {square});
  // Pitch acceleration alpha from rest, sampled at t = 0 only (a 1 ms plan): L-dot = Iyy alpha
  // e_y moves the ZMP by -Iyy alpha / (m g) along x (the CoM still): 0.02 m outside the rear
  // edge is a violation, 0.005 m is not.
  auto alpha = [](double outside) { return (0.3 + outside) * kMass * kGravity / kIyy; };
  plan(r, 0, 0, alpha(0.02), 0, {square}, 1e-3);
  plan(r, 0, 0, alpha(0.005), 0, {square}, 1e-3);
  // Line support (a trot's diagonal, LF-RH) and the CoM 1.5 cm (violation) or 0.5 cm (within
  // the band) beside it; then four feet: the line's plane comes from its neighbours.
  const std::vector<fb::Vec3> diagonal = {{0.3, 0.2, 0.0}, {-0.3, -0.2, 0.0}};
  const double off = std::hypot(0.3, 0.2) / 0.3;  // y offset per unit distance to the line
  plan(r, 0, 0, 0, 0.015 * off, {square, diagonal});
  plan(r, 0, 0, 0, 0.005 * off, {square, diagonal});
  const Report rep = r.evaluate();
  EXPECT_EQ(rep.motion_plans, 7u);
  EXPECT_EQ(rep.zmp_violations, 4u);
  // All stamped 0: each plan was in force at t = 0 only (the next one replaced it), the last
  // one for all of it. At t = 0 the first, third and fourth violate; the line plans do not.
  EXPECT_EQ(rep.zmp_violations_tracked, 3u);
  ASSERT_TRUE(rep.zmp_violation_first.has_value());
  EXPECT_DOUBLE_EQ(*rep.zmp_violation_first, 0.0);
}

TEST(RecordReport, PlanViolationsAgainstTheBand) {
  // The same line support alone with a wider band: 1.5 cm off is inside a 2 cm band.
  const std::vector<fb::Vec3> diagonal = {{0.3, 0.2, 0.0}, {-0.3, -0.2, 0.0}};
  const double off = std::hypot(0.3, 0.2) / 0.3;
  Record r;
  r.robotModel();
  plan(r, 0, 0, 0, 0.015 * off, {diagonal});
  ReportOptions o;
  o.zmp_line_band = 0.02;
  EXPECT_EQ(r.evaluate(o).zmp_violations, 0u);
  EXPECT_EQ(r.evaluate().zmp_violations, 1u);
}

TEST(RecordReport, TimingAndRealTimeFactor) {
  Record r;
  const Vector3 base(0, 0, 0.5);
  for (int k = 0; k <= 100; ++k) {
    r.state(k, base, 0, Vector3::Zero(), stance(base), {0, 0, 0, 0}, 0.001);  // 1 ms physics
    r.frames.push_back(r.b.finish(fb::CreateEventDirect(r.b.fbb(), fb::EventLevel::Info, "x"),
                                  {k / r.rate, static_cast<std::uint64_t>(k), "wbc-step", 0.004}));
  }
  Report rep = r.evaluate();
  EXPECT_NEAR(rep.stage_ms.at("simulate").median_ms, 1.0, 1e-9);
  EXPECT_NEAR(rep.stage_ms.at("wbc-step").max_ms, 4.0, 1e-9);
  // 1 s simulated with 101 ticks of 5 ms of compute; no run_time Event: no wall-clock rtf.
  EXPECT_NEAR(*rep.compute_rtf, 1.0 / (101 * 0.005), 1e-9);
  EXPECT_FALSE(rep.rtf.has_value());
  // simulate's run_time Event: the wall-clock rtf, and its 2 s are no stage's compute.
  r.frames.push_back(
      r.b.finish(fb::CreateEventDirect(r.b.fbb(), fb::EventLevel::Info, "run_time", "2 s"),
                 {1.0, 100, "simulate", 2.0}));
  rep = r.evaluate();
  EXPECT_NEAR(*rep.rtf, 1.0 / 2.0, 1e-9);
  EXPECT_NEAR(rep.stage_ms.at("simulate").max_ms, 1.0, 1e-9);
  EXPECT_NEAR(*rep.compute_rtf, 1.0 / (101 * 0.005), 1e-9);
  Record untimed;
  untimed.state(0, base, 0, Vector3::Zero(), stance(base));
  EXPECT_FALSE(untimed.evaluate().rtf.has_value());
  EXPECT_FALSE(untimed.evaluate().compute_rtf.has_value());
  EXPECT_TRUE(untimed.evaluate().stage_ms.empty());
}

}  // namespace
}  // namespace stride::report
