#include "stride/map/elevation_inpainting.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

namespace stride::map {

namespace {

// Least-squares plane z = c0 + c1 x + c2 y in cell coordinates, from running sums.
struct PlaneSums {
  double n = 0, x = 0, y = 0, z = 0, xx = 0, xy = 0, yy = 0, xz = 0, yz = 0;
  void add(double px, double py, double pz) {
    n += 1;
    x += px;
    y += py;
    z += pz;
    xx += px * px;
    xy += px * py;
    yy += py * py;
    xz += px * pz;
    yz += py * pz;
  }
};

struct Plane {
  double c0 = std::numeric_limits<double>::quiet_NaN(), c1 = 0, c2 = 0;
  double at(double px, double py) const { return c0 + c1 * px + c2 * py; }
  bool valid() const { return std::isfinite(c0); }
};

Plane fitPlane(const PlaneSums& s) {
  Plane p;
  if (s.n < 1) return p;
  const double mx = s.x / s.n, my = s.y / s.n, mz = s.z / s.n;
  const double cxx = s.xx / s.n - mx * mx, cxy = s.xy / s.n - mx * my, cyy = s.yy / s.n - my * my;
  const double cxz = s.xz / s.n - mx * mz, cyz = s.yz / s.n - my * mz;
  const double det = cxx * cyy - cxy * cxy;
  // Collinear (or single) cells fix no tilt across their line: fall back to their mean.
  if (s.n >= 3 && det > 1e-6 * (cxx + cyy) * (cxx + cyy) && det > 0) {
    p.c1 = (cyy * cxz - cxy * cyz) / det;
    p.c2 = (cxx * cyz - cxy * cxz) / det;
  }
  p.c0 = mz - p.c1 * mx - p.c2 * my;
  return p;
}

}  // namespace

struct ElevationInpainter::Impl {
  cv::Mat known;          // 8U, 255 where the cell is known
  cv::Mat holes;          // 8U, 255 where it is unknown (the inpaint mask)
  cv::Mat dist_to_hole;   // 32F, known cells: distance (cells) to the nearest hole
  cv::Mat labels;         // 32S, nearest hole component of every cell
  cv::Mat dist_to_known;  // 32F, hole cells: distance (cells) to the nearest known cell
  cv::Mat residual;       // 32F, (height − plane) · scale, 0 in holes
  cv::Mat residual_filled;
  std::vector<PlaneSums> sums;
  std::vector<Plane> planes;
  std::vector<char> open;  // per hole component: touches the region's border
  int nx = 0, ny = 0;
  double cx = 0.0, cy = 0.0;  // the centre of the region (cells), the planes' origin

