#pragma once
// Dense strictly convex QP by the Goldfarb–Idnani dual active-set method (Goldfarb & Idnani 1983,
// "A numerically stable dual method for solving strictly convex quadratic programs"):
//
//   min_x ½ xᵀ H x + gᵀ x   s.t.   A_eq x = b_eq,   D x ≤ f
//
// the thesis' Eq. 3.7 (Q = H, c = g, ξ = x) plus equalities for the whole-body controller and the
// com-plan SQP. Multipliers follow the Lagrangian L = ½xᵀHx + gᵀx + y_eqᵀ(A_eq x − b_eq)
// + y_inᵀ(D x − f), so at the optimum  H x + g + A_eqᵀ y_eq + Dᵀ y_in = 0,  y_in ≥ 0.
//
// The solver is sized once (n_max, m_eq_max, m_in_max); every solve with n ≤ n_max,
// m_eq ≤ m_eq_max, m_in ≤ m_in_max allocates nothing. Inputs are Eigen::Ref, so blocks of
// larger column-major matrices are used in place (a row-major or expression argument would be
// copied into a temporary, i.e. allocate). A problem without equalities (or inequalities) passes
// a matrix with zero rows, e.g. Eigen::MatrixXd(0, n) or M.topRows(0), and an empty vector.
#include <Eigen/Core>
#include <optional>
#include <span>

#include "stride/qp/hessian_factor.hpp"
#include "stride/qp/qp_status.hpp"

namespace stride::qp {

struct QpSettings {
  // Iteration limit: each constraint addition or deletion counts one. ≤ 0 means
  // 10·(n + m_eq + m_in) + 10, far above the ~(number of active constraints) a solve needs.
  int max_iterations = 0;
  // A constraint counts as violated when its residual exceeds feasibility_tolerance times its
  // natural rounding scale |f_j| + ‖d_j‖·‖x‖ (relative, so row scaling does not matter), plus
  // the rounding the iterate carries from its largest earlier value, 1000 ε ‖d_j‖ max‖x_k‖ (so
  // a problem whose only feasible point is x = 0 with f = 0 is not called infeasible). It is
  // also the threshold below which a linearly dependent equality is accepted as redundant.
  double feasibility_tolerance = 1e-11;
  // A new constraint normal n counts as linearly dependent on the active ones when the part of
  // L⁻¹n outside their span is below dependence_tolerance·‖L⁻¹n‖ (the sine of the angle in the
  // H⁻¹ metric).
  double dependence_tolerance = 1e-10;
  // Tikhonov term rho ≥ 0: solve(H, …) factorizes H + rho·I. Use a small value (≈1e-9·‖H‖) for a
  // Hessian that is only semi-definite (e.g. a task without a regularizer); it changes the
  // solution by O(rho). The reported objective and multipliers are those of the regularized
  // problem. Unused by the solve(HessianFactor, …) overload (the factor already carries it).
  double regularization = 0.0;
};

class DenseQpSolver {
 public:
  DenseQpSolver(int n_max, int m_eq_max, int m_in_max, const QpSettings& settings = {});

  // Factorizes H (+ rho·I, see QpSettings::regularization) and solves. Only H's lower triangle
  // is read. Throws std::invalid_argument on inconsistent sizes (a programming error); every
  // numerical outcome is the returned status.
  QpStatus solve(const Eigen::Ref<const Eigen::MatrixXd>& H,
                 const Eigen::Ref<const Eigen::VectorXd>& g,
                 const Eigen::Ref<const Eigen::MatrixXd>& A_eq,
                 const Eigen::Ref<const Eigen::VectorXd>& b_eq,
                 const Eigen::Ref<const Eigen::MatrixXd>& D,
                 const Eigen::Ref<const Eigen::VectorXd>& f);

  // Same problem with a Hessian factorized beforehand (HessianFactor::compute, or a given L or
  // L⁻ᵀ): skips the O(n³) factorization, which dominates small solves.
  QpStatus solve(const HessianFactor& H_factor, const Eigen::Ref<const Eigen::VectorXd>& g,
                 const Eigen::Ref<const Eigen::MatrixXd>& A_eq,
                 const Eigen::Ref<const Eigen::VectorXd>& b_eq,
                 const Eigen::Ref<const Eigen::MatrixXd>& D,
                 const Eigen::Ref<const Eigen::VectorXd>& f);

