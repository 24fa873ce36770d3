// Normals and local-plane measures (thesis 2.1.1–2.1.2) against closed forms — planes (exact)
// and spheres (the leading-order error of a PCA over a horizontal disc, derived below) — and
// against two independent implementations: a brute-force PCA with Eigen's iterative solver, and
// PCL's pcl::NormalEstimation on the same cells and radius.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <pcl/features/normal_3d.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include "map_test_constants.hpp"
#include "stride/map/surface_normals.hpp"

namespace stride::map {
namespace {

using testing::kRes;

Eigen::Vector3d normalAt(const SurfaceMeasures& m, int ix, int iy) {
  return Eigen::Vector3d(m.normal_x(ix, iy), m.normal_y(ix, iy), m.normal_z(ix, iy));
}

// Heights of f(x, y) at the cell centres of an nx × ny grid with its min corner at (x0, y0).
template <typename F>
Layer sample(int nx, int ny, double x0, double y0, F f) {
  Layer h(nx, ny);
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      h(ix, iy) = static_cast<float>(f(x0 + (ix + 0.5) * kRes, y0 + (iy + 0.5) * kRes));
    }
  }
  return h;
}

TEST(SmallestEigenpair, MatchesEigenOnRandomCovariances) {
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int k = 0; k < 1000; ++k) {
    Eigen::Matrix3d A;
    for (int i = 0; i < 9; ++i) A(i) = g(rng);
    A.row(2) *= 0.05 + 0.5 * (k % 10) / 10.0;  // flattish patches, as terrain gives
    const Eigen::Matrix3d C = A * A.transpose();
    const double c[6] = {C(0, 0), C(0, 1), C(0, 2), C(1, 1), C(1, 2), C(2, 2)};
    double lambda0 = 0;
    Eigen::Vector3d v;
    ASSERT_TRUE(smallestEigenpair(c, lambda0, v));
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
    const double gap = es.eigenvalues()(1) - es.eigenvalues()(0);
    EXPECT_NEAR(lambda0, es.eigenvalues()(0), 1e-12 * es.eigenvalues()(2));
    // Eigenvector accuracy degrades as ε·λ2/gap.
    const Eigen::Vector3d ref = es.eigenvectors().col(0);
    EXPECT_LT(std::min((v - ref).norm(), (v + ref).norm()),
              1e-12 * es.eigenvalues()(2) / gap + 1e-13);
  }
  // λ0 = λ1: no unique normal.
  const double flat_line[6] = {1.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  double l = 0;
  Eigen::Vector3d v;
  EXPECT_FALSE(smallestEigenpair(flat_line, l, v));
}

TEST(SurfaceNormals, PlaneNormalsSlopeAndMeasuresAreExact) {
  SurfaceNormalEstimator est;
  SurfaceMeasures m;
  // Tilts from level to 60°, several azimuths, the radii of use; border cells (clipped discs)
  // included. (Heights are float32, as on the wire: their rounding, ~6e-8 m here, bounds the
  // accuracy to ~1e-7 over a 5 cm disc but to ~2e-6 over a disc of one cell.)
  for (const auto& tilt : std::vector<std::pair<double, double>>{
           {0.0, 0.0}, {0.3, -0.2}, {-0.05, 0.7}, {1.2, 1.0}, {0.0, -1.7}}) {
    const double a = tilt.first, b = tilt.second;  // z = a x + b y + …
    // Heights within ±1 m (float32 resolution ≤ 6e-8 m) on a 0.8 m × 0.7 m grid.
    const Layer h = sample(40, 35, 0.5, -0.3, [&](double x, double y) {
      return a * (x - 0.9) + b * (y - 0.05) + 0.1;
    });
    const Eigen::Vector3d n_true = Eigen::Vector3d(-a, -b, 1.0).normalized();
    const double slope_true = std::atan(std::hypot(a, b));
    for (double radius : {0.05, 0.1}) {
      est.compute(h, kRes, radius, m);
      for (int iy = 0; iy < h.cols(); ++iy) {
        for (int ix = 0; ix < h.rows(); ++ix) {
          ASSERT_LT((normalAt(m, ix, iy) - n_true).norm(), 1e-6)
              << a << "," << b << " r " << radius;
          ASSERT_NEAR(m.slope(ix, iy), slope_true, 1e-6);
          ASSERT_LT(m.roughness(ix, iy), 1e-6);
          ASSERT_LT(m.curvature(ix, iy), 1e-3);
        }
      }
    }
  }
}

