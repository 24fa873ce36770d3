#include "stride/robot/kinematics.hpp"

#include <stdexcept>
#include <string>

namespace stride::robot {

KinematicsWorkspace::KinematicsWorkspace(const RobotModel& model)
    : X(model.numBodies()),
      w_R_b(model.numBodies(), Matrix3::Identity()),
      w_p_b(model.numBodies(), Vector3::Zero()),
      v(model.numBodies(), Vector6::Zero()),
      a_bias(model.numBodies(), Vector6::Zero()),
      J_w_foot(model.numLegs(), Matrix3X::Zero(3, model.nv())),
      J_b_foot(model.numLegs(), Matrix3X::Zero(3, model.nv())),
      Jdot_u_foot(model.numLegs(), Vector3::Zero()) {}

void KinematicsWorkspace::require(unsigned needed, const char* what) const {
  if ((stage & needed) != needed) {
    throw std::logic_error(std::string(what) +
                           ": the kinematics pass it reads has not been computed for this state");
  }
}

const KinematicsWorkspace& computeForwardKinematics(const RobotModel& model,
                                                    KinematicsWorkspace& kin,
                                                    const ConstVectorRef& q) {
  if (q.size() != model.nq() || static_cast<int>(kin.X.size()) != model.numBodies()) {
    throw std::invalid_argument("computeForwardKinematics: q or the workspace has the wrong size");
  }
  kin.w_R_b[0] = getBaseOrientation(q).normalized().toRotationMatrix();
  kin.w_p_b[0] = getBasePosition(q);
  for (int i = 1; i < model.numBodies(); ++i) {
    const Body& body = model.body(i);
    const double qi = q(kNqBase + i - 1);
    spatial::Transform& X = kin.X[i];
    if (body.joint_type == JointType::kRevolute) {
      const Matrix3 p_R_b = body.p_R_j * Eigen::AngleAxisd(qi, body.axis).toRotationMatrix();
      X.E = p_R_b.transpose();
      X.r = body.p_p_j;
    } else {
      X.E = body.p_R_j.transpose();
      X.r = body.p_p_j + body.p_R_j * (body.axis * qi);
    }
    const int p = body.parent;
    kin.w_R_b[i].noalias() = kin.w_R_b[p] * X.E.transpose();
    kin.w_p_b[i] = kin.w_p_b[p] + kin.w_R_b[p] * X.r;
  }
  kin.stage = KinematicsWorkspace::kPoses;
  return kin;
}

const KinematicsWorkspace& updateBodyVelocities(const RobotModel& model, KinematicsWorkspace& kin,
                                                const ConstVectorRef& u) {
  kin.require(KinematicsWorkspace::kPoses, "updateBodyVelocities");
  if (u.size() != model.nv())
    throw std::invalid_argument("updateBodyVelocities: u has the wrong size");
  kin.v[0].head<3>() = u.segment<3>(3);
  kin.v[0].tail<3>() = u.head<3>();
  kin.a_bias[0].setZero();
  for (int i = 1; i < model.numBodies(); ++i) {
    const int p = model.body(i).parent;
    const Vector6 vJ = motionSubspace(model.body(i)) * u(kDofBase + i - 1);
    kin.v[i] = spatial::applyMotion(kin.X[i], kin.v[p]) + vJ;
    kin.a_bias[i] =
        spatial::applyMotion(kin.X[i], kin.a_bias[p]) + spatial::crossMotion(kin.v[i], vJ);
  }
  kin.stage = (kin.stage & ~(KinematicsWorkspace::kJdotU)) | KinematicsWorkspace::kVelocities;
  return kin;
}

const std::vector<Matrix3X>& computeFootJacobians(const RobotModel& model,
                                                  KinematicsWorkspace& kin) {
  kin.require(KinematicsWorkspace::kPoses, "computeFootJacobians");
  const Matrix3& w_R_0 = kin.w_R_b[0];
  for (int l = 0; l < model.numLegs(); ++l) {
    const Leg& leg = model.leg(l);
    const Position3 p_foot = getFootPositionWorld(model, kin, l);
    Matrix3X& J = kin.J_w_foot[l];
    J.setZero();
    // Base columns for u's base part in base coordinates: v_foot = R v + (R ω) × (p_f - p_b).
    J.leftCols<3>() = w_R_0;
    J.middleCols<3>(3).noalias() = -spatial::skew(p_foot - kin.w_p_b[0]) * w_R_0;
    for (int b : leg.bodies) {
      const Body& body = model.body(b);
      const Vector3 w_axis = kin.w_R_b[b] * body.axis;
      J.col(kDofBase + b - 1) = body.joint_type == JointType::kRevolute
                                    ? Vector3(w_axis.cross(p_foot - kin.w_p_b[b]))
                                    : w_axis;
    }
    kin.J_b_foot[l].noalias() = w_R_0.transpose() * J;
  }
  kin.stage |= KinematicsWorkspace::kJacobians;
  return kin.J_w_foot;
}

const std::vector<Vector3>& updateFootJdotU(const RobotModel& model, KinematicsWorkspace& kin) {
  kin.require(KinematicsWorkspace::kPoses | KinematicsWorkspace::kVelocities, "updateFootJdotU");
  for (int l = 0; l < model.numLegs(); ++l) {
    const Leg& leg = model.leg(l);
    const int b = leg.foot_body;
    const Vector3& r = leg.foot_offset;
    const Vector3 omega = kin.v[b].head<3>();
    const Vector3 v_origin = kin.v[b].tail<3>();
    // Classical acceleration of a body-fixed point from the spatial acceleration (body
    // coordinates): a_origin + α × r + ω × (v_origin + ω × r) (Featherstone Eq. 2.40 with the
    // ω × v term that turns spatial into classical acceleration).
    const Vector3 b_a = kin.a_bias[b].tail<3>() + kin.a_bias[b].head<3>().cross(r) +
                        omega.cross(v_origin + omega.cross(r));
    kin.Jdot_u_foot[l].noalias() = kin.w_R_b[b] * b_a;
  }
  kin.stage |= KinematicsWorkspace::kJdotU;
  return kin.Jdot_u_foot;
}

Isometry3 getBodyPose(const KinematicsWorkspace& kin, int body) {
  kin.require(KinematicsWorkspace::kPoses, "getBodyPose");
  Isometry3 T = Isometry3::Identity();
  T.linear() = kin.w_R_b[body];
  T.translation() = kin.w_p_b[body];
  return T;
}

Isometry3 getFramePose(const RobotModel& model, const KinematicsWorkspace& kin, int frame) {
  const Frame& f = model.frame(frame);
  return getBodyPose(kin, f.body) * f.b_T_f;
}

Position3 getFootPositionWorld(const RobotModel& model, const KinematicsWorkspace& kin, int leg) {
  kin.require(KinematicsWorkspace::kPoses, "getFootPositionWorld");
  const Leg& l = model.leg(leg);
  return kin.w_p_b[l.foot_body] + kin.w_R_b[l.foot_body] * l.foot_offset;
}

Position3 getFootPositionBase(const RobotModel& model, const KinematicsWorkspace& kin, int leg) {
  return kin.w_R_b[0].transpose() * (getFootPositionWorld(model, kin, leg) - kin.w_p_b[0]);
}

Position3 getHipPositionWorld(const RobotModel& model, const KinematicsWorkspace& kin, int leg) {
  kin.require(KinematicsWorkspace::kPoses, "getHipPositionWorld");
  return kin.w_p_b[0] + kin.w_R_b[0] * model.leg(leg).b_p_hip;
}

Position3 getCenterOfMassWorld(const RobotModel& model, const KinematicsWorkspace& kin) {
  kin.require(KinematicsWorkspace::kPoses, "getCenterOfMassWorld");
  Vector3 sum = Vector3::Zero();
  for (int i = 0; i < model.numBodies(); ++i) {
    const Body& body = model.body(i);
    sum += body.mass * (kin.w_p_b[i] + kin.w_R_b[i] * body.com);
  }
  return sum / model.totalMass();
}

Vector3 getCenterOfMassVelocityWorld(const RobotModel& model, const KinematicsWorkspace& kin) {
  kin.require(KinematicsWorkspace::kPoses | KinematicsWorkspace::kVelocities,
              "getCenterOfMassVelocityWorld");
  // Each body's CoM point velocity, (v + ω × c) in body coordinates, rotated to W, mass-weighted.
  Vector3 sum = Vector3::Zero();
  for (int i = 0; i < model.numBodies(); ++i) {
    const Body& body = model.body(i);
    const Vector6& v = kin.v[i];
    sum += body.mass * (kin.w_R_b[i] * (v.tail<3>() + v.head<3>().cross(body.com)));
  }
  return sum / model.totalMass();
}

Vector3 getFootVelocityWorld(const RobotModel& model, const KinematicsWorkspace& kin, int leg) {
  kin.require(KinematicsWorkspace::kPoses | KinematicsWorkspace::kVelocities,
              "getFootVelocityWorld");
  const Leg& l = model.leg(leg);
  const Vector6& v = kin.v[l.foot_body];
  return kin.w_R_b[l.foot_body] * (v.tail<3>() + v.head<3>().cross(l.foot_offset));
}

const Matrix3X& getFootJacobianWorld(const KinematicsWorkspace& kin, int leg) {
  kin.require(KinematicsWorkspace::kJacobians, "getFootJacobianWorld");
  return kin.J_w_foot[leg];
}

const Matrix3X& getFootJacobianBase(const KinematicsWorkspace& kin, int leg) {
  kin.require(KinematicsWorkspace::kJacobians, "getFootJacobianBase");
  return kin.J_b_foot[leg];
}

const Vector3& getFootJdotU(const KinematicsWorkspace& kin, int leg) {
  kin.require(KinematicsWorkspace::kJdotU, "getFootJdotU");
  return kin.Jdot_u_foot[leg];
}

}  // namespace stride::robot
