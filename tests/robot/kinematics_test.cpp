// Checks lib/robot's kinematics against two independent references: Bullet's btMultiBody built
// from the same URDF by lib/sim's builder (poses of every URDF link, feet, hips, centre of mass)
// and central finite differences in the tangent space (foot Jacobians in world and base frame,
// J̇·u, foot velocities).
#include "stride/robot/kinematics.hpp"

#include <gtest/gtest.h>

#include <random>

#include "bullet_reference.hpp"
#include "test_robots.hpp"

namespace stride::robot {
namespace {

using testing::BulletReference;
using testing::exampleRobots;
using testing::randomState;

constexpr int kStates = 100;
constexpr double kEps = 1e-6;  // central differences: error ~ eps² + 1e-16 / eps

Position3 footAt(const RobotModel& model, KinematicsWorkspace& kin, const VectorX& q, int leg) {
  computeForwardKinematics(model, kin, q);
  return getFootPositionWorld(model, kin, leg);
}

TEST(Kinematics, LinkPosesMatchBullet) {
  for (const auto& robot : exampleRobots()) {
    SCOPED_TRACE(robot.name);
    const RobotModel model =
        loadRobotModel(robot.description.urdf_text, robot.description.config_text);
    BulletReference bullet(model, robot.description.urdf_text);
    KinematicsWorkspace kin(model);
    std::mt19937 rng(1);
    double worst_position = 0.0, worst_rotation = 0.0, worst_foot = 0.0, worst_com = 0.0;
    for (int s = 0; s < kStates; ++s) {
      const auto state = randomState(model, rng);
      computeForwardKinematics(model, kin, state.q);
      bullet.setState(state.q, state.u);
      for (int f = 0; f < model.numFrames(); ++f) {
        const Isometry3 ours = getFramePose(model, kin, f);
        const Isometry3 theirs = bullet.linkPose(model.frame(f).name);
        worst_position =
            std::max(worst_position, (ours.translation() - theirs.translation()).norm());
        worst_rotation = std::max(worst_rotation, (ours.linear() - theirs.linear()).norm());
      }
      // Bullet's centre of mass: its link frames sit at the links' CoMs.
      Vector3 com = Vector3::Zero();
      const auto& links = bullet.multiBody().links();
      for (int k = 0; k < static_cast<int>(links.size()); ++k) {
        const Isometry3 w_T_com = bullet.multiBody().linkPose(k) * links[k].com_T_link.inverse();
        com += links[k].mass * w_T_com.translation();
      }
      worst_com =
          std::max(worst_com, (getCenterOfMassWorld(model, kin) - com / model.totalMass()).norm());
      for (int l = 0; l < model.numLegs(); ++l) {
        const Vector3 theirs = bullet.linkPose(model.leg(l).foot_link).translation();
        worst_foot = std::max(worst_foot, (getFootPositionWorld(model, kin, l) - theirs).norm());
        // The hip is the origin of the leg's first joint frame, i.e. of its first moving link.
        const Vector3 hip =
            bullet.linkPose(model.body(model.leg(l).bodies.front()).name).translation();
        EXPECT_LT((getHipPositionWorld(model, kin, l) - hip).norm(), 1e-10);
      }
    }
    EXPECT_LT(worst_foot, 1e-10);
    EXPECT_LT(worst_position, 1e-10);
    EXPECT_LT(worst_rotation, 1e-10);
    EXPECT_LT(worst_com, 1e-10);
  }
}

TEST(Kinematics, FootJacobiansMatchFiniteDifferences) {
  for (const auto& robot : exampleRobots()) {
    SCOPED_TRACE(robot.name);
    const RobotModel model =
        loadRobotModel(robot.description.urdf_text, robot.description.config_text);
    KinematicsWorkspace kin(model), fd(model);
    std::mt19937 rng(2);
    VectorX q_plus(model.nq()), q_minus(model.nq());
    double worst_world = 0.0, worst_base = 0.0;
    for (int s = 0; s < 20; ++s) {
      const auto state = randomState(model, rng);
      computeForwardKinematics(model, kin, state.q);
      computeFootJacobians(model, kin);
      for (int k = 0; k < model.nv(); ++k) {
        const VectorX e = VectorX::Unit(model.nv(), k);
        integrateConfiguration(model, state.q, e, kEps, q_plus);
        integrateConfiguration(model, state.q, e, -kEps, q_minus);
        for (int l = 0; l < model.numLegs(); ++l) {
          const Vector3 column =
              (footAt(model, fd, q_plus, l) - footAt(model, fd, q_minus, l)) / (2 * kEps);
          worst_world =
              std::max(worst_world, (getFootJacobianWorld(kin, l).col(k) - column).norm());
          if (k >= kDofBase) {
            // Joint columns in the base frame: derivative of the base-relative foot position.
            computeForwardKinematics(model, fd, q_plus);
            const Vector3 plus = getFootPositionBase(model, fd, l);
            computeForwardKinematics(model, fd, q_minus);
            const Vector3 minus = getFootPositionBase(model, fd, l);
            worst_base =
                std::max(worst_base,
                         (getFootJacobianBase(kin, l).col(k) - (plus - minus) / (2 * kEps)).norm());
          }
        }
      }
      for (int l = 0; l < model.numLegs(); ++l) {
        EXPECT_TRUE(getFootJacobianBase(kin, l).isApprox(
            kin.w_R_b[0].transpose() * getFootJacobianWorld(kin, l), 1e-14));
        // Legs only move with their own joints.
        for (int j = 0; j < model.numJoints(); ++j) {
          const bool own = std::find(model.leg(l).joints.begin(), model.leg(l).joints.end(), j) !=
                           model.leg(l).joints.end();
          if (!own) {
            EXPECT_EQ(getFootJacobianWorld(kin, l).col(kDofBase + j).norm(), 0.0);
          }
        }
      }
    }
    EXPECT_LT(worst_world, 1e-6);
    EXPECT_LT(worst_base, 1e-6);
  }
}

TEST(Kinematics, JdotUMatchesFiniteDifferencesOfJu) {
  // J̇u = d/dt (J(q(t)) u) along q(t) = q ⊕ t u, by central differences.
  for (const auto& robot : exampleRobots()) {
    SCOPED_TRACE(robot.name);
    const RobotModel model =
        loadRobotModel(robot.description.urdf_text, robot.description.config_text);
    KinematicsWorkspace kin(model), fd(model);
    std::mt19937 rng(3);
    VectorX q_plus(model.nq()), q_minus(model.nq());
    double worst = 0.0, worst_velocity = 0.0;
    for (int s = 0; s < kStates; ++s) {
      const auto state = randomState(model, rng);
      computeForwardKinematics(model, kin, state.q);
      updateBodyVelocities(model, kin, state.u);
      computeFootJacobians(model, kin);
      updateFootJdotU(model, kin);
      integrateConfiguration(model, state.q, state.u, kEps, q_plus);
      integrateConfiguration(model, state.q, state.u, -kEps, q_minus);
      for (int l = 0; l < model.numLegs(); ++l) {
        computeForwardKinematics(model, fd, q_plus);
        const Vector3 ju_plus = computeFootJacobians(model, fd)[l] * state.u;
        computeForwardKinematics(model, fd, q_minus);
        const Vector3 ju_minus = computeFootJacobians(model, fd)[l] * state.u;
        const Vector3 expected = (ju_plus - ju_minus) / (2 * kEps);
        worst = std::max(worst,
                         (getFootJdotU(kin, l) - expected).norm() / std::max(1.0, expected.norm()));
        worst_velocity = std::max(
            worst_velocity,
            (getFootVelocityWorld(model, kin, l) - getFootJacobianWorld(kin, l) * state.u).norm());
      }
    }
    EXPECT_LT(worst, 1e-6);
    EXPECT_LT(worst_velocity, 1e-12);
  }
}

TEST(Kinematics, CenterOfMassVelocityMatchesFiniteDifferences) {
  // d/dt CoM(q ⊕ t u) by central differences: the joints' share included (the rigid-base
  // v + ω × r, which com-plan used before, misses it and fails this).
  for (const auto& robot : exampleRobots()) {
    SCOPED_TRACE(robot.name);
    const RobotModel model =
        loadRobotModel(robot.description.urdf_text, robot.description.config_text);
    KinematicsWorkspace kin(model), fd(model);
    std::mt19937 rng(5);
    VectorX q_plus(model.nq()), q_minus(model.nq());
    double worst = 0.0, worst_rigid = 0.0;
    for (int s = 0; s < kStates; ++s) {
      const auto state = randomState(model, rng);
      computeForwardKinematics(model, kin, state.q);
      updateBodyVelocities(model, kin, state.u);
      integrateConfiguration(model, state.q, state.u, kEps, q_plus);
      integrateConfiguration(model, state.q, state.u, -kEps, q_minus);
      computeForwardKinematics(model, fd, q_plus);
      const Vector3 plus = getCenterOfMassWorld(model, fd);
      computeForwardKinematics(model, fd, q_minus);
      const Vector3 minus = getCenterOfMassWorld(model, fd);
      const Vector3 expected = (plus - minus) / (2 * kEps);
      worst = std::max(worst, (getCenterOfMassVelocityWorld(model, kin) - expected).norm() /
                                  std::max(1.0, expected.norm()));
      Vector3 w_v_b, w_omega_b;
      baseVelocityToWorld(state.q, state.u, w_v_b, w_omega_b);
      const Vector3 rigid =
          w_v_b + w_omega_b.cross(getCenterOfMassWorld(model, kin) - getBasePosition(state.q));
      worst_rigid = std::max(worst_rigid, (rigid - expected).norm());
    }
    EXPECT_LT(worst, 1e-6);
    EXPECT_GT(worst_rigid, 1e-3);  // the joints' share is not negligible
  }
}

TEST(Kinematics, GettersRefuseStaleOrMissingPasses) {
  const auto robots = exampleRobots();
  const RobotModel model =
      loadRobotModel(robots[0].description.urdf_text, robots[0].description.config_text);
  KinematicsWorkspace kin(model);
  EXPECT_THROW(getFootPositionWorld(model, kin, 0), std::logic_error);
  computeForwardKinematics(model, kin, nominalConfiguration(model));
  EXPECT_THROW(getFootJacobianWorld(kin, 0), std::logic_error);
  EXPECT_THROW(updateFootJdotU(model, kin), std::logic_error);
  EXPECT_THROW(computeForwardKinematics(model, kin, VectorX::Zero(3)), std::invalid_argument);
}

}  // namespace
}  // namespace stride::robot
