// Checks HessianFactor's factors against their defining identities (L Lᵀ = H, J0 = L⁻ᵀ so
// J0ᵀ H J0 = I) and against Eigen's own LLT, for each way of providing them, and its refusals.
#include "stride/qp/hessian_factor.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "random_qp.hpp"

namespace stride::qp {
namespace {

using testing::randomSpd;

TEST(HessianFactor, ComputeSatisfiesDefiningIdentities) {
  // L Lᵀ reproduces H and J0 whitens it, to rounding, for several sizes within one object.
  HessianFactor factor(40);
  for (int n : {1, 2, 7, 40, 13}) {
    const Eigen::MatrixXd H = randomSpd(n, 10 + n);
    ASSERT_EQ(factor.compute(H), QpStatus::kOptimal);
    ASSERT_EQ(factor.size(), n);
    const Eigen::MatrixXd L = factor.L();
    const Eigen::MatrixXd J0 = factor.J0();
    EXPECT_TRUE(L.isLowerTriangular(0.0));
    EXPECT_TRUE(J0.isUpperTriangular(0.0));
    EXPECT_LT((L * L.transpose() - H).norm() / H.norm(), 1e-14);
    EXPECT_LT((J0.transpose() * H * J0 - Eigen::MatrixXd::Identity(n, n)).norm(), 1e-11);
    // Eigen's LLT of the same matrix is the same (unique with a positive diagonal).
    const Eigen::MatrixXd L_eigen = H.llt().matrixL();
    EXPECT_LT((L - L_eigen).norm() / L_eigen.norm(), 1e-14);
  }
}

TEST(HessianFactor, RegularizationAddsTikhonovTerm) {
  // compute(H, rho) factorizes H + rho·I: checked by reconstruction.
  const Eigen::MatrixXd H = randomSpd(6, 3);
  HessianFactor factor(6);
  ASSERT_EQ(factor.compute(H, 0.25), QpStatus::kOptimal);
  const Eigen::MatrixXd L = factor.L();
  EXPECT_LT((L * L.transpose() - H - 0.25 * Eigen::MatrixXd::Identity(6, 6)).norm(), 1e-13);
}

TEST(HessianFactor, GivenFactorsRoundTrip) {
  // A given L yields the same J0 as compute(H); a given J0 yields the same L.
  const Eigen::MatrixXd H = randomSpd(9, 4);
  HessianFactor from_H(9), from_L(9), from_J0(9);
  ASSERT_EQ(from_H.compute(H), QpStatus::kOptimal);
  const Eigen::MatrixXd L = H.llt().matrixL();
  ASSERT_EQ(from_L.setCholeskyFactor(L), QpStatus::kOptimal);
  EXPECT_LT((from_L.J0() - from_H.J0()).norm() / from_H.J0().norm(), 1e-13);
  ASSERT_EQ(from_J0.setInverseCholeskyFactor(from_H.J0()), QpStatus::kOptimal);
  EXPECT_LT((from_J0.L() - L).norm() / L.norm(), 1e-12);
  // Only the relevant triangle of the input is read.
  Eigen::MatrixXd L_full = L;
  L_full.triangularView<Eigen::StrictlyUpper>().setConstant(99.0);
  ASSERT_EQ(from_L.setCholeskyFactor(L_full), QpStatus::kOptimal);
  EXPECT_LT((from_L.J0() - from_H.J0()).norm() / from_H.J0().norm(), 1e-13);
}

TEST(HessianFactor, DiagonalInverseFactor) {
  // For H = diag(h), J0 = diag(1/√h) and L = diag(√h): closed form.
  const Eigen::Vector3d h(4.0, 0.25, 9.0);
  HessianFactor factor(3);
  ASSERT_EQ(
      factor.setInverseCholeskyFactor(h.cwiseSqrt().cwiseInverse().asDiagonal().toDenseMatrix()),
      QpStatus::kOptimal);
  EXPECT_LT((factor.L() - Eigen::Matrix3d(h.cwiseSqrt().asDiagonal())).norm(), 1e-15);
}

TEST(HessianFactor, RejectsIndefiniteSingularAndNonFinite) {
  // Not positive definite (or only to rounding) is kNotConvex; NaN is kNumericalFailure.
  HessianFactor factor(3);
  EXPECT_EQ(factor.compute(Eigen::Vector3d(1.0, -1.0, 2.0).asDiagonal().toDenseMatrix()),
            QpStatus::kNotConvex);
  EXPECT_FALSE(factor.valid());
  Eigen::Matrix3d singular = Eigen::Matrix3d::Zero();
  singular.topLeftCorner<2, 2>() << 1.0, 1.0, 1.0, 1.0;  // rank 1 and a zero row
  EXPECT_EQ(factor.compute(singular), QpStatus::kNotConvex);
  // Semi-definite to rounding: eigenvalues 1, 1, 1e-18.
  EXPECT_EQ(factor.compute(Eigen::Vector3d(1.0, 1.0, 1e-18).asDiagonal().toDenseMatrix()),
            QpStatus::kNotConvex);
  // ... which a Tikhonov term repairs.
  EXPECT_EQ(factor.compute(Eigen::Vector3d(1.0, 1.0, 1e-18).asDiagonal().toDenseMatrix(), 1e-9),
            QpStatus::kOptimal);
  Eigen::Matrix3d nan = Eigen::Matrix3d::Identity();
  nan(2, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(factor.compute(nan), QpStatus::kNumericalFailure);
  EXPECT_EQ(factor.setCholeskyFactor(Eigen::Vector3d(1.0, -2.0, 1.0).asDiagonal().toDenseMatrix()),
            QpStatus::kNotConvex);
  EXPECT_EQ(factor.setInverseCholeskyFactor(Eigen::Matrix3d::Zero()), QpStatus::kNotConvex);
  EXPECT_THROW(factor.compute(Eigen::Matrix4d::Identity()), std::invalid_argument);
  EXPECT_THROW(factor.compute(Eigen::MatrixXd::Identity(3, 2)), std::invalid_argument);
}

}  // namespace
}  // namespace stride::qp
