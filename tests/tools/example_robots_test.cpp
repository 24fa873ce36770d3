// Every example robot (examples/robots/*.urdf) loads by its URDF alone, as a new user gives it:
// `frames make RobotModel --robot URDF` (no robot config) finds four legs in the canonical order
// with three joints each and the foot links the URDF names (custom_names, whose legs follow no
// naming convention, needs its config and is refused without it). Every scenario under
// examples/scenarios/robots/ parses and starts: `simulate --hold` for 10 ms, one cloud, no fall.
// The robot without a camera link (light_quad) is warned about its guessed sensor mount.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "../io/stream_buffers.hpp"
#include "run_process.hpp"
#include "stride/io/frame_builder.hpp"

namespace stride {
namespace {

using test::ProcessResult;
using test::runProcess;

const std::string kExamples = std::string(STRIDE_SOURCE_DIR) + "/examples/";

std::vector<std::filesystem::path> filesUnder(const std::string& dir, const std::string& ext) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ext) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ExampleRobots, EachLoadsFromItsUrdfAlone) {
  int count = 0;
  for (const auto& urdf : filesUnder(kExamples + "robots", ".urdf")) {
    const std::string name = urdf.stem().string();
    SCOPED_TRACE(name);
    const ProcessResult r =
        runProcess({FRAMES_BINARY, "make", "RobotModel", "--robot", urdf.string()});
    if (name == "custom_names") {  // port/starboard, bow/stern "paws": only its config names them
      EXPECT_EQ(r.status, 65) << r.err;
      continue;
    }
    ASSERT_EQ(r.status, 0) << r.err;
    const std::vector<io::Frame> got = test::decode(r.out);
    ASSERT_EQ(got.size(), 1u);
    const auto* m = got[0].payload<fb::RobotModel>();
    ASSERT_NE(m, nullptr);
    EXPECT_EQ(m->name()->str(), name);
    ASSERT_EQ(m->legs()->size(), 4u);
    const char* canonical[] = {"LF", "RF", "LH", "RH"};
    for (int l = 0; l < 4; ++l) EXPECT_EQ(m->legs()->Get(l)->str(), canonical[l]);
    ASSERT_EQ(m->feet()->size(), 4u);
    for (int l = 0; l < 4; ++l) {
      // The foot of leg LF is FL_foot or LF_FOOT: its name holds the leg's token.
      std::string foot = m->feet()->Get(l)->str();
      std::transform(foot.begin(), foot.end(), foot.begin(), ::toupper);
      const std::string leg = canonical[l];
      const std::string alt = std::string{leg[1] == 'F' ? 'F' : 'R', leg[0] == 'L' ? 'L' : 'R'};
      EXPECT_TRUE(foot.find(leg) != std::string::npos || foot.find(alt) != std::string::npos)
          << foot;
    }
    EXPECT_EQ(m->joints()->size(), 12u);
    ++count;
  }
  EXPECT_GE(count, 4);  // anymal_class, small_quad, light_quad, heavy_quad
}

TEST(ExampleRobots, EveryRobotScenarioStarts) {
  int count = 0;
  for (const auto& yaml : filesUnder(kExamples + "scenarios/robots", ".yaml")) {
    SCOPED_TRACE(yaml.string());
    const ProcessResult r =
        runProcess({SIMULATE_BINARY, "--scenario", yaml.string(), "--hold", "--duration", "0.01"});
    // 10 ms ends short of the scenario's goal (exit 1, "missed the goal"), not in a fall.
    EXPECT_TRUE(r.status == 0 || r.status == 1) << r.err;
    EXPECT_NE(r.err.find(": 0.010 s simulated"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("fell"), std::string::npos) << r.err;
    const bool guessed = r.err.find("warning: the robot has no link named *optical* or *camera*") !=
                         std::string::npos;
    EXPECT_EQ(guessed, yaml.filename().string().starts_with("light_quad-")) << r.err;
    ++count;
  }
  EXPECT_GE(count, 12);  // flat trot, step, stairs for each of the four robots
}

}  // namespace
}  // namespace stride
