#pragma once
// The foothold QP (thesis 3.3.4, Eq. 3.7-3.9): min_xi 1/2 xi^T Q xi + c^T xi s.t. D xi <= f with
// xi = (x_1, y_1, ..., x_n, y_n) the footholds in the virtual plane frame P. Per leg the cost
// tracks the corrected foothold (Eq. 3.8) and the previous solution (Eq. 3.9); the constraints
// keep each foothold inside a convex reach polygon around the leg's hip projected onto P, plus
// optional half-planes (stride's safety constraints, which keep a foothold on the safe side of
// a terrain edge). Q is constant (the diagonal weights), so its factor is computed once; a solve
// allocates nothing. Solved by the Goldfarb-Idnani method of lib/qp.
#include <algorithm>
#include <vector>

#include <Eigen/Core>

#include "stride/common/types.hpp"
#include "stride/qp/dense_qp_solver.hpp"
#include "stride/qp/hessian_factor.hpp"

namespace stride::foothold {

struct FootholdQpWeights {
  Eigen::Vector2d corrected{1.0, 1.0};  // diagonal of W_Corr (Eq. 3.8), > 0
  Eigen::Vector2d previous{0.1, 0.1};   // diagonal of W_Prev (Eq. 3.9), >= 0
};

class FootholdQp {
 public:
  // reach_polygons: per leg, vertices (P, m) relative to the leg's reference point (setLeg),
  // counter-clockwise, convex, at least three, the same count for every leg. max_extra:
  // half-planes per solve beyond the reach polygons. Throws std::invalid_argument on a polygon
  // that is not convex and counter-clockwise, unequal vertex counts or bad weights.
  FootholdQp(int legs, const std::vector<std::vector<Position>>& reach_polygons,
             const FootholdQpWeights& weights, int max_extra);
  // The same polygon for every leg.
  FootholdQp(int legs, const std::vector<Position>& reach_polygon, const FootholdQpWeights& weights,
             int max_extra)
      : FootholdQp(legs, std::vector<std::vector<Position>>(std::max(legs, 0), reach_polygon),
                   weights, max_extra) {}

  int legCount() const { return legs_; }
  int variableCount() const { return 2 * legs_; }
  int reachEdgeCount() const { return edges_; }

  // Per-solve inputs. setLeg writes leg i's reach rows and cost; clearHalfPlanes before adding
  // this solve's extra rows; addHalfPlane adds a . xi_leg <= b. stance_shift_p: how far the
  // reference point moves during the stance after the touch-down (P, m); the foothold must be in
  // reach at both ends of it, the polygon intersected with itself shifted by it (each edge's
  // half-plane tightened by min(0, n . shift): the polygons share their normals).
  void setLeg(int leg, const Position& hip_p, const Position& r_corr_p, const Position& r_prev_p,
              const Position& stance_shift_p = Position::Zero());
  void clearHalfPlanes() { extra_ = 0; }
  void addHalfPlane(int leg, const Eigen::Vector2d& a, double b);
  int halfPlaneCount() const { return extra_; }

  // Solves with the reach rows and, if with_half_planes, the extra rows.
  qp::QpStatus solve(bool with_half_planes = true);

  Position solution(int leg) const { return solver_.x().segment<2>(2 * leg); }
  int iterations() const { return solver_.iterations(); }
  // Cost of Eq. 3.8 + 3.9 at the solution, constants included (m^2 times the weights):
  // sum_i 1/2 |xi_i - r_corr_i|^2_W_corr + 1/2 |xi_i - r_prev_i|^2_W_prev.
  double cost() const { return solver_.objective() + constant_; }
  int inequalityCount() const { return inequalities_; }  // of the last solve
  // Largest D xi - f of the last solve over the rows used, at least 0 (m; 0 when feasible).
  double maxViolation() const;
  // True if xi_leg satisfies leg's reach rows within tolerance (m).
  bool insideReach(int leg, const Position& xi_p, double tolerance = 1e-9) const;
  // Outward unit normals (2 x edges) of leg's reach polygon.
  const Eigen::Matrix2Xd& reachNormals(int leg) const { return normals_[leg]; }

 private:
  int legs_;
  int extra_max_;
  int extra_ = 0;
  int inequalities_ = 0;
  int edges_ = 0;                                // vertices of each reach polygon
  std::vector<Eigen::Matrix2Xd> normals_;        // per leg, outward unit normal of each edge
  std::vector<Eigen::VectorXd> normal_offsets_;  // per leg, n_k . v_k
  Eigen::Vector2d h_diag_;                       // W_corr + W_prev
  FootholdQpWeights weights_;
  qp::HessianFactor factor_;
  qp::DenseQpSolver solver_;
  Eigen::VectorXd g_;
  Eigen::MatrixXd D_;
  Eigen::VectorXd f_;
  Eigen::MatrixXd A_eq_;
  Eigen::VectorXd b_eq_;
  Eigen::VectorXd constants_;  // per leg, the constant part of the cost
  double constant_ = 0.0;
};

}  // namespace stride::foothold