// A sphere of radius R sampled at cell centres. PCA over a horizontal disc of radius r around
// a point of polar angle θ: in the tangent frame (u downhill, v across, w = −(u² + v²)/2R) the
// disc's points have u = Δx / cos θ + tan θ (u² + v²)/2R with (Δx, Δy) uniform in the disc, so
// the patch is shifted downhill by E[u] = tan θ r² (1 + sec² θ)/8R and skewed by
// E[(u − ū)³] = 3 sec² θ (tan θ / 2R) r⁴ (sec² θ/16 − 1/48). A least-squares plane through
// w(u) then tilts by (E[u] + E[(u − ū)³]/(2 Var u))/R, which gives the normal's error
//   ε(θ) = (r/R)² tan θ (1 + 5 sec² θ) / 16   (to leading order in r/R).
double sphereNormalError(double r, double R, double theta) {
  const double sec2 = 1.0 / std::pow(std::cos(theta), 2);
  return (r / R) * (r / R) * std::tan(theta) * (1.0 + 5.0 * sec2) / 16.0;
}

TEST(SurfaceNormals, SphereNormalsHaveTheExpectedAccuracyForTheRadius) {
  SurfaceNormalEstimator est;
  SurfaceMeasures m;
  for (double R : {0.5, 1.0}) {
    const int n = static_cast<int>(2.0 * R / kRes);
    const Layer h = sample(n, n, -R, -R, [&](double x, double y) {
      const double q = R * R - x * x - y * y;
      return q > 0.0 ? std::sqrt(q) : std::numeric_limits<double>::quiet_NaN();
    });
    for (double r : {0.05, 0.1}) {
      est.compute(h, kRes, r, m);
      int checked = 0;
      double worst_ratio_hi = 0.0, worst_ratio_lo = 1e9, kappa_lo = 1e9, kappa_hi = 0.0;
      for (int iy = 0; iy < n; ++iy) {
        for (int ix = 0; ix < n; ++ix) {
          const double x = -R + (ix + 0.5) * kRes, y = -R + (iy + 0.5) * kRes;
          const double rho = std::hypot(x, y);
          const double theta = std::asin(std::min(rho / R, 1.0));
          // Slopes 6°–46°, discs wholly on the sphere.
          if (theta < 0.1 || theta > 0.8 || rho + r > R * std::sin(0.9)) continue;
          const Eigen::Vector3d n_true = Eigen::Vector3d(x, y, h(ix, iy)) / R;
          const double err = (normalAt(m, ix, iy) - n_true).norm();
          const double eps = sphereNormalError(r, R, theta);
          worst_ratio_hi = std::max(worst_ratio_hi, err / eps);
          worst_ratio_lo = std::min(worst_ratio_lo, err / eps);
          // Higher orders and the discrete disc add up to ~35 % at r/R = 0.2.
          EXPECT_LT(err, 1.35 * eps + 1e-6) << "R " << R << " r " << r << " θ " << theta;
          EXPECT_GT(err, 0.8 * eps) << "R " << R << " r " << r << " θ " << theta;
          // The curvature of a sphere is 1/R at any slope (tangent-frame paraboloid), plus the
          // sphere's quartic term: ρ⁴/8R³ fitted by κρ²/2 over a disc (ρ² uniform on [0, r²])
          // adds r²/4R³.
          const double q = (r / R) * (r / R);
          EXPECT_NEAR(m.curvature(ix, iy) * R, 1.0 + q / 4.0, 0.002 + q / 4.0);
          kappa_lo = std::min(kappa_lo, m.curvature(ix, iy) * R);
          kappa_hi = std::max(kappa_hi, m.curvature(ix, iy) * R);
          ++checked;
        }
      }
      EXPECT_GT(checked, 500);
      std::printf(
          "sphere R %.1f r %.2f: error / ε in [%.3f, %.3f], κR in [%.4f, %.4f] over %d cells\n", R,
          r, worst_ratio_lo, worst_ratio_hi, kappa_lo, kappa_hi, checked);
    }
  }
}

