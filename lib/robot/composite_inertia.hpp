#pragma once
// The whole robot as one rigid body at a configuration: its mass, centre of mass and composite
// (centroidal) rotational inertia about that centre, sum_i R_i I_i R_i^T + m_i (|r_i|^2 1 -
// r_i r_i^T). com-plan's motion model (Eq. 4.20's L-dot) and the report's executed ZMP both
// take it at the nominal stance, so they use the same numbers.
#include "stride/common/types.hpp"
#include "stride/robot/kinematics.hpp"
#include "stride/robot/robot_model.hpp"

namespace stride::robot {

struct CompositeInertia {
  double mass = 0.0;                    // kg
  Position3 p_w_com = Vector3::Zero();  // centre of mass, W (m)
  Matrix3 I_b = Matrix3::Zero();        // about the centre of mass, base axes (kg m^2)
};

// Needs computeForwardKinematics(model, kin, q) first.
CompositeInertia computeCompositeInertia(const RobotModel& model, const KinematicsWorkspace& kin);

}  // namespace stride::robot
