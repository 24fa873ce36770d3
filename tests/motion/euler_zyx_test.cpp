// ZYX Euler kinematics and the angular-momentum rate (Eq. 4.20, Eq. 4.24, Eq. 4.28) against
// independent references: Eigen's AngleAxis composition, finite differences of R, of R(t) along a
// path (the angular velocity) and of L(t) = R I R^T omega (the momentum rate), and finite
// differences of every analytic Jacobian.
#include <gtest/gtest.h>

#include <random>

#include "stride/motion/euler_zyx.hpp"

namespace stride::motion {
namespace {

Vector3 vee(const Matrix3& S) {
  return Vector3(S(2, 1), S(0, 2), S(1, 0));
}

// A smooth Euler path and its derivatives.
struct Path {
  Vector3 a = Vector3(0.3, -0.2, 0.15), b = Vector3(0.7, 1.1, -0.9), c = Vector3(-0.4, 0.5, 0.8);
  Vector3 angle(double t) const { return a + b * t + c * t * t; }
  Vector3 rate(double t) const { return b + 2 * c * t; }
  Vector3 accel(double) const { return 2 * c; }
};

TEST(EulerZyx, RotationIsZThenYThenX) {
  // R = Rz(psi) Ry(theta) Rx(phi), composed with Eigen.
  const Vector3 e(0.4, -0.3, 1.2);
  const Matrix3 R =
      (Eigen::AngleAxisd(e(0), Vector3::UnitZ()) * Eigen::AngleAxisd(e(1), Vector3::UnitY()) *
       Eigen::AngleAxisd(e(2), Vector3::UnitX()))
          .toRotationMatrix();
  EXPECT_LT((rotationZyx(e) - R).norm(), 1e-14);
}

TEST(EulerZyx, RotationDerivativesMatchFiniteDifferences) {
  const Vector3 e(0.4, -0.3, 1.2);
  const auto dR = rotationZyxDerivatives(e);
  const double h = 1e-6;
  for (int j = 0; j < 3; ++j) {
    const Vector3 dh = Vector3::Unit(j) * h;
    const Matrix3 fd = (rotationZyx(e + dh) - rotationZyx(e - dh)) / (2 * h);
    EXPECT_LT((fd - dR[j]).norm(), 1e-8);
  }
}

TEST(EulerZyx, RateMapsMatchTheAngularVelocityOfThePath) {
  // [R-dot R^T] is omega_W, [R^T R-dot] is omega_B, both by finite differences in time.
  const Path p;
  const double t = 0.37, h = 1e-6;
  const Matrix3 R = rotationZyx(p.angle(t));
  const Matrix3 Rd = (rotationZyx(p.angle(t + h)) - rotationZyx(p.angle(t - h))) / (2 * h);
  const Vector3 e = p.angle(t);
  EXPECT_LT((vee(Rd * R.transpose()) - eulerRateToWorldRate(e(0), e(1)) * p.rate(t)).norm(), 1e-8);
  EXPECT_LT((vee(R.transpose() * Rd) - eulerRateToBodyRate(e(1), e(2)) * p.rate(t)).norm(), 1e-8);
}

TEST(AngularMomentumRate, ValueIsTheTimeDerivativeOfL) {
  // L_W(t) = R I_b R^T omega_W, differentiated numerically along the path.
  const Path p;
  const Matrix3 I = (Matrix3() << 0.5, 0.02, -0.01, 0.02, 1.1, 0.03, -0.01, 0.03, 1.3).finished();
  auto L = [&](double t) {
    const Vector3 e = p.angle(t);
    const Matrix3 R = rotationZyx(e);
    return Vector3(R * I * R.transpose() * eulerRateToWorldRate(e(0), e(1)) * p.rate(t));
  };
  const double t = 0.61, h = 1e-5;
  const Vector3 fd = (L(t + h) - L(t - h)) / (2 * h);
  const AngularMomentumRate a = angularMomentumRate(I, p.angle(t), p.rate(t), p.accel(t));
  EXPECT_LT((fd - a.value).norm(), 1e-7 * (1.0 + fd.norm()));
}

TEST(AngularMomentumRate, JacobiansMatchFiniteDifferences) {
  // d L-dot / d (Phi, Phi-dot, Phi-ddot), central differences, 1e-6 relative.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Matrix3 I = Vector3(0.4, 1.0, 1.1).asDiagonal();
  for (int trial = 0; trial < 20; ++trial) {
    Vector3 e, r, a;
    for (int i = 0; i < 3; ++i) {
      e(i) = u(rng);
      r(i) = 2 * u(rng);
      a(i) = 5 * u(rng);
    }
    const AngularMomentumRate A = angularMomentumRate(I, e, r, a);
    const double h = 1e-6;
    for (int j = 0; j < 3; ++j) {
      const Vector3 d = Vector3::Unit(j) * h;
      const Vector3 fe =
          (angularMomentumRate(I, e + d, r, a).value - angularMomentumRate(I, e - d, r, a).value) /
          (2 * h);
      const Vector3 fr =
          (angularMomentumRate(I, e, r + d, a).value - angularMomentumRate(I, e, r - d, a).value) /
          (2 * h);
      const Vector3 fa =
          (angularMomentumRate(I, e, r, a + d).value - angularMomentumRate(I, e, r, a - d).value) /
          (2 * h);
      EXPECT_LT((fe - A.d_euler.col(j)).norm(), 1e-6 * (1.0 + A.d_euler.norm()));
      EXPECT_LT((fr - A.d_rate.col(j)).norm(), 1e-6 * (1.0 + A.d_rate.norm()));
      EXPECT_LT((fa - A.d_accel.col(j)).norm(), 1e-6 * (1.0 + A.d_accel.norm()));
    }
  }
}

}  // namespace
}  // namespace stride::motion
