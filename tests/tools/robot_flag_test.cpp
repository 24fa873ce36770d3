// Every tool that takes `--robot` treats a bad robot file the same way (issue 3): each malformed
// fixture of tests/robot/fixtures exits 65 with one stderr line naming the culprit, a missing
// file exits 66, and a good robot is accepted. The reference is lib/robot's own error for each
// fixture (tests/robot/urdf_loader_test.cpp), seen through the tool's exit status.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "run_process.hpp"

namespace {

using stride::test::ProcessResult;
using stride::test::runProcess;

struct ToolCase {
  std::string name;
  std::vector<std::string> argv;  // the command before --robot
};

// The tools built in this tree (the list comes from CMake: a subset build lacks some).
std::vector<ToolCase> toolCases() {
  const std::string examples = std::string(STRIDE_SOURCE_DIR) + "/examples/";
  std::vector<ToolCase> cases = {{"frames", {FRAMES_BINARY, "make", "RobotModel"}}};
#ifdef SIMULATE_BINARY
  cases.push_back({"simulate",
                   {SIMULATE_BINARY, "--scenario", examples + "scenarios/flat-trot.yaml", "--hold",
                    "--duration", "0.01"}});
#endif
#ifdef MAP_FUSE_BINARY
  cases.push_back({"map-fuse", {MAP_FUSE_BINARY}});
#endif
#ifdef FOOTHOLDS_BINARY
  cases.push_back({"footholds", {FOOTHOLDS_BINARY}});
#endif
#ifdef COM_PLAN_BINARY
  cases.push_back({"com-plan", {COM_PLAN_BINARY}});
#endif
#ifdef WBC_STEP_BINARY
  cases.push_back({"wbc-step", {WBC_STEP_BINARY}});
#endif
  return cases;
}

struct Fixture {
  const char* file;
  const char* culprit;  // what the one line must name
};

// tests/robot/fixtures, with the element lib/robot names for each (urdf_loader_test.cpp).
const Fixture kMalformed[] = {
    {"missing_inertia.urdf", "LF_HIP"},  {"zero_mass.urdf", "LF_HIP"},
    {"loop.urdf", "LF_SHANK"},           {"cycle.urdf", "'a'"},
    {"leg_without_foot.urdf", "RF_KFE"}, {"not_positive_definite.urdf", "inertia"},
};

ProcessResult runWithRobot(const ToolCase& tool, const std::string& urdf) {
  std::vector<std::string> argv = tool.argv;
  argv.push_back("--robot");
  argv.push_back(urdf);
  return runProcess(argv);
}

TEST(RobotFlag, MalformedUrdfExits65WithOneLineNamingTheCulprit) {
  const std::string fixtures = std::string(STRIDE_SOURCE_DIR) + "/tests/robot/fixtures/";
  for (const ToolCase& tool : toolCases()) {
    for (const Fixture& f : kMalformed) {
      SCOPED_TRACE(tool.name + " --robot " + f.file);
      const ProcessResult r = runWithRobot(tool, fixtures + f.file);
      EXPECT_EQ(r.status, 65) << r.err;
      ASSERT_EQ(r.errLines().size(), 1u) << r.err;
      EXPECT_EQ(r.err.rfind(tool.name + ": ", 0), 0u) << r.err;
      EXPECT_NE(r.err.find(f.culprit), std::string::npos) << r.err;
      EXPECT_TRUE(r.out.empty() || tool.name == "simulate") << r.out.size();
    }
  }
}

TEST(RobotFlag, MissingFileExits66AndAGoodRobotIsAccepted) {
  const std::string robots = std::string(STRIDE_SOURCE_DIR) + "/examples/robots/";
  for (const ToolCase& tool : toolCases()) {
    SCOPED_TRACE(tool.name);
    ProcessResult r = runWithRobot(tool, robots + "no_such_robot.urdf");
    EXPECT_EQ(r.status, 66) << r.err;
    EXPECT_EQ(r.errLines().size(), 1u) << r.err;
    EXPECT_NE(r.err.find("no_such_robot.urdf"), std::string::npos) << r.err;

    std::vector<std::string> argv = tool.argv;
    argv.insert(argv.end(), {"--robot", robots + "small_quad.urdf", "--robot-config",
                             robots + "small_quad.yaml"});
    r = runProcess(argv);
    if (tool.name == "simulate") {
      // It ran the robot: 1 only says a 10 ms run does not reach the scenario's goal.
      EXPECT_TRUE(r.status == 0 || r.status == 1) << r.err;
      EXPECT_FALSE(r.out.empty());
    } else {
      EXPECT_EQ(r.status, 0) << r.err;
    }
  }
}

}  // namespace
