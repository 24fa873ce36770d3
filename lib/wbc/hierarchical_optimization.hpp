#pragma once
// Hierarchical (lexicographic) optimization with equality and inequality tasks, as the
// whole-body controller of the thesis' chapter 5 uses it (Bellicoso et al., Humanoids 2016,
// "Perception-less terrain adaptation through whole body control and hierarchical
// optimization", Sec. III, after Kanoun et al. 2011 and de Lasa et al. 2010).
//
// A priority p holds tasks   A_p x = b_p  (least squares)   and   D_p x ≤ f_p.
// Priority p is solved in the null space of the equalities of every priority above it,
// x = x*_{p−1} + Z_{p−1} z, as the QP
//
//   min_{z, v}  ‖A_p (x*_{p−1} + Z_{p−1} z) − b_p‖² + ‖v‖² + ρ ‖z‖²
//   s.t.        D_p (x*_{p−1} + Z_{p−1} z) − f_p ≤ v,         v ≥ 0,
//               D_q (x*_{p−1} + Z_{p−1} z) − f_q ≤ v*_q      for every q < p,
//
// whose slacks v*_q are fixed once priority q is solved. Then x*_p = x*_{p−1} + Z_{p−1} z* and
// Z_p = Z_{p−1} · null(A_p Z_{p−1}). The optimal (A_p x, v) of a priority is unique, and no
// lower priority can change it: A_p x is frozen by the null space, and v*_p bounds D_p x − f_p.
// ρ is a small Tikhonov term (HoSettings::regularization) that makes each QP strictly convex,
// as the Goldfarb–Idnani solver of lib/qp needs; its bias is then removed by polishing the
// solution on the face of its active rows (HoSettings::polish_rounds), so a priority's optimum
// agrees with a brute-force lexicographic reference to about 1e-8 relative.
//
// A priority may instead be hard (LevelMode::kHard): its equalities and inequalities are
// constraints (the slacks are then 0) and the objective is only the tie-break ‖z‖². The
// equalities are eliminated with the QR that gives the null space, z = B⁺r + N w (B = A_p Z), so
// they hold to rounding and the QP in w has H = I and only the inequalities. If that QP is
// infeasible, the priority keeps its equalities as constraints and gives its inequalities slacks
// (min ‖v‖²), and only if that is infeasible too (equalities in conflict with the inequalities
// above) is it solved as a soft priority; either way the status is kRelaxed and the solution the
// least-violating one instead of a failure. (The whole-body controller relies on this: the
// equations of motion stay exact even when the friction pyramids and torque limits cannot all
// hold.)
//
// All storage is sized by HoDimensions at construction; reset/add*/solve allocate nothing.
#include <Eigen/Core>
#include <vector>

#include "stride/common/types.hpp"
#include "stride/qp/dense_qp_solver.hpp"
#include "stride/qp/hessian_factor.hpp"
#include "stride/wbc/column_pivoted_qr.hpp"
#include "stride/wbc/null_space_basis.hpp"

