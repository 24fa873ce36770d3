// Runs the real simulate binary: with --hold it completes (exit 0) and two runs with the same
// scenario and seed write the same bytes (another seed: other bytes); against a stand-in
// controller the stream follows the tick protocol (RobotModel first, each tick's frames then
// RobotState seq k, a JointCommand seq k per tick) and the record holds every frame once; a
// controller that answers the wrong seq, closes, stalls or sends a short array stops the run
// with exit 65 and a message saying so; a limp robot falls (exit 1); bad scenarios and flags
// exit 64 or 66 naming the key or file. After RobotModel comes the Info Event "scenario" with the
// scenario's name, seed, duration, goal and fall limits, then the Terrain it simulates.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_process.hpp"
#include "stride/io/reader.hpp"
#include "stride/robot/robot_files.hpp"
#include "stride/robot/urdf_loader.hpp"

namespace stride {
namespace {

const std::string kSimulate = SIMULATE_BINARY;
const std::string kStub = STUB_BINARY;
const std::string kRobots = std::string(STRIDE_SOURCE_DIR) + "/examples/robots/";

class Simulate : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("simulate_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // A scenario file in the temp folder; the robot given by absolute paths.
  std::string scenario(const std::string& body, const std::string& robot = "anymal_class") {
    const std::string path = (dir_ / "scenario.yaml").string();
    std::ofstream(path) << "robot:\n  urdf: " << kRobots << robot << ".urdf\n  config: " << kRobots
                        << robot << ".yaml\n"
                        << body;
    return path;
  }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }

