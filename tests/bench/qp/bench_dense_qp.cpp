// lib/qp on the problem sizes of the per-tick controllers: the foothold QP (Eq. 3.7, 8
// variables, 4 legs × 6 reach-polygon edges), the whole-body controller's QPs (30 variables with
// 18 equalities and 40 inequalities; 42 with 30 and 60) and a com-plan SQP step (108 variables,
// 150 constraints, the size issue 7 quotes SLSQP at ~43 ms for, and 288 variables), plus the
// sizes lib/foothold and lib/wbc solve per tick (foothold with octagons and safety half-planes,
// 8/0/34; the WBC's QPs after equality elimination, 12/0/44, 6/0/44, 12/0/34). Each is solved
// with the Hessian factorized in the call (solve(H, …)) and with a factor computed once
// (solve(HessianFactor, …), the constant-Hessian path). NLopt's SLSQP on the 108-variable problem
// is measured beside it. Problems are built outside the timed loop, with fixed seeds.
//
// Run: bench_qp --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <nlopt.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "../../qp/random_qp.hpp"
#include "stride/qp/dense_qp_solver.hpp"

namespace stride::qp {
namespace {

using testing::RandomQp;

// Eq. 3.7, Eq. 3.8, Eq. 3.9 for four legs: weights on the corrected and previous footholds, a
// hexagonal reach polygon around each projected hip; two of the four corrected footholds lie
// outside their polygon, so two constraints are active, as when the terrain pushes footholds
// outwards.
RandomQp footholdQp() {
  constexpr int kLegs = 4, kEdges = 6;
  const double w_corr = 1.0, w_prev = 0.1, reach = 0.15;
  const Eigen::Vector2d hips[kLegs] = {{0.3, 0.2}, {0.3, -0.2}, {-0.3, 0.2}, {-0.3, -0.2}};
  const Eigen::Vector2d offsets[kLegs] = {{0.05, 0.02}, {0.25, -0.1}, {-0.02, 0.04}, {-0.3, -0.2}};
  RandomQp qp;
  qp.H = Eigen::MatrixXd::Zero(2 * kLegs, 2 * kLegs);
  qp.g.resize(2 * kLegs);
  qp.A_eq.resize(0, 2 * kLegs);
  qp.b_eq.resize(0);
  qp.D = Eigen::MatrixXd::Zero(kLegs * kEdges, 2 * kLegs);
  qp.f.resize(kLegs * kEdges);
  for (int i = 0; i < kLegs; ++i) {
    const Eigen::Vector2d p_corr = hips[i] + offsets[i];
    const Eigen::Vector2d p_prev = hips[i];
    qp.H.block<2, 2>(2 * i, 2 * i) = (w_corr + w_prev) * Eigen::Matrix2d::Identity();
    qp.g.segment<2>(2 * i) = -w_corr * p_corr - w_prev * p_prev;
    for (int e = 0; e < kEdges; ++e) {
      const double angle = 2.0 * std::numbers::pi * (e + 0.5) / kEdges;
      const Eigen::Vector2d normal(std::cos(angle), std::sin(angle));
      qp.D.block<1, 2>(i * kEdges + e, 2 * i) = normal.transpose();
      qp.f(i * kEdges + e) = normal.dot(hips[i]) + reach;
    }
  }
  return qp;
}

// The foothold QP exactly as lib/foothold builds it (FootholdQp): four legs, the default
// octagonal reach polygon of inner radius 0.2 m around each projected hip (32 rows) and one
// safety half-plane per front leg (an unsafe strip ahead, 3.3.4), the corrected front footholds
// beyond the strip's far side and out of reach, so reach rows and half-planes are active.
RandomQp footholdQpAsPlanned() {
  constexpr int kLegs = 4, kEdges = 8, kHalfPlanes = 2;
  const double w_corr = 1.0, w_prev = 0.1, reach = 0.2;
  const Eigen::Vector2d hips[kLegs] = {{0.3, 0.2}, {0.3, -0.2}, {-0.3, 0.2}, {-0.3, -0.2}};
  const Eigen::Vector2d corr[kLegs] = {{0.55, 0.22}, {0.52, -0.25}, {-0.28, 0.2}, {-0.3, -0.2}};
  RandomQp qp;
  qp.H = Eigen::MatrixXd::Zero(2 * kLegs, 2 * kLegs);
  qp.g.resize(2 * kLegs);
  qp.A_eq.resize(0, 2 * kLegs);
  qp.b_eq.resize(0);
  qp.D = Eigen::MatrixXd::Zero(kLegs * kEdges + kHalfPlanes, 2 * kLegs);
  qp.f.resize(kLegs * kEdges + kHalfPlanes);
  for (int i = 0; i < kLegs; ++i) {
    qp.H.block<2, 2>(2 * i, 2 * i) = (w_corr + w_prev) * Eigen::Matrix2d::Identity();
    qp.g.segment<2>(2 * i) = -w_corr * corr[i] - w_prev * hips[i];
    for (int e = 0; e < kEdges; ++e) {
      const double angle = 2.0 * std::numbers::pi * e / kEdges;
      const Eigen::Vector2d normal(std::cos(angle), std::sin(angle));
      qp.D.block<1, 2>(i * kEdges + e, 2 * i) = normal.transpose();
      qp.f(i * kEdges + e) = normal.dot(hips[i]) + reach;
    }
  }
  // Front feet stay beyond x = 0.42 (the strip ends at 0.37, margin 0.05): -x <= -0.42.
  for (int k = 0; k < kHalfPlanes; ++k) {
    qp.D(kLegs * kEdges + k, 2 * k) = -1.0;
    qp.f(kLegs * kEdges + k) = -0.42;
  }
  return qp;
}

RandomQp randomQp(int n, int m_eq, int m_in, unsigned seed) {
  std::mt19937 rng(seed);
  testing::RandomQpOptions o;
  o.n = n;
  o.m_eq = m_eq;
  o.m_in = m_in;
  o.log10_condition = 3.0;
  o.g_scale = 1.0;  // unconstrained minimum near the feasible set: a moderate active set
  return testing::makeRandomQp(rng, o);
}

RandomQp problem(int which) {
  switch (which) {
    case 0:
      return footholdQp();
    case 1:
      return randomQp(30, 18, 40, 1);
    case 2:
      return randomQp(42, 30, 60, 2);
    case 3:
      return randomQp(108, 30, 120, 3);
    case 4:
      return randomQp(288, 60, 240, 4);
    case 5:
      return footholdQpAsPlanned();
    case 6:
      return randomQp(12, 0, 44, 6);
    case 7:
      return randomQp(6, 0, 44, 7);
    default:
      return randomQp(12, 0, 34, 8);
  }
}

void setLabel(benchmark::State& state, const RandomQp& qp, const DenseQpSolver& solver) {
  state.counters["n"] = static_cast<double>(qp.g.size());
  state.counters["m_eq"] = static_cast<double>(qp.A_eq.rows());
  state.counters["m_in"] = static_cast<double>(qp.D.rows());
  state.counters["active"] = static_cast<double>(solver.activeSet().size());
  state.counters["qp_iter"] = solver.iterations();
}

void BM_DenseQpFactorizeEachSolve(benchmark::State& state) {
  const RandomQp qp = problem(static_cast<int>(state.range(0)));
  DenseQpSolver solver(static_cast<int>(qp.g.size()), static_cast<int>(qp.A_eq.rows()),
                       static_cast<int>(qp.D.rows()));
  for (auto _ : state) {
    const QpStatus status = solver.solve(qp.H, qp.g, qp.A_eq, qp.b_eq, qp.D, qp.f);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(solver.x().data());
  }
  if (solver.status() != QpStatus::kOptimal) state.SkipWithError("not optimal");
  setLabel(state, qp, solver);
}

void BM_DenseQpConstantHessian(benchmark::State& state) {
  const RandomQp qp = problem(static_cast<int>(state.range(0)));
  DenseQpSolver solver(static_cast<int>(qp.g.size()), static_cast<int>(qp.A_eq.rows()),
                       static_cast<int>(qp.D.rows()));
  HessianFactor factor(static_cast<int>(qp.g.size()));
  if (factor.compute(qp.H) != QpStatus::kOptimal) state.SkipWithError("factorization failed");
  for (auto _ : state) {
    const QpStatus status = solver.solve(factor, qp.g, qp.A_eq, qp.b_eq, qp.D, qp.f);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(solver.x().data());
  }
  if (solver.status() != QpStatus::kOptimal) state.SkipWithError("not optimal");
  setLabel(state, qp, solver);
}

void BM_HessianFactorCompute(benchmark::State& state) {
  const RandomQp qp = problem(static_cast<int>(state.range(0)));
  HessianFactor factor(static_cast<int>(qp.g.size()));
  for (auto _ : state) {
    benchmark::DoNotOptimize(factor.compute(qp.H));
    benchmark::DoNotOptimize(factor.J0().data());
  }
  state.counters["n"] = static_cast<double>(qp.g.size());
}

// ---- NLopt SLSQP on the same problem, for the com-plan comparison of issue 7 ----------------

double slsqpObjective(unsigned n, const double* x, double* grad, void* data) {
  const auto& qp = *static_cast<const RandomQp*>(data);
  const Eigen::Map<const Eigen::VectorXd> xv(x, n);
  const Eigen::VectorXd Hx = qp.H * xv;
  if (grad != nullptr) Eigen::Map<Eigen::VectorXd>(grad, n) = Hx + qp.g;
  return 0.5 * xv.dot(Hx) + qp.g.dot(xv);
}

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

void slsqpEqualities(unsigned m, double* result, unsigned n, const double* x, double* grad,
                     void* data) {
  const auto& qp = *static_cast<const RandomQp*>(data);
  Eigen::Map<Eigen::VectorXd>(result, m) =
      qp.A_eq * Eigen::Map<const Eigen::VectorXd>(x, n) - qp.b_eq;
  if (grad != nullptr) Eigen::Map<RowMajor>(grad, m, n) = qp.A_eq;
}

void slsqpInequalities(unsigned m, double* result, unsigned n, const double* x, double* grad,
                       void* data) {
  const auto& qp = *static_cast<const RandomQp*>(data);
  Eigen::Map<Eigen::VectorXd>(result, m) = qp.D * Eigen::Map<const Eigen::VectorXd>(x, n) - qp.f;
  if (grad != nullptr) Eigen::Map<RowMajor>(grad, m, n) = qp.D;
}

void BM_NloptSlsqp(benchmark::State& state) {
  RandomQp qp = problem(static_cast<int>(state.range(0)));
  const int n = static_cast<int>(qp.g.size());
  const std::vector<double> tol_eq(qp.A_eq.rows(), 1e-10), tol_in(qp.D.rows(), 1e-10);
  nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, n);
  nlopt_set_min_objective(opt, slsqpObjective, &qp);
  if (qp.A_eq.rows() > 0) {
    nlopt_add_equality_mconstraint(opt, qp.A_eq.rows(), slsqpEqualities, &qp, tol_eq.data());
  }
  nlopt_add_inequality_mconstraint(opt, qp.D.rows(), slsqpInequalities, &qp, tol_in.data());
  nlopt_set_ftol_rel(opt, 1e-10);
  nlopt_set_xtol_rel(opt, 1e-8);
  nlopt_set_maxeval(opt, 2000);
  std::vector<double> x(n);
  double f_min = 0.0;
  for (auto _ : state) {
    std::fill(x.begin(), x.end(), 0.0);
    benchmark::DoNotOptimize(nlopt_optimize(opt, x.data(), &f_min));
    benchmark::DoNotOptimize(x.data());
  }
  nlopt_destroy(opt);
  state.counters["n"] = n;
}

// Arguments: 0 foothold (8/0/24), 1 WBC (30/18/40), 2 WBC (42/30/60), 3 com-plan (108/30/120),
// 4 com-plan (288/60/240); the sizes lib/foothold and lib/wbc actually solve per tick:
// 5 foothold as planned (8/0/34: octagons + two safety half-planes), and the WBC's QPs after a
// hard priority's equalities are eliminated (lib/wbc/README.md): 6 four stance legs, priority
// 1-2 (12/0/44), 7 four legs, priority 3 (6/0/44), 8 two stance legs (12/0/34).
BENCHMARK(BM_DenseQpFactorizeEachSolve)->DenseRange(0, 8)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DenseQpConstantHessian)->DenseRange(0, 8)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HessianFactorCompute)->DenseRange(0, 8)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NloptSlsqp)->Arg(0)->Arg(1)->Arg(3)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace stride::qp
