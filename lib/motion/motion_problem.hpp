#pragma once
// The transcription of the CoM motion optimization (thesis 4.2-4.3) into a nonlinear program
//   min_x 1/2 x^T H x + g^T x + f0   s.t.   A_eq x = b_eq,   c(x) >= 0,
// in one of two variable spaces:
//  - kCoefficients: the spline coefficients alpha of Eq. 4.5 for the optimized DoFs, with the
//    junction equalities of Eq. 4.15 (position, velocity and - stride's choice,
//    lib/motion/README.md - acceleration) and the ballistic flight equalities as explicit rows (the
//    SLSQP reference);
//  - kKnotStates: each coordinate's position, velocity and acceleration at the segment junctions,
//    every segment the quintic Hermite interpolant between its two knots. Continuity holds by
//    construction, so the equalities are parameterized away; across a full flight phase the knot
//    after the flight is the ballistic image of the knot before it (the SQP's space).
// In both, one slack variable per regularized DoF (Eq. 4.17-4.18) follows the spline variables.
// Costs: Eq. 4.9, 4.10, 4.11, 4.13, 4.14, 4.18. Inequalities: Eq. 4.16, 4.17, 4.21, 4.22.
//
// Softened inequalities (ZMP for line and point support, 4.2.5; kinematic limits on the first
// samples, 4.3.3) are written h_i + s_i >= 0, s_i >= 0 with cost w s_i^2 and their slack
// eliminated in closed form, s_i = max(0, -h_i): they add the penalty w max(0, -h_i)^2 to the
// cost (the same optimum, without one variable and two rows per soft row). The two side rows
// of a line support (and the two pairs of a point support) are one two-sided row each, penalty
// w d^2 with d the ZMP's signed distance to the line: smooth, so its Gauss-Newton model in the
// SQP is exact. Such rows carry penalty > 0.
#include <array>
#include <utility>
#include <vector>

#include "stride/motion/horizon.hpp"
#include "stride/motion/motion_types.hpp"
#include "stride/motion/path_regularizer.hpp"
#include "stride/motion/zmp_constraint.hpp"

namespace stride::motion {

enum class VariableSpace { kCoefficients, kKnotStates };

// alpha of one (segment, DoF) = Z x[index] + offset, with count used columns.
struct CoefficientMap {
  int count = 0;
  std::array<int, kSplineCoefficients> index{};
  Eigen::Matrix<double, kSplineCoefficients, kSplineCoefficients> Z =
      Eigen::Matrix<double, kSplineCoefficients, kSplineCoefficients>::Zero();
  SplineCoefficients offset = SplineCoefficients::Zero();
};

enum class RowType { kFinalBox, kRegularizer, kZmp, kNormalForce, kKinematicMin, kKinematicMax };

struct InequalityRow {
  RowType type = RowType::kZmp;
  int sample = -1;    // the sample the row is evaluated at
  int dof = 0;        // coordinate (linear rows)
  double sign = 1.0;  // linear rows: sign * (xi - target) + bound
  double target = 0.0;
  double bound = 0.0;
  int slack = -1;          // variable index of the row's slack (regularizer rows), else -1
  double penalty = 0.0;    // > 0: a softened row, cost penalty * max(0, -h)^2 instead of h >= 0
  bool two_sided = false;  // softened pair +h >= 0, -h >= 0 (a line's sides): penalty * h^2
  int item = 0;            // half-plane index (ZMP) or stance-foot index (kinematic)
  int phase = -1;
  bool relaxed = false;  // a hard row the SQP's elastic mode softened for this solve
};

class MotionProblem {
 public:
  // zeta_0, zeta_dot_0: the initial state of Eq. 4.11; previous may be null or empty.
  void build(const MotionInput& input, const MotionModel& model, const MotionConfig& config,
             const std::vector<Segment>& segments, const PathRegularizer& regularizer,
             const PiecewiseQuintic* previous, const Vector6& zeta_0, const Vector6& zeta_dot_0,
             VariableSpace space);

  VariableSpace space() const { return space_; }
  int variables() const { return n_variables_; }
  int splineVariables() const { return n_spline_; }
  const std::vector<int>& optimizedDofs() const { return dofs_; }
  const std::vector<Segment>& segments() const { return segments_; }
  const std::vector<Sample>& samples() const { return samples_; }
  const std::vector<InequalityRow>& rows() const { return rows_; }
  int inequalities() const { return static_cast<int>(rows_.size()); }
  int softInequalities() const { return n_soft_; }
  // Equalities of the formulation (Eq. 4.15 and flight); rows of A_eq only in kCoefficients.
  int formulationEqualities() const { return n_formulation_equalities_; }
  int linearInequalities() const { return n_linear_; }
  int zmpInequalities() const { return n_zmp_; }
  int kinematicInequalities() const { return n_kinematic_; }

