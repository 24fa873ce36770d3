#include "map_streams.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <Eigen/Geometry>

#include "stride/io/eigen_view.hpp"
#include "stride/io/frame_builder.hpp"

namespace stride::test {

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

Isometry3 downLookingSensor(const Vector3& p_w) {
  Isometry3 T = Isometry3::Identity();
  T.linear() = Eigen::AngleAxisd(M_PI, Vector3::UnitX()).toRotationMatrix();  // z_S = −z_W
  T.translation() = p_w;
  return T;
}

Eigen::Matrix3Xf stepCloud(const StepWorld& world, const Isometry3& w_T_s, double half_width,
                           double spacing, const map::SensorNoiseModel& noise, std::mt19937& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  const int n = static_cast<int>(std::floor(2.0 * half_width / spacing)) + 1;
  Eigen::Matrix3Xf p_s(3, n * n);
  const Isometry3 s_T_w = w_T_s.inverse();
  int k = 0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = w_T_s.translation().x() - half_width + i * spacing;
      const double y = w_T_s.translation().y() - half_width + j * spacing;
      const Vector3 p = s_T_w * Vector3(x, y, world.height(x));
      const double d = p.norm();
      // Along the ray: the range error of the noise model (σ_normal).
      const Vector3 noisy = p + (p / d) * (noise.sigmaNormal(d) * gauss(rng));
      p_s.col(k++) = noisy.cast<float>();
    }
  }
  return p_s;
}

io::Frame robotStateFrame(double stamp, std::uint64_t seq, const Vector3& p_w_base) {
  io::FrameBuilder b;
  const fb::Pose pose(io::toFb(p_w_base), fb::Quat(1, 0, 0, 0));
  const fb::Twist twist(fb::Vec3(0, 0, 0), fb::Vec3(0, 0, 0));
  return b.finish(fb::CreateRobotState(b.fbb(), &pose, &twist), {stamp, seq, "simulate"});
}

io::Frame robotStateFrame(double stamp, std::uint64_t seq, const Isometry3& w_T_b,
                          const std::vector<double>& q_j) {
  io::FrameBuilder b;
  const fb::Pose pose = io::toFb(w_T_b);
  const fb::Twist twist(fb::Vec3(0, 0, 0), fb::Vec3(0, 0, 0));
  const auto joints = b.fbb().CreateVector(q_j);
  return b.finish(fb::CreateRobotState(b.fbb(), &pose, &twist, joints), {stamp, seq, "simulate"});
}

io::Frame robotModelFrame(double stamp, std::uint64_t seq, const std::string& urdf,
                          const std::string& config) {
  io::FrameBuilder b;
  const auto name = b.fbb().CreateString("robot");
  const auto urdf_text = b.fbb().CreateString(urdf);
  const auto config_text = b.fbb().CreateString(config);
  return b.finish(fb::CreateRobotModel(b.fbb(), name, urdf_text, config_text),
                  {stamp, seq, "simulate"});
}

io::Frame pointCloudFrame(double stamp, std::uint64_t seq, const Eigen::Matrix3Xf& p_s,
                          const Isometry3& w_T_s, const map::SensorNoiseModel& noise) {
  io::FrameBuilder b;
  auto& f = b.fbb();
  const auto name = f.CreateString("depth_camera");
  const auto points = f.CreateVector(p_s.data(), static_cast<std::size_t>(p_s.size()));
  const auto n = fb::CreateSensorNoise(f, noise.a, noise.b, noise.c, noise.k);
  const fb::Pose pose = io::toFb(w_T_s);
  return b.finish(fb::CreatePointCloud(f, name, &pose, 0, points, n), {stamp, seq, "simulate"});
}

io::Frame velocityCommandFrame(double stamp, std::uint64_t seq, double v_x) {
  io::FrameBuilder b;
  return b.finish(fb::CreateVelocityCommandDirect(b.fbb(), v_x, 0.0, 0.0, "trot"),
                  {stamp, seq, "frames"});
}