// Brute-force PCA of one cell: collect the disc, two-pass covariance, Eigen's iterative solver.
struct Reference {
  bool valid = false;
  Eigen::Vector3d normal;
  double roughness = 0, curvature = 0;
};
Reference bruteForce(const Layer& h, int ix, int iy, double radius) {
  Reference ref;
  if (std::isnan(h(ix, iy))) return ref;
  std::vector<Eigen::Vector3d> pts;
  const int w = static_cast<int>(radius / kRes) + 1;
  for (int dy = -w; dy <= w; ++dy) {
    for (int dx = -w; dx <= w; ++dx) {
      const int x = ix + dx, y = iy + dy;
      if (x < 0 || y < 0 || x >= h.rows() || y >= h.cols() || std::isnan(h(x, y))) continue;
      if ((dx * dx + dy * dy) * kRes * kRes > radius * radius * (1 + 1e-9)) continue;
      pts.emplace_back(x * kRes, y * kRes, h(x, y));
    }
  }
  if (pts.size() < 3) return ref;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) C += (p - mean) * (p - mean).transpose();
  C /= static_cast<double>(pts.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  ref.valid = true;
  ref.normal = es.eigenvectors().col(0);
  if (ref.normal.z() < 0) ref.normal = -ref.normal;
  ref.roughness = std::sqrt(std::max(es.eigenvalues()(0), 0.0));
  // The paraboloid a = c + g·t + κ u by Eigen's QR on [1 t1 t2 u] (a second method), the
  // tangent basis from Eigen's unitOrthogonal.
  const Eigen::Vector3d pc(ix * kRes, iy * kRes, h(ix, iy));
  const Eigen::Vector3d t1 = ref.normal.unitOrthogonal(), t2 = ref.normal.cross(t1);
  Eigen::MatrixXd A(pts.size(), 4);
  Eigen::VectorXd b(pts.size());
  for (std::size_t j = 0; j < pts.size(); ++j) {
    const Eigen::Vector3d d = pts[j] - pc;
    const double a = ref.normal.dot(d);
    A.row(j) << 1.0, t1.dot(d), t2.dot(d), 0.5 * (d.squaredNorm() - a * a);
    b(j) = a;
  }
  ref.curvature = pts.size() >= 4 ? std::abs(A.colPivHouseholderQr().solve(b)(3)) : 0.0;
  return ref;
}

TEST(SurfaceNormals, MatchBruteForcePcaOnRoughTerrainWithHoles) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Layer h = sample(70, 64, 0.0, 0.0, [&](double x, double y) {
    return 0.1 * std::sin(4 * x) * std::cos(3 * y) + 0.3 * x + (x > 0.7 ? 0.12 : 0.0) +
           0.004 * (u(rng) - 0.5);
  });
  for (int i = 0; i < h.size(); ++i) {
    if (u(rng) < 0.15) h(i) = std::numeric_limits<float>::quiet_NaN();
  }
  SurfaceNormalEstimator est;
  SurfaceMeasures m;
  for (double radius : {0.03, 0.05, 0.09}) {
    est.compute(h, kRes, radius, m);
    int valid = 0;
    for (int iy = 0; iy < h.cols(); ++iy) {
      for (int ix = 0; ix < h.rows(); ++ix) {
        const Reference ref = bruteForce(h, ix, iy, radius);
        ASSERT_EQ(ref.valid, !std::isnan(m.normal_z(ix, iy))) << ix << "," << iy;
        if (!ref.valid) continue;
        ++valid;
        EXPECT_LT((normalAt(m, ix, iy) - ref.normal).norm(), 2e-6);
        EXPECT_NEAR(m.roughness(ix, iy), ref.roughness, 1e-7 + 1e-5 * ref.roughness);
        EXPECT_NEAR(m.curvature(ix, iy), ref.curvature, 1e-4 + 1e-4 * ref.curvature);
        EXPECT_NEAR(m.slope(ix, iy), std::acos(ref.normal.z()), 2e-6);
      }
    }
    EXPECT_GT(valid, 3000);
  }
}

