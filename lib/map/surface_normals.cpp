#include "stride/map/surface_normals.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Geometry>

namespace stride::map {

namespace {
constexpr int kSums = 10;  // n, x, y, z, xx, xy, xz, yy, yz, zz
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
}  // namespace

bool smallestEigenpair(const double c[6], double& lambda0, Eigen::Vector3d& v) {
  const double xx = c[0], xy = c[1], xz = c[2], yy = c[3], yz = c[4], zz = c[5];
  // det(C − λI) = −λ³ + t λ² − m λ + d.
  const double t = xx + yy + zz;
  const double m = xx * yy - xy * xy + xx * zz - xz * xz + yy * zz - yz * yz;
  const double d = xx * (yy * zz - yz * yz) - xy * (xy * zz - yz * xz) + xz * (xy * yz - yy * xz);
  if (!(t > 0.0)) return false;
  // Newton from λ = 0: on [0, λ0] the cubic is positive, decreasing and convex (its inflection
  // is at t/3 ≥ λ0), so the iterates rise monotonically to λ0.
  double lambda = 0.0;
  for (int it = 0; it < 60; ++it) {
    const double p = ((-lambda + t) * lambda - m) * lambda + d;
    const double dp = (-3.0 * lambda + 2.0 * t) * lambda - m;
    if (!(dp < 0.0)) break;  // λ0 is (numerically) a multiple root
    const double step = p / dp;
    lambda -= step;
    if (std::abs(step) <= 1e-15 * t) break;
  }
  // Below 1e-12 of the trace λ0 is the rounding of the moments (a flat patch gives ~1e-15 t):
  // report an exact plane (its √ would otherwise show as a 1e-7 relative roughness).
  if (lambda < 1e-12 * t) lambda = 0.0;
  lambda0 = lambda;
  // The eigenvector is orthogonal to the rows of C − λ0 I (rank 2 when λ0 is simple): take the
  // largest cross product of two rows (written out: this runs once per cell).
  const double a0 = xx - lambda, a1 = yy - lambda, a2 = zz - lambda;
  // r0 = (a0, xy, xz), r1 = (xy, a1, yz), r2 = (xz, yz, a2)
  const Eigen::Vector3d c01(xy * yz - xz * a1, xz * xy - a0 * yz, a0 * a1 - xy * xy);
  const Eigen::Vector3d c02(xy * a2 - xz * yz, xz * xz - a0 * a2, a0 * yz - xy * xz);
  const Eigen::Vector3d c12(a1 * a2 - yz * yz, yz * xz - xy * a2, xy * yz - a1 * xz);
  const double n01 = c01.squaredNorm(), n02 = c02.squaredNorm(), n12 = c12.squaredNorm();
  double best = n01;
  v = c01;
  if (n02 > best) {
    best = n02;
    v = c02;
  }
  if (n12 > best) {
    best = n12;
    v = c12;
  }
  // A cross product of size ~ (t·ε)² is rounding: λ0 is not simple, the patch no plane.
  if (!(best > 1e-24 * t * t * t * t)) return false;
  v /= std::sqrt(best);
  return true;
}

void SurfaceNormalEstimator::prepare(double rc, int nx, int ny) {
  if (rc != radius_cells_) {
    radius_cells_ = rc;
    rows_ = static_cast<int>(std::floor(rc + 1e-9));
    half_width_.resize(2 * rows_ + 1);
    for (int dy = -rows_; dy <= rows_; ++dy) {
      // Cells with dx² + dy² ≤ rc² (a hair of tolerance so exact boundary cells are in).
      half_width_[dy + rows_] =
          static_cast<int>(std::floor(std::sqrt(std::max(rc * rc - dy * dy, 0.0)) + 1e-9));
    }
  }
  if (nx != nx_ || ny != ny_) {
    nx_ = nx;
    ny_ = ny;
    prefix_.assign(static_cast<std::size_t>(ny) * (nx + 1) * kSums, 0.0);
  }
}

double SurfaceNormalEstimator::prefixSums(const Eigen::Ref<const Layer>& elevation,
                                          double inv_res) {
  const int nx = static_cast<int>(elevation.rows());
  const int ny = static_cast<int>(elevation.cols());
  // Coordinates in cells (x = ix, y = iy, z = (h − h_ref)/res): one scale for all three axes,
  // so eigenvectors are those of the metric covariance, and small numbers for the sums.
  double h_ref = 0.0;
  for (int i = 0; i < nx * ny; ++i) {
    const float h = elevation(i % nx, i / nx);
    if (!std::isnan(h)) {
      h_ref = h;
      break;
    }
  }
  for (int iy = 0; iy < ny; ++iy) {
    double* p = &prefix_[static_cast<std::size_t>(iy) * (nx + 1) * kSums];
    std::fill(p, p + kSums, 0.0);
    for (int ix = 0; ix < nx; ++ix) {
      const double* o = p + ix * kSums;
      double* q = p + (ix + 1) * kSums;
      const float h = elevation(ix, iy);
      if (std::isnan(h)) {
        std::copy(o, o + kSums, q);
        continue;
      }
      const double x = ix, y = iy, z = (h - h_ref) * inv_res;
      q[0] = o[0] + 1.0;
      q[1] = o[1] + x;
      q[2] = o[2] + y;
      q[3] = o[3] + z;
      q[4] = o[4] + x * x;
      q[5] = o[5] + x * y;
      q[6] = o[6] + x * z;
      q[7] = o[7] + y * y;
      q[8] = o[8] + y * z;
      q[9] = o[9] + z * z;
    }
  }
  return h_ref;
}

double SurfaceNormalEstimator::paraboloidCurvature(const Eigen::Ref<const Layer>& elevation, int ix,
                                                   int iy, double inv_res, const Eigen::Vector3d& n,
                                                   const Eigen::Matrix3d& C,
                                                   const Eigen::Vector3d& q_mean) const {
  // Least squares of a_j = c + g1 t1_j + g2 t2_j + κ u_j over the disc's points p_j, with
  // q_j = p_j − p_c (cells), a_j = n·q_j the height above the tangent plane at the cell,
  // t_j = T q_j the position within it (T = [t1 t2]ᵀ) and u_j = (|q_j|² − a_j²)/2. The tilt
  // terms keep the PCA normal's own error (a tilt of order (r/R)² on a sphere) out of κ:
  // without them the disc, lopsided in the tangent frame on a slope, turned that tilt into a
  // few % of 1/R. By the Frisch–Waugh theorem κ is u's coefficient after both sides are
  // centred and u is regressed on t: κ = cov(u, a) / (var u − cov(t, u)ᵀ cov(t)⁻¹ cov(t, u)).
  // Since n is an eigenvector of C = cov(q), cov(t, a) = T C n = 0, and cov(t) = T C Tᵀ,
  // cov(u, a) = n·cov(q, u), cov(t, u) = T cov(q, u): only Σu, Σu² and Σq u need a pass over
  // the disc's points (its moments up to the fourth would need 25 more prefix sums per cell).
  const int nx = static_cast<int>(elevation.rows());
  const int ny = static_cast<int>(elevation.cols());
  const float hc = elevation(ix, iy);
  double su = 0.0, suu = 0.0;
  Eigen::Vector3d squ = Eigen::Vector3d::Zero();
  int count = 0;
  for (int dy = -rows_; dy <= rows_; ++dy) {
    const int y = iy + dy;
    if (y < 0 || y >= ny) continue;
    const int w = half_width_[dy + rows_];
    const int a0 = std::max(ix - w, 0), b0 = std::min(ix + w + 1, nx);
    for (int x = a0; x < b0; ++x) {
      const float h = elevation(x, y);
      if (std::isnan(h)) continue;
      const double qx = x - ix, qy = dy, qz = (h - hc) * inv_res;
      const double a = n.x() * qx + n.y() * qy + n.z() * qz;
      const double u = 0.5 * (qx * qx + qy * qy + qz * qz - a * a);
      su += u;
      suu += u * u;
      squ += u * Eigen::Vector3d(qx, qy, qz);
      ++count;
    }
  }
  if (count < 4) return 0.0;  // the four coefficients need four points
  const double inv = 1.0 / count;
  const double u_mean = su * inv;
  const Eigen::Vector3d cov_qu = squ * inv - q_mean * u_mean;
  const double var_u = suu * inv - u_mean * u_mean;
  // Any orthonormal basis of the tangent plane: κ does not depend on which.
  const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
  const Eigen::Vector2d cov_tu(t1.dot(cov_qu), t2.dot(cov_qu));
  const double c11 = t1.dot(C * t1), c12 = t1.dot(C * t2), c22 = t2.dot(C * t2);
  const double det = c11 * c22 - c12 * c12;
  if (!(det > 0.0)) return 0.0;
  const double explained = (c22 * cov_tu.x() * cov_tu.x() - 2.0 * c12 * cov_tu.x() * cov_tu.y() +
                            c11 * cov_tu.y() * cov_tu.y()) /
                           det;
  const double residual_var = var_u - explained;
  // All points on one circle around the cell (or collinear with it): no paraboloid to fit.
  if (!(residual_var > 1e-9 * var_u)) return 0.0;
  return std::abs(n.dot(cov_qu) / residual_var);
}

void SurfaceNormalEstimator::compute(const Eigen::Ref<const Layer>& elevation, double resolution,
                                     double radius, SurfaceMeasures& out) {
  const int nx = static_cast<int>(elevation.rows());
  const int ny = static_cast<int>(elevation.cols());
  if (!(resolution > 0.0) || !(radius >= resolution)) {
    throw std::invalid_argument("surface normals: need resolution > 0 and radius >= resolution");
  }
  for (Layer* l :
       {&out.normal_x, &out.normal_y, &out.normal_z, &out.slope, &out.curvature, &out.roughness}) {
    l->resize(nx, ny);
  }
  if (nx == 0 || ny == 0) return;

  prepare(radius / resolution, nx, ny);
  const double inv_res = 1.0 / resolution;
  const double h_ref = prefixSums(elevation, inv_res);

  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      const float h = elevation(ix, iy);
      bool ok = !std::isnan(h);
      double S[kSums] = {0};
      if (ok) {
        for (int dy = -rows_; dy <= rows_; ++dy) {
          const int y = iy + dy;
          if (y < 0 || y >= ny) continue;
          const int w = half_width_[dy + rows_];
          const int a = std::max(ix - w, 0), b = std::min(ix + w + 1, nx);
          const double* row = &prefix_[static_cast<std::size_t>(y) * (nx + 1) * kSums];
          const double* pa = row + a * kSums;
          const double* pb = row + b * kSums;
          for (int c = 0; c < kSums; ++c) S[c] += pb[c] - pa[c];
        }
        ok = S[0] >= 3.0;
      }
      double lambda0 = 0.0;
      Eigen::Vector3d n;
      double mx = 0, my = 0, mz = 0;
      double C[6] = {0};
      if (ok) {
        const double inv = 1.0 / S[0];
        mx = S[1] * inv;
        my = S[2] * inv;
        mz = S[3] * inv;
        C[0] = S[4] * inv - mx * mx;
        C[1] = S[5] * inv - mx * my;
        C[2] = S[6] * inv - mx * mz;
        C[3] = S[7] * inv - my * my;
        C[4] = S[8] * inv - my * mz;
        C[5] = S[9] * inv - mz * mz;
        ok = smallestEigenpair(C, lambda0, n);
      }
      if (!ok) {
        out.normal_x(ix, iy) = out.normal_y(ix, iy) = out.normal_z(ix, iy) = kNaN;
        out.slope(ix, iy) = out.curvature(ix, iy) = out.roughness(ix, iy) = kNaN;
        continue;
      }
      if (n.z() < 0.0) n = -n;
      out.normal_x(ix, iy) = static_cast<float>(n.x());
      out.normal_y(ix, iy) = static_cast<float>(n.y());
      out.normal_z(ix, iy) = static_cast<float>(n.z());
      // Slope in float (what the layer stores; atan2f is half the cost of the double one).
      out.slope(ix, iy) = std::atan2(static_cast<float>(std::sqrt(n.x() * n.x() + n.y() * n.y())),
                                     static_cast<float>(n.z()));
      out.roughness(ix, iy) = static_cast<float>(std::sqrt(lambda0) * resolution);
      Eigen::Matrix3d cov;
      cov << C[0], C[1], C[2], C[1], C[3], C[4], C[2], C[4], C[5];
      const Eigen::Vector3d q_mean(mx - ix, my - iy, mz - (h - h_ref) * inv_res);
      out.curvature(ix, iy) = static_cast<float>(
          paraboloidCurvature(elevation, ix, iy, inv_res, n, cov, q_mean) * inv_res);
    }
  }
}

}  // namespace stride::map
