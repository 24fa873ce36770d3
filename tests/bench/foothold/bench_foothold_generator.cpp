// One foothold optimization for four legs (thesis Table 6.1: LIP-only vs terrain-aware):
// FootholdGenerator::compute on a 4 m x 2 m map at 2 cm with an unsafe strip the front feet
// are about to cross (edge search, Eq. 3.6 step-over, safety half-planes, QP), and the same
// tick as the perception-less baseline. Target: <= 50 us median for the terrain-aware one.
// Also one swing trajectory over a 15 cm step (clearance sampling), and one whole tick of the
// footholds tool's FootholdPlanner (schedule, footholds, support polygons, swings) trotting.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "stride/foothold/foothold_generator.hpp"
#include "stride/foothold/foothold_planner.hpp"
#include "stride/foothold/swing_trajectory.hpp"
#include "stride/gait/gait_pattern.hpp"

namespace stride::foothold {
namespace {

struct Fixture {
  GridGeometry geometry;
  std::vector<float> elevation, score, nx, ny, nz;
  TerrainMap map;
  FootholdInput input;

  Fixture() {
    geometry.resolution = 0.02;
    geometry.nx = 200;
    geometry.ny = 100;
    geometry.origin = Position(-1.0, -1.0);
    const std::size_t cells = static_cast<std::size_t>(geometry.nx) * geometry.ny;
    elevation.assign(cells, 0.0f);
    score.assign(cells, 1.0f);
    nx.assign(cells, 0.0f);
    ny.assign(cells, 0.0f);
    nz.assign(cells, 1.0f);
    for (int iy = 0; iy < geometry.ny; ++iy) {
      for (int ix = 0; ix < geometry.nx; ++ix) {
        const Position c = geometry.centerOf(Index(ix, iy));
        const std::size_t i = ix + static_cast<std::size_t>(geometry.nx) * iy;
        if (c.x() >= 0.60 && c.x() < 0.70) score[i] = 0.0f;  // unsafe strip
        if (c.x() >= 0.70) elevation[i] = 0.15f;             // a step behind it
      }
    }
    map.geometry = geometry;
    map.elevation = elevation.data();
    map.score_binary = score.data();
    map.normal_x = nx.data();
    map.normal_y = ny.data();
    map.normal_z = nz.data();

    input.resize(4);
    input.p_w_base << 0.28, 0.02, 0.5;
    input.w_q_b = Quaternion(Eigen::AngleAxisd(0.05, Vector3::UnitZ()));
    input.v_w_base << 0.45, 0.02, 0.0;
    input.command << 0.5, 0.0, 0.1;
    const double hx[4] = {0.3, 0.3, -0.3, -0.3}, hy[4] = {0.2, -0.2, 0.2, -0.2};
    for (int i = 0; i < 4; ++i) {
      input.p_w_hip.col(i) = input.p_w_base + input.w_q_b * Vector3(hx[i], hy[i], 0.0);
      input.p_w_foot.col(i) << input.p_w_hip(0, i) - 0.04, input.p_w_hip(1, i), 0.0;
      input.contact(i) = true;
    }
    input.stance_duration.setConstant(0.4);
    input.touchdown_time.setConstant(1.0);
  }
};

void runFootholds(benchmark::State& state, bool terrain) {
  Fixture fixture;
  FootholdParams params;
  params.use_terrain = terrain;
  FootholdGenerator generator(4, params);
  generator.compute(fixture.input, &fixture.map);  // warm up: previous solution exists
  int step_overs = 0;
  for (auto _ : state) {
    const FootholdResult& result = generator.compute(fixture.input, &fixture.map);
    benchmark::DoNotOptimize(result.legs[0].optimized.data());
    step_overs = result.legs[0].step_over + result.legs[1].step_over;
  }
  state.counters["step_overs"] = step_overs;
  state.counters["qp_iterations"] = generator.result().solve.iterations;
}

void BM_FootholdTerrainAware(benchmark::State& state) {
  runFootholds(state, true);
}
void BM_FootholdLipOnly(benchmark::State& state) {
  runFootholds(state, false);
}
BENCHMARK(BM_FootholdTerrainAware);
BENCHMARK(BM_FootholdLipOnly);

void BM_SwingOverStep(benchmark::State& state) {
  Fixture fixture;
  SwingPlanner planner;
  SwingTrajectory swing;
  const LayerView elevation(fixture.geometry, fixture.elevation.data());
  for (auto _ : state) {
    planner.plan(0, 0.0, Vector3(0.55, 0.2, 0.0), Vector3::UnitZ(), 0.4, Vector3(0.8, 0.2, 0.15),
                 Vector3::UnitZ(), &elevation, swing);
    benchmark::DoNotOptimize(swing.apex_height);
  }
}
BENCHMARK(BM_SwingOverStep);

// FootholdPlanner::tick with the trot, each iteration 2.5 ms (400 Hz) after the last, so the
// schedule, swings and support polygons change as in a run; the robot itself stays where the
// fixture puts it (feet 4 cm behind the hips, before the unsafe strip).
void runPlanner(benchmark::State& state, bool terrain) {
  Fixture fixture;
  const gait::GaitPattern trot = gait::parseGaitPattern(
      "name: trot\ncycle_time: 0.8\nlegs:\n"
      "  - {liftoff: 0.0, touchdown: 0.5}\n  - {liftoff: 0.5, touchdown: 1.0}\n"
      "  - {liftoff: 0.5, touchdown: 1.0}\n  - {liftoff: 0.0, touchdown: 0.5}\n");
  PlannerConfig config;
  config.initial_gait = "trot";
  config.footholds.use_terrain = terrain;
  FootholdPlanner planner({trot}, config, 0.0);
  PlannerInput in;
  in.resize(4);
  in.p_w_base = fixture.input.p_w_base;
  in.w_q_b = fixture.input.w_q_b;
  in.v_w_base = fixture.input.v_w_base;
  in.command = fixture.input.command;
  in.p_w_hip = fixture.input.p_w_hip;
  in.p_w_foot = fixture.input.p_w_foot;
  long k = 0;
  int swings = 0;
  for (auto _ : state) {
    in.time = static_cast<double>(k++) * 0.0025;  // time must not decrease: keep counting
    planner.tick(in, &fixture.map);
    benchmark::DoNotOptimize(planner.footholds().legs[0].optimized.data());
    swings += planner.swingCount();
  }
  state.counters["swings_per_tick"] =
      benchmark::Counter(static_cast<double>(swings), benchmark::Counter::kAvgIterations);
}
void BM_FootholdPlannerTickTerrainAware(benchmark::State& state) {
  runPlanner(state, true);
}
void BM_FootholdPlannerTickLipOnly(benchmark::State& state) {
  runPlanner(state, false);
}
BENCHMARK(BM_FootholdPlannerTickTerrainAware);
BENCHMARK(BM_FootholdPlannerTickLipOnly);

}  // namespace
}  // namespace stride::foothold
