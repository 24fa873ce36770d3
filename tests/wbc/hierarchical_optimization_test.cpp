// Checks HierarchicalOptimization against a brute-force lexicographic reference (active-set
// enumeration with KKT checks, tests/wbc/lexicographic_reference.hpp) on random stacks of
// conflicting equality and inequality tasks, the strict-priority invariant (perturbing a lower
// priority leaves every higher priority's task values and slacks unchanged), the hard mode's
// exact equalities, and the relaxation of an infeasible hard priority.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "lexicographic_reference.hpp"
#include "stride/wbc/hierarchical_optimization.hpp"

namespace stride::wbc {
namespace {

using testing::ReferenceLevel;

struct Shape {
  int eq, in;
  LevelMode mode;
};

std::vector<ReferenceLevel> randomStack(int n, const std::vector<Shape>& shapes,
                                        std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto matrix = [&](int r, int c) {
    MatrixX M(r, c);
    for (int j = 0; j < c; ++j)
      for (int i = 0; i < r; ++i) M(i, j) = normal(rng);
    return M;
  };
  const auto vector = [&](int r) {
    VectorX v(r);
    for (int i = 0; i < r; ++i) v(i) = normal(rng);
    return v;
  };
  std::vector<ReferenceLevel> levels;
  // Inequalities around a common point, some of them tight or violated there, so the optimum
  // has active constraints and (for soft priorities) non-zero slacks.
  const VectorX x0 = vector(n);
  for (const Shape& s : shapes) {
    ReferenceLevel level;
    level.A = matrix(s.eq, n);
    level.b = 3.0 * vector(s.eq);
    level.D = matrix(s.in, n);
    level.f = level.D * x0 + 0.5 * vector(s.in);
    levels.push_back(level);
  }
  return levels;
}

void load(HierarchicalOptimization& ho, int n, const std::vector<ReferenceLevel>& levels,
          const std::vector<Shape>& shapes) {
  ho.reset(n);
  for (std::size_t p = 0; p < levels.size(); ++p) {
    ho.addLevel(shapes[p].mode);
    if (levels[p].A.rows() > 0) ho.addEqualities(levels[p].A, levels[p].b);
    if (levels[p].D.rows() > 0) ho.addInequalities(levels[p].D, levels[p].f);
  }
}

HoDimensions dimensions(int n) {
  return {n, 4, 16, 16};
}

TEST(HierarchicalOptimization, MatchesBruteForceOnRandomSoftStacks) {
  std::mt19937 rng(2016);
  const int n = 7;
  // Priority 3 asks for more than the 3 dimensions left to it: a least-squares compromise.
  const std::vector<Shape> shapes = {
      {2, 3, LevelMode::kSoft}, {2, 2, LevelMode::kSoft}, {4, 1, LevelMode::kSoft}};
  HierarchicalOptimization ho(dimensions(n));
  int with_slack = 0, with_active = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const auto levels = randomStack(n, shapes, rng);
    load(ho, n, levels, shapes);
    ASSERT_EQ(ho.solve(), HoStatus::kOptimal) << "trial " << trial;
    const auto reference = testing::solveLexicographic(levels, n);
    ASSERT_TRUE(reference.has_value()) << "trial " << trial;
    const VectorX x = ho.x();
    for (std::size_t p = 0; p < levels.size(); ++p) {
      const VectorX value = levels[p].A * x;
      const double scale = 1.0 + reference->task_values[p].norm();
      EXPECT_LT((value - reference->task_values[p]).norm(), 1e-8 * scale)
          << "trial " << trial << " priority " << p;
      EXPECT_LT((ho.slacks(static_cast<int>(p)) - reference->slacks[p]).norm(), 1e-8 * scale)
          << "trial " << trial << " priority " << p;
      with_slack += reference->slacks[p].maxCoeff() > 1e-6 ? 1 : 0;
    }
    with_active += (levels[2].D * x - levels[2].f).maxCoeff() > -1e-9 ? 1 : 0;
  }
  // The stacks did exercise slacks and active constraints (otherwise the test proves little).
  EXPECT_GT(with_slack, 10);
}

TEST(HierarchicalOptimization, WithoutPolishingTheRegularizationBiasShows) {
  // The same stacks as above with polishing off: ρ = 1e-8 alone leaves errors far above 1e-8
  // somewhere, so the comparison above is sensitive to what polishing does.
  std::mt19937 rng(2016);
  const int n = 7;
  const std::vector<Shape> shapes = {
      {2, 3, LevelMode::kSoft}, {2, 2, LevelMode::kSoft}, {4, 1, LevelMode::kSoft}};
  HoSettings settings;
  settings.polish_rounds = 0;
  HierarchicalOptimization ho(dimensions(n), settings);
  double worst = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    const auto levels = randomStack(n, shapes, rng);
    load(ho, n, levels, shapes);
    ASSERT_EQ(ho.solve(), HoStatus::kOptimal);
    const auto reference = testing::solveLexicographic(levels, n);
    ASSERT_TRUE(reference.has_value());
    for (std::size_t p = 0; p < levels.size(); ++p) {
      const double error = (levels[p].A * ho.x() - reference->task_values[p]).norm() /
                           (1.0 + reference->task_values[p].norm());
      worst = std::max(worst, error);
    }
  }
  EXPECT_GT(worst, 1e-6);
}

