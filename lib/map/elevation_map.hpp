#pragma once
// The robot-centric elevation map of map-fuse (thesis ch. 2, after Fankhauser et al.'s
// elevation_mapping): a fixed-size grid that follows the robot. Cells sit on a global lattice
// (cell g covers [g·r, (g+1)·r) along each axis), and a cell's storage slot is g mod n — a
// circular buffer as grid_map's, so moving the map never copies a cell: it only clears the slots
// of the cells that enter. What the map stores per cell is the fused estimate (elevation,
// variance, time and scan of the last update); ElevationFusion writes it and exports it in the
// wire convention (stride::GridGeometry, ix fastest).
#include <cmath>
#include <cstdint>
#include <vector>

#include "stride/common/grid_view.hpp"
#include "stride/common/types.hpp"

namespace stride::map {

// The cell sides a tool accepts, for every map that enters one (map-fuse's --resolution and
// config, an ElevationMap frame in map-score, footholds, wbc-step): the work of map-score's
// normals and of footholds' grid walks grows with 1/resolution (1e-8 m: seconds per tick;
// below 1e-11 an int cast overflows), and a cell wider than a metre holds no foothold.
inline constexpr double kMinResolution = 1e-3;  // m
inline constexpr double kMaxResolution = 1.0;   // m

struct MapConfig {
  double length_x = 2.5;     // m, along x of W; rounded to whole cells
  double length_y = 2.5;     // m, along y of W
  double resolution = 0.02;  // m per cell side
};

class ElevationMap {
 public:
  // Throws std::invalid_argument unless resolution > 0 and each length is at least one cell.
  // The new map is empty and centred on the origin of W.
  explicit ElevationMap(const MapConfig& config);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int cellCount() const { return nx_ * ny_; }
  double resolution() const { return resolution_; }

  // Centres the map on the cell that contains p_w. Cells inside both the old and the new extent
  // keep every value; the cells that enter are unknown. Cost: the entering cells only.
  void moveTo(const Position& p_w);
  // Forgets every cell (the extent stays).
  void clear();

  // Where the map is now, in the wire convention (origin = min corner of unrolled cell (0, 0)).
  GridGeometry geometry() const;
  // World position of the map's centre cell's centre (where moveTo put it).
  Position center() const;

  // Storage slot of the cell containing p_w, or −1 when p_w is outside the map.
  int storageIndex(double x_w, double y_w) const {
    const double gx = std::floor(x_w * inv_resolution_);
    const double gy = std::floor(y_w * inv_resolution_);
    const double lx = gx - static_cast<double>(g0_x_);
    const double ly = gy - static_cast<double>(g0_y_);
    if (!(lx >= 0.0 && ly >= 0.0 && lx < nx_ && ly < ny_)) return -1;  // also rejects NaN
    return slot(static_cast<std::int64_t>(gx), static_cast<std::int64_t>(gy));
  }
  // Storage slot of unrolled (wire) cell index (0 ≤ ix < nx, 0 ≤ iy < ny).
  int storageIndex(const Index& index) const { return slot(g0_x_ + index.x(), g0_y_ + index.y()); }

  // Per-slot cell state. elevation NaN = unknown; variance (m²) and last_update (s) are the
  // values at the last fusion; scan is the ElevationMap::beginScan() number of that fusion.
  std::vector<float>& elevation() { return elevation_; }
  std::vector<float>& variance() { return variance_; }
  std::vector<double>& lastUpdate() { return last_update_; }
  std::vector<std::uint32_t>& scan() { return scan_; }
  const std::vector<float>& elevation() const { return elevation_; }
  const std::vector<float>& variance() const { return variance_; }
  const std::vector<double>& lastUpdate() const { return last_update_; }
  const std::vector<std::uint32_t>& scan() const { return scan_; }

  // Starts a new scan (one point cloud) and returns its number, never 0 (0 marks "no scan").
  std::uint32_t beginScan();
  std::uint32_t currentScan() const { return scan_counter_; }

  // Copies per-slot values into the unrolled wire order (ix fastest): out[ix + nx·iy] =
  // f(slot of (ix, iy)). out must hold nx·ny values.
  template <typename F>
  void unroll(F&& value_of_slot, float* out) const {
    const int sx0 = wrap(g0_x_, nx_);
    for (int iy = 0; iy < ny_; ++iy) {
      const int row = wrap(g0_y_ + iy, ny_) * nx_;
      float* o = out + static_cast<std::ptrdiff_t>(iy) * nx_;
      // The unrolled row is two contiguous runs of the storage row: [sx0, nx) then [0, sx0).
      int ix = 0;
      for (int sx = sx0; sx < nx_; ++sx) o[ix++] = value_of_slot(row + sx);
      for (int sx = 0; sx < sx0; ++sx) o[ix++] = value_of_slot(row + sx);
    }
  }

 private:
  static int wrap(std::int64_t g, int n) {
    const std::int64_t m = g % n;
    return static_cast<int>(m < 0 ? m + n : m);
  }
  int slot(std::int64_t gx, std::int64_t gy) const { return wrap(gx, nx_) + nx_ * wrap(gy, ny_); }
  void clearSlot(int s);

  int nx_ = 0;
  int ny_ = 0;
  double resolution_ = 0.0;
  double inv_resolution_ = 0.0;
  std::int64_t g0_x_ = 0;  // global lattice index of unrolled cell (0, 0)
  std::int64_t g0_y_ = 0;
  std::uint32_t scan_counter_ = 0;
  std::vector<float> elevation_;
  std::vector<float> variance_;
  std::vector<double> last_update_;
  std::vector<std::uint32_t> scan_;
};

}  // namespace stride::map
