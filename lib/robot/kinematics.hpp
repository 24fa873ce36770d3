#pragma once
// Forward kinematics of the floating-base tree: poses of all bodies and frames, body velocities,
// foot positions, hip positions, foot Jacobians (world and base frame) and J̇·u.
//
// Usage per state (each call says which must come before it):
//   computeForwardKinematics(model, kin, q);   // poses
//   updateBodyVelocities(model, kin, u);       // after poses: velocities and J̇·u terms
//   computeFootJacobians(model, kin);          // after poses
//   updateFootJdotU(model, kin);               // after velocities
// then read with the get* functions. Nothing allocates after the workspace is built.
//
// Frames: W world, B base, a body's frame is its joint frame. J_w_foot (3 x nv) maps u to the
// foot point's velocity in world coordinates; J_b_foot = b_R_w J_w_foot is the same velocity in
// base coordinates, and its joint columns are the derivative of the foot position relative to
// the base (the leg Jacobian). J̇·u (world) is the foot acceleration when u̇ = 0:
// w_a_foot = J_w_foot u̇ + J̇_w_foot u.
#include <vector>

#include "stride/common/types.hpp"
#include "stride/robot/configuration.hpp"
#include "stride/robot/robot_model.hpp"
#include "stride/robot/spatial.hpp"

namespace stride::robot {

class KinematicsWorkspace {
 public:
  explicit KinematicsWorkspace(const RobotModel& model);

  // Filled by the compute*/update* functions; read them through the get* functions.
  std::vector<spatial::Transform> X;  // parent -> body coordinate transform (X[0] unused)
  std::vector<Matrix3> w_R_b;         // body orientation in the world
  std::vector<Vector3> w_p_b;         // body origin in the world
  std::vector<Vector6> v;             // body spatial velocity in body coordinates, (ω, v)
  std::vector<Vector6> a_bias;        // body spatial acceleration when u̇ = 0, body coordinates
  std::vector<Matrix3X> J_w_foot;     // per leg, 3 x nv
  std::vector<Matrix3X> J_b_foot;     // per leg, 3 x nv
  std::vector<Vector3> Jdot_u_foot;   // per leg, world coordinates

  enum Stage : unsigned { kPoses = 1u, kVelocities = 2u, kJacobians = 4u, kJdotU = 8u };
  unsigned stage = 0;  // which passes are valid for the current q (and u)
  void require(unsigned needed, const char* what) const;
};

// Poses of all bodies for configuration q (size nq; the quaternion is normalized here).
const KinematicsWorkspace& computeForwardKinematics(const RobotModel& model,
                                                    KinematicsWorkspace& kin,
                                                    const ConstVectorRef& q);
// Body velocities and the velocity-product accelerations for u (size nv). After FK.
const KinematicsWorkspace& updateBodyVelocities(const RobotModel& model, KinematicsWorkspace& kin,
                                                const ConstVectorRef& u);
// J_w_foot and J_b_foot of every leg. After FK.
const std::vector<Matrix3X>& computeFootJacobians(const RobotModel& model,
                                                  KinematicsWorkspace& kin);
// J̇_w_foot u of every leg. After updateBodyVelocities.
const std::vector<Vector3>& updateFootJdotU(const RobotModel& model, KinematicsWorkspace& kin);

// After FK.
Isometry3 getBodyPose(const KinematicsWorkspace& kin, int body);
Isometry3 getFramePose(const RobotModel& model, const KinematicsWorkspace& kin, int frame);
Position3 getFootPositionWorld(const RobotModel& model, const KinematicsWorkspace& kin, int leg);
Position3 getFootPositionBase(const RobotModel& model, const KinematicsWorkspace& kin, int leg);
Position3 getHipPositionWorld(const RobotModel& model, const KinematicsWorkspace& kin, int leg);
Position3 getCenterOfMassWorld(const RobotModel& model, const KinematicsWorkspace& kin);
// After updateBodyVelocities: the CoM velocity in W, every body's share included (the legs'
// motion relative to the base too, which v_base + ω × r leaves out).
Vector3 getCenterOfMassVelocityWorld(const RobotModel& model, const KinematicsWorkspace& kin);
// After updateBodyVelocities.
Vector3 getFootVelocityWorld(const RobotModel& model, const KinematicsWorkspace& kin, int leg);
// After computeFootJacobians.
const Matrix3X& getFootJacobianWorld(const KinematicsWorkspace& kin, int leg);
const Matrix3X& getFootJacobianBase(const KinematicsWorkspace& kin, int leg);
// After updateFootJdotU.
const Vector3& getFootJdotU(const KinematicsWorkspace& kin, int leg);

// The joint's motion subspace S in body coordinates: (axis, 0) revolute, (0, axis) prismatic.
inline Vector6 motionSubspace(const Body& body) {
  Vector6 S = Vector6::Zero();
  if (body.joint_type == JointType::kRevolute) {
    S.head<3>() = body.axis;
  } else {
    S.tail<3>() = body.axis;
  }
  return S;
}

}  // namespace stride::robot
