#include "stride/foothold/foothold_qp.hpp"

#include <algorithm>
#include <stdexcept>

namespace stride::foothold {

FootholdQp::FootholdQp(int legs, const std::vector<std::vector<Position>>& reach_polygons,
                       const FootholdQpWeights& weights, int max_extra)
    : legs_(legs),
      extra_max_(max_extra),
      edges_(reach_polygons.empty() ? 0 : static_cast<int>(reach_polygons.front().size())),
      weights_(weights),
      factor_(2 * legs),
      solver_(2 * legs, 0, legs * edges_ + max_extra) {
  if (legs <= 0 || max_extra < 0) throw std::invalid_argument("FootholdQp: bad sizes");
  if (static_cast<int>(reach_polygons.size()) != legs) {
    throw std::invalid_argument("FootholdQp: one reach polygon per leg");
  }
  const int edges = edges_;
  if (edges < 3) throw std::invalid_argument("FootholdQp: reach polygon needs three vertices");
  if (!(weights.corrected.minCoeff() > 0.0) || !(weights.previous.minCoeff() >= 0.0)) {
    throw std::invalid_argument("FootholdQp: W_corr must be > 0 and W_prev >= 0");
  }
  normals_.assign(legs, Eigen::Matrix2Xd(2, edges));
  normal_offsets_.assign(legs, Eigen::VectorXd(edges));
  for (int leg = 0; leg < legs; ++leg) {
    const std::vector<Position>& polygon = reach_polygons[leg];
    if (static_cast<int>(polygon.size()) != edges) {
      throw std::invalid_argument("FootholdQp: every leg's reach polygon needs as many vertices");
    }
    Eigen::Matrix2Xd& normals = normals_[leg];
    Eigen::VectorXd& offsets = normal_offsets_[leg];
    for (int k = 0; k < edges; ++k) {
      const Eigen::Vector2d e = polygon[(k + 1) % edges] - polygon[k];
      const double length = e.norm();
      if (!(length > 0.0)) {
        throw std::invalid_argument("FootholdQp: repeated reach polygon vertex");
      }
      // Outward normal of a counter-clockwise polygon: the edge turned clockwise.
      normals.col(k) = Eigen::Vector2d(e.y(), -e.x()) / length;
      offsets(k) = normals.col(k).dot(polygon[k]);
    }
    // Convex and counter-clockwise: every vertex on the inner side of every edge.
    for (int k = 0; k < edges; ++k) {
      for (int j = 0; j < edges; ++j) {
        if (normals.col(k).dot(polygon[j]) > offsets(k) + 1e-12) {
          throw std::invalid_argument(
              "FootholdQp: reach polygon must be convex with vertices counter-clockwise");
        }
      }
    }
  }
  // Q = blockdiag(W_corr + W_prev) (Eq. 3.8 + 3.9): diagonal, so J0 = L^-T = diag(1/sqrt(q)).
  h_diag_ = weights.corrected + weights.previous;
  Eigen::MatrixXd J0 = Eigen::MatrixXd::Zero(2 * legs, 2 * legs);
  for (int i = 0; i < legs; ++i) {
    J0(2 * i, 2 * i) = 1.0 / std::sqrt(h_diag_.x());
    J0(2 * i + 1, 2 * i + 1) = 1.0 / std::sqrt(h_diag_.y());
  }
  if (factor_.setInverseCholeskyFactor(J0) != qp::QpStatus::kOptimal) {
    throw std::invalid_argument("FootholdQp: Hessian not positive definite");
  }
  const int rows = legs * edges + max_extra;
  g_ = Eigen::VectorXd::Zero(2 * legs);
  D_ = Eigen::MatrixXd::Zero(rows, 2 * legs);
  f_ = Eigen::VectorXd::Zero(rows);
  A_eq_.resize(0, 2 * legs);
  b_eq_.resize(0);
  constants_ = Eigen::VectorXd::Zero(legs);
}

void FootholdQp::setLeg(int leg, const Position& hip_p, const Position& r_corr_p,
                        const Position& r_prev_p, const Position& stance_shift_p) {
  const int edges = reachEdgeCount();
  // Eq. 3.8 and 3.9: c_i = -W_corr r_corr - W_prev r_prev (W diagonal, so W^T = W).
  g_.segment<2>(2 * leg) =
      -(weights_.corrected.cwiseProduct(r_corr_p) + weights_.previous.cwiseProduct(r_prev_p));
  constants_(leg) = 0.5 * (r_corr_p.dot(weights_.corrected.cwiseProduct(r_corr_p)) +
                           r_prev_p.dot(weights_.previous.cwiseProduct(r_prev_p)));
  // Reach polygon around the hip: n_k . (xi - hip - v_k) <= 0.
  for (int k = 0; k < edges; ++k) {
    const int row = leg * edges + k;
    D_.row(row).segment<2>(2 * leg) = normals_[leg].col(k).transpose();
    f_(row) = normal_offsets_[leg](k) + normals_[leg].col(k).dot(hip_p) +
              std::min(0.0, normals_[leg].col(k).dot(stance_shift_p));
  }
}

void FootholdQp::addHalfPlane(int leg, const Eigen::Vector2d& a, double b) {
  if (extra_ >= extra_max_) throw std::invalid_argument("FootholdQp: too many half-planes");
  const int row = legs_ * reachEdgeCount() + extra_;
  D_.row(row).setZero();
  D_.row(row).segment<2>(2 * leg) = a.transpose();
  f_(row) = b;
  ++extra_;
}

qp::QpStatus FootholdQp::solve(bool with_half_planes) {
  inequalities_ = legs_ * reachEdgeCount() + (with_half_planes ? extra_ : 0);
  constant_ = constants_.sum();
  return solver_.solve(factor_, g_, A_eq_, b_eq_, D_.topRows(inequalities_),
                       f_.head(inequalities_));
}

double FootholdQp::maxViolation() const {
  double worst = 0.0;
  const auto x = solver_.x();
  for (int row = 0; row < inequalities_; ++row) {
    worst = std::max(worst, D_.row(row).transpose().dot(x) - f_(row));
  }
  return worst;
}

bool FootholdQp::insideReach(int leg, const Position& xi_p, double tolerance) const {
  const int edges = reachEdgeCount();
  for (int k = 0; k < edges; ++k) {
    const int row = leg * edges + k;
    if (D_.row(row).segment<2>(2 * leg).transpose().dot(xi_p) > f_(row) + tolerance) return false;
  }
  return true;
}

}  // namespace stride::foothold
