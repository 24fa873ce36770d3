#pragma once
// Terrain edge estimation (thesis 3.3.1): walk the binary score layer (Eq. 2.2, 1 = safe) along
// the line from the foot's current (last stance) position towards its desired LIP foothold and
// report the first unsafe cell. stride also measures the edge's size along the line (where the
// unsafe run ends, for stepping over it, Eq. 3.6) and the edge's direction in the map (the score
// gradient), for the safety constraint of the foothold QP. Everything in W (x, y), m.
#include "stride/common/types.hpp"
#include "stride/foothold/terrain_map.hpp"

namespace stride::foothold {

struct EdgeSearchSettings {
  double extension = 0.05;    // m searched beyond the target, so a target just short of an edge
                              // (within the safety margin) still sees it
  double exit_search = 0.40;  // m beyond the edge searched for the end of the unsafe run
  bool unknown_is_unsafe = false;  // NaN score cells count as unsafe (else as not unsafe)
  // NaN score cells the line reaches after a known cell count as unsafe: terrain the sensor
  // saw up to a point and not beyond is the shadow of an edge, lower than the line of sight
  // (a gap, a drop), of unknown depth. Cells never seen from the start of the line (behind
  // the start pose, where the hind feet first step) stay as unknown_is_unsafe says.
  bool unknown_after_known_is_unsafe = true;
  // m: an unsafe run shorter than this along the line is skipped as noise and the search goes
  // on behind it. A real edge makes a band as wide as the score's neighbourhood (normals and
  // curvature over a 5 cm radius: 4-5 cells of a 2 cm map); sensor noise makes single cells,
  // and taking one of them for the edge (a step-over lands w beyond it) can put the foot on the
  // real band just behind. 0: every run is an edge.
  double min_run_length = 0.0;
};

struct TerrainEdge {
  bool found = false;  // an unsafe cell lies on [start, target + extension]
  Eigen::Vector2d direction = Eigen::Vector2d::Zero();  // unit, start -> target
  double target_distance = 0.0;                         // |target - start| (m)
  double edge_distance = 0.0;        // distance from start to where the line enters the unsafe cell
  Position edge = Position::Zero();  // that entry point (the first unsafe cell's boundary)
  Eigen::Vector2d edge_normal = Eigen::Vector2d::Zero();  // unit, out of the unsafe region
                                                          // towards the start side
  bool exit_found = false;     // the unsafe run ends within exit_search beyond the edge
  double exit_distance = 0.0;  // distance from start to the first safe cell after the run
  Position exit = Position::Zero();
  Eigen::Vector2d exit_normal = Eigen::Vector2d::Zero();  // unit, out of the unsafe region
                                                          // on the far side
};

// Searches the score layer of `map` (which must have one) from `start` towards `target`.
// Allocation-free.
TerrainEdge searchTerrainEdge(const TerrainMap& map, const Position& start, const Position& target,
                              const EdgeSearchSettings& settings);

}  // namespace stride::foothold
