// map-fuse: depth clouds become a robot-centric elevation map (thesis ch. 2). Reads PointCloud
// (points in the sensor frame, sensor pose in W), RobotState (the base moves the map; with the
// RobotModel, the joints place the robot's collision shapes for the self-filter), fuses each
// cloud at the end of its tick and writes ElevationMap frames at a set rate, chosen from the
// stamps; every frame read is passed on. `--pcd FILE` maps a PCD file instead.
#include <chrono>

#include "common/robot_source.hpp"
#include "common/tool.hpp"
#include "map-fuse/fuse_config.hpp"
#include "map-fuse/map_fuser.hpp"
#include "map-fuse/pcd_input.hpp"
#include "stride/map/pcd_file.hpp"
#include "map-fuse/map_fuse_tool.hpp"

namespace {

using namespace stride;

struct Flags {
  mapfuse::FuseSettings settings;
  std::string config;
  mapfuse::PcdFlags pcd;
  bool no_self_filter = false;
};

// Frames built here rather than by the Emitter (which stamps with the current RobotState): the
// map written at the end of input carries its last cloud's stamp, --pcd frames stamp 0.
class OwnFrames {
 public:
  explicit OwnFrames(bool timing) : timing_(timing) {}
  flatbuffers::FlatBufferBuilder& begin() {
    start_ = std::chrono::steady_clock::now();
    builder_.reset();
    return builder_.fbb();
  }
  template <class T>
  const io::Frame& finish(flatbuffers::Offset<T> payload, double stamp, std::uint64_t seq) {
    std::optional<double> compute_time;
    if (timing_) {
      compute_time =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    builder_.finish(payload, {stamp, seq, "map-fuse", compute_time}, frame_);
    return frame_;
  }

 private:
  bool timing_;
  io::FrameBuilder builder_;
  io::Frame frame_;
  std::chrono::steady_clock::time_point start_;
};

void addOptions(tool::Tool& t, Flags& flags) {
  mapfuse::FuseSettings& s = flags.settings;
  auto& o = t.options();
  o.add("--length-x", s.map.length_x, "Map side along x of W (rounded to whole cells)", "m");
  o.add("--length-y", s.map.length_y, "Map side along y of W (rounded to whole cells)", "m");
  o.add("--resolution", s.map.resolution, "Cell side", "m");
  o.add("--rate", s.rate,
        "ElevationMap frames per second of stream time (from the stamps); 0 = after every tick "
        "that fused a cloud",
        "Hz");
  o.add("--config", flags.config,
        "YAML file with the fusion and filter parameters (map-fuse(1), CONFIGURATION)")
      ->type_name("FILE");
  o.add("--pcd", flags.pcd.file,
        "Map a PCD file instead of reading a stream: writes its PointCloud frame and the "
        "ElevationMap made from it")
      ->type_name("FILE");
  o.add("--sensor-pose", flags.pcd.sensor_pose,
        "With --pcd: pose of the sensor frame in W, position then quaternion (w, x, y, z); "
        "default the file's VIEWPOINT",
        "m, -")
      ->delimiter(',')
      ->expected(7)
      ->allow_extra_args(false)
      ->type_name("X,Y,Z,QW,QX,QY,QZ");
  o.add("--noise", flags.pcd.noise,
        "With --pcd: the sensor's noise model, sigma = a + b (d - c)^2 along a ray and k d "
        "across it; default a RealSense-class camera (0.000611,0.003587,0.3515,0.01576)",
        "m, 1/m, m, -")
      ->delimiter(',')
      ->expected(4)
      ->allow_extra_args(false)
      ->type_name("A,B,C,K");

  o.flag("--no-self-filter", flags.no_self_filter,
         "Fuse the robot's own legs too: no robot self-filter (map-fuse(1), SELF-FILTER)");
}

}  // namespace

int stride::mapfuse::toolMain(int argc, char** argv) {
  tool::Tool t("map-fuse",
               "Fuses depth clouds into a robot-centric elevation map (thesis ch. 2): reads "
               "PointCloud and RobotState, writes ElevationMap frames at a set rate.");
  Flags flags;
  mapfuse::FuseSettings& s = flags.settings;
  addOptions(t, flags);
  tool::RobotSource robot(t);

  std::unique_ptr<mapfuse::MapFuser> fuser;
  std::unique_ptr<OwnFrames> own;
  map::PcdCloud pcd;
  t.onStart([&] {
    if (!flags.config.empty()) mapfuse::readConfig(flags.config, s);
    s.self_filter_on = !flags.no_self_filter;
    robot.loadFromFlags();
    try {
      fuser = std::make_unique<mapfuse::MapFuser>(s);
    } catch (const std::invalid_argument& e) {
      throw tool::UsageError(e.what());
    }
    own = std::make_unique<OwnFrames>(t.flags().timing);
    if (flags.pcd.file.empty()) {
      if (!flags.pcd.sensor_pose.empty() || !flags.pcd.noise.empty()) {
        throw tool::UsageError("--sensor-pose and --noise go with --pcd");
      }
      return;
    }
    if (t.cli().get_option("FILE")->count() > 0) {
      throw tool::UsageError("--pcd reads no stream: give no FILE");
    }
    pcd = mapfuse::readPcd(flags.pcd);
  });

  t.consume<fb::PointCloud>(tool::Forward::Yes);
  t.onFrame([&](const io::Frame& f, tool::Emitter&) {
    if (f.type() == fb::Payload::PointCloud) fuser->addCloud(f);
  });
  t.onTick([&](const tool::Tick& tick, tool::Emitter& out) {
    // The robot, when the stream (or --robot) has one, and its state for the self-filter
    // (with --no-self-filter the robot is not needed, not even read).
    const robot::RobotModel* model = s.self_filter_on ? robot.get(tick) : nullptr;
    if (model != nullptr) {
      if (robot.changed()) fuser->setRobot(*model);
      fuser->addState(tick.state());
    }
    const fb::Pose* base = tick.robotState().base_pose();
    if (fuser->tick(base != nullptr ? &base->position() : nullptr, tick.stamp())) {
      out.emit(fuser->build(out.fbb(), tick.stamp()));
    }
  });
  t.onEnd([&](tool::Emitter& out) {
    if (!flags.pcd.file.empty()) {
      // The PCD's cloud is a frame like any other (stamp 0, seq 0) and is mapped as one.
      const io::Frame& cloud = own->finish(mapfuse::pcdCloud(own->begin(), pcd, flags.pcd), 0.0, 0);
      out.forward(cloud);
      fuser->addCloud(cloud);
    }
    if (fuser->finish()) {
      const double stamp = fuser->lastCloudStamp();
      out.forward(own->finish(fuser->build(own->begin(), stamp), stamp, fuser->lastCloudSeq()));
    }
  });
  return t.run(argc, argv);
}
