// Checks the scenario parser: every example scenario parses into the terrain its comments
// describe; the example heightmap loads with the scale and origin of its generator (the
// generator's formula re-evaluated at pixel centres); and every kind of bad scenario (unknown
// key, wrong type, negative rate, rates that don't divide, missing file) fails naming the key,
// with exit status 64, or 66 for a file.
#include "stride/sim/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace stride::sim {
namespace {

const std::string kScenarios = std::string(STRIDE_SOURCE_DIR) + "/examples/scenarios";

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("no such file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Scenario parseExample(const std::string& name) {
  const std::string path = kScenarios + "/" + name;
  return parseScenario(readFile(path), name, kScenarios, readFile);
}

// The error a scenario text gives, parsed from the examples folder.
ScenarioError errorOf(const std::string& yaml) {
  try {
    parseScenario(yaml, "test.yaml", kScenarios, readFile);
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << yaml;
  return ScenarioError("", "");
}

TEST(Scenario, EveryExampleParses) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kScenarios)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().filename().string());
    const Scenario s = parseExample(entry.path().filename().string());
    EXPECT_FALSE(s.robot.urdf_text.empty());
    EXPECT_FALSE(s.robot.config_text.empty());
    EXPECT_EQ(s.physicsStepsPerTick(), 3);
    EXPECT_GT(s.duration, 0.0);
    EXPECT_FALSE(s.commands.empty());
    ++count;
  }
  EXPECT_GE(count, 7);
}

TEST(Scenario, Step14cmIsUpAndBackDown) {
  const Scenario s = parseExample("step-14cm.yaml");
  const Terrain& t = s.terrain.terrain;
  EXPECT_NEAR(t.height(Position(0.5, 0.0)), 0.0, 1e-12);
  EXPECT_NEAR(t.height(Position(1.5, 0.3)), 0.14, 1e-12);
  EXPECT_NEAR(t.height(Position(2.5, 0.0)), 0.0, 1e-12);  // back down after 1.2 m
  EXPECT_EQ(s.robot.auto_height, true);
  EXPECT_EQ(s.control_rate, 400.0);
  EXPECT_EQ(s.physics_rate, 1200.0);
  ASSERT_EQ(s.commands.size(), 3u);
  EXPECT_EQ(s.commands[1].gait, "trot");
  EXPECT_EQ(s.commands[1].v_x, 0.25);
  EXPECT_TRUE(s.goal.enabled);
  EXPECT_EQ(s.goal.region.x_min, 3.0);
  EXPECT_TRUE(std::isinf(s.goal.region.x_max));
}

