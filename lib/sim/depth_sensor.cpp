#include "stride/sim/depth_sensor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "stride/sim/heightfield_ray_caster.hpp"

namespace stride::sim {
namespace {

std::uint64_t mix(std::uint64_t z) {  // splitmix64's finalizer
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform in (0, 1]: never 0, so the logarithm of Box-Muller stays finite.
double unitOpen(std::uint64_t bits) {
  return (static_cast<double>(bits >> 11) + 1.0) * 0x1.0p-53;
}

// The plane z = kNearPlane of S clips the boxes before projection. Tiny, so that a box almost
// touching the camera is still seen by the rays it blocks.
constexpr double kNearPlane = 1e-9;
// How far past the terrain hit a fallback ray still asks Bullet (m), so that Bullet's own hit on
// the same triangle is inside its segment.
constexpr double kTerrainSlack = 1e-6;

}  // namespace

void gaussianDraws(std::uint64_t seed, std::uint64_t frame, std::uint64_t pixel, double n[4]) {
  const std::uint64_t key = mix(mix(seed ^ 0x5851f42d4c957f2dULL) + frame * 0x9e3779b97f4a7c15ULL);
  for (int pair = 0; pair < 2; ++pair) {
    const std::uint64_t h1 = mix(key + mix(pixel * 4 + 2 * pair));
    const std::uint64_t h2 = mix(key + mix(pixel * 4 + 2 * pair + 1));
    const double r = std::sqrt(-2.0 * std::log(unitOpen(h1)));
    const double phi = 2.0 * std::numbers::pi * unitOpen(h2);
    n[2 * pair] = r * std::cos(phi);
    n[2 * pair + 1] = r * std::sin(phi);
  }
}

bool segmentHitsBox(const OrientedBox& box, const Vector3& origin, const Vector3& direction,
                    double length) {
  const Matrix3 R_t = box.w_T_box.linear().transpose();
  const Vector3 o = R_t * (origin - box.w_T_box.translation());
  const Vector3 d = R_t * direction;
  double t0 = 0.0, t1 = length;
  for (int i = 0; i < 3; ++i) {
    const double lo = -box.half_extents[i], hi = box.half_extents[i];
    if (d[i] == 0.0) {
      if (o[i] < lo || o[i] > hi) return false;
      continue;
    }
    double ta = (lo - o[i]) / d[i];
    double tb = (hi - o[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

bool shapeContains(const BodyShape& shape, const Vector3& p, double tolerance) {
  const Vector3 l = shape.w_T_shape.inverse() * p;
  const Vector3& h = shape.half_extents;
  switch (shape.type) {
    case BodyShape::Type::kBox:
      return (l.array().abs() <= h.array() + tolerance).all();
    case BodyShape::Type::kSphere:
      return l.norm() <= h.x() + tolerance;
    case BodyShape::Type::kCylinder:
      return l.head<2>().norm() <= h.x() + tolerance && std::abs(l.z()) <= h.z() + tolerance;
  }
  return false;
}

namespace {

// Intersects [t0, t1] with the slab |o + t d| <= h of one axis; false when it becomes empty.
bool clipToSlab(double o, double d, double h, double& t0, double& t1) {
  if (d == 0.0) return std::abs(o) <= h;
  double ta = (-h - o) / d, tb = (h - o) / d;
  if (ta > tb) std::swap(ta, tb);
  t0 = std::max(t0, ta);
  t1 = std::min(t1, tb);
  return t0 <= t1;
}

}  // namespace

bool rayEntersShape(const BodyShape& shape, const Vector3& origin, const Vector3& direction,
                    double max_distance, double& t) {
  const Matrix3 R_t = shape.w_T_shape.linear().transpose();
  const Vector3 o = R_t * (origin - shape.w_T_shape.translation());
  const Vector3 d = R_t * direction;
  const Vector3& h = shape.half_extents;
  double t0 = 0.0, t1 = max_distance;
  switch (shape.type) {
    case BodyShape::Type::kBox:
      for (int i = 0; i < 3; ++i)
        if (!clipToSlab(o[i], d[i], h[i], t0, t1)) return false;
      break;
    case BodyShape::Type::kSphere: {
      // |o + t d|^2 = r^2 with |d| = 1: t^2 + 2 b t + c = 0.
      const double b = o.dot(d), c = o.squaredNorm() - h.x() * h.x();
      const double disc = b * b - c;
      if (disc < 0.0) return false;
      const double root = std::sqrt(disc);
      t0 = std::max(t0, -b - root);
      t1 = std::min(t1, -b + root);
      if (t0 > t1) return false;
      break;
    }
    case BodyShape::Type::kCylinder: {
      // The side: |(o + t d)_xy|^2 = r^2, a t^2 + 2 b t + c = 0; then the caps' slab in z.
      const double a = d.head<2>().squaredNorm();
      const double b = o.head<2>().dot(d.head<2>());
      const double c = o.head<2>().squaredNorm() - h.x() * h.x();
      if (a == 0.0) {
        if (c > 0.0) return false;  // parallel to the axis, outside the side
      } else {
        const double disc = b * b - a * c;
        if (disc < 0.0) return false;
        const double root = std::sqrt(disc);
        t0 = std::max(t0, (-b - root) / a);
        t1 = std::min(t1, (-b + root) / a);
        if (t0 > t1) return false;
      }
      if (!clipToSlab(o.z(), d.z(), h.z(), t0, t1)) return false;
      break;
    }
  }
  t = t0;
  return true;
}

DepthSensor::DepthSensor(const DepthSensorConfig& config) : config_(config) {
  if (config_.width <= 0 || config_.height <= 0)
    throw std::invalid_argument("depth sensor: resolution must be positive");
  if (!(config_.horizontal_fov > 0.0 && config_.horizontal_fov < std::numbers::pi))
    throw std::invalid_argument("depth sensor: horizontal field of view must be in (0, pi)");
  if (!(config_.vertical_fov >= 0.0 && config_.vertical_fov < std::numbers::pi))
    throw std::invalid_argument("depth sensor: vertical field of view must be in [0, pi)");
  if (!(config_.min_range >= 0.0 && config_.max_range > config_.min_range))
    throw std::invalid_argument("depth sensor: needs 0 <= min_range < max_range");
  // Pinhole: the image spans the field of view edge to edge.
  fx_ = 0.5 * config_.width / std::tan(0.5 * config_.horizontal_fov);
  fy_ = config_.vertical_fov > 0.0 ? 0.5 * config_.height / std::tan(0.5 * config_.vertical_fov)
                                   : fx_;
  cx_ = 0.5 * config_.width;
  cy_ = 0.5 * config_.height;
  rays_.resize(static_cast<std::size_t>(pixelCount()));
  for (int v = 0; v < config_.height; ++v) {
    for (int u = 0; u < config_.width; ++u) {
      Ray& ray = rays_[u + config_.width * v];
      ray.u_n = (u + 0.5 - cx_) / fx_;
      ray.v_n = (v + 0.5 - cy_) / fy_;
      ray.direction = Vector3(ray.u_n, ray.v_n, 1.0).normalized();
      // Across the ray: the image x axis made orthogonal to it, then the third axis.
      ray.lateral_x = (Vector3::UnitX() - ray.direction.x() * ray.direction).normalized();
      ray.lateral_y = ray.direction.cross(ray.lateral_x);
    }
  }
  mask_.assign(rays_.size(), 0);
}

bool DepthSensor::emit(int pixel, double d, std::uint64_t seed, std::uint64_t frame,
                       std::vector<float>& points_s) const {
  if (d < config_.min_range || d > config_.max_range) return false;
  const Ray& ray = rays_[pixel];
  Vector3 p = d * ray.direction;
  if (config_.add_noise) {
    double n[4];
    gaussianDraws(seed, frame, static_cast<std::uint64_t>(pixel), n);
    const double s_n = config_.noise.sigmaNormal(d);
    const double s_l = config_.noise.sigmaLateral(d);
    p += (n[0] * s_n) * ray.direction + (n[1] * s_l) * ray.lateral_x + (n[2] * s_l) * ray.lateral_y;
  }
  points_s.push_back(static_cast<float>(p.x()));
  points_s.push_back(static_cast<float>(p.y()));
  points_s.push_back(static_cast<float>(p.z()));
  return true;
}

void DepthSensor::markCandidates(const Isometry3& w_T_s, std::span<const OrientedBox> bodies) {
  std::fill(mask_.begin(), mask_.end(), 0);
  const Isometry3 s_T_w = w_T_s.inverse();
  const int w = config_.width, h = config_.height;
  for (const OrientedBox& box : bodies) {
    const Isometry3 s_T_box = s_T_w * box.w_T_box;
    Vector3 corners[8];
    for (int i = 0; i < 8; ++i)
      corners[i] = s_T_box * Vector3((i & 1 ? 1 : -1) * box.half_extents.x(),
                                     (i & 2 ? 1 : -1) * box.half_extents.y(),
                                     (i & 4 ? 1 : -1) * box.half_extents.z());
    // The part of the box in front of the camera (z >= kNearPlane) is the convex hull of the
    // corners in front and of the points where edges cross the plane; its projection is inside
    // the rectangle of their normalized coordinates.
    double u_lo = std::numeric_limits<double>::infinity(), u_hi = -u_lo;
    double v_lo = u_lo, v_hi = -u_lo;
    auto include = [&](const Vector3& c) {
      u_lo = std::min(u_lo, c.x() / c.z());
      u_hi = std::max(u_hi, c.x() / c.z());
      v_lo = std::min(v_lo, c.y() / c.z());
      v_hi = std::max(v_hi, c.y() / c.z());
    };
    for (int i = 0; i < 8; ++i) {
      if (corners[i].z() >= kNearPlane) include(corners[i]);
      for (int axis = 1; axis < 8; axis <<= 1) {  // the 3 edges from corner i to a higher index
        const int j = i | axis;
        if (j == i) continue;
        const double zi = corners[i].z(), zj = corners[j].z();
        if ((zi < kNearPlane) != (zj < kNearPlane)) {
          const double s = (kNearPlane - zi) / (zj - zi);
          Vector3 c = corners[i] + s * (corners[j] - corners[i]);
          c.z() = kNearPlane;
          include(c);
        }
      }
    }
    if (!(u_lo <= u_hi)) continue;  // the box is wholly behind the camera
    // Pixel centres inside [u_lo, u_hi] x [v_lo, v_hi]: u_n = (col + 0.5 - cx) / fx, so
    // col = u_n fx + cx - 0.5; one pixel of margin each side, clamped before the cast.
    auto pixel = [](double x, int hi) {
      return static_cast<int>(std::clamp(x, -1.0, static_cast<double>(hi) + 1.0));
    };
    const int col_lo = std::max(0, pixel(std::floor(u_lo * fx_ + cx_ - 0.5), w) - 1);
    const int col_hi = std::min(w - 1, pixel(std::ceil(u_hi * fx_ + cx_ - 0.5), w) + 1);
    const int row_lo = std::max(0, pixel(std::floor(v_lo * fy_ + cy_ - 0.5), h) - 1);
    const int row_hi = std::min(h - 1, pixel(std::ceil(v_hi * fy_ + cy_ - 0.5), h) + 1);
    for (int row = row_lo; row <= row_hi; ++row)
      if (col_lo <= col_hi)
        std::fill(mask_.begin() + row * w + col_lo, mask_.begin() + row * w + col_hi + 1, 1);
  }
}

DepthCaptureStats DepthSensor::capture(const Isometry3& w_T_s, const HeightfieldRayCaster& terrain,
                                       std::span<const OrientedBox> bodies, const RayQuery* exact,
                                       std::uint64_t seed, std::uint64_t frame,
                                       std::vector<float>& points_s) {
  points_s.clear();
  const bool check_bodies = exact != nullptr && !bodies.empty();
  if (check_bodies) {
    grown_.assign(bodies.begin(), bodies.end());
    for (OrientedBox& box : grown_) box.half_extents.array() += DepthSensor::kBodySlack;
    markCandidates(w_T_s, grown_);
  }
  const Matrix3 R = w_T_s.linear();
  const Vector3 o = w_T_s.translation();
  DepthCaptureStats stats;
  stats.rays = pixelCount();
  RayHit hit;
  for (int i = 0; i < stats.rays; ++i) {
    const Vector3 d = R * rays_[i].direction;
    bool found = terrain.cast(o, d, config_.max_range, hit);
    double range = found ? hit.distance : config_.max_range;
    if (check_bodies && mask_[i]) {
      bool may_meet = false;
      for (const OrientedBox& box : grown_)
        if (segmentHitsBox(box, o, d, range)) {
          may_meet = true;
          break;
        }
      if (may_meet) {
        // Bullet answers over every object, but only up to the terrain hit already known
        // exactly (the two agree on the terrain): a shorter ray is a much cheaper rayTest.
        ++stats.fallbacks;
        double body_range;
        const double limit = found ? range + kTerrainSlack : config_.max_range;
        if (exact->cast(o, d, limit, body_range) && (!found || body_range < range)) {
          range = body_range;
          found = true;
        }
      }
    }
    if (found && emit(i, range, seed, frame, points_s)) ++stats.points;
  }
  return stats;
}

DepthCaptureStats DepthSensor::capture(const Isometry3& w_T_s, const HeightfieldRayCaster& terrain,
                                       std::span<const BodyShape> shapes, std::uint64_t seed,
                                       std::uint64_t frame, std::vector<float>& points_s) {
  points_s.clear();
  const Matrix3 R = w_T_s.linear();
  const Vector3 o = w_T_s.translation();
  seen_.clear();
  grown_.clear();
  for (const BodyShape& shape : shapes) {
    if (shapeContains(shape, o, kHousingTolerance)) continue;
    seen_.push_back(shape);
    // The box enclosing the shape, for the image rectangle (exact: the test below is exact).
    grown_.push_back(OrientedBox{shape.w_T_shape, shape.half_extents});
  }
  if (!seen_.empty()) markCandidates(w_T_s, grown_);
  DepthCaptureStats stats;
  stats.rays = pixelCount();
  RayHit hit;
  for (int i = 0; i < stats.rays; ++i) {
    const Vector3 d = R * rays_[i].direction;
    bool found = terrain.cast(o, d, config_.max_range, hit);
    double range = found ? hit.distance : config_.max_range;
    if (!seen_.empty() && mask_[i]) {
      ++stats.body_rays;
      for (const BodyShape& shape : seen_) {
        double t;
        if (rayEntersShape(shape, o, d, range, t) && (!found || t < range)) {
          range = t;
          found = true;
        }
      }
    }
    if (found && emit(i, range, seed, frame, points_s)) ++stats.points;
  }
  return stats;
}

DepthCaptureStats DepthSensor::captureExact(const Isometry3& w_T_s, const RayQuery& exact,
                                            std::uint64_t seed, std::uint64_t frame,
                                            std::vector<float>& points_s) const {
  points_s.clear();
  const Matrix3 R = w_T_s.linear();
  const Vector3 o = w_T_s.translation();
  DepthCaptureStats stats;
  stats.rays = pixelCount();
  stats.fallbacks = stats.rays;
  for (int i = 0; i < stats.rays; ++i) {
    double range;
    if (exact.cast(o, R * rays_[i].direction, config_.max_range, range) &&
        emit(i, range, seed, frame, points_s))
      ++stats.points;
  }
  return stats;
}

}  // namespace stride::sim
