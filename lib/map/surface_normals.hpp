#pragma once
// Surface normals and the local-plane measures of map-score (thesis 2.1.1 and 2.1.2).
// For every cell with a height, the cell centres (x, y, elevation) within a disc of radius r
// around it (horizontal distance, the cell itself included) give the 3 × 3 covariance
// C = mean((p − p̄)(p − p̄)ᵀ) with eigenvalues λ0 ≤ λ1 ≤ λ2; then
//   normal    = the eigenvector of λ0, oriented so n_z > 0 (PCA, 2.1.1); NaN when fewer than 3
//               cells have a height or they are collinear;
//   slope     = the angle between the normal and e_z, atan2(√(n_x² + n_y²), n_z) (= acos n_z,
//               better conditioned near 0), rad;
//   roughness = √λ0, the RMS distance of the patch from its fitted plane along the normal, m
//               (2.1.2 "deviation along the direction of the surface normal");
//   curvature = |κ|, 1/m, of the least-squares paraboloid a = c + g·t + κ ρ_t²/2 through the
//               patch, a the height of a point above the tangent plane at the cell's own point
//               p_c (normal n), t its position within that plane and ρ_t = |t| (a sphere of
//               radius R gives ≈ 1/R at any slope, a plane 0) (2.1.2 "deviation of a local patch
//               from a plane"). Every point of the disc counts, so height noise σ enters as
//               about σ/√(N var(ρ_t²/2)); the cell's own distance from the
//               patch plane alone (2 n·(p_c − p̄)/E ρ_t², the estimate this replaced) carries
//               2σ/E ρ_t²: 8 1/m for σ = 5 mm on a 5 cm disc.
// Speed: the sums Σ1, Σx, Σy, Σz, Σxx, … over a disc come from per-row prefix sums (a disc is
// 2⌊r/res⌋+1 row runs), O(rows) per cell whatever r is, and λ0 from Newton's method on the
// characteristic cubic started at 0, which converges monotonically to the smallest root. The
// curvature's fit visits the disc's cells once more (O(r²) per cell).
#include <vector>

#include "stride/map/map_layers.hpp"

namespace stride::map {

struct SurfaceMeasures {
  Layer normal_x, normal_y, normal_z;  // unit normal in W
  Layer slope;                         // rad
  Layer curvature;                     // 1/m
  Layer roughness;                     // m
};

// Smallest eigenvalue of a symmetric positive semi-definite 3 × 3 matrix (entries xx, xy, xz,
// yy, yz, zz) and its unit eigenvector; returns false (normal undefined) when the two smallest
// eigenvalues coincide up to rounding.
bool smallestEigenpair(const double c[6], double& lambda0, Eigen::Vector3d& v);

class SurfaceNormalEstimator {
 public:
  // Computes every layer of `out` (resized to nx × ny) from heights (NaN = unknown) on a grid of
  // the given resolution (m), over discs of radius `radius` (m, ≥ one cell). Cells without a
  // height get NaN. Allocates only when the grid size or the radius changes.
  void compute(const Eigen::Ref<const Layer>& elevation, double resolution, double radius,
               SurfaceMeasures& out);

 private:
  // The steps of compute: the disc of radius rc cells (rows_, half_width_) and the buffers for
  // an nx × ny map; the per-row prefix sums of the cell coordinates (returns h_ref, the height
  // the z coordinates are taken from).
  void prepare(double rc, int nx, int ny);
  double prefixSums(const Eigen::Ref<const Layer>& elevation, double inv_res);
  // The curvature of cell (ix, iy), in 1/cell, from its normal n, the covariance C of its
  // disc's points and their mean relative to the cell's own point (cells; inv_res = 1/res).
  double paraboloidCurvature(const Eigen::Ref<const Layer>& elevation, int ix, int iy,
                             double inv_res, const Eigen::Vector3d& n, const Eigen::Matrix3d& C,
                             const Eigen::Vector3d& q_mean) const;

  std::vector<double> prefix_;   // per row: (nx + 1) × kSums running sums
  std::vector<int> half_width_;  // disc run half-width of row offset dy = −R … R
  int nx_ = 0, ny_ = 0, rows_ = -1;
  double radius_cells_ = -1.0;
};

}  // namespace stride::map
