#include "stride/motion/sqp_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "stride/motion/slsqp_solver.hpp"
#include "stride/qp/dense_qp_solver.hpp"
#include "stride/qp/hessian_factor.hpp"

namespace stride::motion {

struct SqpSolver::Workspace {
  std::unique_ptr<qp::DenseQpSolver> qp;
  std::unique_ptr<qp::HessianFactor> factor;
  MatrixX J, D, A_eq, Hk;
  VectorX c, c_trial, f, b_eq, x_trial, d, grad, gk;
  std::vector<int> hard, soft;

  void reserve(int n, int m) {
    if (!qp || qp->maxVariables() < n || qp->maxInequalities() < m) {
      qp = std::make_unique<qp::DenseQpSolver>(n, 0, m);
      factor = std::make_unique<qp::HessianFactor>(n);
    }
  }
};

SqpSolver::SqpSolver() : w_(std::make_unique<Workspace>()) {}
SqpSolver::~SqpSolver() = default;
SqpSolver::SqpSolver(SqpSolver&&) noexcept = default;
SqpSolver& SqpSolver::operator=(SqpSolver&&) noexcept = default;

namespace {

constexpr double kProximalScale = 1e-10;

// l1 norm of the hard rows' violation.
double hardViolation(const MotionProblem& p, const VectorX& c, bool max_norm) {
  double v = 0.0;
  for (int i = 0; i < static_cast<int>(c.size()); ++i) {
    if (p.rows()[i].penalty > 0.0 || c(i) >= 0.0) continue;
    v = max_norm ? std::max(v, -c(i)) : v - c(i);
  }
  return v;
}

// Max violation of the rows that were hard when the problem was built (relaxed ones included).
double builtHardViolation(const MotionProblem& p, const VectorX& c) {
  double v = 0.0;
  for (int i = 0; i < static_cast<int>(c.size()); ++i) {
    const InequalityRow& r = p.rows()[i];
    if ((r.penalty == 0.0 || r.relaxed) && c(i) < 0.0) v = std::max(v, -c(i));
  }
  return v;
}

// The rows the elastic mode may relax: the legs' reach and the final box, what a motion can
// miss by a little and still be walked. The ZMP and normal-force rows are the motion's balance:
// a plan that breaks them tips the robot over, and is worse than the previous plan.
bool relaxable(const InequalityRow& r) {
  return r.type == RowType::kKinematicMin || r.type == RowType::kKinematicMax ||
         r.type == RowType::kFinalBox;
}

// Elastic mode, one escalation: first the relaxable hard rows violated at the current point (a
// foot out of reach: what makes the linearization infeasible), then every relaxable hard row.
// Returns false when nothing is left to relax.
bool relaxForInfeasibleQp(MotionProblem& p, const VectorX& c, double weight) {
  if (!(weight > 0.0)) return false;
  bool relaxed = false;
  const int m = static_cast<int>(c.size());
  for (int i = 0; i < m; ++i) {
    if (p.rows()[i].penalty == 0.0 && relaxable(p.rows()[i]) && c(i) < 0.0) {
      p.relaxRow(i, weight);
      relaxed = true;
    }
  }
  if (relaxed) return true;
  for (int i = 0; i < m; ++i) {
    if (p.rows()[i].penalty == 0.0 && relaxable(p.rows()[i])) {
      p.relaxRow(i, weight);
      relaxed = true;
    }
  }
  return relaxed;
}

}  // namespace

SolveInfo SqpSolver::solve(MotionProblem& problem, VectorX& x, const MotionConfig& config) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  SolveInfo info;
  info.solver = "sqp";
  fillProblemCounts(problem, info);
  Workspace& w = *w_;
  const int n = problem.variables();
  const int m = problem.inequalities();
  const std::vector<InequalityRow>& rows = problem.rows();
  const auto splitRows = [&] {
    w.hard.clear();
    w.soft.clear();
    for (int i = 0; i < m; ++i) (rows[i].penalty > 0.0 ? w.soft : w.hard).push_back(i);
  };
  splitRows();
  int m_hard = static_cast<int>(w.hard.size());
  w.reserve(n, m_hard);
  bool relaxed = false;
  w.A_eq.resize(0, n);
  w.b_eq.resize(0);
  const double rho = 1e-12 * std::max(1.0, problem.hessian().diagonal().maxCoeff());

