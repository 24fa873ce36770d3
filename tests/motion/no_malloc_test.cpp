// What per-tick planning allocates once the planner has seen a whole gait cycle: every heap
// allocation of the process (libstride's Eigen and std containers included, see
// tests/support/allocation_counter.hpp) is counted while MotionPlanner::plan runs the ticks of a
// second cycle at 50 Hz, for the paths the tool uses (SQP in 6 DoF with full and 3 DoF without
// kinematic constraints, torso mode). Torso mode allocates nothing. The SQP allocates nothing on a
// tick whose problem has the sizes of the one before (the same tick planned again); when the sizes
// change (samples, rows and variables follow the horizon), Eigen's dynamic matrices of the problem
// and the SQP (H, g, J, c, D, f, x) reallocate: that count is printed and bounded, not zero.
// Reference: zero by construction if nothing allocates; the first cycle (cold buffers) must
// allocate, which shows the hook counts. Its own binary, so no other test runs with malloc
// interposed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "allocation_counter.hpp"
#include "gait_fixtures.hpp"
#include "stride/motion/motion_planner.hpp"

namespace stride::motion {
namespace {

struct Case {
  const char* name;
  PlanMode mode;
  DofSelection dofs;
  KinematicConstraints kinematics;
};

// Allocations during the ticks of the second cycle, after a first cycle at 50 Hz; and, in
// `repeated`, those of planning each second-cycle tick a second time (same sizes).
long allocationsPerCycle(const test::GaitSpec& gait, const Case& c, long* first_cycle,
                         long* repeated) {
  MotionConfig config = test::configFor(gait);
  config.mode = c.mode;
  config.dofs = c.dofs;
  config.kinematics = c.kinematics;
  MotionPlanner planner(test::quadruped().model, config);
  const int per_cycle = static_cast<int>(std::lround(gait.cycle / 0.02));
  std::vector<MotionInput> inputs;
  for (int k = 0; k < 2 * per_cycle; ++k) {
    inputs.push_back(test::makeScenario(gait, test::flat(), 0.02 * k).input);
  }
  long counts[2] = {0, 0};
  *repeated = 0;
  for (int k = 0; k < 2 * per_cycle; ++k) {
    SolveStatus status = SolveStatus::kFailed;
    counts[k / per_cycle] +=
        stride::test::allocationsDuring([&] { status = planner.plan(inputs[k]).solve.status; });
    EXPECT_NE(status, SolveStatus::kFailed) << c.name << " tick " << k;
    if (k < per_cycle) continue;
    // The same tick again: the planner's state moved on, the problem's sizes did not.
    const MotionPlanner::State state = planner.state();
    *repeated += stride::test::allocationsDuring([&] { planner.plan(inputs[k]); });
    planner.setState(state);
  }
  *first_cycle = counts[0];
  return counts[1];
}

TEST(MotionPlannerNoMalloc, PlanAllocatesNothingUnlessTheProblemSizesChange) {
  if (!stride::test::allocationCountingAvailable()) GTEST_SKIP() << "a sanitizer interposes malloc";
  const Case cases[] = {
      {"sqp 6 DoF full", PlanMode::kOptimization, DofSelection::kFull, KinematicConstraints::kFull},
      {"sqp 3 DoF none", PlanMode::kOptimization, DofSelection::kTranslation,
       KinematicConstraints::kNone},
      {"torso", PlanMode::kTorso, DofSelection::kFull, KinematicConstraints::kFull},
  };
  // Trot (line support) and flying trot (flight phases); the static walk's 2.4 s cycle would
  // triple the run time for the same code paths.
  for (const test::GaitSpec& gait : {test::trot(), test::flyingTrot()}) {
    for (const Case& c : cases) {
      long first = 0, repeated = 0;
      const long second = allocationsPerCycle(gait, c, &first, &repeated);
      const long ticks = std::lround(gait.cycle / 0.02);
      std::printf(
          "%s, %s: %ld allocations in the first cycle, %ld in the second (%.1f per tick), %ld "
          "planning its ticks again\n",
          gait.name.c_str(), c.name, first, second, double(second) / ticks, repeated);
      EXPECT_GT(first, 0) << "the hook counts nothing";
      EXPECT_EQ(repeated, 0) << gait.name << ", " << c.name;
      if (c.mode == PlanMode::kTorso) {
        EXPECT_EQ(second, 0) << gait.name << ", " << c.name;
      } else {
        // The Eigen reallocations when sizes change: a few per tick (about 4 measured).
        EXPECT_LE(second, 10 * ticks) << gait.name << ", " << c.name;
      }
    }
  }
}

}  // namespace
}  // namespace stride::motion
