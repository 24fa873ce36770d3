#pragma once
// A terrain sampled on a square grid of nodes: what the physics (btHeightfieldTerrainShape,
// bullet_heightfield.hpp) and the depth sensor's ray caster (heightfield_ray_caster.hpp) both
// see. Node (ix, iy) sits at origin + (ix, iy) * resolution with height heights[ix + nx * iy]
// (ix fastest, as Bullet reads its data and as the wire's grid layers are stored). Each cell is
// split into two triangles exactly as Bullet's heightfield does without flipQuadEdges: the
// diagonal joins nodes (ix + 1, iy) and (ix, iy + 1). Heights are float32 because that is what
// Bullet is given (its typed float* constructor, see bullet_heightfield.hpp).
//
// A vertical edge of the analytic terrain becomes a ramp one resolution wide in the sampled
// surface, ending at the edge (the node at the edge takes the upper side's height when the
// feature includes its start, u >= 0).
#include <vector>

#include "stride/common/types.hpp"

namespace stride::sim {

class Terrain;

struct HeightfieldGeometry {
  Position origin = Position::Zero();  // W position of node (0, 0), m
  double resolution = 0.02;            // node spacing, m
  int nx = 0;                          // nodes along x of W (>= 2)
  int ny = 0;                          // nodes along y of W (>= 2)

  double xMax() const { return origin.x() + (nx - 1) * resolution; }
  double yMax() const { return origin.y() + (ny - 1) * resolution; }
  Position node(int ix, int iy) const {
    return origin + resolution * Position(static_cast<double>(ix), static_cast<double>(iy));
  }
};

class Heightfield {
 public:
  Heightfield() = default;
  // Heights given directly, nx * ny values with ix fastest.
  Heightfield(const HeightfieldGeometry& geometry, std::vector<float> heights);

  // Samples terrain.height at every node.
  static Heightfield sample(const Terrain& terrain, const HeightfieldGeometry& geometry);
  // The grid covering [center - size / 2, center + size / 2] at the given resolution (the size
  // is rounded up to whole cells).
  static HeightfieldGeometry covering(const Position& center, const Position& size,
                                      double resolution);

  const HeightfieldGeometry& geometry() const { return geometry_; }
  const std::vector<float>& heights() const { return heights_; }
  float node(int ix, int iy) const { return heights_[ix + geometry_.nx * iy]; }
  float minHeight() const { return min_height_; }
  float maxHeight() const { return max_height_; }

  bool contains(const Position& p) const;
  // Height of the triangulated surface at p (m); NaN outside the grid.
  double heightAt(const Position& p) const;
  // Upward unit normal of the triangle under p; (0, 0, 1) outside the grid.
  Vector3 normalAt(const Position& p) const;

 private:
  // Cell (ix, iy) containing p and the fractions (fx, fy) in [0, 1] inside it; false outside.
  bool locate(const Position& p, int& ix, int& iy, double& fx, double& fy) const;

  HeightfieldGeometry geometry_;
  std::vector<float> heights_;
  float min_height_ = 0.0f;
  float max_height_ = 0.0f;
};

}  // namespace stride::sim