  // The steps of fillHoles. Images are ny rows × nx columns: pixel (row iy, col ix) is cell
  // (ix, iy).
  int markKnown(const Eigen::Ref<const Layer>& elevation);
  std::size_t fitHolePlanes(const Eigen::Ref<const Layer>& elevation, int ring_cells);
  double residualScale(const Eigen::Ref<const Layer>& elevation, int radius_cells) const;
  void writeResiduals(const Eigen::Ref<const Layer>& elevation, double s);
  void leaveOpenHoles(std::size_t label_count);
  void leaveFarCells(double max_distance_cells);
  int writeFilled(double s, Eigen::Ref<Layer> filled) const;
};

// The known-cell image and the inpaint mask; the number of holes.
int ElevationInpainter::Impl::markKnown(const Eigen::Ref<const Layer>& elevation) {
  known.create(ny, nx, CV_8U);
  int hole_count = 0;
  for (int iy = 0; iy < ny; ++iy) {
    auto* k = known.ptr<std::uint8_t>(iy);
    for (int ix = 0; ix < nx; ++ix) {
      const bool unknown = std::isnan(elevation(ix, iy));
      k[ix] = unknown ? 0 : 255;
      hole_count += unknown;
    }
  }
  if (hole_count != 0 && hole_count != nx * ny) cv::bitwise_not(known, holes);
  return hole_count;
}

// Planes through the known ring of each hole component (the whole region's plane where a ring
// fixes none); coordinates centred on the region (cells). The number of components.
std::size_t ElevationInpainter::Impl::fitHolePlanes(const Eigen::Ref<const Layer>& elevation,
                                                    int ring_cells) {
  // Distance of known cells to the holes and, for every cell, the nearest hole component.
  cv::distanceTransform(known, dist_to_hole, labels, cv::DIST_L2, cv::DIST_MASK_3,
                        cv::DIST_LABEL_CCOMP);
  double max_label = 0;
  cv::minMaxLoc(labels, nullptr, &max_label);
  const auto label_count = static_cast<std::size_t>(max_label) + 1;
  sums.assign(label_count, PlaneSums{});
  planes.assign(label_count, Plane{});
  PlaneSums all;
  for (int iy = 0; iy < ny; ++iy) {
    const auto* k = known.ptr<std::uint8_t>(iy);
    const auto* d = dist_to_hole.ptr<float>(iy);
    const auto* l = labels.ptr<int>(iy);
    for (int ix = 0; ix < nx; ++ix) {
      if (!k[ix]) continue;
      const double px = ix - cx, py = iy - cy, pz = elevation(ix, iy);
      all.add(px, py, pz);
      if (d[ix] <= ring_cells) sums[static_cast<std::size_t>(l[ix])].add(px, py, pz);
    }
  }
  const Plane global = fitPlane(all);
  for (std::size_t c = 0; c < label_count; ++c) {
    planes[c] = fitPlane(sums[c]);
    if (!planes[c].valid()) planes[c] = global;
  }
  return label_count;
}

// Scale: the largest residual that inpaint reads (known cells near a hole) maps to 2^23
// image units, the float32 mantissa: one unit is max_residual / 2^23 (≤ 1 µm for residuals
// up to 8 m), so OpenCV's unit-sized bias is negligible and rounding stays below a unit.
constexpr double kUnits = 8388608.0;  // 2^23

double ElevationInpainter::Impl::residualScale(const Eigen::Ref<const Layer>& elevation,
                                               int radius_cells) const {
  double max_residual = 0.0;
  for (int iy = 0; iy < ny; ++iy) {
    const auto* k = known.ptr<std::uint8_t>(iy);
    const auto* d = dist_to_hole.ptr<float>(iy);
    const auto* l = labels.ptr<int>(iy);
    for (int ix = 0; ix < nx; ++ix) {
      if (!k[ix] || d[ix] > radius_cells + 1) continue;
      const Plane& p = planes[static_cast<std::size_t>(l[ix])];
      max_residual = std::max(max_residual, std::abs(elevation(ix, iy) - p.at(ix - cx, iy - cy)));
    }
  }
  return std::min(kUnits / std::max(max_residual, 1e-9), 1e9);
}

// (height − plane) · s at the known cells, 0 in the holes.
void ElevationInpainter::Impl::writeResiduals(const Eigen::Ref<const Layer>& elevation, double s) {
  // Far cells (never read by inpaint) may exceed the range; clamp them to stay finite.
  constexpr double kFloatLimit = 2.0 * kUnits;
  residual.create(ny, nx, CV_32F);
  for (int iy = 0; iy < ny; ++iy) {
    const auto* k = known.ptr<std::uint8_t>(iy);
    const auto* l = labels.ptr<int>(iy);
    auto* r = residual.ptr<float>(iy);
    for (int ix = 0; ix < nx; ++ix) {
      if (!k[ix]) {
        r[ix] = 0.0f;
        continue;
      }
      const Plane& p = planes[static_cast<std::size_t>(l[ix])];
      const double v = (elevation(ix, iy) - p.at(ix - cx, iy - cy)) * s;
      r[ix] = static_cast<float>(std::clamp(v, -kFloatLimit, kFloatLimit));
    }
  }
}

// Holes open to the region's border leave the inpaint mask.
void ElevationInpainter::Impl::leaveOpenHoles(std::size_t label_count) {
  open.assign(label_count, 0);
  auto markBorder = [&](int ix, int iy) {
    if (holes.ptr<std::uint8_t>(iy)[ix])
      open[static_cast<std::size_t>(labels.ptr<int>(iy)[ix])] = 1;
  };
  for (int ix = 0; ix < nx; ++ix) {
    markBorder(ix, 0);
    markBorder(ix, ny - 1);
  }
  for (int iy = 0; iy < ny; ++iy) {
    markBorder(0, iy);
    markBorder(nx - 1, iy);
  }
  for (int iy = 0; iy < ny; ++iy) {
    auto* mask = holes.ptr<std::uint8_t>(iy);
    const auto* l = labels.ptr<int>(iy);
    for (int ix = 0; ix < nx; ++ix) {
      if (mask[ix] && open[static_cast<std::size_t>(l[ix])]) mask[ix] = 0;
    }
  }
}

// Hole cells farther than max_distance_cells from every known cell leave the inpaint mask.
void ElevationInpainter::Impl::leaveFarCells(double max_distance_cells) {
  cv::distanceTransform(holes, dist_to_known, cv::DIST_L2, cv::DIST_MASK_3);
  for (int iy = 0; iy < ny; ++iy) {
    auto* mask = holes.ptr<std::uint8_t>(iy);
    const auto* d = dist_to_known.ptr<float>(iy);
    for (int ix = 0; ix < nx; ++ix) {
      if (mask[ix] && d[ix] > max_distance_cells) mask[ix] = 0;
    }
  }
}

// The inpainted residual back on its hole's plane, at every cell of the mask; their number.
int ElevationInpainter::Impl::writeFilled(double s, Eigen::Ref<Layer> filled) const {
  int filled_count = 0;
  for (int iy = 0; iy < ny; ++iy) {
    const auto* mask = holes.ptr<std::uint8_t>(iy);
    const auto* l = labels.ptr<int>(iy);
    const auto* r = residual_filled.ptr<float>(iy);
    for (int ix = 0; ix < nx; ++ix) {
      if (!mask[ix]) continue;  // known, or too far: stays NaN
      const Plane& p = planes[static_cast<std::size_t>(l[ix])];
      filled(ix, iy) = static_cast<float>(p.at(ix - cx, iy - cy) + r[ix] / s);
      ++filled_count;
    }
  }
  return filled_count;
}

ElevationInpainter::ElevationInpainter(const InpaintConfig& config)
    : config_(config), impl_(std::make_unique<Impl>()) {
  if (!(config.radius > 0.0) || !std::isfinite(config.radius)) {
    throw std::invalid_argument("inpaint: radius must be > 0");
  }
}

ElevationInpainter::~ElevationInpainter() = default;
ElevationInpainter::ElevationInpainter(ElevationInpainter&&) noexcept = default;
ElevationInpainter& ElevationInpainter::operator=(ElevationInpainter&&) noexcept = default;

int ElevationInpainter::compute(const Eigen::Ref<const Layer>& elevation, double resolution,
                                Layer& filled) {
  filled = elevation;
  const int nx = static_cast<int>(elevation.rows());
  const int ny = static_cast<int>(elevation.cols());
  // Work on the known cells' bounding box grown by max_distance: nothing beyond can be filled,
  // and a robot-centric map is often mostly unseen (behind the robot, outside the view).
  int x0 = nx, x1 = -1, y0 = ny, y1 = -1;
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      if (std::isnan(elevation(ix, iy))) continue;
      x0 = std::min(x0, ix);
      x1 = std::max(x1, ix);
      y0 = std::min(y0, iy);
      y1 = std::max(y1, iy);
    }
  }
  if (x1 < 0) return 0;  // nothing known
  if (config_.max_distance > 0.0) {
    const int margin = static_cast<int>(std::ceil(config_.max_distance / resolution)) + 1;
    x0 = std::max(x0 - margin, 0);
    y0 = std::max(y0 - margin, 0);
    x1 = std::min(x1 + margin, nx - 1);
    y1 = std::min(y1 + margin, ny - 1);
  } else {
    x0 = y0 = 0;
    x1 = nx - 1;
    y1 = ny - 1;
  }
  const int w = x1 - x0 + 1, h = y1 - y0 + 1;
  Eigen::Ref<Layer> out = filled.block(x0, y0, w, h);
  return fillHoles(elevation.block(x0, y0, w, h), resolution, out);
}

