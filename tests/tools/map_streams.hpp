#pragma once
// Streams for the map-fuse and map-score tool tests, made in the tests: analytic worlds (a
// floor with a step), a down-looking depth sensor that samples them with the sensor noise model
// of formats/frame.fbs, a robot walking towards the step, and ElevationMap frames written
// directly from known heights. Plus running the binaries and reading their output back.
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "../io/stream_buffers.hpp"
#include "run_process.hpp"
#include "stride/common/grid_view.hpp"
#include "stride/common/types.hpp"
#include "stride/io/frame.hpp"
#include "stride/map/sensor_noise_model.hpp"
#include "tool_contract.hpp"

namespace stride::test {

void writeFile(const std::string& path, const std::string& text);

// A floor at z = 0 and, for x ≥ step_x, a plateau at step_height.
struct StepWorld {
  double step_x = 0.5;
  double step_height = 0.15;
  double height(double x) const { return x >= step_x ? step_height : 0.0; }
};

// A sensor at p_w looking straight down (optical z along −z of W, x of S along x of W).
Isometry3 downLookingSensor(const Vector3& p_w);

// Points in S of the sensor at w_T_s seeing `world` on a square grid of the given spacing (m)
// and half-width (m) around the sensor's foot point, each moved along its ray by the noise
// model's σ_normal(d) (N(0, 1) draws from rng; noise with a = b = 0 gives exact points).
Eigen::Matrix3Xf stepCloud(const StepWorld& world, const Isometry3& w_T_s, double half_width,
                           double spacing, const map::SensorNoiseModel& noise, std::mt19937& rng);

io::Frame robotStateFrame(double stamp, std::uint64_t seq, const Vector3& p_w_base);
// A RobotState with the base at w_T_b and joint positions q_j (RobotModel.joints order).
io::Frame robotStateFrame(double stamp, std::uint64_t seq, const Isometry3& w_T_b,
                          const std::vector<double>& q_j);
// A RobotModel frame carrying URDF and config text (names left out: map-fuse reads the text).
io::Frame robotModelFrame(double stamp, std::uint64_t seq, const std::string& urdf,
                          const std::string& config);
io::Frame pointCloudFrame(double stamp, std::uint64_t seq, const Eigen::Matrix3Xf& p_s,
                          const Isometry3& w_T_s, const map::SensorNoiseModel& noise);
io::Frame velocityCommandFrame(double stamp, std::uint64_t seq, double v_x);
io::Frame eventFrame(double stamp, std::uint64_t seq, const std::string& code);

// An ElevationMap frame (source "map-fuse") with the given layers, in the order given.
io::Frame elevationMapFrame(double stamp, std::uint64_t seq, const GridGeometry& g,
                            const std::vector<std::pair<std::string, std::vector<float>>>& layers);

// A robot walking along x from 0 to `distance` over `duration` s: RobotState ticks at
// `tick_rate`, a cloud of the step world every 1/cloud_rate s (on the tick, before its state),
// a VelocityCommand and an Event at the start (frames the tools must pass on).
struct WalkSpec {
  double duration = 1.0;
  double tick_rate = 100.0;
  double cloud_rate = 10.0;
  double distance = 0.4;
  double sensor_forward = 0.35;  // sensor ahead of the base, m
  double sensor_height = 0.9;    // above the floor, m
  double half_width = 0.6;
  double spacing = 0.012;
  StepWorld world;
  map::SensorNoiseModel noise;
  unsigned seed = 7;
};
std::vector<io::Frame> walkOverStep(const WalkSpec& spec);

std::string binaryStream(const std::vector<io::Frame>& frames);
std::string jsonStream(const std::vector<io::Frame>& frames);
// (test::decode of stream_buffers.hpp reads the tools' output back into frames.)

// The map layer as a float vector (empty when the map has no such layer).
std::vector<float> layerOf(const io::Frame& map_frame, const std::string& name);
GridGeometry geometryOf(const io::Frame& map_frame);

inline constexpr std::size_t kToolMemoryLimit = std::size_t{1} << 30;  // 1 GiB of address space
ProcessResult mapFuse(std::vector<std::string> args, const std::string& input = {});
ProcessResult mapScore(std::vector<std::string> args, const std::string& input = {});

}  // namespace stride::test