  std::filesystem::path dir_;
};

std::vector<io::Frame> framesOf(const std::string& bytes) {
  const int fd = ::memfd_create("frames", 0);
  if (::write(fd, bytes.data(), bytes.size()) != static_cast<ssize_t>(bytes.size())) return {};
  ::lseek(fd, 0, SEEK_SET);
  io::Reader reader(fd);
  std::vector<io::Frame> frames;
  io::Frame f;
  while (reader.next(f)) frames.push_back(f);
  ::close(fd);
  return frames;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_F(Simulate, HoldCompletesAndSameSeedGivesSameBytes) {
  const std::string s = scenario("duration: 0.3\nseed: 4\nsensor: {width: 40, height: 30}\n");
  const test::ProcessResult a = test::runProcess({kSimulate, "--scenario", s, "--hold"});
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(a.errLines().size(), 1u) << a.err;  // the one-line summary
  EXPECT_NE(a.err.find("simulate: completed: 0.300 s simulated"), std::string::npos) << a.err;
  const test::ProcessResult b = test::runProcess({kSimulate, "--scenario", s, "--hold"});
  EXPECT_EQ(a.out, b.out);
  const test::ProcessResult c =
      test::runProcess({kSimulate, "--scenario", s, "--hold", "--seed", "5"});
  EXPECT_EQ(a.out.size(), c.out.size());
  EXPECT_NE(a.out, c.out);  // the noise of the clouds differs
  // 0.3 s at 400 Hz: ticks 0..120; clouds at 20 Hz: 7.
  const std::vector<io::Frame> frames = framesOf(a.out);
  ASSERT_FALSE(frames.empty());
  EXPECT_EQ(frames.front().type(), fb::Payload::RobotModel);
  // Then the scenario Event a record is evaluated by (lib/report/scenario_info.hpp).
  ASSERT_GE(frames.size(), 2u);
  const fb::Event* info = frames[1].payload<fb::Event>();
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->code()->str(), "scenario");
  // The fall limits the scenario does not give are the robot's (lib/robot: 0.3 of its nominal
  // base height, 1 rad), written out so the record says what was used.
  const std::string text = info->text()->str();
  const std::string head = "name=scenario seed=4 duration=0.3 fall_min_height=";
  ASSERT_EQ(text.rfind(head, 0), 0u) << text;
  const robot::RobotDescription d = robot::readRobotDescription(
      std::string(kRobots) + "anymal_class.urdf", std::string(kRobots) + "anymal_class.yaml");
  const robot::RobotModel model = robot::loadRobotModel(d.urdf_text, d.config_text);
  EXPECT_EQ(std::stod(text.substr(head.size())), model.parameters().fall_min_height);
  EXPECT_NEAR(model.parameters().fall_min_height,
              robot::kFallHeightFraction * model.parameters().nominal_base_height, 1e-15);
  EXPECT_NE(text.find(" fall_max_tilt=1"), std::string::npos) << text;
  // Then the Terrain it simulates: the scenario's default terrain (8 m x 4 m around (2, 0) at
  // 2 cm, flat at 0) node by node.
  ASSERT_GE(frames.size(), 3u);
  const fb::Terrain* terrain = frames[2].payload<fb::Terrain>();
  ASSERT_NE(terrain, nullptr);
  EXPECT_EQ(frames[2].seq(), 0u);
  EXPECT_DOUBLE_EQ(terrain->resolution(), 0.02);
  EXPECT_EQ(terrain->nx(), 401u);
  EXPECT_EQ(terrain->ny(), 201u);
  EXPECT_NEAR(terrain->origin()->x(), -2.0, 1e-12);
  EXPECT_NEAR(terrain->origin()->y(), -2.0, 1e-12);
  ASSERT_EQ(terrain->heights()->size(), 401u * 201u);
  for (float h : *terrain->heights()) ASSERT_EQ(h, 0.0f);
  int states = 0, clouds = 0;
  for (const io::Frame& f : frames) {
    states += f.type() == fb::Payload::RobotState;
    clouds += f.type() == fb::Payload::PointCloud;
    EXPECT_EQ(f.source(), "simulate");
  }
  EXPECT_EQ(states, 121);
  EXPECT_EQ(clouds, 7);
  EXPECT_EQ(frames.back().type(), fb::Payload::RobotState);
  EXPECT_EQ(frames.back().seq(), 120u);
}

// The Terrain frame is the sampled heightfield node by node (a vertical edge: the node at the
// edge takes the upper side) and the friction regions clipped to the grid.
TEST_F(Simulate, TerrainFrameHoldsTheHeightfieldAndFrictionRegions) {
  const std::string s = scenario(
      "duration: 0.01\nsensor: {enabled: false}\n"
      "terrain:\n  center: [0.5, 0.0]\n  size: [2.0, 1.0]\n  resolution: 0.05\n"
      "  friction: 0.7\n  features: [{step: {x: 1.0, height: 0.14}}]\n"
      "  friction_regions: [{region: {x: [1.0, .inf], y: [-0.25, 0.25]}, friction: 0.3},\n"
      "                     {region: {x: [5, 6]}, friction: 0.1}]\n");
  const test::ProcessResult r = test::runProcess({kSimulate, "--scenario", s, "--hold"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<io::Frame> frames = framesOf(r.out);
  ASSERT_GE(frames.size(), 3u);
  const fb::Terrain* t = frames[2].payload<fb::Terrain>();
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(t->nx(), 41u);
  ASSERT_EQ(t->ny(), 21u);
  EXPECT_NEAR(t->origin()->x(), -0.5, 1e-12);
  EXPECT_NEAR(t->origin()->y(), -0.5, 1e-12);
  for (std::uint32_t iy = 0; iy < t->ny(); ++iy) {
    for (std::uint32_t ix = 0; ix < t->nx(); ++ix) {
      ASSERT_EQ(t->heights()->Get(ix + t->nx() * iy), ix >= 30 ? 0.14f : 0.0f) << ix << " " << iy;
    }
  }
  EXPECT_DOUBLE_EQ(t->friction(), 0.7);
  ASSERT_EQ(t->friction_regions()->size(), 1u);  // the second one misses the grid
  const fb::FrictionRegion* region = t->friction_regions()->Get(0);
  EXPECT_DOUBLE_EQ(region->friction(), 0.3);
  EXPECT_NEAR(region->min()->x(), 1.0, 1e-12);
  EXPECT_NEAR(region->max()->x(), 1.5, 1e-12);  // the unbounded side, clipped
  EXPECT_NEAR(region->min()->y(), -0.25, 1e-12);
  EXPECT_NEAR(region->max()->y(), 0.25, 1e-12);
}

TEST_F(Simulate, ControllerFollowsTheTickProtocol) {
  const std::string s = scenario(
      "duration: 0.1\nsensor: {width: 20, height: 15}\n"
      "commands: [{t: 0.05, v_x: 0.2, gait: trot}]\n");
  const std::string record = file("run.strd");
  const test::ProcessResult r =
      test::runProcess({kSimulate, "--scenario", s, "--controller", kStub, "--record", record});
  ASSERT_EQ(r.status, 0) << r.err;
  // stdout carries the record too; the record file is zstd-compressed (by default), the same
  // frames byte for byte once read.
  const std::string packed = readFile(record);
  ASSERT_GE(packed.size(), 4u);
  EXPECT_EQ(packed.substr(0, 4), std::string("\x28\xb5\x2f\xfd"));
  const std::vector<io::Frame> frames = framesOf(r.out);
  const std::vector<io::Frame> recorded = framesOf(packed);
  ASSERT_EQ(recorded.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_TRUE(std::equal(recorded[i].bytes().begin(), recorded[i].bytes().end(),
                           frames[i].bytes().begin(), frames[i].bytes().end()))
        << i;
  }
  ASSERT_GT(frames.size(), 2u);
  EXPECT_EQ(frames[0].type(), fb::Payload::RobotModel);
  // Per tick k: simulate's frames (seq k) end with RobotState k, then the controller's
  // JointCommand k; copies the stub passed through are not recorded twice.
  std::uint64_t tick = 0;
  int commands = 0, velocity = 0;
  bool state_seen = false;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    const io::Frame& f = frames[i];
    if (f.source() == "simulate") {
      if (state_seen) {
        ++tick;
        state_seen = false;
      }
      EXPECT_EQ(f.seq(), tick) << i;
      if (f.type() == fb::Payload::RobotState) state_seen = true;
      if (f.type() == fb::Payload::VelocityCommand) {
        ++velocity;
        EXPECT_EQ(f.seq(), 20u);  // t = 0.05 s at 400 Hz
      }
    } else {
      ASSERT_EQ(f.type(), fb::Payload::JointCommand) << i;
      EXPECT_TRUE(state_seen) << "JointCommand before the tick's RobotState at " << i;
      EXPECT_EQ(f.seq(), tick);
      ++commands;
    }
  }
  EXPECT_EQ(tick, 40u);
  EXPECT_EQ(commands, 41);  // the last tick's too, drained at the end
  EXPECT_EQ(velocity, 1);
}

TEST_F(Simulate, ControllerThatBreaksTheProtocolStopsTheRun) {
  const std::string s = scenario("duration: 0.2\nsensor: {enabled: false}\n");
  struct Case {
    std::string flags, message;
  };
  for (const Case& c : {Case{"--wrong-seq 5", "JointCommand with seq 6 while waiting for tick 5"},
                        Case{"--close-at 7", "output ended at tick 7"},
                        Case{"--stall-at 3", "no JointCommand for tick 3 within 1.0 s"},
                        Case{"--short", "JointCommand.torque has 11 values, the robot has 12"}}) {
    const test::ProcessResult r = test::runProcess(
        {kSimulate, "--scenario", s, "--timeout", "1", "--controller", kStub + " " + c.flags});
    EXPECT_EQ(r.status, 65) << c.flags << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.flags << ": " << r.err;
  }
}

// Killing one stage of a pipeline mid-run ends the loop with a message naming that stage, and
// the record ends on a whole frame: every tick before the kill is in it, complete.
TEST_F(Simulate, KilledStageIsNamedAndTheRecordEndsOnAWholeTick) {
  const std::string s = scenario("duration: 0.5\nsensor: {enabled: false}\n");
  const std::string record = file("run.strd");
  const test::ProcessResult r =
      test::runProcess({kSimulate, "--scenario", s, "--timeout", "5", "--record", record,
                        "--controller", "cat | " + kStub + " --kill-at 20 | cat"});
  EXPECT_EQ(r.status, 65) << r.err;
  EXPECT_EQ(r.errLines().size(), 1u) << r.err;
  EXPECT_NE(r.err.find("output ended at tick 20, before its JointCommand: stage 2 "
                       "(simulate_controller_stub) was killed by signal 9"),
            std::string::npos)
      << r.err;
  // The reader throws on a truncated frame; the record decodes whole.
  const std::vector<io::Frame> frames = framesOf(readFile(record));
  std::uint64_t last_state = 0, last_command = 0;
  for (const io::Frame& f : frames) {
    if (f.type() == fb::Payload::RobotState) last_state = f.seq();
    if (f.type() == fb::Payload::JointCommand) last_command = f.seq();
  }
  EXPECT_EQ(last_state, 20u);
  EXPECT_EQ(last_command, 19u);
}

// A stage that stops answering (SIGSTOP, as `kill -STOP` on com-plan) ends the run after
// --timeout with a message naming it, and simulate leaves no stopped process behind: it
// continues and terminates the pipeline. Bounded by the test's own timeout, not timed here.
TEST_F(Simulate, StoppedStageIsNamedAfterTheTimeout) {
  const std::string s = scenario("duration: 0.5\nsensor: {enabled: false}\n");
  const test::ProcessResult r =
      test::runProcess({kSimulate, "--scenario", s, "--timeout", "1", "--controller",
                        "cat | " + kStub + " --stop-at 20 | cat"});
  EXPECT_EQ(r.status, 65) << r.err;
  EXPECT_EQ(r.errLines().size(), 1u) << r.err;
  EXPECT_NE(r.err.find("no JointCommand for tick 20 within 1.0 s (--timeout): stage 2 "
                       "(simulate_controller_stub) is stopped"),
            std::string::npos)
      << r.err;
}

// The mkfifo form: simulate does not run the stages, so it cannot name the one that stopped;
// it says so, after --timeout.
TEST_F(Simulate, StoppedPipelineInTheFifoFormSaysItCannotKnowTheStage) {
  const std::string s = scenario("duration: 0.5\nsensor: {enabled: false}\n");
  const std::string a = file("to_stub"), b = file("to_sim"), err = file("err");
  // Redirections open in order: the stub's `> b` meets simulate's `< b`, then `< a` its `> a`.
  const std::string script = "mkfifo '" + a + "' '" + b + "' && { '" + kStub +
                             "' --stop-at 20 > '" + b + "' < '" + a + "' & stub=$!; '" + kSimulate +
                             "' --scenario '" + s + "' --timeout 1 < '" + b + "' > '" + a +
                             "' 2> '" + err + "'; rc=$?; kill -KILL $stub; exit $rc; }";
  const test::ProcessResult r = test::runProcess({"/bin/sh", "-c", script});
  EXPECT_EQ(r.status, 65) << readFile(err);
  EXPECT_NE(readFile(err).find("no JointCommand for tick 20 within 1.0 s (--timeout) (a stage "
                               "stopped answering; simulate cannot know which"),
            std::string::npos)
      << readFile(err);
}

TEST_F(Simulate, LimpRobotFallsExit1) {
  const std::string s = scenario("duration: 3\nsensor: {enabled: false}\n");
  const test::ProcessResult r =
      test::runProcess({kSimulate, "--scenario", s, "--controller", kStub + " --limp"});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("simulate: fell:"), std::string::npos) << r.err;
  const std::vector<io::Frame> frames = framesOf(r.out);
  bool fell = false;
  for (const io::Frame& f : frames)
    if (const auto* e = f.payload<fb::Event>()) fell |= e->code()->str() == "fell";
  EXPECT_TRUE(fell);
}

TEST_F(Simulate, MissedGoalExit1) {
  const std::string s = scenario("duration: 0.1\nsensor: {enabled: false}\ngoal: {x: [1, 2]}\n");
  const test::ProcessResult r = test::runProcess({kSimulate, "--scenario", s, "--hold"});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("goal missed"), std::string::npos) << r.err;
}

