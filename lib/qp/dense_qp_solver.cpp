#include "stride/qp/dense_qp_solver.hpp"

#include <Eigen/Jacobi>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

// Notation of Goldfarb & Idnani (1983), "GI83" below. The paper writes every constraint as
// nᵀx ≥ b; ours are A_eq x = b_eq and D x ≤ f, so row a of either becomes n = −a, b = −rhs, and
// the slack s(x) = nᵀx − b = rhs − a·x is negative when the constraint is violated. With that
// sign the paper's multipliers u ≥ 0 are exactly our y (H x + g + A_eqᵀ y_eq + Dᵀ y_in = 0).
//
// The method keeps the unconstrained-in-the-active-subspace optimum of the problem restricted
// to an active set A (a "dual feasible S-pair"), and adds one violated constraint at a time.
// With H = L Lᵀ and the QR factorization L⁻¹ N_A = Q [R; 0], J = L⁻ᵀ Q = [J₁ J₂] gives
//   H⁻¹ = J Jᵀ,  the reduced inverse Hessian J₂ J₂ᵀ,  and the pseudo-inverse N* = R⁻¹ J₁ᵀ,
// so the primal step z = J₂ J₂ᵀ n_p and the dual step r = R⁻¹ J₁ᵀ n_p cost O(n²), and adding or
// dropping a constraint updates J and R by Givens rotations in O(n²), never
// re-factorizing. Dual feasibility (multipliers ≥ 0) holds at every iterate; primal
// feasibility is reached at the end, or infeasibility is proved when a violated constraint
// can be neither reached by a primal step nor made room for by a dual step.

namespace stride::qp {

struct DenseQpSolver::Problem {
  const HessianFactor& factor;
  const Eigen::Ref<const Eigen::VectorXd>& g;
  const Eigen::Ref<const Eigen::MatrixXd>& A_eq;
  const Eigen::Ref<const Eigen::VectorXd>& b_eq;
  const Eigen::Ref<const Eigen::MatrixXd>& D;
  const Eigen::Ref<const Eigen::VectorXd>& f;
};

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = std::numeric_limits<double>::epsilon();
// A dual step component r_l below this fraction of max|r| is rounding noise of an exact zero;
// treating it as positive would turn "infeasible" into an enormous dual step.
constexpr double kDualStepNoise = 100.0 * kEps;
// Rounding carried by an iterate: x is accumulated from steps (x₀ = −H⁻¹g, then x += t·z), so its
// absolute error scales with the largest iterate seen, not with the current one. Where the
// optimum is x = 0 with f = 0 (e.g. the single point a whole-body controller's higher priorities
// leave), |f| + ‖d‖‖x‖ is itself ≈ 0 and any rounding would count as a violation.
constexpr double kIterateNoise = 1000.0 * kEps;

}  // namespace

DenseQpSolver::DenseQpSolver(int n_max, int m_eq_max, int m_in_max, const QpSettings& settings)
    : n_max_(n_max),
      m_eq_max_(m_eq_max),
      m_in_max_(m_in_max),
      settings_(settings),
      own_factor_(n_max),
      J_(Eigen::MatrixXd::Zero(n_max, n_max)),
      R_(Eigen::MatrixXd::Zero(n_max, n_max)),
      x_(Eigen::VectorXd::Zero(n_max)),
      n_p_(Eigen::VectorXd::Zero(n_max)),
      d_(Eigen::VectorXd::Zero(n_max)),
      z_(Eigen::VectorXd::Zero(n_max)),
      r_(Eigen::VectorXd::Zero(n_max)),
      u_(Eigen::VectorXd::Zero(n_max)),
      y_eq_(Eigen::VectorXd::Zero(m_eq_max)),
      y_in_(Eigen::VectorXd::Zero(m_in_max)),
      s_in_(Eigen::VectorXd::Zero(m_in_max)),
      row_norm_in_(Eigen::VectorXd::Zero(m_in_max)),
      active_(Eigen::VectorXi::Constant(n_max, -1)),
      active_position_in_(Eigen::VectorXi::Constant(m_in_max, -1)) {
  if (n_max < 1 || m_eq_max < 0 || m_in_max < 0) {
    throw std::invalid_argument("DenseQpSolver: need n_max ≥ 1, m_eq_max ≥ 0, m_in_max ≥ 0");
  }
}

