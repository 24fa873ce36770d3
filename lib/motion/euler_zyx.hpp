#pragma once
// ZYX Euler angles Phi = (psi, theta, phi) of the base, R = Rz(psi) Ry(theta) Rx(phi) (Eq. 4.24),
// their rotation derivatives (for Eq. 4.28) and the centroidal angular-momentum rate L-dot that
// enters the ZMP (Eq. 4.20), with its analytic derivatives with respect to the Euler angles and
// their first and second time derivatives. Derivation: omega_B = E_B(theta, phi) Phi-dot,
// L_W = R I_B omega_B, so L-dot_W = R (I_B omega-dot_B + omega_B x I_B omega_B); see
// lib/motion/README.md ("Derivations").
#include <array>

#include "stride/common/euler_zyx.hpp"
#include "stride/common/types.hpp"

namespace stride::motion {

// R = Rz(psi) Ry(theta) Rx(phi), euler = (psi, theta, phi) (lib/common/euler_zyx.hpp).
using stride::rotationZyx;
// dR/dpsi, dR/dtheta, dR/dphi (the matrices of Eq. 4.28).
std::array<Matrix3, 3> rotationZyxDerivatives(const Vector3& euler);

// omega_B = E_B(theta, phi) * (psi-dot, theta-dot, phi-dot): angular velocity in the base frame.
Matrix3 eulerRateToBodyRate(double theta, double phi);
// E_W(psi, theta): angular velocity in W from Euler rates, omega_W = E_W * Phi-dot.
Matrix3 eulerRateToWorldRate(double psi, double theta);

// L-dot in W and its Jacobians. d_euler: w.r.t. (psi, theta, phi); d_rate w.r.t. their rates;
// d_accel w.r.t. their second derivatives.
struct AngularMomentumRate {
  Vector3 value = Vector3::Zero();
  Matrix3 d_euler = Matrix3::Zero();
  Matrix3 d_rate = Matrix3::Zero();
  Matrix3 d_accel = Matrix3::Zero();
};

// I_b is the composite (centroidal) inertia in the base frame, kg m^2.
AngularMomentumRate angularMomentumRate(const Matrix3& I_b, const Vector3& euler,
                                        const Vector3& euler_rate, const Vector3& euler_accel);

}  // namespace stride::motion
