// The simulation alone with the built-in hold: the anymal_class example robot standing on a
// 200 x 200 heightfield (0.02 m, 5 mm rough bumps) at 1 kHz physics (500 Hz control). One
// iteration is one control tick (two Bullet steps); the counter sim_s_per_s is the real-time
// factor on one core (simulated seconds per CPU second). Beside it the same with the default
// 160 x 120 depth camera at 20 Hz. Then the cost of one cloud (one iteration) from the settled
// robot, by where the camera sits: on its own link in front of the base (anymal_class'
// depth_camera_optical), inside the base's collision box (sensor.link: base), and on the guessed
// mount of a robot without a camera link (light_quad: on the front face of its body's box); the
// counter body_rays is the rays of one cloud tested against the bodies' shapes.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "stride/sim/scenario.hpp"
#include "stride/sim/simulation.hpp"

namespace stride::sim {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Scenario benchScenario(bool sensor) {
  const std::string yaml =
      "robot: {urdf: ../robots/anymal_class.urdf, config: ../robots/anymal_class.yaml}\n"
      "terrain:\n  center: [0, 0]\n  size: [3.98, 3.98]\n  resolution: 0.02\n"
      "  features: [{rough: {amplitude: 0.005, wavelength: 0.3, seed: 1}}]\n"
      "rates: {physics: 1000, control: 500}\nduration: 1000000\n";
  Scenario s = parseScenario(yaml, "bench", std::string(STRIDE_SOURCE_DIR) + "/examples/scenarios",
                             readFile);
  s.sensor.enabled = sensor;
  return s;
}

void runHold(benchmark::State& state, bool sensor) {
  Simulation sim(benchScenario(sensor));
  std::vector<float> points;
  Isometry3 w_T_s;
  for (int i = 0; i < 500; ++i) {  // settle on the feet before timing
    sim.setHold();
    sim.advance();
  }
  for (auto _ : state) {
    if (sim.sensorDue()) sim.capture(points, w_T_s);
    sim.setHold();
    sim.advance();
    benchmark::DoNotOptimize(sim.state().base_position.data());
  }
  state.counters["sim_s_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) / 500.0, benchmark::Counter::kIsRate);
  state.counters["nodes"] = 200.0 * 200.0;
}

void BM_SimulationHold(benchmark::State& state) {
  runHold(state, false);
}
BENCHMARK(BM_SimulationHold)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

void BM_SimulationHoldWithCamera(benchmark::State& state) {
  runHold(state, true);
}
BENCHMARK(BM_SimulationHoldWithCamera)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

void runCloud(benchmark::State& state, const std::string& robot, const std::string& sensor) {
  const std::string yaml = "robot: {urdf: ../robots/" + robot + ".urdf}\n" + sensor +
                           "terrain:\n  center: [1, 0]\n  size: [5.98, 3.98]\n  resolution: 0.02\n"
                           "  features: [{rough: {amplitude: 0.005, wavelength: 0.3, seed: 1}}]\n"
                           "duration: 1000000\n";
  Simulation sim(parseScenario(yaml, "bench",
                               std::string(STRIDE_SOURCE_DIR) + "/examples/scenarios", readFile));
  std::vector<float> points;
  Isometry3 w_T_s;
  for (int i = 0; i < 400; ++i) {  // settle on the feet
    sim.setHold();
    sim.advance();
  }
  std::uint64_t body_rays = 0;
  for (auto _ : state) {
    const std::uint64_t before = sim.bodyRays();
    sim.capture(points, w_T_s);
    body_rays = sim.bodyRays() - before;
    benchmark::DoNotOptimize(points.data());
  }
  state.counters["body_rays"] = static_cast<double>(body_rays);
  state.counters["points"] = static_cast<double>(points.size() / 3);
}

void BM_CloudCameraOnItsLink(benchmark::State& state) {
  runCloud(state, "anymal_class", "");
}
BENCHMARK(BM_CloudCameraOnItsLink)->Unit(benchmark::kMillisecond);

void BM_CloudCameraInsideTheBase(benchmark::State& state) {
  // 0.2 m ahead of the base origin, inside its 0.55 x 0.24 x 0.2 m box, 30 degrees down.
  runCloud(state, "anymal_class",
           "sensor:\n  link: base\n  offset: {position: [0.2, 0.0, 0.05], "
           "orientation: [0.3535534, -0.6123724, 0.6123724, -0.3535534]}\n");
}
BENCHMARK(BM_CloudCameraInsideTheBase)->Unit(benchmark::kMillisecond);

void BM_CloudGuessedMount(benchmark::State& state) {
  // Its 84 g shanks need a softer hold than the default (tests/sim/simulation_test.cpp).
  runCloud(state, "light_quad", "hold: {kp: 300, kd: 1}\n");
}
BENCHMARK(BM_CloudGuessedMount)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace stride::sim
