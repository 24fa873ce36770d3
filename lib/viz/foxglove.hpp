#pragma once
// A record as Foxglove channels in an MCAP file (frames mcap):
//   /frames/<Type>      every frame as it is: message encoding "flatbuffer", one channel per
//                       payload type, all with the schema stride.fb.Frame (formats/frame.fbs as
//                       a binary schema), so Foxglove browses every field;
//   /tf                 foxglove.FrameTransforms: world -> base and every joint of the robot,
//                       and every URDF link merged into a body, at each RobotState;
//   /robot/collision    foxglove.SceneUpdate: the URDF's collision primitives, each locked to
//                       its link's frame (once, at the first RobotState);
//   /terrain            foxglove.Grid of the Terrain frame: fields elevation and friction;
//   /elevation_map      foxglove.Grid of each ElevationMap: one float32 field per layer;
//   /footholds, /swing, /com_plan, /support   foxglove.SceneUpdate: the optimized (and
//                       nominal) footholds, the swing paths, the CoM plan with its ZMP
//                       (scene.hpp's zmpPath), the support polygon active at the frame's time.
// The JSON channels use Foxglove's JSON encoding (message encoding "json", schema encoding
// "jsonschema"); log time and publish time are the frames' simulated time in ns.
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "stride/io/frame.hpp"
#include "stride/viz/mcap_writer.hpp"
#include "stride/viz/scene.hpp"

namespace stride::viz {

struct FoxgloveOptions {
  double path_dt = 0.02;  // s between samples of swing paths, the CoM plan and its ZMP
};

class FoxgloveExport {
 public:
  explicit FoxgloveExport(McapWriter& writer, FoxgloveOptions options = {});
  ~FoxgloveExport();
  // One frame of the record, in record order. Throws std::runtime_error when the RobotModel's
  // URDF is one lib/robot rejects.
  void add(const io::Frame& frame);
  // Messages per topic so far.
  const std::map<std::string, std::uint64_t>& messageCounts() const { return counts_; }

 private:
  std::uint16_t channel(const std::string& topic, const char* schema);
  void write(const std::string& topic, const char* schema, std::uint64_t time,
             const std::string& json);
  void robotState(const fb::RobotState& s, std::uint64_t time);
  void terrain(const fb::Terrain& terrain, std::uint64_t time);
  void elevationMap(const fb::ElevationMap& map, std::uint64_t time);
  void footholds(const fb::Footholds& footholds, std::uint64_t time);
  void swings(const fb::SwingTrajectories& swings, std::uint64_t time);
  void motionPlan(const fb::MotionPlan& plan, std::uint64_t time);
  void support(const fb::ContactSchedule& schedule, double stamp, std::uint64_t time);

  McapWriter& writer_;
  FoxgloveOptions options_;
  std::uint16_t frame_schema_ = 0;
  std::map<std::string, std::uint16_t> schemas_, channels_;
  std::map<std::string, std::uint64_t> counts_;
  std::unique_ptr<RobotPoses> robot_;
  bool collision_written_ = false;
};

// Nanoseconds of simulated time (negative stamps clamp to 0).
std::uint64_t logTime(double stamp);

}  // namespace stride::viz
