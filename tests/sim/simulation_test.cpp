// Checks the closed-loop simulation on the example robots against physical references: with
// the built-in hold the robots stand 10 s on flat ground and on a 10 degree slope with the base
// moving less than 1 cm, carrying their weight (sum of foot forces = m g); on the slope they hold
// with high friction and slide with low (mu < tan 10 deg); a limp robot falls and the fall
// detector ends the run; a push changes the base velocity; the base twist matches finite
// differences of the pose; torques saturate at the URDF/config limits; the camera pose is
// lib/robot's forward kinematics of the optical frame; two runs give bit-identical states and
// clouds.
#include "stride/sim/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "stride/robot/configuration.hpp"
#include "stride/robot/kinematics.hpp"
#include "stride/robot/robot_model.hpp"

namespace stride::sim {
namespace {

const std::string kExamples = std::string(STRIDE_SOURCE_DIR) + "/examples/scenarios";

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("no such file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string robotYaml(const std::string& robot) {
  return "robot:\n  urdf: ../robots/" + robot + ".urdf\n  config: ../robots/" + robot + ".yaml\n";
}

Scenario scenario(const std::string& yaml) {
  return parseScenario(yaml, "test.yaml", kExamples, readFile);
}

// Runs with the hold for `seconds`; returns the base positions at 0.5 s and at the end.
struct HoldRun {
  Position3 start, settled, end;
  double weight_error = 0.0;  // |sum of foot forces z - m g| / m g at the end
  bool fell = false;
};

HoldRun hold(const Scenario& s, double seconds) {
  Scenario sc = s;
  sc.duration = seconds;
  sc.sensor.enabled = false;
  Simulation sim(sc);
  HoldRun r;
  r.start = sim.state().base_position;
  while (!sim.finished()) {
    sim.setHold();
    sim.advance();
    if (std::abs(sim.time() - 0.5) < 1e-9) r.settled = sim.state().base_position;
  }
  r.end = sim.state().base_position;
  r.fell = sim.outcome() == Outcome::kFell;
  double fz = 0.0;
  for (const FootState& f : sim.state().feet) fz += f.force.z();
  const double mg = sim.model().totalMass() * kGravity;
  r.weight_error = std::abs(fz - mg) / mg;
  return r;
}

std::string slope(double degrees, double friction) {
  const double a = degrees * std::numbers::pi / 180.0;
  // Base pitched nose-up by the slope angle (R_y(-a)) so all four feet reach the incline.
  std::ostringstream y;
  y.precision(17);
  y << "  orientation: [" << std::cos(-a / 2) << ", 0, " << std::sin(-a / 2) << ", 0]\n"
    << "terrain:\n  center: [0, 0]\n  size: [4, 3]\n  friction: " << friction
    << "\n  features:\n    - slope: {angle: " << a << "}\n";
  return y.str();
}

class Robots : public ::testing::TestWithParam<std::string> {};

TEST_P(Robots, HoldStandsTenSecondsOnFlatGround) {
  const HoldRun r = hold(scenario(robotYaml(GetParam())), 10.0);
  EXPECT_FALSE(r.fell);
  EXPECT_LT((r.end - r.settled).norm(), 0.01);
  EXPECT_LT((r.end - r.start).norm(), 0.01);
  EXPECT_LT(r.weight_error, 0.02);
}

TEST_P(Robots, HoldStandsTenSecondsOnATenDegreeSlope) {
  const HoldRun r = hold(scenario(robotYaml(GetParam()) + slope(10.0, 0.8)), 10.0);
  EXPECT_FALSE(r.fell);
  EXPECT_LT((r.end - r.settled).norm(), 0.01);
  EXPECT_LT(r.weight_error, 0.02);
}

INSTANTIATE_TEST_SUITE_P(ExampleRobots, Robots, ::testing::Values("anymal_class", "small_quad"));

// The example robots that come without a robot config stand by their URDF alone. light_quad's
// shank and foot weigh 84 g (about 1.5e-3 kg m^2 about the knee): the default hold damping of
// 8 N m s/rad is unstable at the 1200 Hz step (kd dt / I > 2), so it holds with kd = 1.
class RobotsByUrdfAlone : public ::testing::TestWithParam<std::string> {};

TEST_P(RobotsByUrdfAlone, HoldStandsTenSecondsOnFlatGround) {
  const std::string gains = GetParam() == "light_quad" ? "hold: {kp: 300, kd: 1}\n" : "";
  const HoldRun r =
      hold(scenario("robot:\n  urdf: ../robots/" + GetParam() + ".urdf\n" + gains), 10.0);
  EXPECT_FALSE(r.fell);
  EXPECT_LT((r.end - r.settled).norm(), 0.01);
  EXPECT_LT(r.weight_error, 0.02);
}

INSTANTIATE_TEST_SUITE_P(ExampleRobots, RobotsByUrdfAlone,
                         ::testing::Values("light_quad", "heavy_quad"));

TEST(Simulation, SlidesDownASlopeWithLowFriction) {
  // mu = 0.05 < tan 10 deg = 0.18: the feet cannot hold; mu = 0.8 holds (test above).
  const HoldRun r = hold(scenario(robotYaml("anymal_class") + slope(10.0, 0.05)), 2.0);
  const Vector3 down(-std::cos(10 * M_PI / 180), 0.0, -std::sin(10 * M_PI / 180));
  EXPECT_GT((r.end - r.settled).dot(down), 0.1);
}

TEST(Simulation, LimpRobotFallsAndTheRunEnds) {
  Scenario s = scenario(robotYaml("anymal_class"));
  s.sensor.enabled = false;
  s.duration = 5.0;
  Simulation sim(s);
  while (!sim.finished()) {
    sim.setCommand({}, {}, {}, {}, {});  // no torque at all
    sim.advance();
  }
  EXPECT_EQ(sim.outcome(), Outcome::kFell);
  EXPECT_LT(sim.time(), 2.0);
  ASSERT_FALSE(sim.events().empty());
  EXPECT_EQ(sim.events().back().code, "fell");
  EXPECT_EQ(sim.events().back().level, EventLevel::kError);
}

TEST(Simulation, TwistMatchesThePoseAndPushesMoveTheBase) {
  Scenario s = scenario(robotYaml("anymal_class") +
                        "pushes:\n  - {t: 0.5, impulse: 30.0, direction: [0, 1, 0]}\n");
  s.sensor.enabled = false;
  s.duration = 0.6;
  Simulation sim(s);
  const double dt = 1.0 / s.control_rate;
  double max_vy = 0.0;
  bool pushed = false;
  while (!sim.finished()) {
    const Position3 p0 = sim.state().base_position;
    const Vector3 v0 = sim.state().base_linear_velocity;
    sim.setHold();
    sim.advance();
    const Vector3 v1 = sim.state().base_linear_velocity;
    // Trapezoid rule over the tick: the mean velocity moves the base.
    const Vector3 moved = sim.state().base_position - p0;
    // Within the tick the velocity goes from v0 to v1; however it does, the base moves within
    // dt |v1 - v0| / 2 of the trapezoid (plus the steps' own curvature).
    EXPECT_NEAR((moved - 0.5 * dt * (v0 + v1)).norm(), 0.0, 1e-4 + 0.5 * dt * (v1 - v0).norm())
        << sim.time();
    for (const SimEvent& e : sim.events()) pushed |= e.code == "push";
    max_vy = std::max(max_vy, v1.y());
  }
  EXPECT_TRUE(pushed);
  // 30 N s on 30.4 kg would give 0.99 m/s to the free robot; the feet's friction takes part.
  EXPECT_GT(max_vy, 0.2);
}

TEST(Simulation, TorquesSaturateAtTheLimits) {
  Scenario s = scenario(robotYaml("anymal_class"));
  s.sensor.enabled = false;
  Simulation sim(s);
  const int n = sim.numJoints();
  std::vector<double> torque(n, 0.0);
  torque[0] = 1000.0;
  torque[1] = -1000.0;
  sim.setCommand(torque, {}, {}, {}, {});
  sim.advance();
  EXPECT_DOUBLE_EQ(sim.state().joint_torque(0), 40.0);  // anymal_class.yaml: 40 N m
  EXPECT_DOUBLE_EQ(sim.state().joint_torque(1), -40.0);
  EXPECT_DOUBLE_EQ(sim.state().joint_torque(2), 0.0);
  EXPECT_THROW(sim.setCommand(std::vector<double>(n - 1, 0.0), {}, {}, {}, {}),
               std::invalid_argument);
  std::vector<double> kp(n, 1.0);
  kp[3] = -1.0;
  EXPECT_THROW(sim.setCommand({}, {}, {}, kp, {}), std::invalid_argument);
}

TEST(Simulation, CameraPoseIsTheOpticalFramesKinematics) {
  Scenario s = scenario(robotYaml("anymal_class"));
  s.sensor.config.add_noise = false;
  Simulation sim(s);
  EXPECT_EQ(sim.sensorLink(), "depth_camera_optical");
  ASSERT_TRUE(sim.sensorDue());
  std::vector<float> points;
  Isometry3 w_T_s;
  sim.capture(points, w_T_s);
  EXPECT_GT(points.size(), 3u * 1000);
  // lib/robot's forward kinematics of the same frame at the same state.
  const robot::RobotModel& model = sim.model();
  const RobotState& st = sim.state();
  robot::KinematicsWorkspace kin(model);
  robot::computeForwardKinematics(
      model, kin,
      robot::makeConfiguration(model, st.base_position, st.base_orientation, st.joint_position));
  const Isometry3 expected =
      robot::getFramePose(model, kin, model.findFrame("depth_camera_optical"));
  EXPECT_NEAR((w_T_s.matrix() - expected.matrix()).norm(), 0.0, 1e-9);
  // The camera looks forward and down: the optical axis has +x and -z in W.
  EXPECT_GT(w_T_s.linear()(0, 2), 0.5);
  EXPECT_LT(w_T_s.linear()(2, 2), -0.3);
  // Noise-free points are on the flat ground or above it (the robot's own front legs).
  int on_ground = 0;
  for (std::size_t i = 0; i < points.size(); i += 3) {
    const Vector3 p = w_T_s * Vector3(points[i], points[i + 1], points[i + 2]);
    if (std::abs(p.z()) < 1e-5) ++on_ground;
    EXPECT_GT(p.z(), -1e-5);
  }
  EXPECT_GT(on_ground, static_cast<int>(points.size() / 3) * 8 / 10);
}

// light_quad has no camera link: the sensor goes on the front face of its body's collision box
// (0.38 x 0.098 x 0.10 m, centred on the body frame), looking forward 30 degrees down.
TEST(Simulation, RobotWithoutCameraLinkGetsTheGuessedMount) {
  Scenario s = scenario("robot:\n  urdf: ../robots/light_quad.urdf\n");
  s.sensor.config.add_noise = false;
  Simulation sim(s);
  EXPECT_EQ(sim.sensorLink(), "body");
  EXPECT_NE(sim.sensorMountWarning().find("mounted on body at (0.190, 0.000, 0.000) m"),
            std::string::npos)
      << sim.sensorMountWarning();
  std::vector<float> points;
  Isometry3 w_T_s;
  sim.capture(points, w_T_s);
  const robot::RobotModel& model = sim.model();
  const RobotState& st = sim.state();
  robot::KinematicsWorkspace kin(model);
  robot::computeForwardKinematics(
      model, kin,
      robot::makeConfiguration(model, st.base_position, st.base_orientation, st.joint_position));
  const Isometry3 w_T_body = robot::getFramePose(model, kin, model.findFrame("body"));
  const double c = std::cos(std::numbers::pi / 6), sn = std::sin(std::numbers::pi / 6);
  EXPECT_NEAR((w_T_s.translation() - w_T_body * Vector3(0.19, 0.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((w_T_s.linear().col(2) - w_T_body.linear() * Vector3(c, 0.0, -sn)).norm(), 0.0,
              1e-12);  // optical axis: forward, 30 degrees down
  EXPECT_NEAR((w_T_s.linear().col(0) - w_T_body.linear() * Vector3(0.0, -1.0, 0.0)).norm(), 0.0,
              1e-12);  // image x: the robot's right
  // The camera sits on its own body's box and sees past it: the ground in front, nothing at the
  // camera, most points on the flat ground.
  ASSERT_GT(points.size(), 3u * 1000);
  int on_ground = 0;
  for (std::size_t i = 0; i < points.size(); i += 3) {
    const Vector3 p_s(points[i], points[i + 1], points[i + 2]);
    EXPECT_GT(p_s.norm(), 0.05);
    if (std::abs((w_T_s * p_s).z()) < 1e-5) ++on_ground;
  }
  EXPECT_GT(on_ground, static_cast<int>(points.size() / 3) * 8 / 10);

  // An offset without a link places the camera on the base without guessing; a robot with a
  // camera link is not warned about.
  Scenario with_offset = s;
  with_offset.sensor.has_offset = true;
  with_offset.sensor.config.link_T_sensor = Isometry3::Identity();
  with_offset.sensor.config.link_T_sensor.translation() = Vector3(0.1, 0.0, 0.05);
  Simulation placed(with_offset);
  EXPECT_EQ(placed.sensorLink(), "body");
  EXPECT_TRUE(placed.sensorMountWarning().empty());
  placed.capture(points, w_T_s);
  EXPECT_NEAR((w_T_s.translation() - w_T_body * Vector3(0.1, 0.0, 0.05)).norm(), 0.0, 1e-12);
  EXPECT_TRUE(Simulation(scenario(robotYaml("anymal_class"))).sensorMountWarning().empty());
}

TEST(Simulation, SensorFiresAtItsRate) {
  Scenario s = scenario(robotYaml("anymal_class"));
  s.sensor.config.rate = 20.0;  // every 20 ticks at 400 Hz
  s.sensor.config.width = 8;
  s.sensor.config.height = 6;
  s.duration = 0.2;
  Simulation sim(s);
  std::vector<std::uint64_t> fired;
  while (!sim.finished()) {
    if (sim.sensorDue()) fired.push_back(sim.tick());
    sim.setHold();
    sim.advance();
  }
  EXPECT_EQ(fired, (std::vector<std::uint64_t>{0, 20, 40, 60}));
}

TEST(Simulation, CommandScheduleStartsOnItsTicks) {
  Scenario s = scenario(robotYaml("anymal_class") +
                        "commands:\n  - {t: 0.0, gait: stand}\n  - {t: 0.0125, v_x: 0.3, "
                        "gait: trot}\n  - {t: 0.02, v_x: 0.1}\n");
  s.sensor.enabled = false;
  s.duration = 0.05;
  Simulation sim(s);
  std::vector<std::pair<std::uint64_t, double>> changes;
  while (!sim.finished()) {
    if (const VelocityCommandEntry* c = sim.commandChange())
      changes.push_back({sim.tick(), c->v_x});
    sim.setHold();
    sim.advance();
  }
  // t = 0.0125 s is tick 5 at 400 Hz, t = 0.02 s tick 8.
  ASSERT_EQ(changes.size(), 3u);
  EXPECT_EQ(changes[0], (std::pair<std::uint64_t, double>{0, 0.0}));
  EXPECT_EQ(changes[1], (std::pair<std::uint64_t, double>{5, 0.3}));
  EXPECT_EQ(changes[2], (std::pair<std::uint64_t, double>{8, 0.1}));
}

TEST(Simulation, SameScenarioSameBits) {
  const Scenario s = [] {
    Scenario sc = scenario(robotYaml("anymal_class") +
                           "terrain: {features: [{rough: {amplitude: 0.02, seed: 3}}]}\n"
                           "pushes: [{t: 0.2, impulse: 10, direction: [1, 1, 0]}]\nseed: 9\n");
    sc.duration = 0.4;
    return sc;
  }();
  auto run = [&] {
    Simulation sim(s);
    std::vector<double> out;
    std::vector<float> points;
    Isometry3 T;
    while (!sim.finished()) {
      if (sim.sensorDue()) {
        sim.capture(points, T);
        for (float p : points) out.push_back(p);
      }
      sim.setHold();
      sim.advance();
      const RobotState& st = sim.state();
      out.insert(out.end(), st.base_position.data(), st.base_position.data() + 3);
      out.insert(out.end(), st.joint_position.data(),
                 st.joint_position.data() + st.joint_position.size());
      for (const FootState& f : st.feet) out.insert(out.end(), f.force.data(), f.force.data() + 3);
    }
    return out;
  };
  const std::vector<double> a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
}

TEST(Simulation, EveryExampleScenarioStartsAndStands) {
  // Each example builds (robot, terrain, sensor) and holds its robot for 0.1 s without a fall.
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kExamples)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().filename().string());
    Scenario s = parseScenario(readFile(entry.path().string()), entry.path().filename().string(),
                               kExamples, readFile);
    s.sensor.config.width = 16;
    s.sensor.config.height = 12;
    s.duration = 0.1;
    Simulation sim(s);
    std::vector<float> points;
    Isometry3 T;
    while (!sim.finished()) {
      if (sim.sensorDue()) sim.capture(points, T);
      sim.setHold();
      sim.advance();
    }
    EXPECT_NE(sim.outcome(), Outcome::kFell);
    for (const FootState& f : sim.state().feet) EXPECT_TRUE(f.contact);
    ++count;
  }
  EXPECT_GE(count, 7);
}

TEST(Simulation, ScenarioProblemsNameTheKey) {
  auto key = [](const std::string& yaml) {
    try {
      Simulation sim(scenario(yaml));
    } catch (const ScenarioError& e) {
      return e.key();
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(key("duration: 1\n"), "robot.urdf");
  EXPECT_EQ(key(robotYaml("anymal_class") + "  joints: {LF_KNEE: 0.1}\n"), "robot.joints.LF_KNEE");
  EXPECT_EQ(key(robotYaml("anymal_class") + "sensor: {link: nose}\n"), "sensor.link");
  EXPECT_EQ(key(robotYaml("anymal_class") + "pushes: [{t: 1, impulse: 1, direction: [1, 0, 0], "
                                            "link: tail}]\n"),
            "pushes[0].link");
}

}  // namespace
}  // namespace stride::sim