  // Results of the last solve. Meaningful for kOptimal; otherwise the last iterate (for logs).
  QpStatus status() const { return status_; }
  int iterations() const { return iterations_; }
  double objective() const { return objective_; }  // ½xᵀHx + gᵀx
  Eigen::VectorBlock<const Eigen::VectorXd> x() const { return x_.head(n_); }
  Eigen::VectorBlock<const Eigen::VectorXd> y_eq() const { return y_eq_.head(m_eq_); }
  Eigen::VectorBlock<const Eigen::VectorXd> y_in() const { return y_in_.head(m_in_); }  // ≥ 0
  // Active constraints in the order they were added, indexed in the stacked list [A_eq; D]:
  // equality i is i, inequality j is m_eq + j. Every equality is in it except those found
  // linearly dependent on earlier ones and consistent (redundant; their multiplier is 0).
  std::span<const int> activeSet() const { return {active_.data(), static_cast<std::size_t>(q_)}; }
  bool isInequalityActive(int j) const { return active_position_in_(j) >= 0; }

  const QpSettings& settings() const { return settings_; }
  void setSettings(const QpSettings& settings) { settings_ = settings; }
  int maxVariables() const { return n_max_; }
  int maxEqualities() const { return m_eq_max_; }
  int maxInequalities() const { return m_in_max_; }

 private:
  struct Problem;  // the references of one solve's inputs (defined in the .cpp)

  void checkSizes(int n, const Eigen::Ref<const Eigen::VectorXd>& g,
                  const Eigen::Ref<const Eigen::MatrixXd>& A_eq,
                  const Eigen::Ref<const Eigen::VectorXd>& b_eq,
                  const Eigen::Ref<const Eigen::MatrixXd>& D,
                  const Eigen::Ref<const Eigen::VectorXd>& f) const;
  QpStatus run(const Problem& problem);
  // The steps of run (Goldfarb and Idnani 1983); a status where the solve ends in a step.
  // Step 0: x = −H⁻¹g, empty active set; returns ‖x‖.
  double unconstrainedMinimum(const Problem& problem);
  // The equalities, each with a full step; x_scale grows with the iterates.
  std::optional<QpStatus> addEqualities(const Problem& problem, int max_iterations,
                                        double& x_scale);
  // Step 1: the most violated inactive inequality (residuals in s_in_), -1 when none is.
  int mostViolated(const Problem& problem, double& x_scale);
  // Step 2: full and partial steps until inequality p holds and joins the active set.
  std::optional<QpStatus> satisfy(const Problem& problem, int p, int max_iterations);
  // d = Jᵀ n_p, z = J₂ d₂ (primal step direction), r = R⁻¹ d₁ (negative dual step direction);
  // returns whether n_p is linearly dependent on the active normals (z = 0).
  bool computeStepDirections();
  void addConstraint(int stacked_index, double multiplier);
  void dropConstraint(int position);
  void polish(const Problem& problem);
  QpStatus finish(QpStatus status, const Problem& problem);

  int n_max_, m_eq_max_, m_in_max_;
  QpSettings settings_;
  HessianFactor own_factor_;  // used by solve(H, …)

  // Problem sizes of the last solve.
  int n_ = 0, m_eq_ = 0, m_in_ = 0;
  int q_ = 0;     // number of active constraints
  int q_eq_ = 0;  // of which equalities (always the first q_eq_ positions)
  QpStatus status_ = QpStatus::kNumericalFailure;
  int iterations_ = 0;
  double objective_ = 0.0;
  double norm_d2_ = 0.0;  // ‖d₂‖ of the last computeStepDirections (zᵀn_p = ‖d₂‖²)

  // Workspace, sized at construction.
  Eigen::MatrixXd J_;  // n×n, J = L⁻ᵀ Q with L⁻¹ N_active = Q [R; 0]  (GI83 §3)
  Eigen::MatrixXd R_;  // q×q upper triangular
  Eigen::VectorXd x_, n_p_, d_, z_, r_, u_;  // u: multipliers of the active set, by position
  Eigen::VectorXd y_eq_, y_in_, s_in_, row_norm_in_;
  Eigen::VectorXi active_;              // stacked constraint index by position
  Eigen::VectorXi active_position_in_;  // position of inequality j in the active set, or −1
};

}  // namespace stride::qp