TEST(HierarchicalOptimization, MatchesBruteForceAtControllerSizes) {
  // 24 variables (about a quadruped's u̇ and λ), 26 equality rows over three priorities, task
  // rows scaled like inertias (×30).
  std::mt19937 rng(3);
  const int n = 24;
  const std::vector<Shape> shapes = {
      {8, 4, LevelMode::kSoft}, {6, 3, LevelMode::kSoft}, {12, 1, LevelMode::kSoft}};
  HierarchicalOptimization ho({n, 3, 26, 8});
  for (int trial = 0; trial < 5; ++trial) {
    auto levels = randomStack(n, shapes, rng);
    for (auto& level : levels) {
      level.A *= 30.0;
      level.b *= 30.0;
    }
    load(ho, n, levels, shapes);
    ASSERT_EQ(ho.solve(), HoStatus::kOptimal) << "trial " << trial;
    const auto reference = testing::solveLexicographic(levels, n);
    ASSERT_TRUE(reference.has_value()) << "trial " << trial;
    const VectorX x = ho.x();
    for (std::size_t p = 0; p < levels.size(); ++p) {
      const double scale = 1.0 + reference->task_values[p].norm();
      EXPECT_LT((levels[p].A * x - reference->task_values[p]).norm(), 1e-8 * scale) << trial;
      EXPECT_LT((ho.slacks(static_cast<int>(p)) - reference->slacks[p]).norm(), 1e-8 * scale)
          << trial;
    }
  }
}