void DenseQpSolver::checkSizes(int n, const Eigen::Ref<const Eigen::VectorXd>& g,
                               const Eigen::Ref<const Eigen::MatrixXd>& A_eq,
                               const Eigen::Ref<const Eigen::VectorXd>& b_eq,
                               const Eigen::Ref<const Eigen::MatrixXd>& D,
                               const Eigen::Ref<const Eigen::VectorXd>& f) const {
  const auto fail = [](const char* what) {
    throw std::invalid_argument(std::string("DenseQpSolver::solve: ") + what);
  };
  if (n < 1 || n > n_max_) fail("n must be in 1..n_max");
  if (g.size() != n) fail("g must have n entries");
  if (A_eq.rows() > m_eq_max_) fail("more equalities than m_eq_max");
  if (A_eq.rows() > 0 && A_eq.cols() != n) fail("A_eq must have n columns");
  if (b_eq.size() != A_eq.rows()) fail("b_eq must have one entry per row of A_eq");
  if (D.rows() > m_in_max_) fail("more inequalities than m_in_max");
  if (D.rows() > 0 && D.cols() != n) fail("D must have n columns");
  if (f.size() != D.rows()) fail("f must have one entry per row of D");
}

QpStatus DenseQpSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& H,
                              const Eigen::Ref<const Eigen::VectorXd>& g,
                              const Eigen::Ref<const Eigen::MatrixXd>& A_eq,
                              const Eigen::Ref<const Eigen::VectorXd>& b_eq,
                              const Eigen::Ref<const Eigen::MatrixXd>& D,
                              const Eigen::Ref<const Eigen::VectorXd>& f) {
  if (H.rows() != H.cols()) throw std::invalid_argument("DenseQpSolver::solve: H not square");
  checkSizes(static_cast<int>(H.rows()), g, A_eq, b_eq, D, f);
  n_ = static_cast<int>(H.rows());
  m_eq_ = static_cast<int>(A_eq.rows());
  m_in_ = static_cast<int>(D.rows());
  q_ = q_eq_ = 0;
  iterations_ = 0;
  const QpStatus factor_status = own_factor_.compute(H, settings_.regularization);
  if (factor_status != QpStatus::kOptimal) {
    status_ = factor_status;
    objective_ = std::numeric_limits<double>::quiet_NaN();
    x_.head(n_).setConstant(std::numeric_limits<double>::quiet_NaN());
    y_eq_.head(m_eq_).setZero();
    y_in_.head(m_in_).setZero();
    active_position_in_.head(m_in_).setConstant(-1);
    return status_;
  }
  return run(Problem{own_factor_, g, A_eq, b_eq, D, f});
}

QpStatus DenseQpSolver::solve(const HessianFactor& H_factor,
                              const Eigen::Ref<const Eigen::VectorXd>& g,
                              const Eigen::Ref<const Eigen::MatrixXd>& A_eq,
                              const Eigen::Ref<const Eigen::VectorXd>& b_eq,
                              const Eigen::Ref<const Eigen::MatrixXd>& D,
                              const Eigen::Ref<const Eigen::VectorXd>& f) {
  if (!H_factor.valid()) throw std::invalid_argument("DenseQpSolver::solve: factor not computed");
  checkSizes(H_factor.size(), g, A_eq, b_eq, D, f);
  n_ = H_factor.size();
  m_eq_ = static_cast<int>(A_eq.rows());
  m_in_ = static_cast<int>(D.rows());
  return run(Problem{H_factor, g, A_eq, b_eq, D, f});
}