TEST(Scenario, LateralStepAndRoughAndPushes) {
  const Scenario lateral = parseExample("lateral-walk-step.yaml");
  // Forward over a 10 cm platform from x = 1.0 to 2.2 m.
  EXPECT_NEAR(lateral.terrain.terrain.height(Position(0.9, 0.3)), 0.0, 1e-12);
  EXPECT_NEAR(lateral.terrain.terrain.height(Position(1.1, -0.3)), 0.10, 1e-12);
  EXPECT_NEAR(lateral.terrain.terrain.height(Position(2.3, 0.0)), 0.0, 1e-12);
  ASSERT_EQ(lateral.commands.size(), 3u);
  EXPECT_EQ(lateral.commands[1].gait, "dynamic_lateral_walk");
  EXPECT_GT(lateral.commands[1].v_x,
            0.0);  // the gait's footfall sequence is lateral, not its travel
  EXPECT_EQ(lateral.commands[1].v_y, 0.0);
  const Scenario rough = parseExample("rough.yaml");
  EXPECT_NEAR(rough.terrain.terrain.height(Position(0.5, 0.1)), 0.0, 1e-12);  // flat start
  EXPECT_EQ(rough.terrain.terrain.friction(Position(2.7, 0.0)), 0.4);
  EXPECT_EQ(rough.terrain.terrain.friction(Position(2.0, 0.0)), 0.8);
  ASSERT_EQ(rough.pushes.size(), 1u);
  EXPECT_NEAR((rough.pushes[0].impulse - Vector3(0, 15, 0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(rough.seed, 7u);
}

// examples/terrains/make_heightmap.py's height(x, y).
double generatorHeight(double x, double y) {
  double h = 0.0;
  if (x >= 1.0) h += 0.08 * std::exp(-((x - 1.8) * (x - 1.8) + (y - 0.4) * (y - 0.4)) / 0.15);
  if (x >= 2.6 && x < 3.4 && std::abs(y) < 1.0) h += 0.12;
  if (x >= 3.6)
    h += 0.01 * (1.0 + std::sin(2 * M_PI * (x - 3.6) / 0.4) * std::cos(2 * M_PI * y / 0.6));
  return h;
}

TEST(Scenario, HeightmapExampleHasTheGeneratorsScaleAndOrigin) {
  const Scenario s = parseExample("heightmap.yaml");
  const auto& shape = std::get<Heightmap>(s.terrain.terrain.features().at(0).shape);
  ASSERT_EQ(shape.image.rows, 200);
  ASSERT_EQ(shape.image.cols, 150);
  EXPECT_EQ(shape.image.bit_depth, 16);
  const double quantum = 0.3 / 65535.0;
  int checked = 0;
  for (int r = 0; r < 200; r += 7) {
    for (int c = 0; c < 150; c += 5) {
      // Pixel centres: x = 2.5 + (rows/2 - r - 1/2) 0.02, y = (cols/2 - c - 1/2) 0.02.
      const double x = 2.5 + (100.0 - r - 0.5) * 0.02, y = (75.0 - c - 0.5) * 0.02;
      EXPECT_NEAR(s.terrain.terrain.height(Position(x, y)), generatorHeight(x, y),
                  0.5 * quantum + 1e-12)
          << r << "," << c;
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
  // The platform is where the generator put it: its middle 12 cm up, the start flat.
  EXPECT_NEAR(s.terrain.terrain.height(Position(3.0, 0.0)), 0.12, 1e-4);
  EXPECT_NEAR(s.terrain.terrain.height(Position(0.2, 0.0)), 0.0, 1e-9);
}

TEST(Scenario, EmptyScenarioTakesDefaults) {
  const Scenario s = parseScenario("", "empty.yaml", "", readFile);
  EXPECT_EQ(s.physics_rate, 1200.0);
  EXPECT_EQ(s.control_rate, 400.0);
  EXPECT_TRUE(s.sensor.enabled);
  EXPECT_FALSE(s.goal.enabled);
  EXPECT_TRUE(s.robot.urdf_text.empty());
}

TEST(Scenario, AComplexKeyIsAScenarioErrorNotABadConversion) {
  // The fuzzer's find (tests/fuzz/corpus/scenario/crash-complex-key.yaml): `?   - step: ...`
  // makes a sequence a key of the top level; yaml-cpp's bad conversion escaped the parser and
  // simulate exited 70.
  const ScenarioError e = errorOf("terrain:\n  friction: 0.8\n?   - step: {x: 1, height: 0.1}\n");
  EXPECT_EQ(e.exitCode(), 64);
  EXPECT_NE(std::string(e.what()).find("a key must be a plain name"), std::string::npos)
      << e.what();
  const ScenarioError nested = errorOf("rates:\n  ? [physics]\n  : 1200\n");
  EXPECT_EQ(nested.key(), "rates");
  EXPECT_EQ(nested.exitCode(), 64);
}

TEST(Scenario, AComplexKeyInsideAFeatureOrTheJointsIsAScenarioError) {
  // The second fuzzer find (CI, fuzz.scenario): the same bad conversion, from the loops that
  // read a feature's kind and the initial joint angles, which took keys without the check.
  const ScenarioError feature =
      errorOf("terrain:\n  features:\n    - ? [step]\n      : {x: 1, height: 0.1}\n");
  EXPECT_EQ(feature.key(), "terrain.features[0]");
  EXPECT_EQ(feature.exitCode(), 64);
  const ScenarioError joint = errorOf("robot:\n  joints:\n    ? [LF_HFE]\n    : 0.5\n");
  EXPECT_EQ(joint.key(), "robot.joints");
  EXPECT_EQ(joint.exitCode(), 64);
}

TEST(Scenario, UnknownKeysAreNamed) {
  EXPECT_EQ(errorOf("durration: 3\n").key(), "durration");
  EXPECT_EQ(errorOf("rates: {physics: 1200, contorl: 400}\n").key(), "rates.contorl");
  const ScenarioError e =
      errorOf("terrain:\n  features:\n    - flat: {}\n    - step: {x: 1, heigth: 0.1}\n");
  EXPECT_EQ(e.key(), "terrain.features[1].step.heigth");
  EXPECT_EQ(e.exitCode(), 64);
  EXPECT_EQ(errorOf("terrain: {features: [{cliff: {}}]}\n").key(), "terrain.features[0].cliff");
  EXPECT_EQ(errorOf("sensor: {noise: {a: 0.1, z: 2}}\n").key(), "sensor.noise.z");
}

TEST(Scenario, WrongTypesAreNamed) {
  ScenarioError e = errorOf("rates: {control: fast}\n");
  EXPECT_EQ(e.key(), "rates.control");
  EXPECT_NE(std::string(e.what()).find("expected a number"), std::string::npos);
  EXPECT_EQ(errorOf("seed: 1.5\n").key(), "seed");
  EXPECT_EQ(errorOf("sensor: {width: [1, 2]}\n").key(), "sensor.width");
  EXPECT_EQ(errorOf("robot: {position: [1, 2, 3, 4]}\n").key(), "robot.position");
  EXPECT_EQ(errorOf("goal: {x: [3, 1]}\n").key(), "goal.x");
  EXPECT_EQ(errorOf("sensor: {enabled: maybe}\n").key(), "sensor.enabled");
  EXPECT_EQ(errorOf("terrain: [1, 2]\n").key(), "terrain");
}

TEST(Scenario, BadNumbersAreNamed) {
  ScenarioError e = errorOf("rates: {physics: -1000}\n");
  EXPECT_EQ(e.key(), "rates.physics");
  EXPECT_EQ(e.exitCode(), 64);
  EXPECT_EQ(errorOf("rates: {physics: 1000, control: 400}\n").key(), "rates.physics");
  EXPECT_EQ(errorOf("sensor: {rate: 0}\n").key(), "sensor.rate");
  EXPECT_EQ(errorOf("duration: -2\n").key(), "duration");
  EXPECT_EQ(errorOf("pushes: [{t: 1, impulse: 5, direction: [0, 0, 0]}]\n").key(),
            "pushes[0].direction");
  EXPECT_EQ(errorOf("terrain: {features: [{stepping_stones: {}}]}\n").key(),
            "terrain.features[0].stepping_stones");
  EXPECT_EQ(errorOf("commands: [{t: 2}, {t: 1}]\n").key(), "commands[1].t");
}

TEST(Scenario, MissingFilesExit66NamingTheKey) {
  ScenarioError e = errorOf("robot: {urdf: no/such.urdf}\n");
  EXPECT_EQ(e.key(), "robot.urdf");
  EXPECT_EQ(e.exitCode(), 66);
  EXPECT_NE(std::string(e.what()).find("no/such.urdf"), std::string::npos);
  e = errorOf("terrain: {features: [{heightmap: {file: missing.png}}]}\n");
  EXPECT_EQ(e.key(), "terrain.features[0].heightmap.file");
  EXPECT_EQ(e.exitCode(), 66);
  // A file that is there but is not an image is bad content, not a missing file.
  e = errorOf("terrain: {features: [{heightmap: {file: flat-trot.yaml}}]}\n");
  EXPECT_EQ(e.key(), "terrain.features[0].heightmap.file");
  EXPECT_EQ(e.exitCode(), 64);
}

TEST(Scenario, NotYaml) {
  const ScenarioError e = errorOf("robot: [unclosed\n");
  EXPECT_EQ(e.exitCode(), 64);
  EXPECT_NE(std::string(e.what()).find("YAML"), std::string::npos);
}

}  // namespace
}  // namespace stride::sim