TEST(SurfaceNormals, CurvatureOfANoisyPlaneIsTheNoiseOfAFitToTheWholeDisc) {
  // A flat floor with N(0, σ) heights: κ of the least-squares paraboloid is ~N(0, σ/√S) with
  // S = Σ(u − ū)² over the disc's cells, u = ρ²/2, so the median |κ| is 0.6745 σ/√S. (An
  // estimate from the cell's own height alone has the median 0.6745 · 2σ/E ρ², 2.7 times more
  // on this disc.)
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.005);
  const double sigma = 0.005, radius = 2.5 * kRes;
  const Layer h = sample(80, 80, 0.0, 0.0, [&](double, double) { return noise(rng); });
  SurfaceNormalEstimator est;
  SurfaceMeasures m;
  est.compute(h, kRes, radius, m);
  std::vector<double> u;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx)
      if (dx * dx + dy * dy <= 6.25) u.push_back(0.5 * (dx * dx + dy * dy) * kRes * kRes);
  double mean = 0.0, S = 0.0;
  for (double v : u) mean += v / static_cast<double>(u.size());
  for (double v : u) S += (v - mean) * (v - mean);
  std::vector<double> kappa;
  for (int iy = 3; iy < 77; ++iy)
    for (int ix = 3; ix < 77; ++ix) kappa.push_back(m.curvature(ix, iy));
  std::nth_element(kappa.begin(), kappa.begin() + kappa.size() / 2, kappa.end());
  const double median = kappa[kappa.size() / 2];
  EXPECT_NEAR(median, 0.6745 * sigma / std::sqrt(S), 0.1 * 0.6745 * sigma / std::sqrt(S));
}

TEST(SurfaceNormals, TooFewOrCollinearCellsGiveNoNormal) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Layer h = Layer::Constant(9, 9, nan);
  h(4, 4) = 0.1f;
  h(5, 4) = 0.2f;  // two cells: no plane
  SurfaceNormalEstimator est;
  SurfaceMeasures m;
  est.compute(h, kRes, 0.05, m);
  EXPECT_TRUE(std::isnan(m.normal_z(4, 4)));
  h(6, 4) = 0.3f;  // three collinear points (x and z linear): no unique plane
  est.compute(h, kRes, 0.05, m);
  EXPECT_TRUE(std::isnan(m.normal_z(5, 4)));
  h(6, 4) = 0.25f;  // off the line, but all at one y: the plane y = const, a vertical wall
  est.compute(h, kRes, 0.05, m);
  EXPECT_NEAR(std::abs(m.normal_y(5, 4)), 1.0, 1e-6);
  EXPECT_NEAR(m.slope(5, 4), M_PI / 2, 1e-6);
  EXPECT_TRUE(std::isnan(m.normal_z(0, 0)));  // unknown cell: nothing
  EXPECT_TRUE(std::isnan(m.slope(0, 0)));
}

TEST(SurfaceNormals, AgreeWithPclNormalEstimation) {
  // Gentle terrain (slopes < 0.45): the 3-D radius search of PCL then selects exactly the cells
  // of our horizontal disc (cells inside the disc are ≤ √5 cells away, outside ≥ √8, r = 2.5).
  const Layer h = sample(60, 60, -0.6, -0.6, [](double x, double y) {
    return 0.04 * std::sin(5 * x + 1) * std::cos(4 * y) + 0.1 * x;
  });
  SurfaceNormalEstimator est;
  SurfaceMeasures m;
  est.compute(h, kRes, 0.05, m);

  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (int iy = 0; iy < h.cols(); ++iy) {
    for (int ix = 0; ix < h.rows(); ++ix) {
      cloud->push_back(pcl::PointXYZ(static_cast<float>(-0.6 + (ix + 0.5) * kRes),
                                     static_cast<float>(-0.6 + (iy + 0.5) * kRes), h(ix, iy)));
    }
  }
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(cloud);
  ne.setSearchMethod(
      pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  ne.setRadiusSearch(0.05);
  pcl::PointCloud<pcl::Normal> normals;
  ne.compute(normals);
  ASSERT_EQ(normals.size(), cloud->size());
  double worst = 0.0;
  for (int iy = 0; iy < h.cols(); ++iy) {
    for (int ix = 0; ix < h.rows(); ++ix) {
      const auto& p = normals[static_cast<std::size_t>(ix + h.rows() * iy)];
      Eigen::Vector3d n_pcl(p.normal_x, p.normal_y, p.normal_z);
      if (n_pcl.z() < 0) n_pcl = -n_pcl;
      const double d = (normalAt(m, ix, iy) - n_pcl).norm();
      worst = std::max(worst, d);
      EXPECT_LT(d, 1e-4) << ix << "," << iy;  // PCL accumulates in float
    }
  }
  std::printf("largest |n_ours − n_pcl| = %.2e\n", worst);
}

}  // namespace
}  // namespace stride::map
