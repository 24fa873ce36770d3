// Proves that HessianFactor::compute and DenseQpSolver::solve allocate nothing after
// construction: every heap allocation of the process is counted while they run
// (tests/support/allocation_counter.hpp), in libstride as it is built.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

#include "allocation_counter.hpp"
#include "kkt_check.hpp"
#include "random_qp.hpp"
#include "stride/qp/dense_qp_solver.hpp"

namespace stride::qp {
namespace {

using stride::test::allocationCountingAvailable;
using stride::test::CountAllocations;
using testing::RandomQp;

RandomQp makeProblem(int n, int m_eq, int m_in, unsigned seed, bool planted) {
  std::mt19937 rng(seed);
  testing::RandomQpOptions o;
  o.n = n;
  o.m_eq = m_eq;
  o.m_in = m_in;
  o.planted = planted;
  return testing::makeRandomQp(rng, o);
}

TEST(DenseQpSolverNoMalloc, CounterSeesAllocationsHereAndInsideTheLibrary) {
  // The count must be able to fail: an allocation in this file and one inside libstride (a
  // constructor sizing its workspace) are both counted.
  if (!allocationCountingAvailable()) GTEST_SKIP() << "a sanitizer interposes malloc";
  CountAllocations in_test;
  Eigen::VectorXd v(16);
  v.setZero();
  EXPECT_GT(in_test.stop(), 0);
  CountAllocations in_library;
  const DenseQpSolver solver(8, 0, 24);
  EXPECT_GT(in_library.stop(), 0);
}

TEST(DenseQpSolverNoMalloc, ControllerSizesSolveWithoutAllocating) {
  if (!allocationCountingAvailable()) GTEST_SKIP() << "a sanitizer interposes malloc";
  // The per-tick problem sizes (foothold, whole-body control, a com-plan SQP step) solved
  // repeatedly in one object, by both Hessian paths, counted; results checked after.
  struct Size {
    int n, m_eq, m_in;
  };
  const std::vector<Size> sizes = {
      {8, 0, 24}, {30, 18, 40}, {42, 30, 60}, {108, 36, 114}, {300, 100, 200}};
  for (const Size& s : sizes) {
    std::vector<RandomQp> problems;
    for (unsigned k = 0; k < 4; ++k)
      problems.push_back(makeProblem(s.n, s.m_eq, s.m_in, 100 + k, k % 2));
    // One smaller problem in the same object (n < n_max) and one with a duplicated block.
    problems.push_back(makeProblem(s.n / 2 + 1, s.m_eq / 2, s.m_in / 2, 200, false));
    RandomQp dup = problems[0];
    dup.D = Eigen::MatrixXd(2 * s.m_in, s.n);
    dup.D << problems[0].D, 2.0 * problems[0].D;
    dup.f = Eigen::VectorXd(2 * s.m_in);
    dup.f << problems[0].f, 2.0 * problems[0].f;
    problems.push_back(dup);

    DenseQpSolver solver(s.n, s.m_eq, 2 * s.m_in);
    HessianFactor factor(s.n);
    std::vector<QpStatus> status_H(problems.size()), status_factor(problems.size());
    std::vector<Eigen::VectorXd> x(problems.size(), Eigen::VectorXd::Zero(s.n));
    CountAllocations count;
    for (std::size_t k = 0; k < problems.size(); ++k) {
      const RandomQp& p = problems[k];
      status_H[k] = solver.solve(p.H, p.g, p.A_eq, p.b_eq, p.D, p.f);
      x[k].head(p.g.size()) = solver.x();
      status_factor[k] = factor.compute(p.H);
      if (status_factor[k] == QpStatus::kOptimal) {
        status_factor[k] = solver.solve(factor, p.g, p.A_eq, p.b_eq, p.D, p.f);
      }
    }
    EXPECT_EQ(count.stop(), 0) << "n=" << s.n;
    for (std::size_t k = 0; k < problems.size(); ++k) {
      SCOPED_TRACE(::testing::Message() << "n=" << s.n << " problem " << k);
      EXPECT_EQ(status_H[k], QpStatus::kOptimal);
      EXPECT_EQ(status_factor[k], QpStatus::kOptimal);
      const RandomQp& p = problems[k];
      const int n = static_cast<int>(p.g.size());
      ASSERT_EQ(solver.solve(p.H, p.g, p.A_eq, p.b_eq, p.D, p.f), QpStatus::kOptimal);
      EXPECT_EQ(x[k].head(n), Eigen::VectorXd(solver.x()));  // same result when solved again
      EXPECT_LT(testing::kktResiduals(p, solver.x(), solver.y_eq(), solver.y_in()).max(), 1e-10);
    }
  }
}

TEST(DenseQpSolverNoMalloc, BlocksEdgeCasesAndFailuresDoNotAllocate) {
  // Blocks of larger matrices, zero-constraint problems, infeasible and non-convex problems
  // and the iteration limit: every exit path of solve, counted.
  if (!allocationCountingAvailable()) GTEST_SKIP() << "a sanitizer interposes malloc";
  const RandomQp p = makeProblem(30, 10, 40, 7, false);
  Eigen::MatrixXd big = Eigen::MatrixXd::Zero(100, 40);
  big.block(0, 5, 30, 30) = p.H;
  big.block(30, 5, 10, 30) = p.A_eq;
  big.block(40, 5, 40, 30) = p.D;
  Eigen::MatrixXd D_infeasible(41, 30);
  D_infeasible << p.D, -p.A_eq.row(0);
  Eigen::VectorXd f_infeasible(41);
  f_infeasible << p.f, -p.b_eq(0) - 1.0;  // contradicts equality 0
  const Eigen::MatrixXd indefinite = -Eigen::MatrixXd::Identity(30, 30);
  const Eigen::MatrixXd none(0, 30);
  const Eigen::VectorXd none_v(0);

  DenseQpSolver solver(30, 10, 41);
  QpSettings tight;
  tight.max_iterations = 3;
  DenseQpSolver limited(30, 10, 41, tight);
  CountAllocations count;
  const QpStatus blocks = solver.solve(big.block(0, 5, 30, 30), p.g, big.block(30, 5, 10, 30),
                                       p.b_eq, big.block(40, 5, 40, 30), p.f);
  const QpStatus no_eq = solver.solve(p.H, p.g, none, none_v, p.D, p.f);
  const QpStatus no_in = solver.solve(p.H, p.g, p.A_eq, p.b_eq, none, none_v);
  const QpStatus no_constraints = solver.solve(p.H, p.g, none, none_v, none, none_v);
  const QpStatus infeasible = solver.solve(p.H, p.g, p.A_eq, p.b_eq, D_infeasible, f_infeasible);
  const QpStatus not_convex = solver.solve(indefinite, p.g, p.A_eq, p.b_eq, p.D, p.f);
  const QpStatus max_iter = limited.solve(p.H, p.g, p.A_eq, p.b_eq, p.D, p.f);
  EXPECT_EQ(count.stop(), 0);
  EXPECT_EQ(blocks, QpStatus::kOptimal);
  EXPECT_EQ(no_eq, QpStatus::kOptimal);
  EXPECT_EQ(no_in, QpStatus::kOptimal);
  EXPECT_EQ(no_constraints, QpStatus::kOptimal);
  EXPECT_EQ(infeasible, QpStatus::kInfeasible);
  EXPECT_EQ(not_convex, QpStatus::kNotConvex);
  EXPECT_EQ(max_iter, QpStatus::kMaxIterations);
}

TEST(DenseQpSolverNoMalloc, RowMajorArgumentIsCopied) {
  // Documents the Eigen::Ref caveat: a row-major matrix is not a column-major block, so it is
  // converted into a temporary, which allocates. Feed column-major storage on per-tick paths.
  const RandomQp p = makeProblem(8, 0, 24, 3, false);
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> D_row = p.D;
  if (!allocationCountingAvailable()) GTEST_SKIP() << "a sanitizer interposes malloc";
  DenseQpSolver solver(8, 0, 24);
  solver.solve(p.H, p.g, p.A_eq, p.b_eq, p.D, p.f);  // column-major: the reference
  CountAllocations column_major;
  const QpStatus status_column = solver.solve(p.H, p.g, p.A_eq, p.b_eq, p.D, p.f);
  EXPECT_EQ(column_major.stop(), 0);
  CountAllocations row_major;
  const QpStatus status_row = solver.solve(p.H, p.g, p.A_eq, p.b_eq, D_row, p.f);
  EXPECT_GT(row_major.stop(), 0);
  EXPECT_EQ(status_column, QpStatus::kOptimal);
  EXPECT_EQ(status_row, QpStatus::kOptimal);
}

}  // namespace
}  // namespace stride::qp
