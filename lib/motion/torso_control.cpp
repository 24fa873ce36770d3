#include "stride/motion/torso_control.hpp"

#include <array>
#include <cmath>

#include <Eigen/SVD>

#include "stride/common/euler_zyx.hpp"

namespace stride::motion {

namespace {

// Centred least squares on F of any Eigen type (fixed maximum size: no heap).
template <class MatrixF, class VectorPsi>
TerrainPlane fitCentred(const Vector3* points, int n, MatrixF& F, VectorPsi& psi) {
  TerrainPlane plane;
  if (n == 0) return plane;
  Vector3 mean = Vector3::Zero();
  for (int i = 0; i < n; ++i) mean += points[i];
  mean /= n;
  // Centred least squares: the offset d is exact for the mean, so only (a, b) need F^+; for
  // three or more non-collinear points this is the ordinary solution of Eq. 4.2.
  for (int i = 0; i < n; ++i) {
    F(i, 0) = points[i].x() - mean.x();
    F(i, 1) = points[i].y() - mean.y();
    psi(i) = points[i].z() - mean.z();
  }
  // Full U and V: Eigen supports thin ones only for a dynamic number of columns (F has 2; a
  // debug build asserts). U is at most kMaxPlanePoints square, and F^+ psi is the same.
  Eigen::JacobiSVD<MatrixF> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
  svd.setThreshold(1e-9);
  const Eigen::Vector2d ab = svd.solve(psi);
  plane.a = ab(0);
  plane.b = ab(1);
  plane.d = mean.z() - plane.a * mean.x() - plane.b * mean.y();
  return plane;
}

}  // namespace

TerrainPlane fitPlane(const Vector3* points, int n) {
  if (n <= kMaxPlanePoints) {
    // Per-tick path: storage of fixed maximum size, so the fit allocates nothing.
    Eigen::Matrix<double, Eigen::Dynamic, 2, 0, kMaxPlanePoints, 2> F(n, 2);
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxPlanePoints, 1> psi(n);
    return fitCentred(points, n, F, psi);
  }
  Eigen::MatrixXd F(n, 2);
  Eigen::VectorXd psi(n);
  return fitCentred(points, n, F, psi);
}

TerrainPlane fitPlane(const std::vector<Vector3>& points) {
  return fitPlane(points.data(), static_cast<int>(points.size()));
}

TerrainPlane adaptedPlane(const AdaptedPlaneLeg* legs, int n) {
  if (n > kMaxPlanePoints) {
    return adaptedPlane(std::vector<AdaptedPlaneLeg>(legs, legs + n));
  }
  std::array<Vector3, kMaxPlanePoints> points;
  for (int i = 0; i < n; ++i) {
    const AdaptedPlaneLeg& leg = legs[i];
    const double z = (1.0 - leg.alpha) * leg.p_stance.z() + leg.alpha * leg.z_foothold;
    points[i] = Vector3(leg.p_stance.x(), leg.p_stance.y(), z);
  }
  return fitPlane(points.data(), n);
}

TerrainPlane adaptedPlane(const std::vector<AdaptedPlaneLeg>& legs) {
  if (static_cast<int>(legs.size()) <= kMaxPlanePoints) {
    return adaptedPlane(legs.data(), static_cast<int>(legs.size()));
  }
  std::vector<Vector3> points;
  points.reserve(legs.size());
  for (const AdaptedPlaneLeg& leg : legs) {
    const double z = (1.0 - leg.alpha) * leg.p_stance.z() + leg.alpha * leg.z_foothold;
    points.emplace_back(leg.p_stance.x(), leg.p_stance.y(), z);
  }
  return fitPlane(points);
}

double planePitchAlongHeading(const TerrainPlane& plane, double heading) {
  const double slope = plane.a * std::cos(heading) + plane.b * std::sin(heading);
  return -std::atan(slope);
}

double extensionExcess(const TerrainPlane& plane, double yaw, double pitch,
                       const Vector3& r_b_com_hip) {
  const Vector3 r = rotationZyx(Vector3(yaw, pitch, 0.0)) * r_b_com_hip;
  return r.z() - r_b_com_hip.z() - (plane.a * r.x() + plane.b * r.y());
}

TorsoControl::TorsoControl(const TorsoControlConfig& config) : config_(config) {}

TerrainPlane TorsoControl::propagate(const TerrainPlane& from, const TerrainPlane& raw,
                                     double dt) const {
  const double T = config_.filter_time_constant;
  const double k = (T <= 0.0) ? 1.0 : 1.0 - std::exp(-std::max(dt, 0.0) / T);
  TerrainPlane y;
  y.a = from.a + k * (raw.a - from.a);
  y.b = from.b + k * (raw.b - from.b);
  y.d = from.d + k * (raw.d - from.d);
  return y;
}

const TerrainPlane& TorsoControl::update(const TerrainPlane& raw, double dt) {
  filtered_ = initialized_ ? propagate(filtered_, raw, dt) : raw;
  initialized_ = true;
  return filtered_;
}

Vector3 TorsoControl::orientation(const TerrainPlane& plane, double heading) const {
  return Vector3(heading, config_.pitch_scale * planePitchAlongHeading(plane, heading), 0.0);
}

double TorsoControl::height(const TerrainPlane& plane, double x, double y) const {
  return plane.height(x, y) + config_.nominal_height;
}

}  // namespace stride::motion
