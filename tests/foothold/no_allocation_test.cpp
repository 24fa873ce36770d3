// Per-tick paths allocate nothing after start-up: the whole footholds stage (schedule with a
// gait switch, footholds with terrain, support polygons, swing trajectories) runs 600 ticks
// with every heap allocation of the process counted (tests/support/allocation_counter.hpp), so
// allocations inside libstride and lib/qp count too.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "foothold_test_util.hpp"
#include "stride/foothold/foothold_planner.hpp"

namespace stride::foothold {
namespace {

TEST(NoAllocation, FootholdsStagePerTick) {
  if (!stride::test::allocationCountingAvailable()) {
    GTEST_SKIP() << "a sanitizer interposes malloc";
  }
  std::vector<gait::GaitPattern> gaits;
  for (const char* name : {"stand", "trot", "flying_trot", "static_walk"}) {
    std::ifstream file(std::string(STRIDE_SOURCE_DIR) + "/examples/gaits/" + name + ".yaml");
    std::stringstream text;
    text << file.rdbuf();
    gaits.push_back(gait::parseGaitPattern(text.str()));
  }
  test::TestMap map(0.02, 200, 100, -1.0, -1.0);
  map.unsafeStripX(0.60, 0.70);
  map.stepX(1.0, 0.1);
  const TerrainMap view = map.view();
  PlannerConfig config;
  config.initial_gait = "trot";
  FootholdPlanner planner(gaits, config, 0.0);
  PlannerInput in;
  in.resize(4);
  in.foot_contact = Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(4, true);
  const Matrix3X hips = test::hipOffsets();
  Matrix3X feet(3, 4);
  for (int i = 0; i < 4; ++i) feet.col(i) << hips(0, i), hips(1, i), 0.0;
  auto fill = [&](double t) {
    in.time = t;
    in.p_w_base << 0.4 * t, 0.0, 0.5;
    in.v_w_base << 0.4, 0.0, 0.0;
    in.command << 0.4, 0.0, 0.2;
    for (int i = 0; i < 4; ++i) in.p_w_hip.col(i) = in.p_w_base + hips.col(i);
    in.p_w_foot = feet;
  };
  fill(0.0);
  planner.tick(in, &view);                  // start-up tick
  planner.requestGait("flying_trot", 0.0);  // switches inside the counted ticks

  stride::test::CountAllocations count;
  for (int k = 1; k <= 600; ++k) {
    const double t = 0.005 * k;
    fill(t);
    planner.tick(in, k % 50 == 0 ? nullptr : &view);
    for (int s = 0; s < planner.swingCount(); ++s) {
      feet.col(planner.swing(s).leg) = planner.swing(s).position(t + 0.005);
    }
  }
  EXPECT_EQ(count.stop(), 0);
  EXPECT_EQ(planner.schedule().gait, "flying_trot");
  EXPECT_GT(planner.swingCount() + planner.support().count(), 0);
}

}  // namespace
}  // namespace stride::foothold
