#pragma once
// map-score's work on one ElevationMap frame: check it, run lib/map's MapProcessor on the
// sub-map around the robot (thesis 2.1), and build the output map: the incoming layers cropped
// to the sub-map plus every layer map-score adds, sorted by name.
#include <cstdint>

#include <flatbuffers/flatbuffers.h>

#include "stride/common/types.hpp"
#include "stride/formats/frame_generated.h"
#include "stride/io/frame.hpp"
#include "stride/map/map_processing.hpp"

namespace stride::mapscore {

// Largest map accepted (cells): a map beyond it is malformed input, not something to allocate
// gigabytes for. 4096², e.g. an 80 m square at 2 cm.
inline constexpr std::uint64_t kMaxCells = std::uint64_t{1} << 24;
// Largest normal radius in cells of the map (a normal fits a plane to about pi r^2 cells).
inline constexpr int kMaxNormalRadiusCells = 32;

class MapScorer {
 public:
  // Throws std::invalid_argument on an invalid configuration.
  explicit MapScorer(const map::ProcessingConfig& config);

  // Checks an ElevationMap frame; throws ToolError(65) naming the frame and what is wrong (no
  // cells, too many cells, resolution ≤ 0 or coarser than the normal radius, no elevation
  // layer, two layers of one name).
  void check(const io::Frame& frame) const;
  // Scores a checked map around p_w_robot (NaN: the map's centre) and builds the output map.
  flatbuffers::Offset<fb::ElevationMap> score(const io::Frame& frame, const Position& p_w_robot,
                                              flatbuffers::FlatBufferBuilder& fbb);

  const map::ProcessedLayers& last() const { return *last_; }

 private:
  map::MapProcessor processor_;
  const map::ProcessedLayers* last_ = nullptr;
};

}  // namespace stride::mapscore
