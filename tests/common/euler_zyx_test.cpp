// ZYX Euler angles both ways against an independent construction (Eigen's AngleAxis products)
// and the round trip angles -> R -> angles away from the pitch singularity.
#include "stride/common/euler_zyx.hpp"

#include <gtest/gtest.h>

#include <random>

namespace stride {
namespace {

TEST(CommonEulerZyx, RotationMatchesAngleAxisProducts) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Vector3 e(angle(rng), angle(rng) / 2.0, angle(rng));
    const Matrix3 R =
        (Eigen::AngleAxisd(e(0), Vector3::UnitZ()) * Eigen::AngleAxisd(e(1), Vector3::UnitY()) *
         Eigen::AngleAxisd(e(2), Vector3::UnitX()))
            .toRotationMatrix();
    EXPECT_LT((rotationZyx(e) - R).norm(), 1e-14);
  }
}

TEST(CommonEulerZyx, AnglesOfTheRotationAreTheAngles) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> yaw_roll(-3.1, 3.1), pitch(-1.5, 1.5);
  for (int trial = 0; trial < 50; ++trial) {
    const Vector3 e(yaw_roll(rng), pitch(rng), yaw_roll(rng));
    EXPECT_LT((eulerZyx(rotationZyx(e)) - e).norm(), 1e-12) << e.transpose();
  }
  // Rounding may put |R(2, 0)| a hair above 1: the pitch is then ±pi/2, not NaN.
  Matrix3 R = rotationZyx(Vector3(0.3, 1.5707963267948966, 0.0));
  R(2, 0) = -1.0000000000000002;
  EXPECT_NEAR(eulerZyx(R)(1), 1.5707963267948966, 1e-15);
}

}  // namespace
}  // namespace stride
