#include "stride/report/support_margin.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stride::report {

namespace {

double cross(const Position& o, const Position& a, const Position& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double distanceToSegment(const Position& p, const Position& a, const Position& b) {
  const Position ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

}  // namespace

std::vector<Position> convexHull(std::span<const Position> points) {
  std::vector<Position> pts(points.begin(), points.end());
  std::sort(pts.begin(), pts.end(), [](const Position& a, const Position& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Position> hull(2 * pts.size());
  std::size_t k = 0;
  for (const Position& p : pts) {  // lower hull
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {  // upper hull
    while (k >= lower && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

std::optional<double> supportMargin(const Position& p, std::span<const Position> vertices) {
  const std::vector<Position> hull = convexHull(vertices);
  if (hull.empty()) return std::nullopt;
  if (hull.size() == 1) return -(p - hull[0]).norm();
  if (hull.size() == 2) return -distanceToSegment(p, hull[0], hull[1]);
  double margin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Position& a = hull[i];
    const Position& b = hull[(i + 1) % hull.size()];
    // Counter-clockwise: the interior is on the left of a -> b (Eq. 4.21, unit normal).
    margin = std::min(margin, cross(a, b, p) / (b - a).norm());
  }
  return margin;
}

}  // namespace stride::report