bool DenseQpSolver::computeStepDirections() {
  const int n = n_;
  const int q = q_;
  const int free = n - q;
  const auto J = J_.topLeftCorner(n, n);
  auto d = d_.head(n);
  d.noalias() = J.transpose() * n_p_.head(n);
  // GI83 step 2(a): z = J₂ d₂, the step that moves along n_p without disturbing active constraints.
  auto z = z_.head(n);
  if (free > 0) {
    z.noalias() = J.rightCols(free) * d.tail(free);
  } else {
    z.setZero();
  }
  // GI83 step 2(a): r = R⁻¹ d₁, how the active multipliers must change per unit of u_p.
  auto r = r_.head(q);
  r = d.head(q);
  if (q > 0) R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(r);
  norm_d2_ = free > 0 ? d.tail(free).norm() : 0.0;
  // ‖d₂‖/‖d‖ is the sine of the angle between L⁻¹n_p and the span of the active L⁻¹n_i.
  return !(norm_d2_ > settings_.dependence_tolerance * d.norm());
}

void DenseQpSolver::addConstraint(int stacked_index, double multiplier) {
  // Rotate d = Jᵀn_p so that d_{q+1..n} = 0 (the same rotations applied to J's
  // columns keep Jᵀ N_A = [R; 0] for the old constraints, whose entries there are zero); the
  // new column of R is then d_{1..q+1}.
  const int n = n_;
  const int q = q_;
  auto J = J_.topLeftCorner(n, n);
  Eigen::JacobiRotation<double> G;
  for (int i = n - 1; i > q; --i) {
    if (d_(i) == 0.0) continue;
    double rotated = 0.0;
    G.makeGivens(d_(i - 1), d_(i), &rotated);
    d_(i - 1) = rotated;
    d_(i) = 0.0;
    J.applyOnTheRight(i - 1, i, G);
  }
  R_.col(q).head(q + 1) = d_.head(q + 1);
  u_(q) = multiplier;
  active_(q) = stacked_index;
  if (stacked_index >= m_eq_) active_position_in_(stacked_index - m_eq_) = q;
  ++q_;
}

void DenseQpSolver::dropConstraint(int position) {
  // Deleting column l of R leaves an upper Hessenberg tail; Givens rotations on
  // rows (c, c+1) restore the triangle and, applied to J's columns (c, c+1), keep Jᵀ N_A = [R; 0].
  const int n = n_;
  const int q = q_;
  const int dropped = active_(position);
  if (dropped >= m_eq_) active_position_in_(dropped - m_eq_) = -1;
  for (int c = position; c < q - 1; ++c) {
    R_.col(c).head(c + 2) = R_.col(c + 1).head(c + 2);
    u_(c) = u_(c + 1);
    active_(c) = active_(c + 1);
    if (active_(c) >= m_eq_) active_position_in_(active_(c) - m_eq_) = c;
  }
  auto J = J_.topLeftCorner(n, n);
  Eigen::JacobiRotation<double> G;
  for (int c = position; c < q - 1; ++c) {
    double rotated = 0.0;
    G.makeGivens(R_(c, c), R_(c + 1, c), &rotated);
    R_(c, c) = rotated;
    R_(c + 1, c) = 0.0;
    const int trailing = q - 2 - c;
    if (trailing > 0) R_.block(c, c + 1, 2, trailing).applyOnTheLeft(0, 1, G.adjoint());
    J.applyOnTheRight(c, c + 1, G);
  }
  R_.col(q - 1).head(q).setZero();
  active_(q - 1) = -1;
  --q_;
}

double DenseQpSolver::unconstrainedMinimum(const Problem& P) {
  // GI83 step 0: the unconstrained minimum x = −H⁻¹g = −J0 J0ᵀ g, empty active set.
  const int n = n_;
  const auto J0 = P.factor.J0();
  J_.topLeftCorner(n, n) = J0;
  auto x = x_.head(n);
  d_.head(n).noalias() = J0.transpose().triangularView<Eigen::Lower>() * P.g;
  x.noalias() = J0.triangularView<Eigen::Upper>() * d_.head(n);
  x = -x;
  return x.norm();
}