io::Frame eventFrame(double stamp, std::uint64_t seq, const std::string& code) {
  io::FrameBuilder b;
  return b.finish(
      fb::CreateEventDirect(b.fbb(), fb::EventLevel::Info, code.c_str(), "a frame to pass on"),
      {stamp, seq, "frames"});
}

io::Frame elevationMapFrame(double stamp, std::uint64_t seq, const GridGeometry& g,
                            const std::vector<std::pair<std::string, std::vector<float>>>& layers) {
  io::FrameBuilder b;
  auto& f = b.fbb();
  std::vector<flatbuffers::Offset<fb::MapLayer>> offsets;
  for (const auto& [name, data] : layers) {
    const auto d = f.CreateVector(data);
    offsets.push_back(fb::CreateMapLayer(f, f.CreateString(name), d));
  }
  // Sorted by name, as the schema requires (the readers reject an unsorted list).
  const auto v = f.CreateVectorOfSortedTables(offsets.data(), offsets.size());
  const fb::Vec2 origin = io::toFb(g.origin);
  return b.finish(fb::CreateElevationMap(f, g.resolution, static_cast<std::uint32_t>(g.nx),
                                         static_cast<std::uint32_t>(g.ny), &origin, v),
                  {stamp, seq, "map-fuse"});
}

std::vector<io::Frame> walkOverStep(const WalkSpec& spec) {
  std::mt19937 rng(spec.seed);
  std::vector<io::Frame> frames;
  frames.push_back(velocityCommandFrame(0.0, 0, spec.distance / spec.duration));
  frames.push_back(eventFrame(0.0, 0, "walk_started"));
  const int ticks = static_cast<int>(std::lround(spec.duration * spec.tick_rate));
  const int cloud_every = static_cast<int>(std::lround(spec.tick_rate / spec.cloud_rate));
  for (int k = 0; k < ticks; ++k) {
    const double t = k / spec.tick_rate;
    const Vector3 p_w_base(spec.distance * t / spec.duration, 0.0, 0.5);
    if (k % cloud_every == 0) {
      const Isometry3 w_T_s = downLookingSensor(
          Vector3(p_w_base.x() + spec.sensor_forward, p_w_base.y(), spec.sensor_height));
      frames.push_back(pointCloudFrame(
          t, static_cast<std::uint64_t>(k),
          stepCloud(spec.world, w_T_s, spec.half_width, spec.spacing, spec.noise, rng), w_T_s,
          spec.noise));
    }
    frames.push_back(robotStateFrame(t, static_cast<std::uint64_t>(k), p_w_base));
  }
  return frames;
}

std::string binaryStream(const std::vector<io::Frame>& frames) {
  return encode(frames, io::Encoding::Binary);
}

std::string jsonStream(const std::vector<io::Frame>& frames) {
  return encode(frames, io::Encoding::Json);
}

std::vector<float> layerOf(const io::Frame& map_frame, const std::string& name) {
  const auto view = io::layerView(*map_frame.payload<fb::ElevationMap>(), name);
  if (!view) return {};
  return {view->data(), view->data() + view->size()};
}

GridGeometry geometryOf(const io::Frame& map_frame) {
  const fb::ElevationMap& m = *map_frame.payload<fb::ElevationMap>();
  GridGeometry g;
  g.resolution = m.resolution();
  g.nx = static_cast<int>(m.nx());
  g.ny = static_cast<int>(m.ny());
  g.origin = io::toEigen(*m.origin());
  return g;
}

ProcessResult mapFuse(std::vector<std::string> args, const std::string& input) {
  args.insert(args.begin(), MAP_FUSE_BINARY);
  return runProcess(args, input, kToolMemoryLimit);
}

ProcessResult mapScore(std::vector<std::string> args, const std::string& input) {
  args.insert(args.begin(), MAP_SCORE_BINARY);
  return runProcess(args, input, kToolMemoryLimit);
}

}  // namespace stride::test
