#include "map-fuse/map_fuser.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "common/tool.hpp"
#include "stride/io/eigen_view.hpp"
#include "stride/io/number_format.hpp"

namespace stride::mapfuse {

namespace {

std::string number(double v) {
  std::string s;
  io::appendNumber(s, v);
  return s;
}

using tool::malformed;

// The ElevationMap slot of a stamp at the set rate; the small offset keeps stamps that are
// multiples of the period (0.15 · 20 = 2.9999999999999996) in their own slot.
std::int64_t slotOf(double stamp, double rate) {
  return static_cast<std::int64_t>(std::floor(stamp * rate + 1e-6));
}

}  // namespace

void validate(const FuseSettings& s) {
  const map::MapConfig& m = s.map;
  if (!(m.resolution > 0.0) || !std::isfinite(m.resolution)) {
    throw std::invalid_argument("--resolution must be > 0 (got " + number(m.resolution) + ")");
  }
  if (m.resolution < map::kMinResolution || m.resolution > map::kMaxResolution) {
    throw std::invalid_argument("--resolution must be between " + number(map::kMinResolution) +
                                " and " + number(map::kMaxResolution) + " m (got " +
                                number(m.resolution) + ")");
  }
  if (!(m.length_x >= m.resolution) || !std::isfinite(m.length_x) ||
      !(m.length_y >= m.resolution) || !std::isfinite(m.length_y)) {
    throw std::invalid_argument("--length-x and --length-y must be at least one cell (" +
                                number(m.resolution) + " m)");
  }
  const double cells =
      std::round(m.length_x / m.resolution) * std::round(m.length_y / m.resolution);
  if (cells > static_cast<double>(kMaxCells)) {
    throw std::invalid_argument("the map would have " + number(cells) + " cells, more than " +
                                std::to_string(kMaxCells) +
                                " (check --length-x, --length-y, --resolution)");
  }
  if (!(s.self_filter.padding >= 0.0) || !std::isfinite(s.self_filter.padding)) {
    throw std::invalid_argument("self_filter.padding must be >= 0 m (got " +
                                number(s.self_filter.padding) + ")");
  }
  if (!(s.rate >= 0.0) || !std::isfinite(s.rate)) {
    throw std::invalid_argument("--rate must be >= 0 (got " + number(s.rate) + ")");
  }
}

MapFuser::MapFuser(const FuseSettings& settings)
    : settings_((validate(settings), settings)),
      map_(settings.map),
      fusion_(settings.fusion),
      filter_(settings.filter),
      self_(settings.self_filter) {}

void MapFuser::setRobot(const robot::RobotModel& model) {
  if (settings_.self_filter_on) self_.setModel(model);
}

void MapFuser::addState(const io::Frame& state) {
  if (settings_.self_filter_on) self_.addState(state);
}

void MapFuser::addCloud(const io::Frame& frame) {
  const fb::PointCloud* cloud = frame.payload<fb::PointCloud>();
  if (cloud->sensor_pose() == nullptr) malformed(frame, "PointCloud without sensor_pose");
  const fb::Quat& q = cloud->sensor_pose()->orientation();
  const double norm = std::sqrt(q.w() * q.w() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
  // Hand-written frames round quaternions to a few digits; anything further off is a bug.
  if (!(std::abs(norm - 1.0) <= 1e-2)) {
    malformed(frame, "payload.sensor_pose.orientation is not a unit quaternion (norm " +
                         number(norm) + ")");
  }
  if (cloud->pose_covariance() != nullptr && cloud->pose_covariance()->size() == 36) {
    // A matrix that is not a covariance would give negative height variances in fusion.
    Matrix6 c;
    for (int i = 0; i < 36; ++i) c(i / 6, i % 6) = cloud->pose_covariance()->Get(i);
    const double scale = std::max(1e-300, c.cwiseAbs().maxCoeff());
    const double asymmetry = (c - c.transpose()).cwiseAbs().maxCoeff();
    const double lowest =
        Eigen::SelfAdjointEigenSolver<Matrix6>(c, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
    if (asymmetry > 1e-9 * scale || lowest < -1e-9 * scale) {
      malformed(frame,
                "payload.pose_covariance is not a covariance (symmetric, positive semi-definite)");
    }
  }
  if (!pending_.empty()) fusePending();
  pending_ = frame;
}

void MapFuser::fusePending() {
  const fb::PointCloud& cloud = *pending_.payload<fb::PointCloud>();
  const Isometry3 w_T_s = io::toEigen(*cloud.sensor_pose());
  const io::PointsView p_s = io::pointsView(cloud);
  if (!has_robot_ && p_s.cols() > 0) {
    // No RobotState yet (a stream of clouds alone, --pcd): the map goes where the cloud is.
    const Vector3 mean_s = p_s.cast<double>().rowwise().mean();
    map_.moveTo((w_T_s * mean_s).head<2>());
  }
  map::SensorNoiseModel noise;
  if (const fb::SensorNoise* n = cloud.noise()) noise = {n->a(), n->b(), n->c(), n->k()};
  Matrix6 pose_covariance;
  const Matrix6* covariance = nullptr;
  if (cloud.pose_covariance() != nullptr && cloud.pose_covariance()->size() == 36) {
    // Row-major on the wire; symmetric, so the order matters only for a malformed matrix.
    for (int i = 0; i < 36; ++i) pose_covariance(i / 6, i % 6) = cloud.pose_covariance()->Get(i);
    covariance = &pose_covariance;
  }
  // The robot's own body first: its points would otherwise count as neighbours in the outlier
  // filter.
  const auto off_robot = self_.filter(p_s, w_T_s, pending_.stamp());
  const Eigen::Matrix3Xf& kept = filter_.filter(off_robot, w_T_s);
  last_stats_ = fusion_.fuse(map_, kept, w_T_s, noise, covariance, pending_.stamp());
  last_cloud_stamp_ = pending_.stamp();
  last_cloud_seq_ = pending_.seq();
  has_data_ = true;
  fused_since_build_ = true;
  pending_.clear();
}

bool MapFuser::tick(const fb::Vec3* p_w_base, double stamp) {
  if (p_w_base != nullptr) {
    map_.moveTo(Position(p_w_base->x(), p_w_base->y()));
    has_robot_ = true;
  }
  if (!pending_.empty()) fusePending();
  if (!has_data_) return false;
  if (settings_.rate == 0.0) return fused_since_build_;
  // != rather than >: a stream whose stamps start again (two runs concatenated) goes on at once.
  return !built_ || slotOf(stamp, settings_.rate) != last_slot_;
}

bool MapFuser::finish() {
  if (pending_.empty()) return false;
  fusePending();
  return true;
}

flatbuffers::Offset<fb::ElevationMap> MapFuser::build(flatbuffers::FlatBufferBuilder& fbb,
                                                      double stamp) {
  constexpr std::array kLayers = {map::FusedLayer::kElevation, map::FusedLayer::kVariance,
                                  map::FusedLayer::kUpperBound, map::FusedLayer::kLowerBound,
                                  map::FusedLayer::kLastUpdate};
  const GridGeometry g = map_.geometry();
  std::array<flatbuffers::Offset<fb::MapLayer>, kLayers.size()> layers;
  for (std::size_t i = 0; i < kLayers.size(); ++i) {
    // Exported straight into the builder's vector: filled before the next object is created.
    auto [data, view] = io::createLayerData(fbb, g.nx, g.ny);
    fusion_.exportLayer(map_, kLayers[i], stamp, view.data());
    const std::string_view name = map::layerName(kLayers[i]);
    const auto name_offset = fbb.CreateString(name.data(), name.size());
    layers[i] = fb::CreateMapLayer(fbb, name_offset, data);
  }
  // Sorted by name (the schema's key), so readers may binary-search them.
  const auto layer_vector = fbb.CreateVectorOfSortedTables(layers.data(), layers.size());
  const fb::Vec2 origin = io::toFb(g.origin);
  built_ = true;
  fused_since_build_ = false;
  if (settings_.rate > 0.0) last_slot_ = slotOf(stamp, settings_.rate);
  return fb::CreateElevationMap(fbb, g.resolution, static_cast<std::uint32_t>(g.nx),
                                static_cast<std::uint32_t>(g.ny), &origin, layer_vector);
}

}  // namespace stride::mapfuse
