// Unit tests of DenseQpSolver on problems with closed-form optima (unconstrained, one active
// half-space, boxes, equalities, a foothold QP of Eq. 3.7), infeasible, degenerate and
// constraint-free problems, and its API contracts; every optimum is also KKT-checked.
#include "stride/qp/dense_qp_solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include "kkt_check.hpp"
#include "random_qp.hpp"

namespace stride::qp {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Qp {
  MatrixXd H;
  VectorXd g;
  MatrixXd A_eq;
  VectorXd b_eq;
  MatrixXd D;
  VectorXd f;
};

Qp makeQp(const MatrixXd& H, const VectorXd& g) {
  const auto n = H.rows();
  return {H, g, MatrixXd(0, n), VectorXd(0), MatrixXd(0, n), VectorXd(0)};
}

QpStatus solve(DenseQpSolver& solver, const Qp& qp) {
  return solver.solve(qp.H, qp.g, qp.A_eq, qp.b_eq, qp.D, qp.f);
}

void expectKkt(const Qp& qp, const DenseQpSolver& solver, double tol = 1e-12) {
  const auto res = testing::kktResiduals(qp, solver.x(), solver.y_eq(), solver.y_in());
  EXPECT_LT(res.stationarity, tol);
  EXPECT_LT(res.equality, tol);
  EXPECT_LT(res.inequality, tol);
  EXPECT_EQ(res.dual, 0.0);
  EXPECT_LT(res.complementarity, tol);
}

using testing::randomSpd;

TEST(DenseQpSolver, UnconstrainedDiagonalClosedForm) {
  // min Σ ½h_i x_i² + g_i x_i has x_i = −g_i/h_i and objective −½Σ g_i²/h_i.
  const Eigen::Vector4d h(1.0, 2.0, 0.5, 10.0), g(1.0, -3.0, 2.0, 0.1);
  DenseQpSolver solver(4, 0, 0);
  const Qp qp = makeQp(h.asDiagonal(), g);
  ASSERT_EQ(solve(solver, qp), QpStatus::kOptimal);
  const Eigen::Vector4d x_expected = -g.cwiseQuotient(h);
  EXPECT_LT((solver.x() - x_expected).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(solver.objective(), -0.5 * g.cwiseAbs2().cwiseQuotient(h).sum(), 1e-14);
  EXPECT_EQ(solver.iterations(), 0);
  EXPECT_TRUE(solver.activeSet().empty());
}

TEST(DenseQpSolver, UnconstrainedGeneralMatchesLinearSolve) {
  // Without constraints the optimum solves H x = −g (Eigen's LU as the reference).
  const MatrixXd H = randomSpd(12, 1);
  const VectorXd g = VectorXd::LinSpaced(12, -1.0, 2.0);
  DenseQpSolver solver(12, 3, 3);
  ASSERT_EQ(solve(solver, makeQp(H, g)), QpStatus::kOptimal);
  const VectorXd x_expected = H.fullPivLu().solve(-g);
  EXPECT_LT((solver.x() - x_expected).norm() / x_expected.norm(), 1e-12);
  // Zero-row blocks of any width mean "no constraints" too.
  ASSERT_EQ(solver.solve(H, g, MatrixXd(), VectorXd(), MatrixXd(), VectorXd()), QpStatus::kOptimal);
  EXPECT_LT((solver.x() - x_expected).norm() / x_expected.norm(), 1e-12);
}

TEST(DenseQpSolver, OneActiveHalfSpaceClosedForm) {
  // min ½xᵀHx + gᵀx s.t. dᵀx ≤ f with the unconstrained minimum x_u outside: the optimum is
  // x_u − λ H⁻¹d with λ = (dᵀx_u − f)/(dᵀH⁻¹d) > 0 (Lagrange on one active constraint).
  const int n = 6;
  const MatrixXd H = randomSpd(n, 2);
  const VectorXd g = VectorXd::Ones(n);
  const VectorXd d = VectorXd::LinSpaced(n, 1.0, -0.5);
  const VectorXd x_u = H.llt().solve(-g);
  const double f = d.dot(x_u) - 0.7;
  const VectorXd Hinv_d = H.llt().solve(d);
  const double lambda = (d.dot(x_u) - f) / d.dot(Hinv_d);
  const VectorXd x_expected = x_u - lambda * Hinv_d;

  Qp qp = makeQp(H, g);
  qp.D = d.transpose();
  qp.f = VectorXd::Constant(1, f);
  DenseQpSolver solver(n, 0, 1);
  ASSERT_EQ(solve(solver, qp), QpStatus::kOptimal);
  EXPECT_LT((solver.x() - x_expected).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_NEAR(solver.y_in()(0), lambda, 1e-13);
  ASSERT_EQ(solver.activeSet().size(), 1u);
  EXPECT_EQ(solver.activeSet()[0], 0);  // stacked index: no equalities, inequality 0
  EXPECT_TRUE(solver.isInequalityActive(0));
  expectKkt(qp, solver);

  // Loosened beyond x_u the constraint is inactive and the multiplier exactly zero.
  qp.f(0) = d.dot(x_u) + 0.1;
  ASSERT_EQ(solve(solver, qp), QpStatus::kOptimal);
  EXPECT_LT((solver.x() - x_u).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_EQ(solver.y_in()(0), 0.0);
  EXPECT_FALSE(solver.isInequalityActive(0));
}

TEST(DenseQpSolver, BoxProjectionClosedForm) {
  // min ½‖x − a‖² s.t. lo ≤ x ≤ hi is the clamp of a; the multiplier of an active bound is the
  // distance from a to it.
  const int n = 8;
  const VectorXd a = (VectorXd(n) << -3.0, -0.5, 0.0, 0.9, 1.5, 4.0, -1.0, 1.0).finished();
  const VectorXd lo = VectorXd::Constant(n, -1.0), hi = VectorXd::Constant(n, 1.0);
  Qp qp = makeQp(MatrixXd::Identity(n, n), -a);
  qp.D.resize(2 * n, n);
  qp.D << MatrixXd::Identity(n, n), -MatrixXd::Identity(n, n);
  qp.f.resize(2 * n);
  qp.f << hi, -lo;
  DenseQpSolver solver(n, 0, 2 * n);
  ASSERT_EQ(solve(solver, qp), QpStatus::kOptimal);
  const VectorXd x_expected = a.cwiseMax(lo).cwiseMin(hi);
  EXPECT_LT((solver.x() - x_expected).cwiseAbs().maxCoeff(), 1e-15);
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(solver.y_in()(i), std::max(a(i) - hi(i), 0.0), 1e-15);
    EXPECT_NEAR(solver.y_in()(n + i), std::max(lo(i) - a(i), 0.0), 1e-15);
  }
  expectKkt(qp, solver);
}

TEST(DenseQpSolver, EqualitiesClosedForm) {
  // min ½‖x‖² s.t. 1ᵀx = 1 gives x = 1/n, y = −1/n; adding x_0 + x_1 = 2 with x_0 ≤ 0.5 in
  // two variables gives x = (0.5, 1.5), y_eq = −1.5, y_in = 1 (stationarity by hand).
  const int n = 5;
  Qp qp = makeQp(MatrixXd::Identity(n, n), VectorXd::Zero(n));
  qp.A_eq = MatrixXd::Ones(1, n);
  qp.b_eq = VectorXd::Ones(1);
  DenseQpSolver solver(n, 2, 2);
  ASSERT_EQ(solve(solver, qp), QpStatus::kOptimal);
  EXPECT_LT((solver.x() - VectorXd::Constant(n, 1.0 / n)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(solver.y_eq()(0), -1.0 / n, 1e-15);
  expectKkt(qp, solver);

  Qp two = makeQp(MatrixXd::Identity(2, 2), VectorXd::Zero(2));
  two.A_eq = (MatrixXd(1, 2) << 1.0, 1.0).finished();
  two.b_eq = VectorXd::Constant(1, 2.0);
  two.D = (MatrixXd(1, 2) << 1.0, 0.0).finished();
  two.f = VectorXd::Constant(1, 0.5);
  ASSERT_EQ(solve(solver, two), QpStatus::kOptimal);
  EXPECT_LT((solver.x() - Eigen::Vector2d(0.5, 1.5)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(solver.y_eq()(0), -1.5, 1e-15);
  EXPECT_NEAR(solver.y_in()(0), 1.0, 1e-15);
  expectKkt(two, solver);
}

TEST(DenseQpSolver, FootholdQpOfEq37) {
  // The foothold QP (Eq. 3.7, Eq. 3.8, Eq. 3.9) for four legs: costs W_corr‖ξ_i − p_corr‖² and
  // W_prev‖ξ_i − p_prev‖² give the per-leg target t_i = (w_c p_corr + w_p p_prev)/(w_c + w_p);
  // each leg's reach polygon (hexagon of inradius ρ around its hip) either contains t_i (then
  // ξ_i = t_i) or t_i lies straight beyond one edge's midpoint (then ξ_i is that midpoint).
  constexpr int kLegs = 4, kEdges = 6;
  const double w_c = 2.0, w_p = 0.5, rho = 0.15;
  const Eigen::Vector2d hips[kLegs] = {{0.3, 0.2}, {0.3, -0.2}, {-0.3, 0.2}, {-0.3, -0.2}};
  // Legs 0 and 2 have targets inside; legs 1 and 3 beyond edges 1 and 4.
  Eigen::Vector2d targets[kLegs];
  const auto normal = [](int e) {
    const double angle = 2.0 * std::numbers::pi * e / kEdges;
    return Eigen::Vector2d(std::cos(angle), std::sin(angle));
  };
  targets[0] = hips[0] + Eigen::Vector2d(0.05, -0.03);
  targets[1] = hips[1] + 0.4 * normal(1);
  targets[2] = hips[2] + Eigen::Vector2d(-0.02, 0.08);
  targets[3] = hips[3] + 0.2 * normal(4);
  MatrixXd H = MatrixXd::Zero(2 * kLegs, 2 * kLegs);
  VectorXd g(2 * kLegs);
  MatrixXd D(kLegs * kEdges, 2 * kLegs);
  D.setZero();
  VectorXd f(kLegs * kEdges);
  for (int i = 0; i < kLegs; ++i) {
    // Split each target into a corrected and a previous foothold with the same weighted mean.
    const Eigen::Vector2d p_prev = targets[i] + Eigen::Vector2d(0.1, -0.05);
    const Eigen::Vector2d p_corr = ((w_c + w_p) * targets[i] - w_p * p_prev) / w_c;
    H.block<2, 2>(2 * i, 2 * i) = (w_c + w_p) * Eigen::Matrix2d::Identity();  // Eq. 3.8 + 3.9
    g.segment<2>(2 * i) = -w_c * p_corr - w_p * p_prev;
    for (int e = 0; e < kEdges; ++e) {
      D.block<1, 2>(i * kEdges + e, 2 * i) = normal(e).transpose();
      f(i * kEdges + e) = normal(e).dot(hips[i]) + rho;
    }
  }
  Qp qp{H, g, MatrixXd(0, 2 * kLegs), VectorXd(0), D, f};
  DenseQpSolver solver(2 * kLegs, 0, kLegs * kEdges);
  ASSERT_EQ(solve(solver, qp), QpStatus::kOptimal);
  const Eigen::Vector2d expected[kLegs] = {targets[0], hips[1] + rho * normal(1), targets[2],
                                           hips[3] + rho * normal(4)};
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_LT((solver.x().segment<2>(2 * i) - expected[i]).norm(), 1e-14) << "leg " << i;
  }
  EXPECT_EQ(solver.activeSet().size(), 2u);
  EXPECT_TRUE(solver.isInequalityActive(1 * kEdges + 1));
  EXPECT_TRUE(solver.isInequalityActive(3 * kEdges + 4));
  expectKkt(qp, solver);
}

TEST(DenseQpSolver, DetectsInfeasibility) {
  // Contradictory constraints have no feasible point: x ≤ 0 with x ≥ 1; inconsistent
  // equalities; an equality outside an inequality; a random polytope cut by a half-space
  // that excludes it.
  DenseQpSolver solver(10, 3, 30);
  Qp a = makeQp(MatrixXd::Identity(1, 1), VectorXd::Zero(1));
  a.D = (MatrixXd(2, 1) << 1.0, -1.0).finished();
  a.f = (VectorXd(2) << 0.0, -1.0).finished();
  EXPECT_EQ(solve(solver, a), QpStatus::kInfeasible);

  Qp b = makeQp(MatrixXd::Identity(2, 2), VectorXd::Zero(2));
  b.A_eq = (MatrixXd(2, 2) << 1.0, 1.0, 2.0, 2.0).finished();
  b.b_eq = (VectorXd(2) << 1.0, 3.0).finished();
  EXPECT_EQ(solve(solver, b), QpStatus::kInfeasible);

  Qp c = makeQp(MatrixXd::Identity(2, 2), VectorXd::Zero(2));
  c.A_eq = (MatrixXd(1, 2) << 1.0, 0.0).finished();
  c.b_eq = VectorXd::Constant(1, 2.0);
  c.D = (MatrixXd(1, 2) << 2.0, 0.0).finished();
  c.f = VectorXd::Constant(1, 2.0);
  EXPECT_EQ(solve(solver, c), QpStatus::kInfeasible);

  // A random feasible problem plus a pair of rows that sandwich an empty slab.
  std::mt19937 rng(5);
  testing::RandomQpOptions o;
  o.n = 10;
  o.m_eq = 3;
  o.m_in = 20;
  auto r = testing::makeRandomQp(rng, o);
  Qp d{r.H, r.g, r.A_eq, r.b_eq, MatrixXd(22, 10), VectorXd(22)};
  const VectorXd dir = VectorXd::LinSpaced(10, -1.0, 1.0);
  d.D << r.D, dir.transpose(), -dir.transpose();
  d.f << r.f, 0.3, -0.31;  // dirᵀx ≤ 0.3 and dirᵀx ≥ 0.31
  EXPECT_EQ(solve(solver, d), QpStatus::kInfeasible);
  // The same problem with a non-empty slab is solved.
  d.f(21) = -0.29;
  ASSERT_EQ(solve(solver, d), QpStatus::kOptimal);
  expectKkt(d, solver, 1e-11);
}

TEST(DenseQpSolver, DegenerateDuplicatedConstraints) {
  // Duplicated (and positively scaled) copies of every constraint describe the same feasible
  // set, so the optimum must equal that of the original problem; the copies make the active
  // normals linearly dependent, which the method must skip or swap without cycling.
  std::mt19937 rng(11);
  testing::RandomQpOptions o;
  o.n = 12;
  o.m_eq = 4;
  o.m_in = 18;
  o.planted = true;
  const auto r = testing::makeRandomQp(rng, o);
  Qp base{r.H, r.g, r.A_eq, r.b_eq, r.D, r.f};
  DenseQpSolver solver(12, 12, 54);
  ASSERT_EQ(solve(solver, base), QpStatus::kOptimal);
  const VectorXd x_base = solver.x();
  EXPECT_LT((x_base - r.x_feasible).cwiseAbs().maxCoeff(), 1e-11);

  Qp dup{r.H, r.g, MatrixXd(12, 12), VectorXd(12), MatrixXd(54, 12), VectorXd(54)};
  dup.A_eq << r.A_eq, 3.0 * r.A_eq, -r.A_eq;
  dup.b_eq << r.b_eq, 3.0 * r.b_eq, -r.b_eq;
  dup.D << r.D, r.D, 1e3 * r.D;
  dup.f << r.f, r.f, 1e3 * r.f;
  ASSERT_EQ(solve(solver, dup), QpStatus::kOptimal);
  EXPECT_LT((solver.x() - x_base).cwiseAbs().maxCoeff(), 1e-11);
  EXPECT_LE(static_cast<int>(solver.activeSet().size()), 12);
  expectKkt(dup, solver, 1e-11);
  // The redundant equalities are left out of the active set with zero multipliers.
  for (int i = 4; i < 12; ++i) EXPECT_EQ(solver.y_eq()(i), 0.0);
}

TEST(DenseQpSolver, DegenerateVertex) {
  // Three constraints through the optimum (1, 1) in the plane: x0 ≤ 1, x1 ≤ 1, x0 + x1 ≤ 2,
  // target (2, 3). The multipliers are not unique; x is, and the KKT conditions must hold.
  Qp qp = makeQp(MatrixXd::Identity(2, 2), Eigen::Vector2d(-2.0, -3.0));
  qp.D = (MatrixXd(3, 2) << 1.0, 0.0, 0.0, 1.0, 1.0, 1.0).finished();
  qp.f = Eigen::Vector3d(1.0, 1.0, 2.0);
  DenseQpSolver solver(2, 0, 3);
  ASSERT_EQ(solve(solver, qp), QpStatus::kOptimal);
  EXPECT_LT((solver.x() - Eigen::Vector2d(1.0, 1.0)).cwiseAbs().maxCoeff(), 1e-15);
  expectKkt(qp, solver);
  // More consistent equalities than variables: two of them are redundant.
  Qp eq = makeQp(MatrixXd::Identity(2, 2), VectorXd::Zero(2));
  eq.A_eq = (MatrixXd(4, 2) << 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 2.0, -1.0).finished();
  eq.b_eq = Eigen::Vector4d(1.0, 2.0, 3.0, 0.0);
  DenseQpSolver eq_solver(2, 4, 0);
  ASSERT_EQ(solve(eq_solver, eq), QpStatus::kOptimal);
  EXPECT_LT((eq_solver.x() - Eigen::Vector2d(1.0, 2.0)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(eq_solver.activeSet().size(), 2u);
  expectKkt(eq, eq_solver);
}

TEST(DenseQpSolver, SinglePointFeasibleSetAtTheOrigin) {
  // Rows D x ≤ 0 whose normals positively span Rⁿ (random rows plus minus their sum) leave x = 0
  // as the only feasible point, so the optimum is x = 0 for any g; likewise redundant equalities
  // A x = 0 with more rows than n. Here |f| + ‖d‖‖x‖ → 0, so a tolerance relative to the
  // current iterate alone calls the 1e-17 rounding of x a violation ("infeasible", or cycling);
  // this is the degenerate vertex a whole-body controller's higher priorities hand down.
  std::mt19937 rng(8);
  std::normal_distribution<double> normal(0.0, 1.0);
  int failures = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + trial % 5;
    const int m = n + 1 + trial % 3;
    const bool equalities = trial % 4 == 3;
    Qp qp = makeQp(randomSpd(n, static_cast<unsigned>(100 + trial)), VectorXd::Zero(n));
    for (int j = 0; j < n; ++j) qp.g(j) = normal(rng);
    MatrixXd rows(m, n);
    for (int i = 0; i < m - 1; ++i) {
      for (int j = 0; j < n; ++j) rows(i, j) = normal(rng);
    }
    rows.row(m - 1) = -rows.topRows(m - 1).colwise().sum();
    if (equalities) {
      qp.A_eq = rows;
      qp.b_eq = VectorXd::Zero(m);
    } else {
      qp.D = rows;
      qp.f = VectorXd::Zero(m);
    }
    DenseQpSolver solver(n, m, m);
    const QpStatus status = solve(solver, qp);
    if (status != QpStatus::kOptimal) {
      ++failures;
      continue;
    }
    EXPECT_LT(solver.x().norm(), 1e-12) << "trial " << trial;
    expectKkt(qp, solver, 1e-10);
  }
  EXPECT_EQ(failures, 0);
}

TEST(DenseQpSolver, RowScalingDoesNotChangeTheSolution) {
  // Multiplying a constraint row and its bound by a positive factor changes neither the set nor
  // the optimum; the multiplier scales by the inverse factor.
  std::mt19937 rng(21);
  testing::RandomQpOptions o;
  o.n = 15;
  o.m_eq = 5;
  o.m_in = 30;
  const auto r = testing::makeRandomQp(rng, o);
  Qp qp{r.H, r.g, r.A_eq, r.b_eq, r.D, r.f};
  DenseQpSolver solver(15, 5, 30);
  ASSERT_EQ(solve(solver, qp), QpStatus::kOptimal);
  const VectorXd x = solver.x(), y_in = solver.y_in();
  Qp scaled = qp;
  for (int j = 0; j < 30; ++j) {
    const double s = std::pow(10.0, (j % 7) - 3);  // 1e-3 .. 1e3
    scaled.D.row(j) *= s;
    scaled.f(j) *= s;
  }
  ASSERT_EQ(solve(solver, scaled), QpStatus::kOptimal);
  EXPECT_LT((solver.x() - x).cwiseAbs().maxCoeff(), 1e-12);
  for (int j = 0; j < 30; ++j) {
    EXPECT_NEAR(solver.y_in()(j) * std::pow(10.0, (j % 7) - 3), y_in(j), 1e-10);
  }
}

TEST(DenseQpSolver, FactorPathsGiveTheSameOptimum) {
  // solve(H, …), solve(factor from H), solve(factor from L) and solve(factor from L⁻ᵀ) are the
  // same problem: results agree to rounding.
  std::mt19937 rng(31);
  testing::RandomQpOptions o;
  o.n = 20;
  o.m_eq = 6;
  o.m_in = 35;
  const auto r = testing::makeRandomQp(rng, o);
  DenseQpSolver solver(20, 6, 35);
  ASSERT_EQ(solver.solve(r.H, r.g, r.A_eq, r.b_eq, r.D, r.f), QpStatus::kOptimal);
  const VectorXd x = solver.x();
  const double objective = solver.objective();
  HessianFactor from_H(20), from_L(20), from_J0(20);
  ASSERT_EQ(from_H.compute(r.H), QpStatus::kOptimal);
  ASSERT_EQ(from_L.setCholeskyFactor(r.H.llt().matrixL().toDenseMatrix()), QpStatus::kOptimal);
  ASSERT_EQ(from_J0.setInverseCholeskyFactor(from_H.J0()), QpStatus::kOptimal);
  for (const HessianFactor* factor : {&from_H, &from_L, &from_J0}) {
    ASSERT_EQ(solver.solve(*factor, r.g, r.A_eq, r.b_eq, r.D, r.f), QpStatus::kOptimal);
    EXPECT_LT((solver.x() - x).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_NEAR(solver.objective(), objective, 1e-12 * std::abs(objective));
  }
}

TEST(DenseQpSolver, ReusedAcrossSizesAndFedBlocks) {
  // One solver object handles problems of different sizes bit-identically to a fresh solver,
  // and blocks of larger column-major matrices are accepted in place (Eigen::Ref).
  DenseQpSolver shared(30, 10, 60);
  for (int n : {25, 3, 30, 8}) {
    std::mt19937 rng(40 + n);
    testing::RandomQpOptions o;
    o.n = n;
    o.m_eq = n / 3;
    o.m_in = 2 * n;
    const auto r = testing::makeRandomQp(rng, o);
    DenseQpSolver fresh(n, o.m_eq, o.m_in);
    ASSERT_EQ(fresh.solve(r.H, r.g, r.A_eq, r.b_eq, r.D, r.f), QpStatus::kOptimal);
    ASSERT_EQ(shared.solve(r.H, r.g, r.A_eq, r.b_eq, r.D, r.f), QpStatus::kOptimal);
    EXPECT_EQ(VectorXd(shared.x()), VectorXd(fresh.x()));
    EXPECT_EQ(VectorXd(shared.y_in()), VectorXd(fresh.y_in()));
    EXPECT_EQ(shared.iterations(), fresh.iterations());

    // The same data embedded in a larger matrix [H A_eqᵀ Dᵀ; ...] and passed as blocks.
    MatrixXd big = MatrixXd::Random(n + o.m_eq + o.m_in + 2, n + 3);
    big.block(1, 2, n, n) = r.H;
    big.block(1 + n, 2, o.m_eq, n) = r.A_eq;
    big.block(1 + n + o.m_eq, 2, o.m_in, n) = r.D;
    MatrixXd vectors(n + o.m_eq + o.m_in, 2);
    vectors.col(1) << r.g, r.b_eq, r.f;
    ASSERT_EQ(shared.solve(big.block(1, 2, n, n), vectors.col(1).head(n),
                           big.block(1 + n, 2, o.m_eq, n), vectors.col(1).segment(n, o.m_eq),
                           big.block(1 + n + o.m_eq, 2, o.m_in, n), vectors.col(1).tail(o.m_in)),
              QpStatus::kOptimal);
    EXPECT_EQ(VectorXd(shared.x()), VectorXd(fresh.x()));
  }
}

TEST(DenseQpSolver, IterationLimit) {
  // The box problem needs one iteration per active bound (5 here); a limit of 2 stops it.
  const int n = 5;
  Qp qp = makeQp(MatrixXd::Identity(n, n), VectorXd::Constant(n, -3.0));
  qp.D = MatrixXd::Identity(n, n);
  qp.f = VectorXd::Ones(n);
  QpSettings settings;
  settings.max_iterations = 2;
  DenseQpSolver solver(n, 0, n, settings);
  EXPECT_EQ(solve(solver, qp), QpStatus::kMaxIterations);
  EXPECT_EQ(solver.iterations(), 2);
  settings.max_iterations = 0;  // automatic
  solver.setSettings(settings);
  ASSERT_EQ(solve(solver, qp), QpStatus::kOptimal);
  EXPECT_EQ(solver.iterations(), n);
}

TEST(DenseQpSolver, NotConvexAndRegularization) {
  // An indefinite or singular H is refused (kNotConvex); with a Tikhonov term rho the
  // semi-definite problem min ½x0² − x0 s.t. x1 ≥ 1 is solved with x = (1/(1+rho), 1).
  Qp qp = makeQp(Eigen::Vector2d(1.0, -1.0).asDiagonal(), Eigen::Vector2d(-1.0, 0.0));
  qp.D = (MatrixXd(1, 2) << 0.0, -1.0).finished();
  qp.f = VectorXd::Constant(1, -1.0);
  DenseQpSolver solver(2, 0, 1);
  EXPECT_EQ(solve(solver, qp), QpStatus::kNotConvex);
  qp.H = Eigen::Vector2d(1.0, 0.0).asDiagonal();
  EXPECT_EQ(solve(solver, qp), QpStatus::kNotConvex);
  QpSettings settings;
  settings.regularization = 1e-8;
  solver.setSettings(settings);
  ASSERT_EQ(solve(solver, qp), QpStatus::kOptimal);
  EXPECT_NEAR(solver.x()(0), 1.0 / (1.0 + 1e-8), 1e-15);
  EXPECT_NEAR(solver.x()(1), 1.0, 1e-15);
  EXPECT_NEAR(solver.y_in()(0), 1e-8, 1e-15);  // stationarity of the regularized x1 term
}

TEST(DenseQpSolver, NonFiniteInputAndSizeErrors) {
  // NaN data is a numerical failure, not a crash; inconsistent sizes are programming errors.
  Qp qp = makeQp(MatrixXd::Identity(3, 3), VectorXd::Zero(3));
  qp.D = MatrixXd::Identity(3, 3);
  qp.f = VectorXd::Ones(3);
  qp.f(1) = std::numeric_limits<double>::quiet_NaN();
  DenseQpSolver solver(3, 1, 3);
  EXPECT_EQ(solve(solver, qp), QpStatus::kNumericalFailure);
  qp.f(1) = 1.0;
  qp.g(0) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(solve(solver, qp), QpStatus::kNumericalFailure);
  qp.g(0) = 0.0;
  EXPECT_EQ(solve(solver, qp), QpStatus::kOptimal);
  EXPECT_THROW(solver.solve(MatrixXd::Identity(4, 4), VectorXd::Zero(4), qp.A_eq, qp.b_eq,
                            MatrixXd(0, 4), VectorXd(0)),
               std::invalid_argument);  // n > n_max
  EXPECT_THROW(solver.solve(qp.H, qp.g, MatrixXd::Ones(2, 3), VectorXd::Ones(2), qp.D, qp.f),
               std::invalid_argument);  // m_eq > m_eq_max
  EXPECT_THROW(solver.solve(qp.H, qp.g, qp.A_eq, qp.b_eq, qp.D, VectorXd::Ones(2)),
               std::invalid_argument);  // f size
  EXPECT_THROW(solver.solve(qp.H, qp.g, qp.A_eq, qp.b_eq, MatrixXd::Ones(3, 2), qp.f),
               std::invalid_argument);  // D columns
  HessianFactor never_computed(3);
  EXPECT_THROW(solver.solve(never_computed, qp.g, qp.A_eq, qp.b_eq, qp.D, qp.f),
               std::invalid_argument);
}

}  // namespace
}  // namespace stride::qp