std::optional<QpStatus> DenseQpSolver::addEqualities(const Problem& P, int max_iterations,
                                                     double& x_scale) {
  // Equalities first, each with a full step (no inequality is active yet, so no partial step
  // can occur); their multipliers are free in sign and they are never dropped afterwards.
  const int n = n_;
  const double feas_tol = settings_.feasibility_tolerance;
  auto x = x_.head(n);
  for (int i = 0; i < m_eq_; ++i) {
    if (iterations_ >= max_iterations) return finish(QpStatus::kMaxIterations, P);
    const auto a = P.A_eq.row(i);
    n_p_.head(n) = -a.transpose();
    const double s = P.b_eq(i) - a.dot(x);
    if (computeStepDirections()) {
      // a is a combination of earlier equality rows: consistent (redundant) or contradictory.
      const double scale = std::abs(P.b_eq(i)) + a.norm() * x.norm();
      if (std::abs(s) <= feas_tol * scale + kIterateNoise * a.norm() * x_scale) continue;
      return finish(QpStatus::kInfeasible, P);
    }
    const double t = -s / (norm_d2_ * norm_d2_);  // full step, GI83 step 2(b)
    x += t * z_.head(n);
    x_scale = std::max(x_scale, x.norm());
    u_.head(q_) -= t * r_.head(q_);
    addConstraint(i, t);
    ++q_eq_;
    ++iterations_;
  }
  return std::nullopt;
}

int DenseQpSolver::mostViolated(const Problem& P, double& x_scale) {
  // GI83 step 1: pick the most violated inequality, measured as a distance (residual over the
  // row norm) so that scaling a row does not change the choice.
  const int m_in = m_in_;
  const double feas_tol = settings_.feasibility_tolerance;
  const auto x = x_.head(n_);
  auto s_in = s_in_.head(m_in);
  s_in.noalias() = P.f - P.D * x;
  const double x_norm = x.norm();
  x_scale = std::max(x_scale, x_norm);
  int p = -1;
  double worst = 0.0;
  for (int j = 0; j < m_in; ++j) {
    if (active_position_in_(j) >= 0) continue;
    const double threshold = feas_tol * (std::abs(P.f(j)) + row_norm_in_(j) * x_norm) +
                             kIterateNoise * row_norm_in_(j) * x_scale;
    if (!(s_in(j) < -threshold)) continue;
    const double distance = s_in(j) / std::max(row_norm_in_(j), std::numeric_limits<double>::min());
    if (distance < worst) {
      worst = distance;
      p = j;
    }
  }
  return p;
}

std::optional<QpStatus> DenseQpSolver::satisfy(const Problem& P, int p, int max_iterations) {
  const int n = n_;
  auto x = x_.head(n);
  const auto d_p = P.D.row(p);
  n_p_.head(n) = -d_p.transpose();
  double s_p = s_in_(p);
  double u_p = 0.0;
  // GI83 step 2: move until p is satisfied (full step, p joins the active set) or an active
  // inequality's multiplier reaches zero first (partial step, that constraint leaves).
  while (true) {
    if (iterations_ >= max_iterations) return finish(QpStatus::kMaxIterations, P);
    const bool dependent = computeStepDirections();
    const int q = q_;
    auto r = r_.head(q);
    auto u = u_.head(q);
    // Step 2(b): partial step length t1, the largest dual step keeping u ≥ 0 on inequalities.
    double t1 = kInf;
    int k = -1;
    if (q > q_eq_) {
      const double r_noise = kDualStepNoise * r.cwiseAbs().maxCoeff();
      for (int l = q_eq_; l < q; ++l) {
        if (r(l) > r_noise) {
          const double ratio = u(l) / r(l);
          if (ratio < t1) {
            t1 = ratio;
            k = l;
          }
        }
      }
    }
    // Full step length t2: makes s_p zero along z, with zᵀn_p = ‖d₂‖².
    const double t2 = dependent ? kInf : std::max(0.0, -s_p) / (norm_d2_ * norm_d2_);
    if (t1 == kInf && t2 == kInf) {
      // Step 2(c)(i): n_p is a non-positive combination of active normals that all hold with
      // equality, so no x satisfies them and p together.
      return finish(QpStatus::kInfeasible, P);
    }
    const double t = std::min(t1, t2);
    if (t2 < kInf) x += t * z_.head(n);  // step 2(c)(ii) is a pure dual step (z = 0)
    u -= t * r;
    u_p += t;
    for (int l = q_eq_; l < q; ++l) u(l) = std::max(u(l), 0.0);  // rounding below zero
    ++iterations_;
    if (t2 <= t1) {
      addConstraint(m_eq_ + p, u_p);
      return std::nullopt;
    }
    u(k) = 0.0;
    dropConstraint(k);
    s_p = P.f(p) - d_p.dot(x);
  }
}

