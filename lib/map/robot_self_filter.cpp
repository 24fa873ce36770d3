#include "stride/map/robot_self_filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace stride::map {
namespace {

using robot::ShapeType;

// The shape's "half" vector: box half extents; cylinder (r, r, half length); sphere (r, r, r).
Vector3 halfSize(const robot::CollisionShape& shape) {
  return 0.5 * shape.size;
}

// Radius of the sphere about the shape's centre that holds the shape grown by `padding`.
double boundingRadius(const robot::CollisionShape& shape, double padding) {
  const Vector3 h = halfSize(shape);
  switch (shape.type) {
    case ShapeType::kBox:
      return h.norm() + padding;
    case ShapeType::kCylinder:
      return std::hypot(h.x(), h.z()) + padding;
    case ShapeType::kSphere:
      return h.x() + padding;
  }
  return 0.0;
}

// Squared distance from p (shape frame) to the shape, 0 inside: the inflated shape is the set
// within `padding` of it (the Minkowski sum with a ball, rounded edges and corners).
template <class V>
typename V::Scalar distanceSquared(ShapeType type, const V& p, const V& half) {
  using S = typename V::Scalar;
  switch (type) {
    case ShapeType::kBox: {
      const V d = (p.cwiseAbs() - half).cwiseMax(S(0));
      return d.squaredNorm();
    }
    case ShapeType::kCylinder: {
      const S radial = std::max(std::sqrt(p.x() * p.x() + p.y() * p.y()) - half.x(), S(0));
      const S axial = std::max(std::abs(p.z()) - half.z(), S(0));
      return radial * radial + axial * axial;
    }
    case ShapeType::kSphere: {
      const S d = std::max(p.norm() - half.x(), S(0));
      return d * d;
    }
  }
  return S(0);
}

}  // namespace

RobotSelfFilter::RobotSelfFilter(std::span<const robot::CollisionShape> shapes,
                                 const SelfFilterConfig& config)
    : config_(config), shapes_(shapes.begin(), shapes.end()), placed_(shapes.size()) {
  if (!(config.padding >= 0.0) || !std::isfinite(config.padding)) {
    throw std::invalid_argument("self-filter padding must be >= 0 m (got " +
                                std::to_string(config.padding) + ")");
  }
  for (const robot::CollisionShape& s : shapes_) {
    if (s.body < 0) throw std::invalid_argument("self-filter: a shape has a negative body index");
    num_bodies_ = std::max(num_bodies_, s.body + 1);
  }
}

void RobotSelfFilter::reserve(Eigen::Index n) {
  if (kept_.cols() < n) kept_.resize(3, n);
}

bool RobotSelfFilter::insideInflated(const robot::CollisionShape& shape, const Vector3& p_shape,
                                     double padding) {
  return distanceSquared(shape.type, p_shape, halfSize(shape)) <= padding * padding;
}

Eigen::Map<const Eigen::Matrix3Xf> RobotSelfFilter::filter(
    const Eigen::Ref<const Eigen::Matrix3Xf>& p_s, const Isometry3& w_T_s,
    std::span<const Isometry3> w_T_body) {
  if (static_cast<int>(w_T_body.size()) < num_bodies_) {
    throw std::invalid_argument("self-filter: poses of " + std::to_string(w_T_body.size()) +
                                " bodies given, the shapes need " + std::to_string(num_bodies_));
  }
  const Eigen::Index n = p_s.cols();
  reserve(n);  // allocates only for a cloud larger than any before

  // Place the shapes in S (in double, then stored as float like the points), and one sphere
  // around all of them: most of a cloud is terrain away from the robot, rejected by one test.
  const Isometry3 s_T_w = w_T_s.inverse();
  const double padding = config_.padding;
  Vector3 lo = Vector3::Constant(std::numeric_limits<double>::infinity());
  Vector3 hi = -lo;
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    const robot::CollisionShape& shape = shapes_[i];
    const Isometry3 s_T_shape = s_T_w * w_T_body[shape.body] * shape.b_T_shape;
    Placed& pl = placed_[i];
    pl.shape_R_s = s_T_shape.linear().transpose().cast<float>();
    pl.s_p_shape = s_T_shape.translation().cast<float>();
    pl.half = halfSize(shape).cast<float>();
    const double r = boundingRadius(shape, padding);
    pl.bound2 = static_cast<float>(r * r);
    pl.type = shape.type;
    lo = lo.cwiseMin(s_T_shape.translation() - Vector3::Constant(r));
    hi = hi.cwiseMax(s_T_shape.translation() + Vector3::Constant(r));
  }
  const Eigen::Vector3f all_centre = (0.5 * (lo + hi)).cast<float>();
  const float all_bound2 =
      shapes_.empty() ? -1.0f : static_cast<float>((0.5 * (hi - lo)).squaredNorm());
  const float padding2 = static_cast<float>(padding * padding);

  Eigen::Index kept = 0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Vector3f p = p_s.col(k);
    bool inside = false;
    // !(a <= b) rather than a > b: a NaN point is never inside.
    if ((p - all_centre).squaredNorm() <= all_bound2) {
      for (const Placed& pl : placed_) {
        const Eigen::Vector3f d = p - pl.s_p_shape;
        if (!(d.squaredNorm() <= pl.bound2)) continue;
        const Eigen::Vector3f q = pl.shape_R_s * d;
        if (distanceSquared(pl.type, q, pl.half) <= padding2) {
          inside = true;
          break;
        }
      }
    }
    if (!inside) kept_.col(kept++) = p;
  }
  last_removed_ = n - kept;
  return Eigen::Map<const Eigen::Matrix3Xf>(kept_.data(), 3, kept);
}

}  // namespace stride::map
