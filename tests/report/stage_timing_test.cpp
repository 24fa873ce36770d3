// Checks the per-stage tick times against hand-computed medians and maxima: simulate's frames
// of a tick add up, another tool's frames of a tick give their largest time.
#include <gtest/gtest.h>

#include "stride/report/stage_timing.hpp"

namespace stride::report {
namespace {

TEST(StageTiming, MaxPerTickForToolsSumForSimulate) {
  StageTiming t;
  // footholds: ticks 0, 1, 2 with times 2, 4 (max of 1 and 4), 3 ms -> median 3, max 4.
  t.add("footholds", 0, 0.002);
  t.add("footholds", 1, 0.001);
  t.add("footholds", 1, 0.004);
  t.add("footholds", 2, 0.003);
  // simulate: tick 0 physics 1 ms + camera 5 ms = 6 ms; tick 1 physics 2 ms -> median 4.
  t.add("simulate", 0, 0.001);
  t.add("simulate", 0, 0.005);
  t.add("simulate", 1, 0.002);
  const auto s = t.summary();
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s.at("footholds").median_ms, 3.0, 1e-12);
  EXPECT_NEAR(s.at("footholds").max_ms, 4.0, 1e-12);
  EXPECT_EQ(s.at("footholds").ticks, 3u);
  EXPECT_NEAR(s.at("simulate").median_ms, 4.0, 1e-12);
  EXPECT_NEAR(s.at("simulate").max_ms, 6.0, 1e-12);
  EXPECT_NEAR(t.total(), 0.009 + 0.008, 1e-15);
}

}  // namespace
}  // namespace stride::report