  problem.evaluateInequalities(x, w.c, &w.J);
  double mu = 0.0;
  info.status = SolveStatus::kMaxIterations;
  for (int it = 0; it < config.max_iterations; ++it) {
    if (config.time_limit > 0.0 &&
        std::chrono::duration<double>(Clock::now() - t0).count() > config.time_limit) {
      info.status = SolveStatus::kTimeLimit;
      break;
    }
    // QP model at x: the exact quadratic cost; the softened rows' penalty w max(0, -h)^2 by its
    // Gauss-Newton model w (h + J (x_new - x))^2 on the rows violated at x; the hard rows
    // linearized, c + J (x_new - x) >= 0, i.e. D x_new <= f.
    w.Hk = problem.hessian();
    w.gk = problem.linearCost();
    for (int i : w.soft) {
      if (problem.penaltyResidual(i, w.c(i)) == 0.0 && !rows[i].two_sided) continue;
      const double wt = rows[i].penalty;
      const double r0 = w.c(i) - w.J.row(i).dot(x);
      w.Hk.noalias() += 2.0 * wt * w.J.row(i).transpose() * w.J.row(i);
      w.gk += 2.0 * wt * r0 * w.J.row(i).transpose();
    }
    // When H_k is singular to working precision, a proximal (Levenberg-Marquardt) term
    // (rho_k/2) ||x_new - x||^2 relative to its largest diagonal: the Gauss-Newton terms of the
    // ZMP rows on a 20 ms segment reach 1e9 while the cost's flattest direction is 1e-5, beyond a
    // double's precision for a Cholesky factor. Being proximal it vanishes at a KKT point: it
    // damps the steps, not the solution. Only then: it slows convergence along flat directions.
    bool factored = w.factor->compute(w.Hk, rho) == qp::QpStatus::kOptimal;
    if (!factored) {
      const double rho_k = std::max(rho, kProximalScale * w.Hk.diagonal().maxCoeff());
      w.gk -= rho_k * x;
      factored = w.factor->compute(w.Hk, rho_k) == qp::QpStatus::kOptimal;
    }
    if (!factored) {
      info.status = SolveStatus::kFailed;
      break;
    }
    w.D.resize(m_hard, n);
    w.f.resize(m_hard);
    for (int r = 0; r < m_hard; ++r) {
      const int i = w.hard[r];
      w.D.row(r) = -w.J.row(i);
      w.f(r) = w.c(i) - w.J.row(i).dot(x);
    }
    const qp::QpStatus qs = w.qp->solve(*w.factor, w.gk, w.A_eq, w.b_eq, w.D, w.f);
    info.qp_iterations += static_cast<std::uint32_t>(w.qp->iterations());
    ++info.iterations;
    if (qs == qp::QpStatus::kInfeasible &&
        relaxForInfeasibleQp(problem, w.c, config.elastic_weight)) {
      // The model changed (softened rows, a larger penalty): the merit's penalty restarts.
      relaxed = true;
      splitRows();
      m_hard = static_cast<int>(w.hard.size());
      mu = 0.0;
      continue;
    }
    if (qs != qp::QpStatus::kOptimal) {
      info.status = qs == qp::QpStatus::kInfeasible      ? SolveStatus::kInfeasible
                    : qs == qp::QpStatus::kMaxIterations ? SolveStatus::kMaxIterations
                                                         : SolveStatus::kFailed;
      break;
    }
    w.d = w.qp->x() - x;
    // l1 merit on the hard rows with a penalty above every multiplier (exact penalty).
    const double y_max = m_hard > 0 ? w.qp->y_in().maxCoeff() : 0.0;
    mu = std::max(mu, 1.1 * y_max + 1e-6);
    w.grad.noalias() = problem.hessian() * x;
    w.grad += problem.linearCost();
    problem.addPenaltyGradient(w.c, w.J, w.grad);
    const double viol = hardViolation(problem, w.c, false);
    const double phi = problem.quadraticCost(x) + problem.penalty(w.c) + mu * viol;
    const double slope = w.grad.dot(w.d) - mu * viol;
    double alpha = 1.0, best_alpha = 0.0, best_phi = phi;
    bool accepted = false;
    for (int ls = 0; ls < 12; ++ls) {
      w.x_trial = x + alpha * w.d;
      problem.evaluateInequalities(w.x_trial, w.c_trial, nullptr);
      const double phi_trial = problem.quadraticCost(w.x_trial) + problem.penalty(w.c_trial) +
                               mu * hardViolation(problem, w.c_trial, false);
      if (phi_trial <= phi + 1e-4 * alpha * std::min(slope, 0.0) + 1e-14 * std::abs(phi)) {
        accepted = true;
        break;
      }
      if (phi_trial < best_phi) {
        best_phi = phi_trial;
        best_alpha = alpha;
      }
      alpha *= 0.5;
    }
    if (!accepted) alpha = best_alpha;  // the best decrease found, possibly none
    const double qp_step = w.d.cwiseAbs().maxCoeff();
    if (alpha == 0.0) {
      // No step decreases the merit: x is as good as this model gets.
      const bool converged = qp_step <= 1e-4 * (1.0 + x.cwiseAbs().maxCoeff()) &&
                             hardViolation(problem, w.c, true) <= config.feasibility_tolerance;
      info.status = converged ? SolveStatus::kOptimal : SolveStatus::kFailed;
      break;
    }
    x += alpha * w.d;
    problem.evaluateInequalities(x, w.c, &w.J);
    const double step = alpha * w.d.cwiseAbs().maxCoeff();
    const double violation = hardViolation(problem, w.c, true);
    // KKT test: at the QP's solution grad L(x) = -H_k d, so the merit's directional derivative
    // -slope >= d^T H_k d measures stationarity in the model's own norm, where a step's size in
    // spline coefficients does not (Gauss-Newton on ZMP rows that cannot all be met converges
    // linearly: the lateral walk's steps shrank by 0.86 per iteration for 30 iterations while
    // the merit moved by 1e-6 relative).
    const bool stationary = -slope <= config.tolerance * (1.0 + std::abs(phi));
    if ((stationary || step <= config.tolerance * (1.0 + x.cwiseAbs().maxCoeff())) &&
        violation <= config.feasibility_tolerance) {
      info.status = SolveStatus::kOptimal;
      break;
    }
  }
  info.cost = problem.quadraticCost(x) + problem.penalty(w.c);
  info.max_violation = builtHardViolation(problem, w.c);
  if (relaxed && info.max_violation > config.feasibility_tolerance &&
      (info.status == SolveStatus::kOptimal || info.status == SolveStatus::kMaxIterations ||
       info.status == SolveStatus::kTimeLimit)) {
    // The elastic solve's own optimum (or its last iterate): the least violation it found.
    info.status = SolveStatus::kRelaxed;
  } else if (info.status == SolveStatus::kOptimal &&
             info.max_violation > config.feasibility_tolerance) {
    info.status = SolveStatus::kInfeasible;
  }
  info.solve_time = std::chrono::duration<double>(Clock::now() - t0).count();
  return info;
}

}  // namespace stride::motion
