#pragma once
// Analytic terrain "worlds" and a nominal quadruped for the foothold tests.
#include <cmath>
#include <functional>
#include <vector>

#include "stride/common/types.hpp"
#include "stride/foothold/foothold_generator.hpp"
#include "stride/foothold/terrain_map.hpp"

namespace stride::foothold::test {

// A map whose layers are owned here; view() gives the TerrainMap the stage reads.
struct TestMap {
  GridGeometry geometry;
  std::vector<float> elevation, score, normal_x, normal_y, normal_z;

  // resolution m, covering [x0, x0 + nx r) x [y0, y0 + ny r), flat at height 0, all safe.
  TestMap(double resolution, int nx, int ny, double x0, double y0) {
    geometry.resolution = resolution;
    geometry.nx = nx;
    geometry.ny = ny;
    geometry.origin = Position(x0, y0);
    const std::size_t n = static_cast<std::size_t>(nx) * ny;
    elevation.assign(n, 0.0f);
    score.assign(n, 1.0f);
    normal_x.assign(n, 0.0f);
    normal_y.assign(n, 0.0f);
    normal_z.assign(n, 1.0f);
  }
  std::size_t index(int ix, int iy) const {
    return ix + static_cast<std::size_t>(geometry.nx) * iy;
  }
  // Sets every cell whose centre satisfies `where`.
  void forEachCell(const std::function<void(std::size_t, const Position&)>& f) {
    for (int iy = 0; iy < geometry.ny; ++iy) {
      for (int ix = 0; ix < geometry.nx; ++ix) f(index(ix, iy), geometry.centerOf(Index(ix, iy)));
    }
  }
  // Cells with centre x in [x_from, x_to) unsafe (score 0).
  void unsafeStripX(double x_from, double x_to) {
    forEachCell([&](std::size_t i, const Position& c) {
      if (c.x() >= x_from && c.x() < x_to) score[i] = 0.0f;
    });
  }
  // A step: cells with centre x >= x_edge at `height`.
  void stepX(double x_edge, double height) {
    forEachCell([&](std::size_t i, const Position& c) {
      if (c.x() >= x_edge) elevation[i] = static_cast<float>(height);
    });
  }
  TerrainMap view() const {
    TerrainMap map;
    map.geometry = geometry;
    map.elevation = elevation.data();
    map.score_binary = score.data();
    map.normal_x = normal_x.data();
    map.normal_y = normal_y.data();
    map.normal_z = normal_z.data();
    return map;
  }
};

// Hip offsets of a quadruped in the base frame (LF, RF, LH, RH), m.
inline Matrix3X hipOffsets() {
  Matrix3X p(3, 4);
  p << 0.3, 0.3, -0.3, -0.3,  //
      0.2, -0.2, 0.2, -0.2,   //
      0.0, 0.0, 0.0, 0.0;
  return p;
}

// The robot standing on flat ground at height 0 with its base at (x, y, 0.5) and yaw `yaw`:
// feet under the hips plus `foot_shift` (W), all in stance, stance durations `stance` (s),
// touch-downs due at the tick (t = 1 s: no hip prediction, r_Def under the hip now).
inline FootholdInput standingInput(double x, double y, double yaw, double stance = 0.4,
                                   const Vector3& foot_shift = Vector3::Zero()) {
  FootholdInput in;
  in.resize(4);
  in.p_w_base = Vector3(x, y, 0.5);
  in.w_q_b = Quaternion(Eigen::AngleAxisd(yaw, Vector3::UnitZ()));
  const Matrix3 R = in.w_q_b.toRotationMatrix();
  const Matrix3X hips = hipOffsets();
  for (int i = 0; i < 4; ++i) {
    in.p_w_hip.col(i) = in.p_w_base + R * hips.col(i);
    in.p_w_foot.col(i) = Vector3(in.p_w_hip(0, i), in.p_w_hip(1, i), 0.0) + foot_shift;
  }
  in.stance_duration.setConstant(stance);
  in.time = 1.0;
  in.touchdown_time.setConstant(1.0);
  return in;
}

// Point-in-convex-polygon, by cross products (independent of the QP's rows): true if p lies
// inside the counter-clockwise polygon `vertices` shifted by `centre`, within tolerance (m).
inline bool insidePolygon(const std::vector<Position>& vertices, const Position& centre,
                          const Position& p, double tolerance = 1e-9) {
  const std::size_t n = vertices.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Position a = centre + vertices[k], b = centre + vertices[(k + 1) % n];
    const Position e = b - a, d = p - a;
    if ((e.x() * d.y() - e.y() * d.x()) / e.norm() < -tolerance) return false;
  }
  return true;
}

}  // namespace stride::foothold::test