int ElevationInpainter::fillHoles(const Eigen::Ref<const Layer>& elevation, double resolution,
                                  Eigen::Ref<Layer> filled) {
  Impl& m = *impl_;
  m.nx = static_cast<int>(elevation.rows());
  m.ny = static_cast<int>(elevation.cols());
  if (m.nx == 0 || m.ny == 0) return 0;
  const int hole_count = m.markKnown(elevation);
  if (hole_count == 0 || hole_count == m.nx * m.ny) return 0;

  const int radius_cells = std::max(1, static_cast<int>(std::lround(config_.radius / resolution)));
  const int ring_cells = std::max(3, 2 * radius_cells);
  m.cx = 0.5 * m.nx;
  m.cy = 0.5 * m.ny;
  const std::size_t label_count = m.fitHolePlanes(elevation, ring_cells);
  const double s = m.residualScale(elevation, radius_cells);
  m.writeResiduals(elevation, s);
  // Cells that are not filled — holes open to the region's border (unless fill_open_holes) and
  // cells beyond max_distance — leave the inpaint mask and enter as residual 0, i.e. their
  // hole's own plane: the fill fades to the plane towards them, and cv::inpaint's cost stays
  // proportional to the cells actually filled.
  if (!config_.fill_open_holes) m.leaveOpenHoles(label_count);
  if (config_.max_distance > 0.0) m.leaveFarCells(config_.max_distance / resolution);
  cv::inpaint(m.residual, m.holes, m.residual_filled, radius_cells,
              config_.method == InpaintMethod::kTelea ? cv::INPAINT_TELEA : cv::INPAINT_NS);
  return m.writeFilled(s, filled);
}

}  // namespace stride::map
