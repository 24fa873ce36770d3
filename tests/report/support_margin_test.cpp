// Checks the convex hull and the signed support margin against hand-computed distances for a
// square, a triangle, a segment, a point and collinear points.
#include <gtest/gtest.h>

#include <cmath>

#include "stride/report/support_margin.hpp"

namespace stride::report {
namespace {

TEST(SupportMargin, SquareInsideAndOutside) {
  // Vertices clockwise and repeated: the hull fixes the order.
  const std::vector<Position> square = {{-1, -1}, {-1, 1}, {1, 1}, {1, -1}, {1, 1}};
  EXPECT_NEAR(*supportMargin({0, 0}, square), 1.0, 1e-12);
  EXPECT_NEAR(*supportMargin({0.5, 0.2}, square), 0.5, 1e-12);
  EXPECT_NEAR(*supportMargin({1.5, 0.0}, square), -0.5, 1e-12);
  EXPECT_NEAR(*supportMargin({1.0, 0.3}, square), 0.0, 1e-12);
}

TEST(SupportMargin, TriangleEdgeDistance) {
  const std::vector<Position> tri = {{0, 0}, {4, 0}, {0, 3}};
  // Distance from (1, 1) to the hypotenuse 3x + 4y = 12 is (12 - 7) / 5 = 1; to the legs 1.
  EXPECT_NEAR(*supportMargin({1, 1}, tri), 1.0, 1e-12);
  EXPECT_NEAR(*supportMargin({0.5, 1.0}, tri), 0.5, 1e-12);
}

TEST(SupportMargin, LineAndPointSupport) {
  const std::vector<Position> line = {{0, 0}, {2, 2}};
  EXPECT_NEAR(*supportMargin({1, 1}, line), 0.0, 1e-12);
  EXPECT_NEAR(*supportMargin({1, 0}, line), -std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(*supportMargin({3, 2}, line), -1.0, 1e-12);  // beyond the end: to the end point
  const std::vector<Position> collinear = {{0, 0}, {1, 0}, {2, 0}};
  EXPECT_EQ(convexHull(collinear).size(), 2u);
  EXPECT_NEAR(*supportMargin({1, 0.5}, collinear), -0.5, 1e-12);
  const std::vector<Position> point = {{1, 1}};
  EXPECT_NEAR(*supportMargin({4, 5}, point), -5.0, 1e-12);
  EXPECT_FALSE(supportMargin({0, 0}, std::vector<Position>{}).has_value());
}

TEST(SupportMargin, HullIsCounterClockwise) {
  const std::vector<Position> pts = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}};
  const std::vector<Position> hull = convexHull(pts);
  ASSERT_EQ(hull.size(), 4u);
  double area2 = 0.0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Position& a = hull[i];
    const Position& b = hull[(i + 1) % hull.size()];
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  EXPECT_NEAR(area2, 2.0, 1e-12);  // positive: counter-clockwise, twice the unit area
}

}  // namespace
}  // namespace stride::report