TEST_F(Simulate, BadScenariosNameTheKey) {
  struct Case {
    std::string body;
    int status;
    std::string message;
  };
  for (const Case& c : {Case{"durration: 1\n", 64, "durration: unknown key"},
                        Case{"rates: {physics: -1200}\n", 64, "rates.physics: must be > 0"},
                        Case{"rates: {control: fast}\n", 64, "rates.control: expected a number"},
                        Case{"terrain: {features: [{heightmap: {file: nope.png}}]}\n", 66,
                             "terrain.features[0].heightmap.file: cannot read"},
                        Case{"sensor: {link: nose}\n", 64, "sensor.link"}}) {
    const test::ProcessResult r =
        test::runProcess({kSimulate, "--scenario", scenario(c.body), "--hold"});
    EXPECT_EQ(r.status, c.status) << c.body << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.body << r.err;
    EXPECT_EQ(r.errLines().size(), 1u) << r.err;
  }
  test::ProcessResult r = test::runProcess({kSimulate, "--scenario", file("none.yaml"), "--hold"});
  EXPECT_EQ(r.status, 66);
  EXPECT_NE(r.err.find("--scenario: cannot read"), std::string::npos) << r.err;
  r = test::runProcess({kSimulate, "--robot", file("none.urdf"), "--hold"});
  EXPECT_EQ(r.status, 66);
  r = test::runProcess({kSimulate, "--hold", "--controller", "cat"});
  EXPECT_EQ(r.status, 64);
  r = test::runProcess({kSimulate, "--hold"});  // no robot at all
  EXPECT_EQ(r.status, 64);
  EXPECT_NE(r.err.find("robot.urdf"), std::string::npos) << r.err;
  r = test::runProcess({kSimulate, "--duration", "-1", "--hold"});
  EXPECT_EQ(r.status, 64);
}

TEST_F(Simulate, RobotFlagOverridesAndJsonOutput) {
  const std::string s = scenario("duration: 0.02\nsensor: {enabled: false}\n");
  const test::ProcessResult r =
      test::runProcess({kSimulate, "--scenario", s, "--robot", kRobots + "small_quad.urdf",
                        "--robot-config", kRobots + "small_quad.yaml", "--hold", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_FALSE(r.out.empty());
  EXPECT_EQ(r.out[0], '{');
  EXPECT_NE(r.out.find("\"payload_type\":\"RobotModel\""), std::string::npos);
  EXPECT_NE(r.out.find("FL_calf_joint"), std::string::npos);  // small_quad's joints
}

}  // namespace
}  // namespace stride
