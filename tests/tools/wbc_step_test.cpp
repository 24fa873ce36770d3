// The wbc-step binary run as a child process on streams made here (the example ANYmal-class robot
// standing at its nominal stance) and in the closed loop with simulate: every RobotState is
// preceded by a JointCommand of its seq and every input frame is passed on; standing still with
// no plan (the held first pose) or a constant MotionPlan at the measured CoM, the torques equal
// lib/robot's static stance torques (an independent minimum-norm computation), with either
// pyramid normal; map normals tilted beyond the friction angle change the torques while the
// plane option ignores them; an infeasible priority 1 is one Event and finite, limited torques;
// bad input exits 65 and bad flags or config 64 with one line; and
// `simulate --controller wbc-step` alone keeps the robot standing for 10 s and brings it back
// after a 10 N s lateral push (the record's RobotStates against the start pose).
#include <gtest/gtest.h>

#include <chrono>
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
#include "stride/io/frame_builder.hpp"
#include "stride/robot/configuration.hpp"
#include "stride/robot/kinematics.hpp"
#include "stride/robot/rnea.hpp"
#include "stride/robot/stance_torques.hpp"
#include "stride/robot/urdf_loader.hpp"

namespace stride {
namespace {

using test::ProcessResult;

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kSource = STRIDE_SOURCE_DIR;
const std::string kExamples = kSource + "/examples/";

ProcessResult wbcStep(std::vector<std::string> args, const std::string& input) {
  args.insert(args.begin(), WBC_STEP_BINARY);
  return test::runProcess(args, input, std::size_t{1} << 30);
}

struct Robot {
  std::string urdf = readText(kExamples + "robots/anymal_class.urdf");
  std::string config = readText(kExamples + "robots/anymal_class.yaml");
  robot::RobotModel model = robot::loadRobotModel(urdf, config);
  VectorX q0 = robot::nominalConfiguration(model);
  Matrix3X p_w_foot0;
  Vector3 p_w_com0;
  VectorX tau_static;  // lib/robot's static stance torques, four feet
  Robot() {
    robot::KinematicsWorkspace kin(model);
    robot::DynamicsWorkspace dyn(model);
    robot::computeForwardKinematics(model, kin, q0);
    robot::computeFootJacobians(model, kin);
    robot::computeGravityTerms(model, kin, dyn);
    p_w_foot0.resize(3, model.numLegs());
    for (int l = 0; l < model.numLegs(); ++l)
      p_w_foot0.col(l) = robot::getFootPositionWorld(model, kin, l);
    p_w_com0 = robot::getCenterOfMassWorld(model, kin);
    robot::StanceTorquesWorkspace ws(model);
    const std::vector<int> stance{0, 1, 2, 3};
    tau_static = robot::computeStanceTorques(model, kin, dyn, ws, stance);
  }
};

const Robot& exampleRobot() {
  static const Robot r;
  return r;
}

fb::Vec3 v3(const Vector3& v) {
  return fb::Vec3(v.x(), v.y(), v.z());
}

io::Frame robotModelFrame() {
  const Robot& r = exampleRobot();
  io::FrameBuilder b;
  return b.finish(tool::buildRobotModelPayload(b.fbb(), r.model, r.urdf, r.config),
                  {0.0, 0, "frames"});
}

io::Frame stateFrame(int k, int joints, bool feet = true) {
  const Robot& r = exampleRobot();
  io::FrameBuilder b;
  const fb::Pose pose(v3(r.q0.head<3>()), fb::Quat(r.q0(3), r.q0(4), r.q0(5), r.q0(6)));
  const fb::Twist twist(fb::Vec3(0, 0, 0), fb::Vec3(0, 0, 0));
  VectorX q_j = r.model.nominalJointPositions();
  std::vector<double> jp(q_j.data(), q_j.data() + q_j.size());
  jp.resize(static_cast<std::size_t>(joints), 0.0);
  const std::vector<double> zeros(static_cast<std::size_t>(joints), 0.0);
  std::vector<flatbuffers::Offset<fb::FootState>> fs;
  for (int l = 0; feet && l < r.model.numLegs(); ++l) {
    const fb::Vec3 p = v3(r.p_w_foot0.col(l)), f(0, 0, 80.0), n(0, 0, 1);
    fs.push_back(fb::CreateFootState(b.fbb(), true, &p, &f, &n));
  }
  return b.finish(fb::CreateRobotStateDirect(b.fbb(), &pose, &twist, &jp, &zeros, &zeros, &fs),
                  {k / 400.0, std::uint64_t(k), "simulate"});
}

// A MotionPlan of one quintic segment holding ζ = (CoM, 0, 0, 0) from t = 0 for 1 s.
io::Frame constantPlanFrame() {
  const Vector3 c = exampleRobot().p_w_com0;
  io::FrameBuilder b;
  std::vector<double> coefficients(36, 0.0);
  for (int d = 0; d < 3; ++d) coefficients[static_cast<std::size_t>(d * 6 + 5)] = c(d);
  const auto coeffs = b.fbb().CreateVector(coefficients);
  std::vector<flatbuffers::Offset<fb::PolynomialSegment>> segments = {
      fb::CreatePolynomialSegment(b.fbb(), 0.0, 1.0, coeffs)};
  const auto trajectory = fb::CreatePiecewisePolynomialDirect(b.fbb(), 6, 5, &segments);
  return b.finish(fb::CreateMotionPlan(b.fbb(), b.fbb().CreateString("optimization"), trajectory),
                  {0.0, 0, "com-plan"});
}

std::vector<io::Frame> standingStream(int ticks, bool plan = false) {
  std::vector<io::Frame> frames = {robotModelFrame()};
  if (plan) frames.push_back(constantPlanFrame());
  for (int k = 0; k < ticks; ++k) frames.push_back(stateFrame(k, exampleRobot().model.numJoints()));
  return frames;
}

std::string binaryStream(const std::vector<io::Frame>& frames) {
  return test::encode(frames, io::Encoding::Binary);
}

void expectOneLine(const ProcessResult& r, int status, const std::string& reason) {
  EXPECT_EQ(r.status, status) << r.err;
  const auto lines = r.errLines();
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind("wbc-step: ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(reason), std::string::npos) << lines[0];
}

// Every input frame is passed on in order; the tool's JointCommand of tick k comes right
// before the RobotState of tick k, with its stamp and seq; returns the commands.
std::vector<io::Frame> expectCommandsBeforeStates(const std::vector<io::Frame>& in,
                                                  const std::vector<io::Frame>& out) {
  std::vector<io::Frame> commands;
  std::size_t j = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const io::Frame& f = out[i];
    if (f.source() == "wbc-step") {
      EXPECT_TRUE(f.type() == fb::Payload::JointCommand || f.type() == fb::Payload::Event);
      if (f.type() != fb::Payload::JointCommand) continue;
      EXPECT_LT(j, in.size());
      if (j >= in.size()) break;
      EXPECT_EQ(in[j].type(), fb::Payload::RobotState);
      EXPECT_EQ(in[j].seq(), f.seq());
      EXPECT_EQ(in[j].stamp(), f.stamp());
      commands.push_back(f);
      continue;
    }
    EXPECT_LT(j, in.size());
    if (j >= in.size()) break;
    EXPECT_EQ(test::bytesOf(f), test::bytesOf(in[j])) << "frame " << i;
    ++j;
  }
  EXPECT_EQ(j, in.size());
  return commands;
}

VectorX vecOf(const flatbuffers::Vector<double>* v) {
  VectorX x(v == nullptr ? 0 : v->size());
  for (Eigen::Index i = 0; i < x.size(); ++i) x(i) = v->Get(static_cast<unsigned>(i));
  return x;
}

void expectStaticTorques(const std::vector<io::Frame>& commands) {
  const Robot& r = exampleRobot();
  ASSERT_FALSE(commands.empty());
  for (const io::Frame& f : commands) {
    const fb::JointCommand* c = f.payload<fb::JointCommand>();
    const VectorX tau = vecOf(c->torque());
    ASSERT_EQ(tau.size(), r.model.numJoints());
    EXPECT_LT((tau - r.tau_static).cwiseAbs().maxCoeff(), 1e-6) << "seq " << f.seq() << "\n"
                                                                << tau.transpose() << "\n"
                                                                << r.tau_static.transpose();
    EXPECT_EQ(vecOf(c->position()).size(), r.model.numJoints());
    EXPECT_EQ(vecOf(c->velocity()).size(), r.model.numJoints());
    EXPECT_EQ(vecOf(c->kp()).size(), r.model.numJoints());
    EXPECT_EQ(vecOf(c->kd()).size(), r.model.numJoints());
    // Standing still: the references are the measured posture at rest.
    EXPECT_LT((vecOf(c->position()) - r.model.nominalJointPositions()).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT(vecOf(c->velocity()).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(WbcStep, StandingWithoutAPlanGivesTheStaticTorquesBeforeEachState) {
  const std::vector<io::Frame> in = standingStream(5);
  const ProcessResult r = wbcStep({}, binaryStream(in));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const auto out = test::decode(r.out);
  const auto commands = expectCommandsBeforeStates(in, out);
  EXPECT_EQ(commands.size(), 5u);
  expectStaticTorques(commands);
  // The same input gives the same bytes.
  EXPECT_EQ(wbcStep({}, binaryStream(in)).out, r.out);
}

TEST(WbcStep, AConstantPlanAtTheCenterOfMassAndThePlaneNormalStandTheSame) {
  // The plan's CoM reference, moved to the base origin (lib/wbc shiftTorsoReference), is where
  // the base is: no error, so the static torques again.
  const std::vector<io::Frame> in = standingStream(4, true);
  for (const std::string normal : {"map", "plane"}) {
    const ProcessResult r = wbcStep({"--friction-normal", normal, "--stats"}, binaryStream(in));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto commands = expectCommandsBeforeStates(in, test::decode(r.out));
    EXPECT_EQ(commands.size(), 4u);
    expectStaticTorques(commands);
    // --stats: three lines, every tick ok and planned.
    EXPECT_NE(r.err.find("4 ticks (4 with a MotionPlan): 4 ok, 0 relaxed, 0 degraded, 0 safe"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("priority 1 12/44"), std::string::npos) << r.err;
  }
}

// An ElevationMap around the robot whose normal layers say the ground is tilted by `tilt` about
// x (the robot itself stands level).
io::Frame tiltedNormalMapFrame(double tilt) {
  const int nx = 60, ny = 60;
  const std::size_t cells = static_cast<std::size_t>(nx * ny);
  const std::vector<float> n_x(cells, 0.0f), n_y(cells, static_cast<float>(-std::sin(tilt))),
      n_z(cells, static_cast<float>(std::cos(tilt))), elevation(cells, 0.0f);
  io::FrameBuilder b;
  auto& f = b.fbb();
  std::vector<flatbuffers::Offset<fb::MapLayer>> layers;
  for (const auto& [name, data] : std::vector<std::pair<std::string, const std::vector<float>*>>{
           {"elevation", &elevation}, {"normal_x", &n_x}, {"normal_y", &n_y}, {"normal_z", &n_z}}) {
    const auto d = f.CreateVector(*data);
    layers.push_back(fb::CreateMapLayer(f, f.CreateString(name), d));
  }
  const auto v = f.CreateVector(layers);
  const fb::Vec2 origin(-0.6, -0.6);
  return b.finish(fb::CreateElevationMap(f, 0.02, nx, ny, &origin, v), {0.0, 0, "map-score"});
}

TEST(WbcStep, TheMapsNormalsShapeThePyramidsAndThePlaneOptionIgnoresThem) {
  // Normals tilted by 30° about x: with μ = 0.7 the inscribed pyramid's half-angle is 26°, so a
  // vertical force lies outside every foot's pyramid and the static stance (vertical forces) is
  // not a solution: --friction-normal map must change the torques. The plane through the feet
  // is level, so --friction-normal plane gives the static torques as without a map.
  std::vector<io::Frame> in = {robotModelFrame(), tiltedNormalMapFrame(30.0 * M_PI / 180.0)};
  for (int k = 0; k < 2; ++k) in.push_back(stateFrame(k, exampleRobot().model.numJoints()));
  const ProcessResult plane = wbcStep({"--friction-normal", "plane"}, binaryStream(in));
  ASSERT_EQ(plane.status, 0) << plane.err;
  expectStaticTorques(expectCommandsBeforeStates(in, test::decode(plane.out)));
  const ProcessResult map = wbcStep({}, binaryStream(in));
  ASSERT_EQ(map.status, 0) << map.err;
  const auto commands = expectCommandsBeforeStates(in, test::decode(map.out));
  ASSERT_EQ(commands.size(), 2u);
  const VectorX tau = vecOf(commands[0].payload<fb::JointCommand>()->torque());
  EXPECT_TRUE(tau.allFinite());
  EXPECT_GT((tau - exampleRobot().tau_static).cwiseAbs().maxCoeff(), 1.0) << tau.transpose();
}

TEST(WbcStep, AnInfeasiblePriorityOneIsAnEventAndAFiniteCommandWithinTheLimits) {
  // A minimum normal force of 2000 N per foot cannot be met by a 30 kg robot standing still:
  // priority 1 is relaxed (lib/wbc). The tool says so once in an Event (warning "relaxed")
  // before the first state and keeps writing finite commands within the 40 N m torque limits.
  test::ScratchDir dir;
  const std::string config = dir.file("strict.yaml");
  std::ofstream(config) << "friction: {min_normal_force: 2000}\n";
  const std::vector<io::Frame> in = standingStream(3);
  const ProcessResult r = wbcStep({"--config", config}, binaryStream(in));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto out = test::decode(r.out);
  const auto commands = expectCommandsBeforeStates(in, out);
  ASSERT_EQ(commands.size(), 3u);
  int events = 0;
  for (const io::Frame& f : out) {
    if (f.type() != fb::Payload::Event) continue;
    ++events;
    EXPECT_EQ(f.payload<fb::Event>()->code()->str(), "relaxed");
    EXPECT_EQ(f.payload<fb::Event>()->level(), fb::EventLevel::Warning);
    EXPECT_EQ(f.seq(), 0u);
  }
  EXPECT_EQ(events, 1);
  for (const io::Frame& f : commands) {
    const VectorX tau = vecOf(f.payload<fb::JointCommand>()->torque());
    EXPECT_TRUE(tau.allFinite());
    EXPECT_LE(tau.cwiseAbs().maxCoeff(), 40.0 + 1e-9);
  }
}

TEST(WbcStep, BadInputAndBadFlagsExitWithOneLine) {
  const int nj = exampleRobot().model.numJoints();
  static const std::regex form("^wbc-step: frame [0-9]+ at byte [0-9]+: .+$");
  {
    std::vector<io::Frame> in = {robotModelFrame(), stateFrame(0, nj), stateFrame(1, nj - 1)};
    const ProcessResult r = wbcStep({}, binaryStream(in));
    expectOneLine(r, 65, std::to_string(nj - 1) + " joint positions");
    ASSERT_FALSE(r.errLines().empty());
    EXPECT_TRUE(std::regex_match(r.errLines()[0], form)) << r.err;
  }
  {
    // A NaN joint position (JSON Lines can carry one; the reader refuses it).
    std::string line = test::encode({stateFrame(0, nj)}, io::Encoding::Json);
    const std::string edited =
        std::regex_replace(line, std::regex(R"("joint_position":\[[^,\]]+)"),
                           R"("joint_position":[NaN)", std::regex_constants::format_first_only);
    ASSERT_NE(edited, line);
    const std::string input = test::encode({robotModelFrame()}, io::Encoding::Json) + edited;
    expectOneLine(wbcStep({}, input), 65, "NaN at payload.joint_position[0]");
  }
  {
    // A ContactSchedule of three legs.
    io::FrameBuilder b;
    std::vector<flatbuffers::Offset<fb::LegSchedule>> legs;
    for (int l = 0; l < 3; ++l) legs.push_back(fb::CreateLegScheduleDirect(b.fbb(), true, 0.0));
    std::vector<io::Frame> in = {
        robotModelFrame(),
        b.finish(fb::CreateContactScheduleDirect(b.fbb(), "trot", 0.8, 0.0, 0.8, &legs),
                 {0.0, 0, "footholds"}),
        stateFrame(0, nj)};
    expectOneLine(wbcStep({}, binaryStream(in)), 65, "ContactSchedule has 3 legs");
  }
  // No robot at all.
  expectOneLine(wbcStep({}, binaryStream({stateFrame(0, nj)})), 65, "RobotModel");
  // Bad flags and config.
  expectOneLine(wbcStep({"--friction-normal", "up"}, ""), 64, "--friction-normal");
  test::ScratchDir dir;
  const std::string config = dir.file("bad.yaml");
  std::ofstream(config) << "friction: {mu: -1}\n";
  expectOneLine(wbcStep({"--config", config}, ""), 64, "friction.mu");
  std::ofstream(config) << "torso_linear: {gain: 3}\n";
  expectOneLine(wbcStep({"--config", config}, ""), 64, "torso_linear.gain: unknown key");
  expectOneLine(wbcStep({"--config", dir.file("none.yaml")}, ""), 66, "none.yaml");
  // A good config is taken.
  std::ofstream(config) << "torso_linear: {priority: 2, kp: [50, 50, 80]}\nfriction: {mu: 0.5}\n";
  EXPECT_EQ(wbcStep({"--config", config}, binaryStream(standingStream(2))).status, 0);
}

#ifdef SIMULATE_BINARY
// The base pose of every RobotState of a record.
struct Track {
  std::vector<double> t;
  std::vector<Vector3> p;
  std::vector<double> tilt;  // angle of the base z axis from vertical, rad
  std::vector<Vector3> v;    // base linear velocity, W
};

Track trackOf(const std::string& record) {
  Track track;
  for (const io::Frame& f : test::decode(readText(record))) {
    if (f.type() != fb::Payload::RobotState || f.source() != "simulate") continue;
    const fb::Pose* pose = f.payload<fb::RobotState>()->base_pose();
    const Quaternion q(pose->orientation().w(), pose->orientation().x(), pose->orientation().y(),
                       pose->orientation().z());
    track.t.push_back(f.stamp());
    track.p.emplace_back(pose->position().x(), pose->position().y(), pose->position().z());
    const double cz = (q.normalized().toRotationMatrix() * Vector3::UnitZ()).z();
    track.tilt.push_back(std::acos(std::clamp(cz, -1.0, 1.0)));
    const fb::Twist* twist = f.payload<fb::RobotState>()->base_twist();
    track.v.emplace_back(twist->linear().x(), twist->linear().y(), twist->linear().z());
  }
  return track;
}

TEST(WbcStep, ClosedLoopStandsTenSecondsAndRecoversFromALateralPush) {
  // simulate + wbc-step alone (no plan, no schedule): the held first pose. The scenario pushes
  // the base with 10 N s along +y at 4 s.
  test::ScratchDir dir;
  const std::string record = dir.file("run.strd");
  const auto start = std::chrono::steady_clock::now();
  const ProcessResult r = test::runProcess(
      {SIMULATE_BINARY, "--scenario", kSource + "/tests/tools/data/stand-push.yaml", "--controller",
       WBC_STEP_BINARY, "--duration", "10", "--record", record},
      "", std::size_t{1} << 31);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("completed"), std::string::npos) << r.err;
  std::cout << "simulate + wbc-step, 10 s: " << wall << " s wall; " << r.err;
  const Track track = trackOf(record);
  ASSERT_GT(track.t.size(), 3900u);
  EXPECT_NEAR(track.t.back(), 10.0, 0.01);
  const Vector3 p0 = track.p.front();
  double max_before = 0.0, max_push = 0.0, max_tilt = 0.0, min_height = p0.z(), v_push = 0.0;
  for (std::size_t i = 0; i < track.t.size(); ++i) {
    const double d = (track.p[i] - p0).norm();
    if (track.t[i] < 4.0) max_before = std::max(max_before, d);
    max_push = std::max(max_push, d);
    max_tilt = std::max(max_tilt, track.tilt[i]);
    min_height = std::min(min_height, track.p[i].z());
    if (track.t[i] >= 4.0 && track.t[i] < 4.1) v_push = std::max(v_push, track.v[i].y());
  }
  const double mass = exampleRobot().model.totalMass();
  std::cout << "drift before the push " << max_before << " m, base v_y after it " << v_push
            << " m/s (10 N s / " << mass << " kg = " << 10.0 / mass << "), largest excursion "
            << max_push << " m, final offset " << (track.p.back() - p0).norm() << " m, max tilt "
            << max_tilt << " rad\n";
  // Standing: the base stays within 1 cm of where it started before the push.
  EXPECT_LT(max_before, 0.01);
  // The push is real: the base takes most of the impulse as lateral velocity (the feet's
  // friction and the controller take the rest within the first ticks).
  EXPECT_GT(v_push, 0.5 * 10.0 / mass);
  // ... and the robot neither falls nor stays pushed away: back within 1 cm of the start.
  EXPECT_LT(max_push, 0.1);
  EXPECT_LT(max_tilt, 0.2);
  EXPECT_GT(min_height, p0.z() - 0.1);
  EXPECT_LT((track.p.back() - p0).norm(), 0.01);
}
#endif

}  // namespace
}  // namespace stride
