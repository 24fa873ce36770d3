#include "stride/foothold/terrain_edge.hpp"

#include <cmath>
#include <stdexcept>

#include "stride/foothold/grid_line.hpp"

namespace stride::foothold {

namespace {

// Lines shorter than this (m) have no direction to search along.
constexpr double kMinSearchLength = 1e-6;
// A gradient direction is used only if it faces the expected side within 60 degrees.
constexpr double kMinNormalAlignment = 0.5;

bool isUnsafe(float score, bool unknown_is_unsafe) {
  return std::isnan(score) ? unknown_is_unsafe : score < 0.5f;
}

// Direction of increasing safety at a cell: the Sobel gradient of the binary score (cells
// outside the map or unknown count as safe, or unsafe with unknown_is_unsafe). Zero when flat.
Eigen::Vector2d scoreGradient(const TerrainMap& map, const Index& cell, bool unknown_is_unsafe) {
  auto safety = [&](int dx, int dy) {
    const Index c(cell.x() + dx, cell.y() + dy);
    if (!map.geometry.contains(c)) return 1.0;
    return isUnsafe(TerrainMap::at(map.score_binary, map.geometry, c), unknown_is_unsafe) ? 0.0
                                                                                          : 1.0;
  };
  const double gx = (safety(1, -1) + 2.0 * safety(1, 0) + safety(1, 1)) -
                    (safety(-1, -1) + 2.0 * safety(-1, 0) + safety(-1, 1));
  const double gy = (safety(-1, 1) + 2.0 * safety(0, 1) + safety(1, 1)) -
                    (safety(-1, -1) + 2.0 * safety(0, -1) + safety(1, -1));
  return Eigen::Vector2d(gx, gy);
}

// The gradient's direction if it faces `expected` closely enough, else `expected` itself.
Eigen::Vector2d edgeNormal(const Eigen::Vector2d& gradient, const Eigen::Vector2d& expected) {
  const double norm = gradient.norm();
  if (norm > 0.0 && gradient.dot(expected) >= kMinNormalAlignment * norm) return gradient / norm;
  return expected;
}

}  // namespace

TerrainEdge searchTerrainEdge(const TerrainMap& map, const Position& start, const Position& target,
                              const EdgeSearchSettings& settings) {
  if (!map.hasScore()) throw std::invalid_argument("searchTerrainEdge: map has no score layer");
  TerrainEdge edge;
  const Eigen::Vector2d delta = target - start;
  edge.target_distance = delta.norm();
  if (!(edge.target_distance > kMinSearchLength)) return edge;
  edge.direction = delta / edge.target_distance;
  const double search_end = edge.target_distance + settings.extension;
  const double total = search_end + settings.exit_search;
  Index last_unsafe(0, 0);
  bool seen_known = false;
  traverseGridLine(
      map.geometry, start, start + total * edge.direction,
      [&](const Index& cell, double s_in, double) {
        const float score = TerrainMap::at(map.score_binary, map.geometry, cell);
        seen_known = seen_known || !std::isnan(score);
        const bool unknown_unsafe =
            settings.unknown_is_unsafe || (settings.unknown_after_known_is_unsafe && seen_known);
        const bool unsafe = isUnsafe(score, unknown_unsafe);
        if (!edge.found) {
          if (s_in > search_end) return false;  // nothing unsafe on the way
          if (!unsafe) return true;
          edge.found = true;
          edge.edge_distance = s_in;
          edge.edge = start + s_in * edge.direction;
          edge.edge_normal =
              edgeNormal(scoreGradient(map, cell, unknown_unsafe), -edge.direction);
          last_unsafe = cell;
          return true;
        }
        if (s_in > edge.edge_distance + settings.exit_search) return false;
        if (unsafe) {
          last_unsafe = cell;
          return true;
        }
        if (s_in - edge.edge_distance < settings.min_run_length) {
          edge.found = false;  // a speckle: look on behind it
          return true;
        }
        edge.exit_found = true;
        edge.exit_distance = s_in;
        edge.exit = start + s_in * edge.direction;
        edge.exit_normal =
            edgeNormal(scoreGradient(map, last_unsafe, unknown_unsafe), edge.direction);
        return false;
      });
  return edge;
}

}  // namespace stride::foothold
