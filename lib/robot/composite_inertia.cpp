#include "stride/robot/composite_inertia.hpp"

namespace stride::robot {

CompositeInertia computeCompositeInertia(const RobotModel& model, const KinematicsWorkspace& kin) {
  CompositeInertia c;
  c.p_w_com = getCenterOfMassWorld(model, kin);
  Matrix3 I = Matrix3::Zero();
  for (int i = 0; i < model.numBodies(); ++i) {
    const Body& b = model.body(i);
    const Matrix3& R = kin.w_R_b[i];
    const Vector3 r = kin.w_p_b[i] + R * b.com - c.p_w_com;
    I += R * b.I_com * R.transpose() +
         b.mass * (r.squaredNorm() * Matrix3::Identity() - r * r.transpose());
    c.mass += b.mass;
  }
  c.I_b = kin.w_R_b[0].transpose() * I * kin.w_R_b[0];
  return c;
}

}  // namespace stride::robot
