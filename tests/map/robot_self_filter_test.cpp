// Checks the robot self-filter against points placed by construction at a known distance from
// each primitive (inside it, within the padding of a face, a cylinder's side or cap, a sphere, a
// box corner — or beyond the padding along the outward normal), through random body and sensor
// poses; the padding's effect on points at a known distance; that kept points keep their order
// and that NaN points are kept.
#include "stride/map/robot_self_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace stride::map {
namespace {

using robot::CollisionShape;
using robot::ShapeType;

Isometry3 randomPose(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Isometry3 T = Isometry3::Identity();
  T.linear() = Quaternion(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  T.translation() = spread * Vector3(u(rng), u(rng), u(rng));
  return T;
}

CollisionShape makeShape(ShapeType type, const Vector3& size, int body, const Isometry3& b_T) {
  CollisionShape s;
  s.type = type;
  s.size = size;
  s.body = body;
  s.b_T_shape = b_T;
  return s;
}

// A point of the shape's surface (shape frame) with its outward normal, away from edges, and how
// deep the shape is below it along the normal.
struct SurfacePoint {
  Vector3 p, n;
  double depth;
};

SurfacePoint surfacePoint(const CollisionShape& s, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vector3 h = 0.5 * s.size;
  switch (s.type) {
    case ShapeType::kBox: {
      const int axis = static_cast<int>(rng() % 3);
      const double sign = rng() % 2 ? 1.0 : -1.0;
      Vector3 p(0.9 * h.x() * u(rng), 0.9 * h.y() * u(rng), 0.9 * h.z() * u(rng));
      p(axis) = sign * h(axis);
      return {p, sign * Vector3::Unit(axis), 2.0 * h(axis)};
    }
    case ShapeType::kCylinder: {
      const double a = M_PI * u(rng);
      if (rng() % 2) {  // side
        const Vector3 n(std::cos(a), std::sin(a), 0.0);
        return {h.x() * n + Vector3(0, 0, 0.9 * h.z() * u(rng)), n, h.x()};
      }
      const double sign = rng() % 2 ? 1.0 : -1.0;
      const double rho = 0.9 * h.x() * std::abs(u(rng));
      return {Vector3(rho * std::cos(a), rho * std::sin(a), sign * h.z()), sign * Vector3::UnitZ(),
              2.0 * h.z()};
    }
    case ShapeType::kSphere: {
      const Vector3 n = Vector3(u(rng), u(rng), u(rng)).normalized();
      return {h.x() * n, n, h.x()};
    }
  }
  return {};
}

struct Labelled {
  std::vector<Vector3> p_w;
  std::vector<bool> inside;
};

// Points at a known signed distance t along the outward normal of the shape's surface: inside
// the inflated shape for t <= padding - margin, outside for t >= padding + margin.
Labelled labelledPoints(const CollisionShape& s, const Isometry3& w_T_shape, double padding, int n,
                        std::mt19937& rng) {
  constexpr double kMargin = 2e-3;
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Labelled out;
  for (int k = 0; k < n; ++k) {
    const SurfacePoint sp = surfacePoint(s, rng);
    const bool inside = k % 2 == 0;
    const double t = inside ? -0.9 * sp.depth + u01(rng) * (0.9 * sp.depth + padding - kMargin)
                            : padding + kMargin + 0.1 * u01(rng);
    out.p_w.push_back(w_T_shape * (sp.p + t * sp.n));
    out.inside.push_back(inside);
  }
  if (s.type == ShapeType::kBox) {
    // Around a corner the inflated box is rounded: a point along the corner's outward diagonal
    // at distance d from the corner is d from the box.
    const Vector3 h = 0.5 * s.size;
    for (int k = 0; k < n / 4; ++k) {
      const Vector3 sign(rng() % 2 ? 1.0 : -1.0, rng() % 2 ? 1.0 : -1.0, rng() % 2 ? 1.0 : -1.0);
      const Vector3 dir =
          sign.cwiseProduct(Vector3(u01(rng), u01(rng), u01(rng)) + Vector3::Constant(0.05))
              .normalized();
      const bool inside = k % 2 == 0;
      const double d = inside ? (padding - kMargin) * u01(rng) : padding + kMargin;
      out.p_w.push_back(w_T_shape * (sign.cwiseProduct(h) + d * dir));
      out.inside.push_back(inside);
    }
  }
  return out;
}

Eigen::Matrix3Xf toSensor(const std::vector<Vector3>& p_w, const Isometry3& w_T_s) {
  Eigen::Matrix3Xf p_s(3, static_cast<Eigen::Index>(p_w.size()));
  const Isometry3 s_T_w = w_T_s.inverse();
  for (std::size_t k = 0; k < p_w.size(); ++k) {
    p_s.col(static_cast<Eigen::Index>(k)) = (s_T_w * p_w[k]).cast<float>();
  }
  return p_s;
}

// Whether the filter kept point k: the kept points are the input's in order, so walk both.
std::vector<bool> keptFlags(const Eigen::Matrix3Xf& in,
                            const Eigen::Ref<const Eigen::Matrix3Xf>& kept) {
  std::vector<bool> flags(static_cast<std::size_t>(in.cols()), false);
  Eigen::Index j = 0;
  for (Eigen::Index k = 0; k < in.cols() && j < kept.cols(); ++k) {
    if (in.col(k) == kept.col(j)) {
      flags[static_cast<std::size_t>(k)] = true;
      ++j;
    }
  }
  EXPECT_EQ(j, kept.cols()) << "kept points are not the input's in order";
  return flags;
}

class EachPrimitive : public ::testing::TestWithParam<ShapeType> {};

TEST_P(EachPrimitive, RemovesExactlyThePointsWithinThePadding) {
  std::mt19937 rng(11 + static_cast<int>(GetParam()));
  const Vector3 sizes[] = {{0.07, 0.05, 0.22}, {0.11, 0.11, 0.08}, {0.062, 0.062, 0.062}};
  const Vector3 size = sizes[static_cast<int>(GetParam())];
  for (double padding : {0.0, 0.01, 0.03}) {
    for (int trial = 0; trial < 10; ++trial) {
      // The shape is on body 2 (bodies 0, 1 unused); body and sensor anywhere within 1 m.
      const CollisionShape shape = makeShape(GetParam(), size, 2, randomPose(rng, 0.1));
      std::vector<Isometry3> w_T_body(3, Isometry3::Identity());
      w_T_body[2] = randomPose(rng, 0.5);
      const Isometry3 w_T_s = randomPose(rng, 1.0);
      const Labelled pts = labelledPoints(shape, w_T_body[2] * shape.b_T_shape, padding, 200, rng);
      RobotSelfFilter filter(std::span(&shape, 1), SelfFilterConfig{padding});
      EXPECT_EQ(filter.numBodies(), 3);
      const Eigen::Matrix3Xf p_s = toSensor(pts.p_w, w_T_s);
      const auto kept = filter.filter(p_s, w_T_s, w_T_body);
      const std::vector<bool> flags = keptFlags(p_s, kept);
      Eigen::Index inside = 0;
      for (std::size_t k = 0; k < flags.size(); ++k) {
        EXPECT_EQ(!flags[k], pts.inside[k]) << "point " << k << " padding " << padding;
        inside += pts.inside[k];
      }
      EXPECT_EQ(filter.lastRemoved(), inside);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SelfFilter, EachPrimitive,
                         ::testing::Values(ShapeType::kBox, ShapeType::kCylinder,
                                           ShapeType::kSphere));

TEST(RobotSelfFilter, PaddingDecidesForAPointTwoCentimetresAway) {
  // A 0.2 m cube at the origin; the point is 2 cm above its top face.
  const CollisionShape cube =
      makeShape(ShapeType::kBox, Vector3::Constant(0.2), 0, Isometry3::Identity());
  const std::vector<Isometry3> w_T_body{Isometry3::Identity()};
  Eigen::Matrix3Xf p(3, 1);
  p << 0.05f, -0.03f, 0.12f;
  const Isometry3 w_T_s = Isometry3::Identity();
  for (auto [padding, removed] :
       {std::pair{0.0, 0}, {0.01, 0}, {0.0199, 0}, {0.0201, 1}, {0.03, 1}}) {
    RobotSelfFilter filter(std::span(&cube, 1), SelfFilterConfig{padding});
    EXPECT_EQ(filter.filter(p, w_T_s, w_T_body).cols(), 1 - removed) << padding;
  }
  // The default padding is 3 cm.
  EXPECT_DOUBLE_EQ(SelfFilterConfig{}.padding, 0.03);
  EXPECT_THROW(RobotSelfFilter(std::span(&cube, 1), SelfFilterConfig{-0.01}),
               std::invalid_argument);
}

TEST(RobotSelfFilter, FollowsTheBodyAndKeepsOrderAndNaN) {
  const CollisionShape sphere =
      makeShape(ShapeType::kSphere, Vector3::Constant(0.1), 1, Isometry3::Identity());
  RobotSelfFilter filter(std::span(&sphere, 1));
  std::vector<Isometry3> w_T_body(2, Isometry3::Identity());
  w_T_body[1].translation() = Vector3(1.0, 0.0, 0.0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Eigen::Matrix3Xf p(3, 5);
  p << 0.0f, 1.0f, 1.02f, nan, 2.0f,  //
      0.0f, 0.0f, 0.05f, 0.0f, 0.0f,  //
      0.0f, 0.0f, 0.0f, 0.0f, 0.0f;
  auto kept = filter.filter(p, Isometry3::Identity(), w_T_body);
  ASSERT_EQ(kept.cols(), 3);  // the two points in the sphere (r 5 cm + 3 cm) at x = 1 go
  EXPECT_EQ(kept.col(0), p.col(0));
  EXPECT_TRUE(std::isnan(kept(0, 1)));
  EXPECT_EQ(kept.col(2), p.col(4));
  // The body moves to the origin: now the first point goes and the others stay.
  w_T_body[1].translation().setZero();
  EXPECT_EQ(filter.filter(p, Isometry3::Identity(), w_T_body).cols(), 4);
  EXPECT_EQ(filter.lastRemoved(), 1);
  // Too few poses is a caller's error.
  EXPECT_THROW(filter.filter(p, Isometry3::Identity(), std::span(w_T_body).first(1)),
               std::invalid_argument);
  // No shapes: every point is kept.
  RobotSelfFilter none({});
  EXPECT_EQ(none.filter(p, Isometry3::Identity(), {}).cols(), 5);
}

}  // namespace
}  // namespace stride::map
