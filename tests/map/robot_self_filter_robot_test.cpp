// Checks the self-filter on the ANYmal-class robot end to end: at random joint configurations a
// cloud of points sampled on every collision shape's surface (lib/robot forward kinematics,
// shape frames from the URDF) as seen from the depth camera is removed entirely, while terrain
// points 5 cm below the lowest shape are all kept.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "stride/map/robot_self_filter.hpp"
#include "stride/robot/configuration.hpp"
#include "stride/robot/kinematics.hpp"
#include "stride/robot/robot_files.hpp"
#include "stride/robot/urdf_loader.hpp"

namespace stride::map {
namespace {

using robot::CollisionShape;
using robot::ShapeType;

Vector3 onSurface(const CollisionShape& s, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vector3 h = 0.5 * s.size;
  switch (s.type) {
    case ShapeType::kBox: {
      Vector3 p(h.x() * u(rng), h.y() * u(rng), h.z() * u(rng));
      const int axis = static_cast<int>(rng() % 3);
      p(axis) = (rng() % 2 ? 1.0 : -1.0) * h(axis);
      return p;
    }
    case ShapeType::kCylinder: {
      const double a = M_PI * u(rng);
      return Vector3(h.x() * std::cos(a), h.x() * std::sin(a), h.z() * u(rng));
    }
    case ShapeType::kSphere:
      return h.x() * Vector3(u(rng), u(rng), u(rng)).normalized();
  }
  return Vector3::Zero();
}

TEST(RobotSelfFilterOnRobot, RemovesTheRobotKeepsTheTerrain) {
  const std::string dir = std::string(STRIDE_SOURCE_DIR) + "/examples/robots/";
  const robot::RobotDescription d =
      robot::readRobotDescription(dir + "anymal_class.urdf", dir + "anymal_class.yaml");
  const robot::RobotModel model = robot::loadRobotModel(d.urdf_text, d.config_text);
  const auto shapes = model.collisionShapes();
  ASSERT_GE(shapes.size(), 17u);
  RobotSelfFilter filter(shapes);
  robot::KinematicsWorkspace kin(model);
  const int camera = model.findFrame("depth_camera_optical");
  ASSERT_GE(camera, 0);

  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Isometry3> w_T_body(static_cast<std::size_t>(model.numBodies()));
  for (int trial = 0; trial < 10; ++trial) {
    VectorX q = robot::nominalConfiguration(model);
    robot::setBasePose(Position3(u(rng), u(rng), 0.5),
                       Quaternion(1.0, 0.1 * u(rng), 0.1 * u(rng), u(rng)).normalized(), q);
    for (int j = 0; j < model.numJoints(); ++j) {
      q(7 + j) = model.nominalJointPositions()(j) + 0.5 * u(rng);
    }
    robot::computeForwardKinematics(model, kin, q);
    for (int b = 0; b < model.numBodies(); ++b) w_T_body[b] = robot::getBodyPose(kin, b);
    const Isometry3 w_T_s = robot::getFramePose(model, kin, camera);

    std::vector<Vector3> p_w;
    double lowest = 1e9;
    for (const CollisionShape& s : shapes) {
      const Isometry3 w_T_shape = w_T_body[s.body] * s.b_T_shape;
      lowest = std::min(lowest, w_T_shape.translation().z() - 0.5 * s.size.norm());
      for (int k = 0; k < 200; ++k) p_w.push_back(w_T_shape * onSurface(s, rng));
    }
    const std::size_t robot_points = p_w.size();
    for (int k = 0; k < 4000; ++k) {
      p_w.push_back(Vector3(q(0) + 1.5 * u(rng), q(1) + 1.5 * u(rng), lowest - 0.05));
    }
    Eigen::Matrix3Xf p_s(3, static_cast<Eigen::Index>(p_w.size()));
    const Isometry3 s_T_w = w_T_s.inverse();
    for (std::size_t k = 0; k < p_w.size(); ++k) {
      p_s.col(static_cast<Eigen::Index>(k)) = (s_T_w * p_w[k]).cast<float>();
    }
    const auto kept = filter.filter(p_s, w_T_s, w_T_body);
    EXPECT_EQ(filter.lastRemoved(), static_cast<Eigen::Index>(robot_points)) << trial;
    ASSERT_EQ(kept.cols(), p_s.cols() - static_cast<Eigen::Index>(robot_points));
    // The kept points are the terrain's, in order.
    EXPECT_TRUE(kept.isApprox(p_s.rightCols(kept.cols())));
  }
}

}  // namespace
}  // namespace stride::map
