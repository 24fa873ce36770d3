#pragma once
// A Heightfield as Bullet's btHeightfieldTerrainShape. Two conventions meet here:
// - Bullet re-centres a heightfield on its bounding box: node (ix, iy) with height h is at
//   local ((ix - (nx - 1) / 2) r, (iy - (ny - 1) / 2) r, h - (min + max) / 2) once the shape is
//   scaled by (r, r, 1). bulletHeightfieldOrigin() is the world position of the collision
//   object that puts node (ix, iy) back at heightfield.geometry().node(ix, iy) and height h.
// - The data is given through the typed float* constructor: the legacy constructor with
//   PHY_FLOAT reads the array as btScalar, i.e. as double in this float64 build.
// Bullet does not copy the heights: the Heightfield must outlive the shape.
#include <memory>

#include "stride/common/types.hpp"

class btHeightfieldTerrainShape;

namespace stride::sim {

class Heightfield;

// Deletes the shape (callers need not see Bullet's headers to own one).
struct BulletShapeDeleter {
  void operator()(btHeightfieldTerrainShape* shape) const;
};
using BulletHeightfieldShape = std::unique_ptr<btHeightfieldTerrainShape, BulletShapeDeleter>;

// The shape, scaled to the heightfield's resolution (without Bullet's ray-test accelerator,
// which misses rising rays in 3.24: see the .cpp).
BulletHeightfieldShape makeBulletHeightfieldShape(const Heightfield& heightfield);

// World position of the shape's collision object (identity orientation).
Vector3 bulletHeightfieldOrigin(const Heightfield& heightfield);

}  // namespace stride::sim