namespace stride::wbc {

enum class LevelMode {
  kSoft,  // equalities least squares, inequalities with slacks (Bellicoso et al. 2016)
  kHard,  // constraints; when infeasible, slacked inequalities, then kSoft (see above)
};

enum class HoStatus {
  kOptimal,  // every priority solved as specified
  kRelaxed,  // every priority solved, but a hard one was infeasible and solved with slacks
  kFailed,   // a priority's QP failed; x() holds the solution of the priorities above it
};

const char* toString(HoStatus status);

struct HoDimensions {
  int variables_max = 0;        // n
  int levels_max = 0;           // number of priorities
  int equality_rows_max = 0;    // rows of all A_p together
  int inequality_rows_max = 0;  // rows of all D_p together
};

struct HoSettings {
  // Pivot threshold of the null-space QR, relative to the largest pivot.
  double rank_tolerance = 1e-9;
  // ρ of soft priorities, relative to max(max diag of (A Z)ᵀ(A Z), 1 if the priority has
  // inequalities). The Goldfarb–Idnani solver needs a Hessian it can invert accurately: with
  // ρ ≲ 1e-10 its solutions drift by up to 1e-5 in the random tests, so ρ stays at 1e-8.
  // Alone, that biases a priority's optimum by up to O(√ρ) wherever a higher inequality couples
  // the directions the priority does not see with those it does (1e-2 in the tests).
  double regularization = 1e-8;
  // Polishing (as OSQP polishes its solutions) removes that bias: on the face of the feasible
  // set where the regularized solution's active rows hold with equality, the exact
  // least-squares optimum nearest that solution is found by column-pivoted QRs (the face's
  // affine parametrization, then a minimum-norm least-squares step on it). It replaces the
  // regularized solution when it is feasible and no worse; rows it violates join the active set
  // for up to polish_rounds attempts (in ~2% of random degenerate stacks it gives up, leaving
  // the O(ρ) bias, ≤ 3e-8 relative where seen). 0 disables it.
  int polish_rounds = 3;
  // Compute the null space left after the last priority too (nullSpace(); costs a QR).
  bool last_null_space = false;
  qp::QpSettings qp;
};

// What one priority's QP looked like and how it went (for logs and the benchmark report).
struct LevelReport {
  LevelMode mode = LevelMode::kSoft;
  bool relaxed = false;             // hard priority infeasible: its inequalities got slacks
  bool relaxed_equalities = false;  // … and its equalities too (they conflict with the above)
  bool solved = false;              // false: skipped (no freedom left) or not reached
  qp::QpStatus qp_status = qp::QpStatus::kOptimal;
  int qp_variables = 0;  // z (+ slacks)
  int qp_equalities = 0;
  int qp_inequalities = 0;
  int qp_iterations = 0;
  bool polished = false;      // the exact face optimum replaced the regularized solution
  int equality_rows = 0;      // rows of A_p
  int inequality_rows = 0;    // rows of D_p
  int null_space_before = 0;  // dim of z
  int null_space_after = 0;   // dim left to lower priorities
};

class HierarchicalOptimization {
 public:
  explicit HierarchicalOptimization(const HoDimensions& dimensions,
                                    const HoSettings& settings = {});

  // Starts a new problem in n ≤ variables_max variables, without priorities.
  void reset(int n);
  // Appends a priority below the existing ones; rows added next belong to it. Returns its index.
  int addLevel(LevelMode mode = LevelMode::kSoft);

  // Appends rows to the last priority and returns them to be filled in place (uninitialized).
  struct EqualityRows {
    Eigen::Block<MatrixX> A;
    Eigen::VectorBlock<VectorX> b;
  };
  struct InequalityRows {
    Eigen::Block<MatrixX> D;
    Eigen::VectorBlock<VectorX> f;
  };
  EqualityRows addEqualities(int rows);
  InequalityRows addInequalities(int rows);
  // Copying variants; weight scales the task's rows (its objective by weight²).
  void addEqualities(const Eigen::Ref<const MatrixX>& A, const Eigen::Ref<const VectorX>& b,
                     double weight = 1.0);
  void addInequalities(const Eigen::Ref<const MatrixX>& D, const Eigen::Ref<const VectorX>& f);

  HoStatus solve();

  // Results of the last solve().
  HoStatus status() const { return status_; }
  int failedLevel() const { return failed_level_; }  // −1 unless kFailed
  Eigen::VectorBlock<const VectorX> x() const { return x_.head(n_); }
  int variables() const { return n_; }
  int levels() const { return levels_; }
  const LevelReport& report(int level) const { return reports_[level]; }
  // Fixed slack v*_p of each inequality row of priority p (0 where satisfied).
  Eigen::VectorBlock<const VectorX> slacks(int level) const;
  // The rows of priority p as given (scaled by weight), for residual checks.
  Eigen::Block<const MatrixX> A(int level) const;
  Eigen::VectorBlock<const VectorX> b(int level) const;
  Eigen::Block<const MatrixX> D(int level) const;
  Eigen::VectorBlock<const VectorX> f(int level) const;
  // Null-space basis left after the last solved priority (n × dim); after the last priority of
  // the stack only with HoSettings::last_null_space (else the one before it).
  Eigen::Block<const MatrixX> nullSpace() const { return Z_.topLeftCorner(n_, nz_); }

