// Checks the collision shapes the loader keeps against the URDF: on a small hand-written URDF with
// a fixed joint the shapes' types, sizes and body-frame poses equal the hand-composed transforms;
// on the example robots the count equals the <collision> elements of the file (counted in the
// text, not through urdfdom), named shapes have the file's sizes and poses, and the world pose
// through the body equals the one through the link frame at random configurations.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "stride/robot/kinematics.hpp"
#include "stride/robot/urdf_loader.hpp"
#include "test_robots.hpp"

namespace stride::robot {
namespace {

using testing::exampleRobots;

constexpr const char* kInertial =
    R"(<inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>)";

// base (box) -revolute-> arm (cylinder, rotated origin) -fixed-> tip (sphere, box, mesh).
std::string smallUrdf() {
  return std::string(R"(<robot name="tiny">
  <link name="base">)") +
         kInertial + R"(
    <collision><origin xyz="0.1 0 0.05"/><geometry><box size="0.4 0.2 0.1"/></geometry></collision>
  </link>
  <joint name="LF_J" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0.2 0.1 0" rpy="0 0 1.5707963267948966"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="10"/>
  </joint>
  <link name="arm">)" +
         kInertial + R"(
    <collision><origin xyz="0 0 -0.1" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.03" length="0.2"/></geometry></collision>
  </link>
  <joint name="arm_to_foot" type="fixed">
    <parent link="arm"/><child link="LF_FOOT"/>
    <origin xyz="0 0.05 -0.25" rpy="0 0.5 0"/>
  </joint>
  <link name="LF_FOOT">
    <collision><geometry><sphere radius="0.02"/></geometry></collision>
    <collision><origin xyz="0.01 0 0" rpy="0 0 0.3"/><geometry><box size="0.01 0.02 0.03"/></geometry></collision>
    <collision><geometry><mesh filename="package://tiny/foot.stl"/></geometry></collision>
  </link>
</robot>)";
}

Isometry3 pose(const Vector3& p, const Matrix3& R) {
  Isometry3 T = Isometry3::Identity();
  T.linear() = R;
  T.translation() = p;
  return T;
}

Matrix3 rotX(double a) {
  return Eigen::AngleAxisd(a, Vector3::UnitX()).toRotationMatrix();
}
Matrix3 rotY(double a) {
  return Eigen::AngleAxisd(a, Vector3::UnitY()).toRotationMatrix();
}
Matrix3 rotZ(double a) {
  return Eigen::AngleAxisd(a, Vector3::UnitZ()).toRotationMatrix();
}

TEST(CollisionShapes, FixedJointMergeMatchesHandComposedPoses) {
  const RobotModel model = loadRobotModel(smallUrdf());
  ASSERT_EQ(model.numBodies(), 2);
  // The mesh is skipped: 1 base box + 1 arm cylinder + the tip's sphere and box.
  ASSERT_EQ(model.collisionShapes().size(), 4u);
  ASSERT_EQ(model.collisionShapes(0).size(), 1u);
  ASSERT_EQ(model.collisionShapes(1).size(), 3u);
  const double half_pi = std::numbers::pi / 2;

  const CollisionShape& box = model.collisionShapes(0)[0];
  EXPECT_EQ(box.type, ShapeType::kBox);
  EXPECT_EQ(box.body, 0);
  EXPECT_EQ(model.frame(box.frame).name, "base");
  EXPECT_TRUE(box.size.isApprox(Vector3(0.4, 0.2, 0.1)));
  EXPECT_TRUE(box.b_T_shape.isApprox(pose({0.1, 0, 0.05}, Matrix3::Identity()), 1e-15));

  const CollisionShape& cyl = model.collisionShapes(1)[0];
  EXPECT_EQ(cyl.type, ShapeType::kCylinder);
  EXPECT_EQ(cyl.body, 1);
  EXPECT_EQ(model.frame(cyl.frame).name, "arm");
  EXPECT_DOUBLE_EQ(cyl.radius(), 0.03);
  EXPECT_DOUBLE_EQ(cyl.size.z(), 0.2);
  EXPECT_TRUE(cyl.b_T_shape.isApprox(pose({0, 0, -0.1}, rotX(half_pi)), 1e-12));

  // The tip's shapes: body frame = arm frame, b_T_tip = translation (0, 0.05, -0.25) · Ry(0.5).
  const Isometry3 b_T_tip = pose({0, 0.05, -0.25}, rotY(0.5));
  const CollisionShape& sphere = model.collisionShapes(1)[1];
  EXPECT_EQ(sphere.type, ShapeType::kSphere);
  EXPECT_EQ(model.frame(sphere.frame).name, "LF_FOOT");
  EXPECT_DOUBLE_EQ(sphere.radius(), 0.02);
  EXPECT_TRUE(sphere.size.isApprox(Vector3::Constant(0.04)));
  EXPECT_TRUE(sphere.f_T_shape.isApprox(Isometry3::Identity()));
  EXPECT_TRUE(sphere.b_T_shape.isApprox(b_T_tip, 1e-12));

  const CollisionShape& tip_box = model.collisionShapes(1)[2];
  EXPECT_EQ(tip_box.type, ShapeType::kBox);
  EXPECT_TRUE(tip_box.size.isApprox(Vector3(0.01, 0.02, 0.03)));
  // Written out: the box centre is 0.01 along the tip's x axis, which Ry(0.5) turns into
  // (0.01 cos 0.5, 0, -0.01 sin 0.5) in the arm frame.
  const Vector3 centre(0.01 * std::cos(0.5), 0.05, -0.25 - 0.01 * std::sin(0.5));
  EXPECT_TRUE(tip_box.b_T_shape.translation().isApprox(centre, 1e-12));
  EXPECT_TRUE(tip_box.b_T_shape.linear().isApprox(rotY(0.5) * rotZ(0.3), 1e-12));
}

