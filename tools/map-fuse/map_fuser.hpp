#pragma once
// map-fuse's state between frames: the robot-centric map, the fusion, the robot self-filter and
// the cloud filter of lib/map, the cloud waiting for its tick to end, and the emission schedule
// (a rate chosen from the stamps, never the wall clock). map-fuse/map_fuse_tool.cpp wires it to the
// frame loop.
#include <cstdint>
#include <optional>

#include <flatbuffers/flatbuffers.h>

#include "map-fuse/self_filter_stage.hpp"
#include "stride/formats/frame_generated.h"
#include "stride/io/frame.hpp"
#include "stride/map/cloud_filter.hpp"
#include "stride/map/elevation_fusion.hpp"
#include "stride/map/elevation_map.hpp"
#include "stride/map/robot_self_filter.hpp"

namespace stride::mapfuse {

// Largest map accepted (cells), so a typo in --length-x cannot ask for gigabytes: 4096², e.g. an
// 80 m square at 2 cm.
inline constexpr std::int64_t kMaxCells = std::int64_t{1} << 24;

struct FuseSettings {
  map::MapConfig map;
  map::FusionConfig fusion;
  map::CloudFilterConfig filter;
  map::SelfFilterConfig self_filter;
  bool self_filter_on = true;  // false: --no-self-filter
  double rate = 20.0;          // Hz of ElevationMap frames; 0 = after every tick that fused a cloud
};

// Throws std::invalid_argument naming the flag or key that is out of range.
void validate(const FuseSettings& settings);

class MapFuser {
 public:
  // Throws std::invalid_argument on invalid settings (validate, and lib/map's own checks).
  explicit MapFuser(const FuseSettings& settings);

  // A PointCloud frame as it arrives: checked (a malformed pose throws ToolError 65 naming the
  // frame) and kept until the tick that carries it ends. A cloud still waiting (two clouds in
  // one tick) is fused first.
  void addCloud(const io::Frame& cloud);
  // The robot of the stream (or --robot), for the self-filter; again whenever it changes.
  // Without one (a stream of clouds alone, --pcd) clouds are fused as they are.
  void setRobot(const robot::RobotModel& model);
  // The RobotState ending a tick, before tick(): the robot's configuration for the self-filter.
  void addState(const io::Frame& state);
  // The RobotState ending a tick: the map moves to the base position (null: a state without a
  // pose; the map stays), the waiting cloud is fused. Returns true when a map is due now.
  bool tick(const fb::Vec3* p_w_base, double stamp);
  // End of input: fuses a cloud no tick ended (a stream of clouds alone, --pcd) and returns
  // true, so that its map is written; false when every cloud was fused on a tick.
  bool finish();

  // Builds the map as it stands at `stamp` (variance grown to it) and marks it written.
  flatbuffers::Offset<fb::ElevationMap> build(flatbuffers::FlatBufferBuilder& fbb, double stamp);

  // Stamp and seq of the last cloud fused (for the map written at the end of input).
  double lastCloudStamp() const { return last_cloud_stamp_; }
  std::uint64_t lastCloudSeq() const { return last_cloud_seq_; }
  const map::ElevationMap& map() const { return map_; }
  const map::FuseStats& lastStats() const { return last_stats_; }
  // Points the self-filter removed from the last cloud fused.
  Eigen::Index lastSelfFiltered() const { return self_.lastRemoved(); }

 private:
  void fusePending();

  FuseSettings settings_;
  map::ElevationMap map_;
  map::ElevationFusion fusion_;
  map::CloudFilter filter_;
  SelfFilterStage self_;
  io::Frame pending_;  // the cloud waiting for its tick to end (empty: none)
  bool has_robot_ = false;
  bool has_data_ = false;           // a cloud has been fused
  bool fused_since_build_ = false;  // fused data that no map frame has shown yet
  bool built_ = false;
  std::int64_t last_slot_ = 0;  // floor(stamp · rate) of the last map frame
  double last_cloud_stamp_ = 0.0;
  std::uint64_t last_cloud_seq_ = 0;
  map::FuseStats last_stats_;
};

}  // namespace stride::mapfuse
