#include "sim_frames.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "common/robot_source.hpp"
#include "stride/report/scenario_info.hpp"
#include "stride/robot/robot_model.hpp"

namespace stride::simulate {
namespace {

fb::Vec3 vec3(const Vector3& v) {
  return fb::Vec3(v.x(), v.y(), v.z());
}

fb::Pose pose(const Vector3& p, const Quaternion& q) {
  return fb::Pose(vec3(p), fb::Quat(q.w(), q.x(), q.y(), q.z()));
}

io::FrameHeader header(const sim::Simulation& sim, std::optional<double> compute_time = {}) {
  return io::FrameHeader(sim.time(), sim.tick(), kSource, compute_time);
}

}  // namespace

io::Frame robotModelFrame(io::FrameBuilder& b, const sim::Simulation& sim) {
  const auto payload = tool::buildRobotModelPayload(
      b.fbb(), sim.model(), sim.scenario().robot.urdf_text, sim.scenario().robot.config_text);
  return b.finish(payload, io::FrameHeader(0.0, 0, kSource));
}

io::Frame robotStateFrame(io::FrameBuilder& b, const sim::Simulation& sim,
                          std::optional<double> compute_time) {
  const sim::RobotState& s = sim.state();
  auto& f = b.fbb();
  std::vector<flatbuffers::Offset<fb::FootState>> feet;
  for (const sim::FootState& foot : s.feet) {
    const fb::Vec3 p = vec3(foot.position), force = vec3(foot.force), n = vec3(foot.normal);
    feet.push_back(fb::CreateFootState(f, foot.contact, &p, &force, &n));
  }
  const fb::Pose base_pose = pose(s.base_position, s.base_orientation);
  const fb::Twist twist(vec3(s.base_linear_velocity), vec3(s.base_angular_velocity));
  const auto q = f.CreateVector(s.joint_position.data(), s.joint_position.size());
  const auto qd = f.CreateVector(s.joint_velocity.data(), s.joint_velocity.size());
  const auto tau = f.CreateVector(s.joint_torque.data(), s.joint_torque.size());
  const auto feet_v = f.CreateVector(feet);
  return b.finish(fb::CreateRobotState(f, &base_pose, &twist, q, qd, tau, feet_v),
                  header(sim, compute_time));
}

io::Frame pointCloudFrame(io::FrameBuilder& b, const sim::Simulation& sim,
                          const std::vector<float>& points_s, const Isometry3& w_T_s,
                          std::optional<double> compute_time) {
  auto& f = b.fbb();
  const sim::DepthNoise& n = sim.sensorConfig().noise;
  const fb::Pose sensor_pose = pose(w_T_s.translation(), Quaternion(w_T_s.linear()).normalized());
  const auto name = f.CreateString(sim.sensorLink());
  const auto points = f.CreateVector(points_s.data(), points_s.size());
  // A sensor without noise reports a zero noise model.
  const bool noisy = sim.sensorConfig().add_noise;
  const auto noise = fb::CreateSensorNoise(f, noisy ? n.a : 0.0, noisy ? n.b : 0.0,
                                           noisy ? n.c : 0.0, noisy ? n.k : 0.0);
  return b.finish(fb::CreatePointCloud(f, name, &sensor_pose, 0, points, noise),
                  header(sim, compute_time));
}

io::Frame velocityCommandFrame(io::FrameBuilder& b, const sim::Simulation& sim,
                               const sim::VelocityCommandEntry& c) {
  auto& f = b.fbb();
  const auto gait =
      c.gait.empty() ? flatbuffers::Offset<flatbuffers::String>() : f.CreateString(c.gait);
  return b.finish(fb::CreateVelocityCommand(f, c.v_x, c.v_y, c.omega_z, gait), header(sim));
}

io::Frame eventFrame(io::FrameBuilder& b, const sim::Simulation& sim, const sim::SimEvent& e) {
  auto& f = b.fbb();
  const fb::EventLevel level = e.level == sim::EventLevel::kError     ? fb::EventLevel::Error
                               : e.level == sim::EventLevel::kWarning ? fb::EventLevel::Warning
                                                                      : fb::EventLevel::Info;
  const auto code = f.CreateString(e.code);
  const auto text = f.CreateString(e.text);
  return b.finish(fb::CreateEvent(f, level, code, text), header(sim));
}

io::Frame runTimeEventFrame(io::FrameBuilder& b, const sim::Simulation& sim, double wall) {
  auto& f = b.fbb();
  char text[96];
  std::snprintf(text, sizeof text, "%.3f s simulated in %.3f s of wall-clock time", sim.time(),
                wall);
  const auto c = f.CreateString("run_time");
  const auto t = f.CreateString(text);
  return b.finish(fb::CreateEvent(f, fb::EventLevel::Info, c, t), header(sim, wall));
}

io::Frame scenarioEventFrame(io::FrameBuilder& b, const sim::Simulation& sim) {
  const sim::Scenario& s = sim.scenario();
  report::ScenarioInfo info;
  info.name = std::filesystem::path(s.name).stem().string();
  info.seed = s.seed;
  info.duration = s.duration;
  if (s.goal.enabled) {
    info.goal = report::GoalRegion{s.goal.region.x_min, s.goal.region.x_max, s.goal.region.y_min,
                                   s.goal.region.y_max};
  }
  info.fall_min_height = s.fall.min_height;
  info.fall_max_tilt = s.fall.max_tilt;
  auto& f = b.fbb();
  const auto code = f.CreateString(report::kScenarioEventCode);
  const auto text = f.CreateString(report::formatScenarioEvent(info));
  return b.finish(fb::CreateEvent(f, fb::EventLevel::Info, code, text), header(sim));
}

io::Frame terrainFrame(io::FrameBuilder& b, const sim::Simulation& sim) {
  const sim::Heightfield& h = sim.heightfield();
  const sim::HeightfieldGeometry& g = h.geometry();
  const sim::Terrain& terrain = sim.scenario().terrain.terrain;
  auto& f = b.fbb();
  std::vector<flatbuffers::Offset<fb::FrictionRegion>> regions;
  for (const sim::FrictionRegion& r : terrain.frictionRegions()) {
    // Scenario regions may be unbounded; the wire holds finite numbers only.
    const fb::Vec2 lo(std::max(r.region.x_min, g.origin.x()),
                      std::max(r.region.y_min, g.origin.y()));
    const fb::Vec2 hi(std::min(r.region.x_max, g.xMax()), std::min(r.region.y_max, g.yMax()));
    if (lo.x() >= hi.x() || lo.y() >= hi.y()) continue;
    regions.push_back(fb::CreateFrictionRegion(f, &lo, &hi, r.friction));
  }
  const fb::Vec2 origin(g.origin.x(), g.origin.y());
  const auto heights = f.CreateVector(h.heights().data(), h.heights().size());
  const auto regions_v = f.CreateVector(regions);
  const auto payload = fb::CreateTerrain(f, g.resolution, static_cast<std::uint32_t>(g.nx),
                                         static_cast<std::uint32_t>(g.ny), &origin, heights,
                                         terrain.defaultFriction(), regions_v);
  return b.finish(payload, header(sim));
}

}  // namespace stride::simulate