  const HoSettings& settings() const { return settings_; }
  const HoDimensions& dimensions() const { return dims_; }

 private:
  struct Level {
    LevelMode mode = LevelMode::kSoft;
    int eq_begin = 0, eq_end = 0, in_begin = 0, in_end = 0;
  };
  // Solves priority p in the current null space; returns the QP status and fills z_.
  qp::QpStatus solveHard(const Level& level, LevelReport& report);
  qp::QpStatus solveSoft(const Level& level, LevelReport& report, bool hard_equalities);
  void buildInequalitiesAbove(const Level& level);
  // Exact optimum on the face of the regularized solution's active rows (see HoSettings);
  // reads and updates sol_. Returns whether it was accepted.
  bool polish(int me, int nz, int mi, int mc, bool hard_equalities, double rho);
  // Its steps. Without active rows: one step of iterative refinement of sol_ (false when the
  // refined point leaves the inequalities).
  bool refineUnconstrained(int nz, int mi, int mc, double rho);
  // p0_: the face's point nearest the regularized solution, for the first qe rows of B and the
  // q active rows of C; false when dependent rows disagree. rank: the face's row rank.
  bool nearestFacePoint(int nz, int mi, int mc, int qe, int q, double scale, int& rank);
  // p_ = p0_ + N_A t, t the minimum-norm least-squares step on the face.
  void leastSquaresOnFace(int nz, int mi, int mo, int rank);
  // Rows of C that p_ violates join the active set (q grows); true when there are none.
  bool joinViolatedRows(int nq, int mc, int& q);

  HoDimensions dims_;
  HoSettings settings_;
  int n_ = 0;
  int levels_ = 0;
  int eq_rows_ = 0, in_rows_ = 0;
  std::vector<Level> level_;          // levels_max, preallocated
  std::vector<LevelReport> reports_;  // levels_max, preallocated
  HoStatus status_ = HoStatus::kOptimal;
  int failed_level_ = -1;

  // Problem data.
  MatrixX A_all_, D_all_;  // equality_rows_max × n_max, inequality_rows_max × n_max
  VectorX b_all_, f_all_;
  VectorX v_all_;  // fixed slacks per inequality row

  // Solution and null space.
  VectorX x_;
  MatrixX Z_, Z_next_;      // n_max × n_max
  bool z_identity_ = true;  // Z = I (before the first null space), not stored
  int nz_ = 0;

  // Per-priority QP workspace (sized for the worst case: every variable plus every slack).
  MatrixX B_;      // A_p Z
  VectorX r_;      // b_p − A_p x
  MatrixX H_, C_;  // QP Hessian, inequality matrix [D Z, −I; …]
  VectorX g_, d_;
  MatrixX identity_;  // J0 = I for hard priorities
  VectorX sol_;       // the priority's QP solution (z, v), possibly polished

  // Polishing workspace.
  Eigen::VectorXi active_rows_;
  Eigen::VectorXi is_active_;
  MatrixX CAt_, NA_, M_;
  VectorX p0_, p_, rhs_, t_, viol_, residual_;
  MatrixX Cw_;  // a hard priority's inequalities in the equalities' null space
  VectorX dw_, face_residual_;
  MatrixX A_eq_;
  ColumnPivotedQr qr_face_, qr_ls_;
  MatrixX Rt_;
  VectorX u_;
  ColumnPivotedQr qr_min_;
  qp::HessianFactor factor_, identity_factor_;
  qp::DenseQpSolver qp_;
  NullSpaceBasis null_space_;
};

}  // namespace stride::wbc
