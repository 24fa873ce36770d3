#pragma once
// Where the friction pyramid's normal comes from (thesis 5.2). The thesis' change to the
// controller of Bellicoso et al. 2016 is to build each stance foot's pyramid around the terrain
// normal measured at that foot — the map's normal_x/y/z layers (2.1.1) at the foot position —
// instead of around the normal of the plane through the feet; stride keeps both so the two can
// be compared (NormalSource).
#include <Eigen/Core>

#include "stride/common/grid_view.hpp"
#include "stride/common/types.hpp"

namespace stride::wbc {

enum class NormalSource {
  kMeasured,  // the map's normal layers at each foot (thesis 5.2); plane normal where unknown
  kPlane,     // the normal of the least-squares plane through the (last) stance feet
};

// The map's three normal layers, looked up by name once (outside the control loop).
struct NormalLayers {
  LayerView normal_x;
  LayerView normal_y;
  LayerView normal_z;
};

// Unit terrain normal in W at the cell containing p (x, y); NaN (all three) where the map has
// no data, p is off the map, or the stored vector is degenerate. Oriented with n_z > 0.
Vector3 terrainNormalAt(const NormalLayers& layers, const Position& p);

// Normal of the least-squares plane z = a x + b y + d through the columns of `points`
// (Eq. 4.1, Eq. 4.2: π̂ = F⁺ψ), n = (−a, −b, 1)/‖·‖. False (normal untouched) with fewer than three
// points or when their (x, y) are collinear.
bool planeNormal(const Eigen::Ref<const Matrix3X>& points, Vector3& normal);

// A usable pyramid normal: `measured` if it is finite and points up (n_z > min_z), renormalized;
// else `fallback`.
Vector3 selectNormal(const Vector3& measured, const Vector3& fallback, double min_z = 0.1);

}  // namespace stride::wbc
