// What per-tick planning allocates once the planner has seen a whole gait cycle: every
// malloc/calloc/realloc of the process (libstride's Eigen and std containers included: an
// executable's malloc interposes the shared library's) is counted while MotionPlanner::plan
// runs the ticks of a second cycle at 50 Hz, for the paths the tool uses (SQP in 6 DoF with
// full and 3 DoF without kinematic constraints, torso mode). Torso mode allocates nothing. The SQP allocates
// nothing on a tick whose problem has the sizes of the one before (the same tick planned
// again); when the sizes change (samples, rows and variables follow the horizon), Eigen's
// dynamic matrices of the problem and the SQP (H, g, J, c, D, f, x) reallocate: that count is
// printed and bounded, not zero. Reference: zero by construction if nothing allocates; the
// first cycle (cold buffers) must allocate, which shows the hook counts. Its own binary, so no
// other test runs with malloc interposed.
#include <gtest/gtest.h>

#include <dlfcn.h>
#include <execinfo.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "gait_fixtures.hpp"
#include "stride/motion/motion_planner.hpp"

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
}

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
std::atomic<bool> g_trace{false};

void noteAllocation() {
  if (!g_counting.load(std::memory_order_relaxed)) return;
  ++g_allocations;
  if (g_trace.load(std::memory_order_relaxed)) {
    // Where it happens (STRIDE_TRACE_MALLOC=1): backtrace without allocating (warmed up below).
    g_counting = false;
    void* frames[12];
    const int n = ::backtrace(frames, 12);
    ::backtrace_symbols_fd(frames, n, 2);
    ::write(2, "--\n", 3);
    g_counting = true;
  }
}
}  // namespace

extern "C" void* malloc(std::size_t n) {
  noteAllocation();
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t size) {
  noteAllocation();
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, std::size_t n) {
  noteAllocation();
  return __libc_realloc(p, n);
}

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
    long before = g_allocations.load();
    g_counting = true;
    const MotionResult& r = planner.plan(inputs[k]);
    g_counting = false;
    counts[k / per_cycle] += g_allocations.load() - before;
    EXPECT_NE(r.solve.status, SolveStatus::kFailed) << c.name << " tick " << k;
    if (k < per_cycle) continue;
    // The same tick again: the planner's state moved on, the problem's sizes did not.
    const MotionPlanner::State state = planner.state();
    before = g_allocations.load();
    g_counting = true;
    planner.plan(inputs[k]);
    g_counting = false;
    *repeated += g_allocations.load() - before;
    planner.setState(state);
  }
  *first_cycle = counts[0];
  return counts[1];
}

TEST(MotionPlannerNoMalloc, PlanAllocatesNothingUnlessTheProblemSizesChange) {
  {
    void* warm[2];
    ::backtrace(warm, 2);  // loads libgcc's unwinder now, not inside the hook
  }
  g_trace = std::getenv("STRIDE_TRACE_MALLOC") != nullptr;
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
