// Proves the per-tick paths of lib/wbc (null spaces, the hierarchical optimization, the
// controller's step) allocate nothing after construction: every heap allocation of the process
// is counted while they run (tests/support/allocation_counter.hpp), in libstride as it is built.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

#include "allocation_counter.hpp"
#include "stride/wbc/hierarchical_optimization.hpp"
#include "stride/wbc/null_space_basis.hpp"
#include "wbc_fixture.hpp"

namespace stride::wbc {
namespace {

using stride::test::allocationCountingAvailable;
using stride::test::CountAllocations;

TEST(WbcNoMalloc, CounterSeesAllocationsHereAndInsideTheLibrary) {
  // The count must be able to fail, in this file and inside libstride.
  if (!allocationCountingAvailable()) GTEST_SKIP() << "a sanitizer interposes malloc";
  CountAllocations in_test;
  VectorX v(16);
  v.setZero();
  EXPECT_GT(in_test.stop(), 0);
  CountAllocations in_library;
  const NullSpaceBasis basis(4, 4);
  EXPECT_GT(in_library.stop(), 0);
}

TEST(WbcNoMalloc, NullSpaceBasisOfChangingSizes) {
  if (!allocationCountingAvailable()) GTEST_SKIP() << "a sanitizer interposes malloc";
  std::mt19937 rng(1);
  std::normal_distribution<double> normal;
  std::vector<MatrixX> matrices;
  for (int m = 0; m <= 12; m += 3) {
    for (int n = 1; n <= 18; n += 5) {
      MatrixX B(m, n);
      for (int i = 0; i < B.size(); ++i) B.data()[i] = normal(rng);
      matrices.push_back(B);
    }
  }
  NullSpaceBasis basis(12, 18);
  CountAllocations count;
  for (const MatrixX& B : matrices) basis.compute(B);
  EXPECT_EQ(count.stop(), 0);
}

TEST(WbcNoMalloc, HierarchicalOptimizationOfChangingStacks) {
  if (!allocationCountingAvailable()) GTEST_SKIP() << "a sanitizer interposes malloc";
  // Stacks of different sizes, hard and soft, with conflicts (slacks, relaxation, polishing),
  // solved one after the other as a controller would over ticks.
  std::mt19937 rng(2);
  std::normal_distribution<double> normal;
  const auto random = [&](int r, int c) {
    MatrixX M(r, c);
    for (int i = 0; i < M.size(); ++i) M.data()[i] = normal(rng);
    return M;
  };
  struct Stack {
    int n;
    std::vector<MatrixX> A, D;
    std::vector<VectorX> b, f;
    std::vector<LevelMode> modes;
  };
  std::vector<Stack> stacks;
  for (int trial = 0; trial < 12; ++trial) {
    Stack s;
    s.n = 10 + trial % 5 * 4;
    for (int p = 0; p < 3; ++p) {
      const int me = 2 + (trial + p) % 4, mi = (trial + 2 * p) % 5;
      s.A.push_back(random(me, s.n));
      s.b.push_back(random(me, 1));
      s.D.push_back(random(mi, s.n));
      s.f.push_back(random(mi, 1));
      s.modes.push_back(p == 0 && trial % 2 == 0 ? LevelMode::kHard : LevelMode::kSoft);
    }
    stacks.push_back(s);
  }
  HierarchicalOptimization ho({26, 3, 16, 16});
  int solved = 0;
  CountAllocations count;
  for (const Stack& s : stacks) {
    ho.reset(s.n);
    for (int p = 0; p < 3; ++p) {
      ho.addLevel(s.modes[p]);
      ho.addEqualities(s.A[p], s.b[p], 2.0);
      ho.addInequalities(s.D[p], s.f[p]);
    }
    solved += ho.solve() != HoStatus::kFailed ? 1 : 0;
  }
  EXPECT_EQ(count.stop(), 0);
  EXPECT_EQ(solved, 12);
}

TEST(WbcNoMalloc, ControllerTicksOverChangingContacts) {
  if (!allocationCountingAvailable()) GTEST_SKIP() << "a sanitizer interposes malloc";
  // A trot-like sequence of stance sets (4, 2 diagonal, 3, 2, none, early and late touch-down),
  // a failing tick (NaN input) and the plane-normal option, one controller, inputs prepared
  // beforehand: every step() is counted.
  testing::RobotFixture f;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const std::vector<std::vector<int>> sequence = {{0, 1, 2, 3}, {0, 3}, {1, 2},      {0, 1, 2},
                                                  {1, 2},       {},     {0, 1, 2, 3}};
  std::vector<WbcInput> inputs;
  for (std::size_t k = 0; k < sequence.size(); ++k) {
    for (int i = 0; i < f.model.nv(); ++i) f.u(i) = 0.2 * unit(rng);
    f.fill();
    f.setContacts(sequence[k]);
    f.input.a_ref = Vector3(unit(rng), unit(rng), unit(rng));
    f.input.normal_w_foot.col(0) = Vector3(0.2, 0.0, 1.0).normalized();
    inputs.push_back(f.input);
  }
  inputs.back().planned_contact[0] = 0;  // early touch-down
  inputs.back().swing_phase(0) = 0.9;
  inputs.back().measured_contact[1] = 0;  // late touch-down
  WbcInput bad = inputs.front();
  bad.h(0) = std::numeric_limits<double>::quiet_NaN();
  inputs.push_back(bad);
  inputs.push_back(inputs.front());

  WbcConfig config;
  WholeBodyController wbc(f.joints(), f.feet(), f.model.torqueLimits(), config);
  config.normal_source = NormalSource::kPlane;
  WholeBodyController wbc_plane(f.joints(), f.feet(), f.model.torqueLimits(), config);
  int safe = 0;
  CountAllocations count;
  for (int round = 0; round < 2; ++round) {
    for (const WbcInput& in : inputs) {
      safe += wbc.step(in).status == WbcStatus::kSafe ? 1 : 0;
      wbc_plane.step(in);
    }
  }
  EXPECT_EQ(count.stop(), 0);
  EXPECT_EQ(safe, 2);  // only the NaN ticks
}

}  // namespace
}  // namespace stride::wbc
