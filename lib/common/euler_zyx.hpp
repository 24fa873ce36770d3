#pragma once
// ZYX Euler angles of the base, euler = (psi, theta, phi) = (yaw, pitch, roll), with
// R = Rz(psi) Ry(theta) Rx(phi) (Eq. 4.24): the convention of the MotionPlan's angles
// (formats/README.md, "Conventions"). One home for every stage that converts (lib/motion's
// derivatives and angular-momentum rate build on it; lib/wbc, lib/report and com-plan convert).
#include <algorithm>
#include <cmath>

#include "stride/common/types.hpp"

namespace stride {

// The elementary rotations about z, y and x by angle a.
inline Matrix3 rotationZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3 R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}
inline Matrix3 rotationY(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3 R;
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  return R;
}
inline Matrix3 rotationX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3 R;
  R << 1, 0, 0, 0, c, -s, 0, s, c;
  return R;
}

// R = Rz(psi) Ry(theta) Rx(phi).
inline Matrix3 rotationZyx(const Vector3& euler) {
  return rotationZ(euler(0)) * rotationY(euler(1)) * rotationX(euler(2));
}

// The angles of R, pitch in [-pi/2, pi/2]: R(2, 0) = -sin(theta), R(1, 0) / R(0, 0) = tan(psi),
// R(2, 1) / R(2, 2) = tan(phi).
inline Vector3 eulerZyx(const Matrix3& R) {
  const double theta = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  return Vector3(std::atan2(R(1, 0), R(0, 0)), theta, std::atan2(R(2, 1), R(2, 2)));
}

}  // namespace stride