int countOccurrences(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

TEST(CollisionShapes, ExampleRobotsKeepEveryCollisionOfTheirFiles) {
  std::mt19937 rng(7);
  for (const auto& robot : exampleRobots()) {
    SCOPED_TRACE(robot.name);
    const RobotModel model =
        loadRobotModel(robot.description.urdf_text, robot.description.config_text);
    // The example robots have primitives only, so every <collision> becomes a shape.
    EXPECT_EQ(countOccurrences(robot.description.urdf_text, "<mesh"), 0);
    EXPECT_EQ(static_cast<int>(model.collisionShapes().size()),
              countOccurrences(robot.description.urdf_text, "<collision"));
    std::size_t total = 0;
    for (int b = 0; b < model.numBodies(); ++b) {
      for (const CollisionShape& s : model.collisionShapes(b)) {
        EXPECT_EQ(s.body, b);
        EXPECT_EQ(model.frame(s.frame).body, b);
        EXPECT_TRUE((s.size.array() > 0.0).all());
      }
      total += model.collisionShapes(b).size();
    }
    EXPECT_EQ(total, model.collisionShapes().size());
    // Every foot has its sphere centred at the foot point, of the foot radius.
    for (int l = 0; l < model.numLegs(); ++l) {
      const Leg& leg = model.leg(l);
      int spheres = 0;
      for (const CollisionShape& s : model.collisionShapes(leg.foot_body)) {
        if (s.type != ShapeType::kSphere || s.frame != leg.foot_frame) continue;
        ++spheres;
        EXPECT_DOUBLE_EQ(s.radius(), leg.foot_radius);
        EXPECT_TRUE(s.b_T_shape.translation().isApprox(leg.foot_offset, 1e-12));
      }
      EXPECT_EQ(spheres, 1) << leg.name;
    }
    // Through the body or through the link frame, the world pose is the same.
    KinematicsWorkspace kin(model);
    for (int trial = 0; trial < 5; ++trial) {
      const testing::RandomState state = testing::randomState(model, rng);
      computeForwardKinematics(model, kin, state.q);
      for (const CollisionShape& s : model.collisionShapes()) {
        const Isometry3 via_body = getBodyPose(kin, s.body) * s.b_T_shape;
        const Isometry3 via_frame = getFramePose(model, kin, s.frame) * s.f_T_shape;
        EXPECT_TRUE(via_body.isApprox(via_frame, 1e-12));
      }
    }
  }
}

TEST(CollisionShapes, AnymalShankAndBaseAsInTheFile) {
  const auto robots = exampleRobots();
  const RobotModel model =
      loadRobotModel(robots[0].description.urdf_text, robots[0].description.config_text);
  ASSERT_EQ(model.collisionShapes(0).size(), 2u);  // base box, camera box
  EXPECT_TRUE(model.collisionShapes(0)[0].size.isApprox(Vector3(0.55, 0.24, 0.2)));
  EXPECT_TRUE(model.collisionShapes(0)[1].size.isApprox(Vector3(0.03, 0.09, 0.025)));
  // LF shank: the shank box (pitched -0.3015 at (0.05, -0.01, -0.16)), then the foot sphere.
  const Leg& lf = model.leg(0);
  const auto shank = model.collisionShapes(lf.foot_body);
  ASSERT_EQ(shank.size(), 2u);
  EXPECT_EQ(shank[0].type, ShapeType::kBox);
  EXPECT_TRUE(shank[0].size.isApprox(Vector3(0.035, 0.035, 0.3)));
  EXPECT_TRUE(shank[0].b_T_shape.isApprox(pose({0.05, -0.01, -0.16}, rotY(-0.3015)), 1e-12));
  EXPECT_EQ(shank[1].type, ShapeType::kSphere);
  // The thigh: its box and the knee cylinder, turned to lie along y.
  const auto thigh = model.collisionShapes(lf.bodies[1]);
  ASSERT_EQ(thigh.size(), 2u);
  EXPECT_EQ(thigh[1].type, ShapeType::kCylinder);
  EXPECT_DOUBLE_EQ(thigh[1].radius(), 0.05);
  EXPECT_TRUE(thigh[1].b_T_shape.isApprox(pose({0, 0.109, -0.25}, rotX(1.570796)), 1e-12));
}

}  // namespace
}  // namespace stride::robot