  // The quadratic cost: 1/2 x^T H x + g^T x + f0 (H constant, positive definite).
  const MatrixX& hessian() const { return H_; }
  const VectorX& linearCost() const { return g_; }
  double costConstant() const { return f0_; }
  double quadraticCost(const VectorX& x) const;
  // The penalty of the softened rows for row values c, and its gradient given their Jacobian.
  double penalty(const VectorX& c) const;
  void addPenaltyGradient(const VectorX& c, const MatrixX& J, VectorX& gradient) const;
  // The factor e in penalty = w e^2 of row i (0 when the row is satisfied or hard).
  double penaltyResidual(int i, double c) const {
    const InequalityRow& r = rows_[i];
    return r.penalty == 0.0 ? 0.0 : (r.two_sided ? c : std::min(c, 0.0));
  }
  // The whole objective: quadratic cost plus penalty (evaluates the rows).
  double cost(const VectorX& x);
  // Elastic mode: hard row i becomes a softened one, weight * max(0, -h)^2, until the next
  // build(); penalty() and hardness tests see it as soft, rows()[i].relaxed says it was hard.
  void relaxRow(int i, double weight);

  const MatrixX& equalityMatrix() const { return A_eq_; }
  const VectorX& equalityVector() const { return b_eq_; }

  // c(x) >= 0 and, optionally, its Jacobian (rows x variables, overwritten).
  void evaluateInequalities(const VectorX& x, VectorX& c, MatrixX* jacobian);
  // max(|A_eq x - b_eq|, max(-c_i(x), 0) over the hard rows).
  double maxViolation(const VectorX& x);

  // Spline coefficients of x; non-optimized DoFs from the path regularizer. Absolute times.
  void trajectory(const VectorX& x, PiecewiseQuintic& out) const;
  // A starting point that follows `guess` (absolute times) where it is defined and the path
  // regularizer elsewhere, slacks just large enough for their rows.
  void initialPoint(const PiecewiseQuintic* guess, VectorX& x);

  // Per-sample states of the last evaluation (all 6 DoFs).
  const std::vector<MotionState>& sampleStates() const { return states_; }
  const CoefficientMap& coefficientMap(int segment, int dof_index) const {
    return maps_[segment * static_cast<int>(dofs_.size()) + dof_index];
  }

 private:
  struct Affine {  // a knot quantity as sum weight * x[index] + constant
    int count = 0;
    std::array<int, 3> index{};
    std::array<double, 3> weight{};
    double constant = 0.0;
    void add(const Affine& other, double scale);
  };
  struct PhaseData {
    SupportPlane plane;
    std::vector<ZmpHalfPlane> half_planes;  // supportHalfPlanes', then a soft phase's band rows
    int base_half_planes = 0;
    bool soft = false;
  };

  void buildParameterization();
  void buildCost();
  void buildRows();
  void computeStates(const VectorX& x);
  void addTrackingTerm(int segment, int dof_index, const SplineBasis& basis, double weight,
                       double reference);
  void chainRule(const SampleGradient& gradient, int sample, int row, MatrixX& J,
                 const Vector6* dof_weight) const;
  double flightAcceleration(int dof) const { return dof == kZ ? -kGravity : 0.0; }

  VariableSpace space_ = VariableSpace::kKnotStates;
  MotionInput input_;
  MotionModel model_;
  MotionConfig config_;
  std::vector<Segment> segments_;
  std::vector<Sample> samples_;
  std::vector<std::array<SplineBasis, 3>> basis_;  // eta, eta-dot, eta-ddot per sample
  std::vector<int> dofs_;
  std::vector<CoefficientMap> maps_;
  std::vector<PhaseData> phases_;
  std::vector<MotionState> reference_;  // path regularizer at each sample
  std::vector<MotionState> states_;     // last evaluation
  std::vector<AngularMomentumRate> L_dot_;
  std::vector<SegmentCoefficients> alpha_;        // last evaluation, per segment (all DoFs)
  std::vector<std::vector<Affine>> knot_affine_;  // per optimized DoF: (n+1) * 3 entries
  std::vector<std::array<int, 3>> knot_owner_;    // free variable -> (DoF index, knot, quantity)
  PathRegularizer regularizer_;
  const PiecewiseQuintic* previous_ = nullptr;
  Vector6 zeta_0_, zeta_dot_0_;
  std::vector<InequalityRow> rows_;
  std::vector<RowType> slack_kind_;  // per slack: what it softens
  int n_spline_ = 0;
  int n_variables_ = 0;
  int n_formulation_equalities_ = 0;
  int n_linear_ = 0, n_zmp_ = 0, n_kinematic_ = 0, n_soft_ = 0;
  MatrixX H_;
  VectorX g_;
  double f0_ = 0.0;
  MatrixX A_eq_;
  VectorX b_eq_;
  std::vector<Eigen::Matrix<double, 6, 6>> Q_block_;  // coefficient-space cost per (k, dof)
  std::vector<SplineCoefficients> c_block_;
  VectorX c_scratch_;
  // Scratch and parked storage of build() and the evaluations (per tick: no heap once grown).
  mutable VectorX Hx_;
  std::vector<SupportPhase> spare_phases_;
  std::vector<PhaseData> spare_phase_data_;
  std::vector<std::vector<Affine>> spare_affine_;
  std::vector<Vector3> vertex_scratch_;
  std::vector<std::pair<int, RowType>> slacks_;
  std::vector<MotionState> knot_states_;
};

}  // namespace stride::motion