TEST(HierarchicalOptimization, HardPrioritiesHoldTheirEqualitiesExactly) {
  // A feasible hard priority 1 (like the equations of motion) is satisfied to rounding; the
  // lower priorities still match the brute-force reference.
  std::mt19937 rng(5);
  const int n = 8;
  const std::vector<Shape> shapes = {
      {3, 4, LevelMode::kHard}, {3, 2, LevelMode::kSoft}, {4, 0, LevelMode::kSoft}};
  HierarchicalOptimization ho(dimensions(n));
  int checked = 0;
  for (int trial = 0; trial < 40; ++trial) {
    auto levels = randomStack(n, shapes, rng);
    // Make priority 1 feasible: its inequalities hold with margin at a point solving A x = b.
    const VectorX x_feasible = levels[0].A.completeOrthogonalDecomposition().solve(levels[0].b);
    levels[0].f = levels[0].D * x_feasible + VectorX::Constant(levels[0].D.rows(), 0.1);
    load(ho, n, levels, shapes);
    ASSERT_EQ(ho.solve(), HoStatus::kOptimal)
        << "trial " << trial << " level " << ho.failedLevel() << " relaxed " << ho.report(0).relaxed
        << " " << qp::toString(ho.report(std::max(ho.failedLevel(), 0)).qp_status);
    const VectorX x = ho.x();
    EXPECT_LT((levels[0].A * x - levels[0].b).cwiseAbs().maxCoeff(), 1e-10);
    // Inequalities to lib/qp's relative feasibility tolerance.
    const double scale = 1.0 + levels[0].f.cwiseAbs().maxCoeff() + levels[0].D.norm() * x.norm();
    EXPECT_LT((levels[0].D * x - levels[0].f).maxCoeff(), 1e-10 * scale);
    EXPECT_FALSE(ho.report(0).relaxed);
    const auto reference = testing::solveLexicographic(levels, n);
    ASSERT_TRUE(reference.has_value());
    for (std::size_t p = 1; p < levels.size(); ++p) {
      const double scale = 1.0 + reference->task_values[p].norm();
      EXPECT_LT((levels[p].A * x - reference->task_values[p]).norm(), 1e-8 * scale)
          << "trial " << trial << " priority " << p;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 40);
}

TEST(HierarchicalOptimization, InfeasibleHardPriorityKeepsItsEqualities) {
  // x₀ = 1 as an equality and x₀ ≤ 0 as an inequality cannot both hold: the hard priority keeps
  // the equality and gives the inequality the slack v = x₀ − 0 = 1 (closed form); priority 2
  // gets the remaining freedom (x₁, x₂) and cannot move x₀.
  const int n = 3;
  HierarchicalOptimization ho(dimensions(n));
  ho.reset(n);
  ho.addLevel(LevelMode::kHard);
  MatrixX A = MatrixX::Zero(1, n);
  A(0, 0) = 1.0;
  ho.addEqualities(A, VectorX::Ones(1));
  ho.addInequalities(A, VectorX::Zero(1));
  ho.addLevel(LevelMode::kSoft);
  ho.addEqualities(MatrixX::Identity(n, n), VectorX::Constant(n, 2.0));
  EXPECT_EQ(ho.solve(), HoStatus::kRelaxed);
  EXPECT_TRUE(ho.report(0).relaxed);
  EXPECT_FALSE(ho.report(0).relaxed_equalities);
  EXPECT_NEAR(ho.x()(0), 1.0, 1e-12);
  EXPECT_NEAR(ho.slacks(0)(0), 1.0, 1e-12);
  EXPECT_NEAR(ho.x()(1), 2.0, 1e-8);
  EXPECT_NEAR(ho.x()(2), 2.0, 1e-8);
}

TEST(HierarchicalOptimization, HardEqualitiesInConflictWithAboveAreLeastSquares) {
  // Priority 1 holds x₀ ≤ 0; a hard priority 2 asks x₀ = 1 and x₁ = 1. Its equalities cannot
  // hold with the row above, so it becomes a least-squares priority: x₀ = 0 (as close as the
  // row above allows), x₁ = 1 exactly.
  const int n = 2;
  HierarchicalOptimization ho(dimensions(n));
  ho.reset(n);
  ho.addLevel(LevelMode::kHard);
  ho.addInequalities(MatrixX::Identity(1, n), VectorX::Zero(1));
  ho.addLevel(LevelMode::kHard);
  ho.addEqualities(MatrixX::Identity(n, n), VectorX::Ones(n));
  EXPECT_EQ(ho.solve(), HoStatus::kRelaxed);
  EXPECT_FALSE(ho.report(0).relaxed);
  EXPECT_TRUE(ho.report(1).relaxed_equalities);
  EXPECT_NEAR(ho.x()(0), 0.0, 1e-9);
  EXPECT_NEAR(ho.x()(1), 1.0, 1e-9);
}

TEST(HierarchicalOptimization, LowerPriorityCannotChangeAHigherOptimum) {
  // Perturbing priority 3 (its matrices and targets) moves the solution but leaves the task
  // values A_p x and slacks v*_p of priorities 1 and 2 unchanged.
  std::mt19937 rng(99);
  const int n = 7;
  const std::vector<Shape> shapes = {
      {2, 3, LevelMode::kHard}, {2, 3, LevelMode::kSoft}, {3, 2, LevelMode::kSoft}};
  HierarchicalOptimization ho(dimensions(n));
  int moved = 0;
  for (int trial = 0; trial < 30; ++trial) {
    auto levels = randomStack(n, shapes, rng);
    load(ho, n, levels, shapes);
    ASSERT_NE(ho.solve(), HoStatus::kFailed)
        << ho.failedLevel() << " " << qp::toString(ho.report(ho.failedLevel()).qp_status);
    const VectorX x_before = ho.x();
    const VectorX v0 = ho.slacks(0), v1 = ho.slacks(1);
    auto perturbed = levels;
    const auto other = randomStack(n, shapes, rng);
    perturbed[2] = other[2];
    load(ho, n, perturbed, shapes);
    ASSERT_NE(ho.solve(), HoStatus::kFailed);
    const VectorX x_after = ho.x();
    for (int p = 0; p < 2; ++p) {
      const double scale = 1.0 + (levels[p].A * x_before).norm();
      EXPECT_LT((levels[p].A * (x_after - x_before)).norm(), 1e-9 * scale) << trial;
    }
    EXPECT_LT((ho.slacks(0) - v0).norm(), 1e-9) << trial;
    EXPECT_LT((ho.slacks(1) - v1).norm(), 1e-9) << trial;
    moved += (x_after - x_before).norm() > 1e-3 ? 1 : 0;
  }
  EXPECT_GE(moved, 10);  // priority 3 did have freedom to use (else it is pinned by inequalities)
}

TEST(HierarchicalOptimization, SinglePointLeftByAboveNeedsNoRetry) {
  // Priority 1's rows D x ≤ 0 have normals that positively span Rⁿ (random rows and minus their
  // sum), so x = 0 is the only point it leaves; priority 2's QP in z then has the rows above as
  // D z ≤ 0 and, with its regularized objective, the optimum z = 0 at a degenerate vertex. lib/qp
  // used to call that QP infeasible from rounding (a retry with loosened rows hid it here); now
  // every stack must solve, at x = 0 as the feasible set says.
  std::mt19937 rng(51);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int n = 2; n <= 6; ++n) {
    HierarchicalOptimization ho({n, 2, 2, n + 2});
    for (int trial = 0; trial < 20; ++trial) {
      MatrixX D(n + 1, n);
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) D(i, j) = normal(rng);
      D.row(n) = -D.topRows(n).colwise().sum();
      MatrixX A(2, n);
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < 2; ++i) A(i, j) = normal(rng);
      ho.reset(n);
      ho.addLevel(LevelMode::kSoft);
      ho.addInequalities(D, VectorX::Zero(n + 1));
      ho.addLevel(LevelMode::kSoft);
      ho.addEqualities(A, 3.0 * VectorX::Ones(2));
      ASSERT_EQ(ho.solve(), HoStatus::kOptimal)
          << "n " << n << " trial " << trial << " level " << ho.failedLevel() << " "
          << qp::toString(ho.report(std::max(ho.failedLevel(), 0)).qp_status);
      EXPECT_LT(ho.x().norm(), 1e-9) << "n " << n << " trial " << trial;
    }
  }
}

