#pragma once
// How far a point (a ZMP, a centre of pressure) lies inside a support region seen from above:
// the convex hull of the feet in contact, projected on the horizontal plane of W.
//
// The margin is the smallest signed distance from the point to the lines of the hull's edges,
// positive inside: the left-hand side h = d^T p + r of Eq. 4.21 with d a unit edge normal, so
// it is the quantity the motion optimization keeps >= 0. A hull of two points (a trot's
// diagonal) is a line: the margin is minus the distance to the segment (0 on it, never
// positive); one point: minus the distance to it; no points (flight): no margin.
#include <optional>
#include <span>
#include <vector>

#include "stride/common/types.hpp"

namespace stride::report {

// Convex hull of points in the plane, counter-clockwise, without collinear or repeated points
// (Andrew's monotone chain). Two points give a segment, one a point.
std::vector<Position> convexHull(std::span<const Position> points);

// Signed margin of p against the convex hull of `vertices` (any order), as the file comment
// says; nullopt for no vertices.
std::optional<double> supportMargin(const Position& p, std::span<const Position> vertices);

}  // namespace stride::report
