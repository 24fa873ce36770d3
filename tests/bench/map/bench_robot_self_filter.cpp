// map-fuse's robot self-filter on one 20 000-point cloud from the ANYmal-class robot's depth
// camera at its nominal stance: 18 000 terrain points (the fusion benchmark's 160 × 125 scan)
// and 2 000 points on the front legs' collision shapes, against the robot's shapes with the
// default 3 cm padding. Once with the body poses given (the filter alone), once with the forward
// kinematics map-fuse runs per cloud.
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "../../map/synthetic_scene.hpp"
#include "stride/map/robot_self_filter.hpp"
#include "stride/robot/configuration.hpp"
#include "stride/robot/kinematics.hpp"
#include "stride/robot/robot_files.hpp"
#include "stride/robot/urdf_loader.hpp"

namespace stride::map {
namespace {

struct SelfFilterFixture {
  robot::RobotModel model;
  VectorX q;
  std::vector<Isometry3> w_T_body;
  Isometry3 w_T_s;
  Eigen::Matrix3Xf cloud;

  static robot::RobotModel load() {
    const std::string dir = std::string(STRIDE_SOURCE_DIR) + "/examples/robots/";
    const robot::RobotDescription d =
        robot::readRobotDescription(dir + "anymal_class.urdf", dir + "anymal_class.yaml");
    return robot::loadRobotModel(d.urdf_text, d.config_text);
  }

  SelfFilterFixture() : model(load()) {
    q = robot::nominalConfiguration(model);
    robot::KinematicsWorkspace kin(model);
    robot::computeForwardKinematics(model, kin, q);
    for (int b = 0; b < model.numBodies(); ++b) w_T_body.push_back(robot::getBodyPose(kin, b));
    w_T_s = robot::getFramePose(model, kin, model.findFrame("depth_camera_optical"));
    test::StepTerrain terrain;
    terrain.x_step = 0.9;
    std::mt19937 rng(1);
    const Eigen::Matrix3Xf ground = test::scan(terrain, w_T_s, test::cameraRays(160, 125, 1.2, 0.9),
                                               SensorNoiseModel{}, 4.0, rng);
    constexpr Eigen::Index kGround = 18000, kLegs = 2000;
    cloud.resize(3, kGround + kLegs);
    for (Eigen::Index k = 0; k < kGround; ++k) cloud.col(k) = ground.col(k % ground.cols());
    // Points on the surfaces of the front legs' shapes (LF, RF), seen from the camera.
    std::vector<const robot::CollisionShape*> legs;
    for (int l = 0; l < 2; ++l) {
      for (int b : model.leg(l).bodies) {
        for (const robot::CollisionShape& s : model.collisionShapes(b)) legs.push_back(&s);
      }
    }
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Isometry3 s_T_w = w_T_s.inverse();
    for (Eigen::Index k = 0; k < kLegs; ++k) {
      const robot::CollisionShape& s = *legs[static_cast<std::size_t>(k) % legs.size()];
      const Vector3 p_shape =
          0.5 * s.size.cwiseProduct(Vector3(u(rng), u(rng), u(rng)).normalized());
      cloud.col(kGround + k) = (s_T_w * w_T_body[s.body] * s.b_T_shape * p_shape).cast<float>();
    }
  }
};

void BM_SelfFilter20kPoints(benchmark::State& state) {
  const SelfFilterFixture f;
  RobotSelfFilter filter(f.model.collisionShapes());
  filter.reserve(f.cloud.cols());
  for (auto _ : state) {
    auto kept = filter.filter(f.cloud, f.w_T_s, f.w_T_body);
    benchmark::DoNotOptimize(kept.data());
    benchmark::ClobberMemory();
  }
  state.counters["points"] = static_cast<double>(f.cloud.cols());
  state.counters["shapes"] = filter.numShapes();
  state.counters["removed"] = static_cast<double>(filter.lastRemoved());
}
BENCHMARK(BM_SelfFilter20kPoints)->Unit(benchmark::kMicrosecond);

void BM_SelfFilter20kPointsWithKinematics(benchmark::State& state) {
  const SelfFilterFixture f;
  RobotSelfFilter filter(f.model.collisionShapes());
  filter.reserve(f.cloud.cols());
  robot::KinematicsWorkspace kin(f.model);
  std::vector<Isometry3> w_T_body(f.w_T_body.size());
  for (auto _ : state) {
    robot::computeForwardKinematics(f.model, kin, f.q);
    for (int b = 0; b < f.model.numBodies(); ++b) w_T_body[b] = robot::getBodyPose(kin, b);
    auto kept = filter.filter(f.cloud, f.w_T_s, w_T_body);
    benchmark::DoNotOptimize(kept.data());
    benchmark::ClobberMemory();
  }
  state.counters["removed"] = static_cast<double>(filter.lastRemoved());
}
BENCHMARK(BM_SelfFilter20kPointsWithKinematics)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace stride::map