QpStatus DenseQpSolver::run(const Problem& P) {
  const int n = n_;
  const int m_eq = m_eq_;
  const int m_in = m_in_;
  q_ = q_eq_ = 0;
  iterations_ = 0;
  y_eq_.head(m_eq).setZero();
  y_in_.head(m_in).setZero();
  active_position_in_.head(m_in).setConstant(-1);
  const int max_iterations =
      settings_.max_iterations > 0 ? settings_.max_iterations : 10 * (n + m_eq + m_in) + 10;

  if (!P.g.allFinite() || !P.b_eq.allFinite() || !P.f.allFinite() || !P.A_eq.allFinite() ||
      !P.D.allFinite()) {
    x_.head(n).setConstant(std::numeric_limits<double>::quiet_NaN());
    return finish(QpStatus::kNumericalFailure, P);
  }
  double x_scale = unconstrainedMinimum(P);  // largest ‖x‖ of the iterates, see kIterateNoise
  if (const auto status = addEqualities(P, max_iterations, x_scale)) return *status;

  if (m_in == 0) return finish(QpStatus::kOptimal, P);
  row_norm_in_.head(m_in) = P.D.rowwise().norm();
  while (true) {
    if (!x_.head(n).allFinite() || !u_.head(q_).allFinite())
      return finish(QpStatus::kNumericalFailure, P);
    const int p = mostViolated(P, x_scale);
    if (p < 0) return finish(QpStatus::kOptimal, P);
    if (const auto status = satisfy(P, p, max_iterations)) return *status;
  }
}

void DenseQpSolver::polish(const Problem& P) {
  // Recompute x and u from the final factorization instead of the accumulated steps: with
  // x = J w, the active constraints N_Aᵀ x = b_A give w₁ = R⁻ᵀ b_A, stationarity gives
  // w₂ = −J₂ᵀ g and u = R⁻¹ (w₁ + J₁ᵀ g). This removes the drift of many incremental updates.
  const int n = n_;
  const int q = q_;
  const auto J = J_.topLeftCorner(n, n);
  auto c = d_.head(n);
  c.noalias() = J.transpose() * P.g;
  auto w1 = r_.head(q);
  for (int l = 0; l < q; ++l) {
    const int idx = active_(l);
    w1(l) = idx < m_eq_ ? -P.b_eq(idx) : -P.f(idx - m_eq_);
  }
  const auto R = R_.topLeftCorner(q, q);
  if (q > 0) R.transpose().triangularView<Eigen::Lower>().solveInPlace(w1);
  auto x = x_.head(n);
  x.noalias() = -J.rightCols(n - q) * c.tail(n - q);
  if (q > 0) x.noalias() += J.leftCols(q) * w1;
  auto u = u_.head(q);
  u = w1 + c.head(q);
  if (q > 0) R.triangularView<Eigen::Upper>().solveInPlace(u);
  for (int l = q_eq_; l < q; ++l) u(l) = std::max(u(l), 0.0);
}

QpStatus DenseQpSolver::finish(QpStatus status, const Problem& P) {
  const int n = n_;
  if (status == QpStatus::kOptimal) polish(P);
  y_eq_.head(m_eq_).setZero();
  y_in_.head(m_in_).setZero();
  for (int l = 0; l < q_; ++l) {
    const int idx = active_(l);
    if (idx < m_eq_) {
      y_eq_(idx) = u_(l);
    } else {
      y_in_(idx - m_eq_) = u_(l);
    }
  }
  // ½xᵀHx + gᵀx = ½‖Lᵀx‖² + gᵀx, which needs only the factor.
  auto v = z_.head(n);
  v.noalias() = P.factor.L().transpose().triangularView<Eigen::Upper>() * x_.head(n);
  objective_ = 0.5 * v.squaredNorm() + P.g.dot(x_.head(n));
  if (status == QpStatus::kOptimal &&
      (!x_.head(n).allFinite() || !u_.head(q_).allFinite() || !std::isfinite(objective_))) {
    status = QpStatus::kNumericalFailure;
  }
  status_ = status;
  return status;
}

}  // namespace stride::qp