TEST(HierarchicalOptimization, ReportsSizesAndNullSpaces) {
  const int n = 6;
  HoSettings settings;
  settings.last_null_space = true;
  HierarchicalOptimization ho(dimensions(n), settings);
  ho.reset(n);
  ho.addLevel(LevelMode::kHard);
  ho.addEqualities(MatrixX::Identity(2, n), VectorX::Ones(2));
  ho.addInequalities(-MatrixX::Identity(3, n), VectorX::Zero(3));
  ho.addLevel(LevelMode::kSoft);
  ho.addEqualities(MatrixX::Ones(1, n), VectorX::Zero(1));
  ho.addInequalities(MatrixX::Identity(1, n), VectorX::Zero(1));
  ASSERT_EQ(ho.solve(), HoStatus::kOptimal);
  // The hard priority's equalities are eliminated: its QP has the 4 remaining variables.
  EXPECT_EQ(ho.report(0).qp_variables, 4);
  EXPECT_EQ(ho.report(0).qp_equalities, 0);
  EXPECT_EQ(ho.report(0).qp_inequalities, 3);
  EXPECT_EQ(ho.report(0).null_space_after, 4);
  EXPECT_EQ(ho.report(1).qp_variables, 4 + 1);     // z and one slack
  EXPECT_EQ(ho.report(1).qp_inequalities, 3 + 2);  // above, own, slack ≥ 0
  EXPECT_EQ(ho.report(1).null_space_after, 3);
  EXPECT_EQ(ho.nullSpace().cols(), 3);
}

}  // namespace
}  // namespace stride::wbc
