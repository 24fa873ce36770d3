// Checks the URDF loader against the example robots' published figures (masses, joint counts,
// hip offsets, leg naming and order), hand-derived merges of fixed joints, and that each kind of
// malformed URDF or config fails with its own error kind and a message naming the culprit.
#include "stride/robot/urdf_loader.hpp"

#include <gtest/gtest.h>

#include <string>

#include "stride/robot/robot_error.hpp"
#include "test_robots.hpp"

namespace stride::robot {
namespace {

using testing::examplePath;
using testing::fixturePath;

RobotModel loadExample(const std::string& name, bool with_config = true) {
  const RobotDescription d = readRobotDescription(
      examplePath(name + ".urdf"), with_config ? examplePath(name + ".yaml") : std::string());
  return loadRobotModel(d.urdf_text, d.config_text);
}

TEST(UrdfLoader, AnymalClassMatchesItsFigures) {
  const RobotModel model = loadExample("anymal_class");
  EXPECT_EQ(model.name(), "anymal_class");
  EXPECT_EQ(model.numJoints(), 12);
  EXPECT_EQ(model.nq(), 19);
  EXPECT_EQ(model.nv(), 18);
  ASSERT_EQ(model.numLegs(), 4);
  // 16.6 kg base + 0.2 kg camera + 4 legs of 1.42 + 1.63 + 0.22 + 0.13 kg.
  EXPECT_NEAR(model.totalMass(), 16.6 + 0.2 + 4 * (1.42 + 1.63 + 0.22 + 0.13), 1e-12);
  EXPECT_NEAR(model.body(0).mass, 16.6 + 0.2, 1e-12);
  const char* legs[] = {"LF", "RF", "LH", "RH"};
  const double sx[] = {1, 1, -1, -1}, sy[] = {1, -1, 1, -1};
  for (int l = 0; l < 4; ++l) {
    const Leg& leg = model.leg(l);
    EXPECT_EQ(leg.name, legs[l]);
    EXPECT_EQ(leg.foot_link, std::string(legs[l]) + "_FOOT");
    ASSERT_EQ(leg.joints.size(), 3u);
    // Legs in order, each leg's joints contiguous: HAA, HFE, KFE.
    for (int k = 0; k < 3; ++k) EXPECT_EQ(leg.joints[k], 3 * l + k);
    EXPECT_EQ(model.jointName(3 * l), std::string(legs[l]) + "_HAA");
    EXPECT_EQ(model.jointName(3 * l + 2), std::string(legs[l]) + "_KFE");
    EXPECT_TRUE(leg.b_p_hip.isApprox(Vector3(0.277 * sx[l], 0.116 * sy[l], 0.0), 1e-15));
    // The foot is merged into the shank at the shank->foot offset.
    EXPECT_EQ(model.body(leg.foot_body).name, std::string(legs[l]) + "_SHANK");
    EXPECT_TRUE(leg.foot_offset.isApprox(Vector3(0.1 * sx[l], -0.02 * sy[l], -0.321), 1e-15));
    EXPECT_DOUBLE_EQ(leg.foot_radius, 0.031);
    EXPECT_DOUBLE_EQ(model.torqueLimits()(3 * l + 1), 40.0);
    EXPECT_DOUBLE_EQ(model.velocityLimits()(3 * l + 1), 12.0);
  }
  EXPECT_DOUBLE_EQ(model.legExtensionMin(), 0.30);
  EXPECT_DOUBLE_EQ(model.legExtensionMax(), 0.58);
  EXPECT_DOUBLE_EQ(model.frictionCoefficient(), 0.7);
  EXPECT_DOUBLE_EQ(model.nominalJointPositions()(1), 0.7);
  EXPECT_DOUBLE_EQ(model.nominalJointPositions()(11), 0.9);
  // The depth camera is a frame on the base, pitched 30 degrees down: its x axis points forward
  // and down.
  const int camera = model.findFrame("depth_camera");
  ASSERT_GE(camera, 0);
  EXPECT_EQ(model.frame(camera).body, 0);
  const Vector3 x_axis = model.frame(camera).b_T_f.linear().col(0);
  EXPECT_NEAR(x_axis.x(), std::cos(M_PI / 6), 1e-6);
  EXPECT_NEAR(x_axis.z(), -std::sin(M_PI / 6), 1e-6);
  const int optical = model.findFrame("depth_camera_optical");
  ASSERT_GE(optical, 0);
  // Optical frame: z along the camera's x (the optical axis), x to its right (-y).
  const Matrix3 c_R_o =
      model.frame(camera).b_T_f.linear().transpose() * model.frame(optical).b_T_f.linear();
  EXPECT_TRUE(c_R_o.col(2).isApprox(Vector3::UnitX(), 1e-6));
  EXPECT_TRUE(c_R_o.col(0).isApprox(-Vector3::UnitY(), 1e-6));
}

TEST(UrdfLoader, MergingFixedLinksKeepsTotalMassAndCentreOfMass) {
  // The camera (0.2 kg at 0.3 m ahead) merged into the base moves the base CoM by the
  // mass-weighted average of the two parts, a hand computation.
  const RobotModel model = loadExample("anymal_class");
  const Matrix3 b_R_c = Eigen::AngleAxisd(0.523599, Vector3::UnitY()).toRotationMatrix();
  const Vector3 camera_com = Vector3(0.3, 0, 0.02) + b_R_c * Vector3(-0.01, 0, 0);
  const Vector3 expected = (16.6 * Vector3(-0.0015, 0.0008, 0.012) + 0.2 * camera_com) / 16.8;
  EXPECT_TRUE(model.body(0).com.isApprox(expected, 1e-12));
  EXPECT_TRUE(model.body(0).I_com.isApprox(model.body(0).I_com.transpose(), 1e-15));
}

TEST(UrdfLoader, SmallQuadLegsAreFoundAndMappedFromFlFrRlRr) {
  const RobotModel model = loadExample("small_quad", /*with_config=*/false);
  ASSERT_EQ(model.numLegs(), 4);
  EXPECT_EQ(model.leg(0).name, "LF");
  EXPECT_EQ(model.leg(0).foot_link, "FL_foot");
  EXPECT_EQ(model.leg(1).foot_link, "FR_foot");
  EXPECT_EQ(model.leg(2).foot_link, "RL_foot");
  EXPECT_EQ(model.leg(3).foot_link, "RR_foot");
  EXPECT_EQ(model.jointName(0), "FL_hip_joint");
  EXPECT_EQ(model.jointName(11), "RR_calf_joint");
  // The massless root "base" absorbs the trunk and the sensors.
  EXPECT_EQ(model.body(0).name, "base");
  EXPECT_NEAR(model.body(0).mass, 4.7 + 0.08 + 0.15, 1e-12);
  EXPECT_NEAR(model.totalMass(), 4.93 + 4 * 1.8, 1e-12);
  EXPECT_GE(model.findFrame("imu_link"), 0);
  EXPECT_GE(model.findFrame("camera_front_optical"), 0);
  EXPECT_DOUBLE_EQ(model.leg(2).foot_radius, 0.02);
  // Without the config: defaults, the derived stance (robot_parameters_test checks it by
  // forward kinematics; here only that the calf is bent inside its limits [-2.7, -0.92]) and
  // the URDF torque limits.
  EXPECT_DOUBLE_EQ(model.frictionCoefficient(), kDefaultFrictionCoefficient);
  EXPECT_LT(model.nominalJointPositions()(2), -0.92);
  EXPECT_GT(model.nominalJointPositions()(2), -2.7);
  EXPECT_EQ(model.parameters().legs[0].nominal_source, ParameterSource::kDerived);
  EXPECT_DOUBLE_EQ(model.torqueLimits()(2), 33.5);
  // Default leg-extension limits from the leg length 0.08 + 0.2 + 0.2 m.
  EXPECT_NEAR(model.legExtensionMax(), kDefaultExtensionMaxFraction * 0.48, 1e-12);
  EXPECT_NEAR(model.legExtensionMin(), kDefaultExtensionMinFraction * 0.48, 1e-12);
}

TEST(UrdfLoader, SmallQuadConfigOverridesTorqueLimitsByJointName) {
  const RobotModel model = loadExample("small_quad");
  EXPECT_DOUBLE_EQ(model.torqueLimits()(2), 30.0);  // FL_calf_joint from the config
  EXPECT_DOUBLE_EQ(model.torqueLimits()(1), 20.0);  // FL_thigh_joint from the URDF
  EXPECT_DOUBLE_EQ(model.frictionCoefficient(), 0.6);
}

TEST(UrdfLoader, CustomNamesNeedTheirConfig) {
  const RobotModel model = loadExample("custom_names");
  EXPECT_EQ(model.numJoints(), 14);
  ASSERT_EQ(model.numLegs(), 4);
  EXPECT_EQ(model.leg(0).foot_link, "port_bow_paw");
  EXPECT_EQ(model.leg(3).foot_link, "starboard_stern_paw");
  // Leg joints first, the mast's two joints last.
  EXPECT_EQ(model.jointName(0), "port_bow_abduct");
  EXPECT_EQ(model.jointName(12), "mast_lift");
  EXPECT_EQ(model.jointName(13), "mast_pan");
  EXPECT_EQ(model.body(13).joint_type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(model.nominalJointPositions()(4), -0.6);

  try {
    loadExample("custom_names", /*with_config=*/false);
    FAIL() << "loaded without naming its legs";
  } catch (const RobotModelError& e) {
    EXPECT_EQ(e.kind(), RobotModelError::Kind::kNoLegs);
    EXPECT_NE(std::string(e.what()).find("robot config"), std::string::npos) << e.what();
  }
}

struct MalformedCase {
  const char* file;
  RobotModelError::Kind kind;
  const char* must_mention;
};

class MalformedUrdf : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(MalformedUrdf, FailsWithItsOwnKindAndNamesTheCulprit) {
  const MalformedCase c = GetParam();
  const RobotDescription d = readRobotDescription(fixturePath(c.file));
  try {
    loadRobotModel(d.urdf_text);
    FAIL() << c.file << " loaded";
  } catch (const RobotModelError& e) {
    EXPECT_EQ(e.kind(), c.kind) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.must_mention), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, MalformedUrdf,
    ::testing::Values(
        MalformedCase{"missing_inertia.urdf", RobotModelError::Kind::kMissingInertia, "LF_HIP"},
        MalformedCase{"zero_mass.urdf", RobotModelError::Kind::kZeroMass, "LF_HIP"},
        MalformedCase{"loop.urdf", RobotModelError::Kind::kLoop, "LF_SHANK"},
        MalformedCase{"cycle.urdf", RobotModelError::Kind::kLoop, "'a'"},
        MalformedCase{"leg_without_foot.urdf", RobotModelError::Kind::kLegWithoutFoot, "RF_KFE"},
        MalformedCase{"not_positive_definite.urdf", RobotModelError::Kind::kInvalidInertia,
                      "LF_HIP"}));

TEST(UrdfLoader, TextThatIsNotAUrdfKeepsUrdfdomsMessage) {
  try {
    loadRobotModel("<robot name='x'><link name='a'></robot");
    FAIL();
  } catch (const RobotModelError& e) {
    EXPECT_EQ(e.kind(), RobotModelError::Kind::kInvalidUrdf);
    EXPECT_NE(std::string(e.what()).find("URDF"), std::string::npos);
  }
  EXPECT_THROW(loadRobotModel(""), RobotModelError);
}

TEST(UrdfLoader, ConfigErrorsNameTheKey) {
  const RobotDescription d = readRobotDescription(examplePath("anymal_class.urdf"));
  const auto kind_of = [&](const std::string& config) {
    try {
      loadRobotModel(d.urdf_text, config);
    } catch (const RobotModelError& e) {
      return e.kind();
    }
    return RobotModelError::Kind::kInvalidUrdf;  // "no error" marker for the checks below
  };
  using K = RobotModelError::Kind;
  EXPECT_EQ(kind_of("legs: {LF: {foot: NO_SUCH_LINK}}"), K::kInvalidConfig);
  EXPECT_EQ(kind_of("legz: {}"), K::kInvalidConfig);
  EXPECT_EQ(kind_of("nominal_stance: {LF: [0, 0.7]}"), K::kInvalidConfig);
  EXPECT_EQ(kind_of("nominal_stance: {LF: [0, 0.7, 3.0]}"), K::kInvalidConfig);  // beyond KFE
  EXPECT_EQ(kind_of("torque_limits: {NO_SUCH_JOINT: 3}"), K::kInvalidConfig);
  EXPECT_EQ(kind_of("leg_extension: {d_min: 0.6, d_max: 0.5}"), K::kInvalidConfig);
  EXPECT_EQ(kind_of("friction_coefficient: -1"), K::kInvalidConfig);
  EXPECT_EQ(kind_of("legs: [oops"), K::kInvalidConfig);
  // A complex key has no name (yaml-cpp's bad conversion escaped as an internal error).
  EXPECT_EQ(kind_of("? [legs]\n: {}\n"), K::kInvalidConfig);
  EXPECT_EQ(kind_of("legs: {? [LF]: LF_FOOT}"), K::kInvalidConfig);
  EXPECT_EQ(kind_of("legs: {LF: {? [foot]: LF_FOOT}}"), K::kInvalidConfig);
  EXPECT_EQ(kind_of("torque_limits: {? [default]: 3}"), K::kInvalidConfig);
  EXPECT_EQ(kind_of("friction_coefficient: 0.5"), K::kInvalidUrdf);  // valid: no error
}

TEST(UrdfLoader, ConfigCanRenameAndReorderLegs) {
  // A config naming only two legs makes a two-legged model in its own order.
  const RobotDescription d = readRobotDescription(examplePath("anymal_class.urdf"));
  const RobotModel model =
      loadRobotModel(d.urdf_text, "legs: {front: {foot: LF_FOOT}, RH: RH_FOOT}");
  ASSERT_EQ(model.numLegs(), 2);
  EXPECT_EQ(model.leg(0).name, "RH");  // canonical names first
  EXPECT_EQ(model.leg(1).name, "front");
  EXPECT_EQ(model.jointName(0), "RH_HAA");
  EXPECT_EQ(model.numJoints(), 12);
}

TEST(RobotFiles, UnreadableFileIsAFileError) {
  EXPECT_THROW(readRobotDescription("/nonexistent/robot.urdf"), RobotFileError);
  EXPECT_THROW(readRobotDescription(examplePath("anymal_class.urdf"), "/nonexistent.yaml"),
               RobotFileError);
}

}  // namespace
}  // namespace stride::robot
