#include "map-score/map_scorer.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/tool.hpp"
#include "stride/io/eigen_view.hpp"
#include "stride/io/number_format.hpp"
#include "stride/map/elevation_map.hpp"

namespace stride::mapscore {

namespace {

std::string number(double v) {
  std::string s;
  io::appendNumber(s, v);
  return s;
}

using tool::malformed;

bool isProcessedLayer(std::string_view name) {
  return std::find(std::begin(map::kProcessedLayerNames), std::end(map::kProcessedLayerNames),
                   name) != std::end(map::kProcessedLayerNames);
}

GridGeometry geometryOf(const fb::ElevationMap& m) {
  GridGeometry g;
  g.resolution = m.resolution();
  g.nx = static_cast<int>(m.nx());
  g.ny = static_cast<int>(m.ny());
  g.origin = m.origin() != nullptr ? io::toEigen(*m.origin()) : Position::Zero();
  return g;
}

const float* layerData(const fb::ElevationMap& m, std::string_view name) {
  const fb::MapLayer* l = io::findLayer(m, name);
  return l != nullptr && l->data() != nullptr ? l->data()->data() : nullptr;
}

}  // namespace

MapScorer::MapScorer(const map::ProcessingConfig& config) : processor_(config) {}

void MapScorer::check(const io::Frame& frame) const {
  const fb::ElevationMap& m = *frame.payload<fb::ElevationMap>();
  if (!(m.resolution() > 0.0)) {
    malformed(frame, "payload.resolution must be > 0 (got " + number(m.resolution()) + ")");
  }
  if (m.resolution() < map::kMinResolution || m.resolution() > map::kMaxResolution) {
    malformed(frame, "payload.resolution must be between " + number(map::kMinResolution) + " and " +
                         number(map::kMaxResolution) + " m (got " + number(m.resolution()) + ")");
  }
  if (m.nx() == 0 || m.ny() == 0) {
    malformed(frame, "ElevationMap without cells (nx = " + std::to_string(m.nx()) +
                         ", ny = " + std::to_string(m.ny()) + ")");
  }
  const std::uint64_t cells = std::uint64_t{m.nx()} * m.ny();
  if (cells > kMaxCells) {
    malformed(frame, "ElevationMap of nx * ny = " + std::to_string(cells) +
                         " cells, more than map-score's limit of " + std::to_string(kMaxCells));
  }
  // The normals' cost per cell grows with (radius / resolution)^2.
  if (processor_.config().normal_radius > kMaxNormalRadiusCells * m.resolution()) {
    malformed(frame, "ElevationMap resolution " + number(m.resolution()) +
                         " m is too fine for the normal radius " +
                         number(processor_.config().normal_radius) + " m: at most " +
                         std::to_string(kMaxNormalRadiusCells) + " cells per radius");
  }
  if (!(m.resolution() <= processor_.config().normal_radius)) {
    malformed(frame, "ElevationMap resolution " + number(m.resolution()) +
                         " m is coarser than the normal radius " +
                         number(processor_.config().normal_radius) + " m (map-score --config)");
  }
  // Repeated layer names never get here: the reader requires names sorted without repeats.
  if (layerData(m, map::layer::kElevation) == nullptr) {
    malformed(frame, "ElevationMap without an elevation layer");
  }
}

flatbuffers::Offset<fb::ElevationMap> MapScorer::score(const io::Frame& frame,
                                                       const Position& p_w_robot,
                                                       flatbuffers::FlatBufferBuilder& fbb) {
  const fb::ElevationMap& m = *frame.payload<fb::ElevationMap>();
  const GridGeometry g = geometryOf(m);
  map::MapInput input{g, layerData(m, map::layer::kElevation),
                      layerData(m, map::layer::kUpperBound), layerData(m, map::layer::kLowerBound)};
  const map::ProcessedLayers& out = processor_.compute(input, p_w_robot);
  last_ = &out;
  const GridGeometry& sub = out.geometry;

  std::vector<flatbuffers::Offset<fb::MapLayer>> layers;
  // The incoming layers (elevation, variance, bounds, last_update and any other), cut to the
  // sub-map; layers map-score writes itself (a map scored twice) are replaced.
  if (m.layers() != nullptr) {
    for (const fb::MapLayer* l : *m.layers()) {
      const std::string_view name = l->name() != nullptr ? l->name()->string_view() : "";
      if (isProcessedLayer(name) || l->data() == nullptr) continue;
      auto [data, view] = io::createLayerData(fbb, sub.nx, sub.ny);
      map::cropLayer(g, l->data()->data(), sub, view.data());
      const auto name_offset = fbb.CreateString(name.data(), name.size());
      layers.push_back(fb::CreateMapLayer(fbb, name_offset, data));
    }
  }
  for (std::string_view name : map::kProcessedLayerNames) {
    const map::Layer& layer = *out.find(name);
    const auto data = fbb.CreateVector(layer.data(), static_cast<std::size_t>(layer.size()));
    const auto name_offset = fbb.CreateString(name.data(), name.size());
    layers.push_back(fb::CreateMapLayer(fbb, name_offset, data));
  }
  const auto layer_vector = fbb.CreateVectorOfSortedTables(layers.data(), layers.size());
  const fb::Vec2 origin = io::toFb(sub.origin);
  return fb::CreateElevationMap(fbb, sub.resolution, static_cast<std::uint32_t>(sub.nx),
                                static_cast<std::uint32_t>(sub.ny), &origin, layer_vector);
}

}  // namespace stride::mapscore
