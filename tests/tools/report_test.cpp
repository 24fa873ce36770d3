// Runs `frames report` on records simulate makes today (--hold: the robot stands) and on the
// example stream, and checks the JSON with jq against what a standing robot must give (no
// fall, no slip to speak of, hip-to-foot distances inside the robot config's limits, as many
// ticks as the duration says); then the plot script writes its PNGs and the sweep and
// ablation scripts gather one CSV row per run (--hold stands in for the controller).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "run_process.hpp"
#include "stride/io/frame_builder.hpp"

namespace {

namespace fs = std::filesystem;
using stride::test::ProcessResult;
using stride::test::runProcess;

const std::string kSource = STRIDE_SOURCE_DIR;

// bash -c SCRIPT with the tools under test first in PATH.
ProcessResult sh(const std::string& script) {
  const std::string path = "export PATH=" + fs::path(FRAMES_BINARY).parent_path().string() + ":" +
                           fs::path(SIMULATE_BINARY).parent_path().string() + ":$PATH\n";
  return runProcess({"/bin/bash", "-c", "set -euo pipefail\n" + path + script});
}

bool have(const std::string& program) {
  return sh("command -v " + program + " > /dev/null").status == 0;
}

class ReportTool : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("stride-report-test-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    // 0.5 s of standing on the flat-trot scenario (the goal is not reached: exit 1).
    const ProcessResult r =
        sh("simulate --scenario " + kSource + "/examples/scenarios/flat-trot.yaml --hold " +
           "--duration 0.5 --timing --record " + (dir_ / "hold.strd").string() +
           " > /dev/null || [ $? -eq 1 ]");
    ASSERT_EQ(r.status, 0) << r.err;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string record() { return (dir_ / "hold.strd").string(); }
  static fs::path dir_;
};
fs::path ReportTool::dir_;

TEST_F(ReportTool, JsonOfAStandingRobot) {
  if (!have("jq")) GTEST_SKIP() << "jq not installed";
  // jq: null < 0.05 holds, so the numbers are checked for being numbers first.
  const ProcessResult r = sh("frames --json report --settle 0 --scenario " + kSource +
                             "/examples/scenarios/flat-trot.yaml " + record() +
                             " | tee /dev/stderr | jq -e '"
                             ".scenario == \"flat-trot\" and .success == false and "
                             ".fell == false and .ticks == 201 and .sim_time == 0.5 and "
                             ".distance < 0.01 and .hip_foot_violations == 0 and "
                             ".hip_foot_min >= .d_min and .hip_foot_max <= .d_max and "
                             ".d_min == 0.3 and .d_max == 0.58 and "
                             "([.slip_max, .vel_rms, .yaw_rate_rms] | map(type) | unique) == "
                             "[\"number\"] and .slip_max < 0.05 and .vel_rms < 0.05 and "
                             ".cop_margin_min > 0 and "
                             "(.zmp_margin_min | type) == \"number\" and "
                             ".zmp_margin_min > 0.05 and .motion_plans == 0 and "
                             ".zmp_violations == 0 and .events.goal_missed == 1 and "
                             "(has(\"rtf\") | not)'");
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST_F(ReportTool, TimingGivesStagesAndRealTimeFactor) {
  if (!have("jq")) GTEST_SKIP() << "jq not installed";
  // Presence and sign only: tests never assert on wall-clock values.
  const ProcessResult r = sh("frames --json --timing report " + record() +
                             " | jq -e '(.rtf | type) == \"number\" and .rtf > 0 and "
                             "(.compute_rtf | type) == \"number\" and .compute_rtf > 0 and "
                             "(.stage_ms.simulate.median | type) == \"number\" and "
                             ".stage_ms.simulate.max >= .stage_ms.simulate.median'");
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST_F(ReportTool, TableAndSeries) {
  const ProcessResult table = sh("frames report " + record());
  ASSERT_EQ(table.status, 0) << table.err;
  EXPECT_NE(table.out.find("hip_foot_violations  0"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("fell                 no"), std::string::npos) << table.out;
  const ProcessResult series = sh("frames report --series " + record());
  ASSERT_EQ(series.status, 0) << series.err;
  std::istringstream lines(series.out);
  std::string header, line;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("stamp,seq,base_x,", 0), 0u) << header;
  EXPECT_NE(header.find("hip_foot_LF,hip_foot_RF,hip_foot_LH,hip_foot_RH"), std::string::npos);
  int rows = 0;
  while (std::getline(lines, line)) ++rows;
  EXPECT_EQ(rows, 201);
}

TEST_F(ReportTool, ExampleStream) {
  // The example stream's RobotModel holds a stub URDF: malformed input, exit 65, one line.
  const std::string stream = kSource + "/examples/streams/one-of-each.jsonl";
  const ProcessResult bad = sh("frames report " + stream);
  EXPECT_EQ(bad.status, 65);
  EXPECT_EQ(bad.errLines().size(), 1u) << bad.err;
  EXPECT_NE(bad.err.find("frames: RobotModel frame 0"), std::string::npos) << bad.err;
  // Without it the record is evaluated without kinematics.
  if (!have("jq")) GTEST_SKIP() << "jq not installed";
  const ProcessResult r = sh("frames --drop RobotModel cat " + stream +
                             " | frames --json report | jq -e '.ticks == 1 and "
                             ".hip_foot_min == null and .events.solver_failed == 1'");
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST_F(ReportTool, BadScenarioFile) {
  const ProcessResult r = sh("frames report --scenario /nonexistent.yaml " + record());
  EXPECT_EQ(r.status, 66) << r.err;
}

// Footholds frames for the plot of Fig. 6.3: the LIP foothold walks 0.1 m per step on flat
// ground, the optimized one lands on a 0.14 m step from x = 0.5 m.
void writeFootholds(const fs::path& file) {
  std::ofstream out(file, std::ios::binary);
  stride::io::FrameBuilder b;
  for (int k = 0; k < 10; ++k) {
    auto& f = b.fbb();
    std::vector<flatbuffers::Offset<stride::fb::LegFoothold>> legs;
    for (int leg = 0; leg < 4; ++leg) {
      const double x = 0.1 * k + (leg < 2 ? 0.3 : -0.3);
      const stride::fb::Vec3 lip(x, 0, 0), opt(x + 0.02, 0, x > 0.5 ? 0.14 : 0.0);
      legs.push_back(stride::fb::CreateLegFoothold(f, 0.1 * k, &lip, &lip, nullptr, &opt, &opt));
    }
    const auto v = f.CreateVector(legs);
    const stride::io::Frame frame =
        b.finish(stride::fb::CreateFootholds(f, nullptr, v, 0, true),
                 {0.05 * k, static_cast<std::uint64_t>(20 * k), "footholds"});
    out.write(reinterpret_cast<const char*>(frame.bytes().data()),
              static_cast<std::streamsize>(frame.bytes().size()));
  }
}

TEST_F(ReportTool, PlotRecordWritesEveryPicture) {
  if (!have("gnuplot")) GTEST_SKIP() << "gnuplot not installed";
  const fs::path out = dir_ / "plots";
  writeFootholds(dir_ / "footholds.strd");
  const fs::path rec = dir_ / "with-footholds.strd";
  // frames cat, not cat: the record is zstd-compressed, the footholds stream is plain.
  ASSERT_EQ(
      sh("frames cat " + record() + " " + (dir_ / "footholds.strd").string() + " > " + rec.string())
          .status,
      0);
  const ProcessResult r =
      sh(kSource + "/examples/plots/plot-record.sh " + rec.string() + " " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* png :
       {"com.png", "orientation.png", "hip-foot.png", "velocity.png", "footholds.png"}) {
    const fs::path p = out / png;
    ASSERT_TRUE(fs::exists(p)) << p;
    EXPECT_GT(fs::file_size(p), 1000u) << p;
    std::ifstream in(p, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG") << p;
  }
}

TEST_F(ReportTool, SweepGathersOneRowPerRun) {
  if (!have("jq") || !have("parallel")) GTEST_SKIP() << "jq or GNU parallel not installed";
  const fs::path out = dir_ / "sweep";
  const ProcessResult r = sh(kSource + "/examples/pipelines/sweep.sh --scenarios " + kSource +
                             "/examples/scenarios/flat-trot.yaml --seeds 2 --hold " +
                             "--duration 0.2 --jobs 2 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream csv(out / "sweep.csv");
  std::string header, row1, row2, extra;
  std::getline(csv, header);
  std::getline(csv, row1);
  std::getline(csv, row2);
  EXPECT_FALSE(std::getline(csv, extra));
  EXPECT_EQ(header.rfind("\"scenario_file\",\"seed\",\"params\",\"exit\",\"scenario\",\"success\","
                         "\"fell\"",
                         0),
            0u)
      << header;
  // Seeds 1 and 2, set "default", simulate's exit 1 (goal missed), scenario name, no fall.
  EXPECT_NE(row1.find(",1,\"default\",1,\"flat-trot\",false,false,0.2,"), std::string::npos)
      << row1;
  EXPECT_NE(row2.find(",2,\"default\",1,\"flat-trot\",false,false,0.2,"), std::string::npos)
      << row2;
}

TEST_F(ReportTool, AblationsAreTheFiveSets) {
  if (!have("jq") || !have("parallel")) GTEST_SKIP() << "jq or GNU parallel not installed";
  const std::string scen = kSource + "/examples/scenarios/flat-trot.yaml";
  const ProcessResult dry = sh(kSource + "/examples/pipelines/ablations.sh --scenarios " + scen +
                               " --seed-list '3 4' --dry-run --out " + (dir_ / "abl").string());
  ASSERT_EQ(dry.status, 0) << dry.err;
  std::istringstream lines(dry.out);
  std::string line, all;
  int n = 0;
  while (std::getline(lines, line)) ++n, all += line + "\n";
  EXPECT_EQ(n, 10);  // 5 sets x 2 seeds
  for (const char* flag : {"\tfull\t", "footholds --no-terrain", "com-plan --mode torso",
                           "com-plan --kinematic none", "wbc-step --friction-normal plane"})
    EXPECT_NE(all.find(flag), std::string::npos) << flag << "\n" << all;
  const ProcessResult run =
      sh(kSource + "/examples/pipelines/ablations.sh --scenarios " + scen +
         " --seed-list 3 --hold --duration 0.1 --out " + (dir_ / "abl").string() +
         " && cut -d, -f3 " + (dir_ / "abl" / "sweep.csv").string());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out,
            "\"params\"\n\"full\"\n\"no-terrain\"\n\"torso\"\n\"no-kinematic\"\n"
            "\"plane-normal\"\n");
}

TEST_F(ReportTool, TerrainSuiteGeneratesSeededScenariosAndTables) {
  if (!have("jq") || !have("parallel") || !have("gnuplot") || !fs::exists("/usr/bin/python3"))
    GTEST_SKIP() << "jq, GNU parallel, gnuplot or /usr/bin/python3 not installed";
  // The generator: the same cell and seed give the same file, two seeds two different ones
  // (placement, start pose, overlay), within the documented jitter.
  const std::string gen = "/usr/bin/python3 " + kSource + "/examples/terrains/make_suite.py";
  const fs::path a = dir_ / "gen-a", b = dir_ / "gen-b";
  ASSERT_EQ(sh(gen + " --cells gap:15cm --seed-list '1 2' --out " + a.string()).status, 0);
  ASSERT_EQ(sh(gen + " --cells gap:15cm --seed-list 1 --out " + b.string()).status, 0);
  auto read = [](const fs::path& p) {
    std::ifstream f(p);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  const std::string s1 = read(a / "scenarios" / "gap-15cm-j1.yaml");
  EXPECT_EQ(s1, read(b / "scenarios" / "gap-15cm-j1.yaml"));
  EXPECT_NE(s1, read(a / "scenarios" / "gap-15cm-j2.yaml"));
  const ProcessResult jitter =
      sh("for f in " + (a / "scenarios").string() +
         "/*.yaml; do "
         "awk '/position:/ { gsub(/[][,]/, \" \"); if ($2 < -0.05 || $2 > 0.05 || $3 < -0.05 || "
         "$3 > 0.05) bad = 1 } /yaw:/ { if ($2 < -0.0873 || $2 > 0.0873) bad = 1 } "
         "/gap:/ { gsub(/[{},]/, \" \"); if ($4 < 1.4 || $4 > 1.6) bad = 1 } "
         "/rough:/ { if ($4 != \"0.01,\") bad = 1 } END { exit bad }' $f; done");
  EXPECT_EQ(jitter.status, 0) << s1;
  // The suite end to end with --hold: one row per run, the tables, the map, exit 0.
  const fs::path out = dir_ / "suite";
  const ProcessResult r =
      sh(kSource + "/examples/pipelines/terrain-suite.sh --cells 'gap:15cm push:5Ns' " +
         "--seed-list 2 --hold --duration 0.05 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream csv(out / "suite.csv");
  std::string line;
  int rows = 0;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("\"family\",\"difficulty\",\"seed\",\"params\"", 0), 0u) << line;
  while (std::getline(csv, line)) {
    ++rows;
    // --hold misses the goal: no success, not clean.
    EXPECT_NE(line.find(",false,false,false,"), std::string::npos) << line;
  }
  EXPECT_EQ(rows, 2);
  const std::string table = read(out / "success.md");
  EXPECT_NE(table.find("| gap | 15cm: **0/1** (0 ok) |"), std::string::npos) << table;
  EXPECT_NE(table.find("| push | 5Ns: **0/1** (0 ok) |"), std::string::npos) << table;
  EXPECT_GT(fs::file_size(out / "heatmap.png"), 1000u);
}

}  // namespace
