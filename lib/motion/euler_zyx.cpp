#include "stride/motion/euler_zyx.hpp"

#include <cmath>

namespace stride::motion {

namespace {

// Derivatives of the elementary rotations with respect to their angle.
Matrix3 rotZd(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3 R;
  R << -s, -c, 0, c, -s, 0, 0, 0, 0;
  return R;
}
Matrix3 rotYd(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3 R;
  R << -s, 0, c, 0, 0, 0, -c, 0, -s;
  return R;
}
Matrix3 rotXd(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3 R;
  R << 0, 0, 0, 0, -s, -c, 0, c, -s;
  return R;
}

}  // namespace

std::array<Matrix3, 3> rotationZyxDerivatives(const Vector3& euler) {
  const Matrix3 Rz = rotationZ(euler(0)), Ry = rotationY(euler(1)), Rx = rotationX(euler(2));
  return {rotZd(euler(0)) * Ry * Rx, Rz * rotYd(euler(1)) * Rx, Rz * Ry * rotXd(euler(2))};
}

Matrix3 eulerRateToBodyRate(double theta, double phi) {
  // omega_B = psi-dot Rx^T Ry^T e_z + theta-dot Rx^T e_y + phi-dot e_x.
  const double st = std::sin(theta), ct = std::cos(theta);
  const double sp = std::sin(phi), cp = std::cos(phi);
  Matrix3 E;
  E << -st, 0, 1, sp * ct, cp, 0, cp * ct, -sp, 0;
  return E;
}

Matrix3 eulerRateToWorldRate(double psi, double theta) {
  // omega_W = psi-dot e_z + theta-dot Rz e_y + phi-dot Rz Ry e_x.
  const double s = std::sin(psi), c = std::cos(psi);
  const double st = std::sin(theta), ct = std::cos(theta);
  Matrix3 E;
  E << 0, -s, c * ct, 0, c, s * ct, 1, 0, -st;
  return E;
}

AngularMomentumRate angularMomentumRate(const Matrix3& I_b, const Vector3& euler,
                                        const Vector3& euler_rate, const Vector3& euler_accel) {
  const double theta = euler(1), phi = euler(2);
  const double st = std::sin(theta), ct = std::cos(theta);
  const double sp = std::sin(phi), cp = std::cos(phi);
  const Vector3& rate = euler_rate;
  const double theta_dot = rate(1), phi_dot = rate(2);

  // E_B and its first and second partial derivatives in theta and phi.
  const Matrix3 E = eulerRateToBodyRate(theta, phi);
  Matrix3 E_t, E_p, E_tt, E_tp, E_pp;
  E_t << -ct, 0, 0, -sp * st, 0, 0, -cp * st, 0, 0;
  E_p << 0, 0, 0, cp * ct, -sp, 0, -sp * ct, -cp, 0;
  E_tt << st, 0, 0, -sp * ct, 0, 0, -cp * ct, 0, 0;
  E_tp << 0, 0, 0, -cp * st, 0, 0, sp * st, 0, 0;
  E_pp << 0, 0, 0, -sp * ct, -cp, 0, -cp * ct, sp, 0;

  const Matrix3 E_dot = E_t * theta_dot + E_p * phi_dot;
  const Vector3 omega = E * rate;                            // omega_B
  const Vector3 omega_dot = E * euler_accel + E_dot * rate;  // omega-dot_B
  const Vector3 I_omega = I_b * omega;
  const Vector3 f = I_b * omega_dot + omega.cross(I_omega);  // body-frame L-dot

  // Jacobians of omega_B and omega-dot_B; columns are the variables named in each comment.
  Matrix3 domega_dangle;  // (unused psi), theta, phi
  domega_dangle.col(0).setZero();
  domega_dangle.col(1) = E_t * rate;
  domega_dangle.col(2) = E_p * rate;
  const Matrix3& domega_drate = E;
  Matrix3 domegadot_dangle;
  domegadot_dangle.col(0).setZero();
  domegadot_dangle.col(1) = E_t * euler_accel + (E_tt * theta_dot + E_tp * phi_dot) * rate;
  domegadot_dangle.col(2) = E_p * euler_accel + (E_tp * theta_dot + E_pp * phi_dot) * rate;
  Matrix3 domegadot_drate = E_dot;
  domegadot_drate.col(1) += E_t * rate;
  domegadot_drate.col(2) += E_p * rate;
  const Matrix3& domegadot_daccel = E;

  // d f = I d(omega-dot) + d(omega) x I omega + omega x I d(omega).
  auto df = [&](const Matrix3& domega, const Matrix3& domegadot) {
    Matrix3 J;
    for (int j = 0; j < 3; ++j) {
      J.col(j) =
          I_b * domegadot.col(j) + domega.col(j).cross(I_omega) + omega.cross(I_b * domega.col(j));
    }
    return J;
  };

  const Matrix3 R = rotationZyx(euler);
  const std::array<Matrix3, 3> dR = rotationZyxDerivatives(euler);

  AngularMomentumRate out;
  out.value = R * f;
  const Matrix3 df_dangle = df(domega_dangle, domegadot_dangle);
  for (int j = 0; j < 3; ++j) out.d_euler.col(j) = dR[j] * f + R * df_dangle.col(j);
  out.d_rate = R * df(domega_drate, domegadot_drate);
  out.d_accel = R * I_b * domegadot_daccel;
  return out;
}

}  // namespace stride::motion
