// Quintic spline primitives (Eq. 4.3, Eq. 4.4, Eq. 4.5, Eq. 4.6, Eq. 4.9) against independent
// references: finite differences of the basis, Gauss-Legendre quadrature of the squared
// acceleration, boundary conditions of the Hermite interpolant, the wire layout of
// formats/frame.fbs, and dropBefore's re-expansion against evaluating the original spline.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "stride/motion/quintic_spline.hpp"

namespace stride::motion {
namespace {

TEST(SplineBasis, DerivativesMatchFiniteDifferences) {
  // eta-dot and eta-ddot are the time derivatives of eta (central differences).
  const double h = 1e-5;
  for (double t : {0.0, 0.13, 0.4}) {
    for (int q = 1; q <= 3; ++q) {
      const SplineBasis fd = (splineBasis(t + h, q - 1) - splineBasis(t - h, q - 1)) / (2 * h);
      EXPECT_LT((fd - splineBasis(t, q)).norm(), 1e-7 * (1.0 + splineBasis(t, q).norm()));
    }
  }
}

TEST(AccelerationCost, MatchesGaussLegendreQuadrature) {
  // Eq. 4.9 closed form vs 5-point Gauss-Legendre (exact for the degree-6 integrand).
  const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                       0.9061798459386640};
  const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                       0.4786286704993665, 0.2369268850561891};
  for (double dt : {0.05, 0.3, 1.7}) {
    Eigen::Matrix<double, 6, 6> Q = Eigen::Matrix<double, 6, 6>::Zero();
    for (int i = 0; i < 5; ++i) {
      const double t = 0.5 * dt * (x[i] + 1.0);
      const SplineBasis b = splineBasis(t, 2);
      Q += 0.5 * dt * w[i] * b * b.transpose();
    }
    EXPECT_LT((Q - accelerationCostMatrix(dt)).norm(), 1e-12 * (1.0 + Q.norm())) << dt;
  }
}

TEST(HermiteMatrix, InterpolatesBoundaryStates) {
  // The interpolant starts in s0 and ends in s1 in position, velocity and acceleration.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double dt : {0.07, 0.4, 2.0}) {
    Eigen::Matrix<double, 6, 1> s;
    for (int i = 0; i < 6; ++i) s(i) = u(rng);
    const SplineCoefficients a = hermiteMatrix(dt) * s;
    for (int q = 0; q < 3; ++q) {
      EXPECT_NEAR(splineBasis(0.0, q).dot(a), s(q), 1e-9);
      EXPECT_NEAR(splineBasis(dt, q).dot(a), s(3 + q), 1e-9 * (1.0 + std::abs(s(3 + q))));
    }
  }
}

TEST(PiecewiseQuintic, EvaluatesInTheWireLayout) {
  // coefficients()[d * 6 + j] multiplies t^(5 - j) of coordinate d (frame.fbs).
  PiecewiseQuintic p;
  p.segments().resize(2);
  p.segments()[0] = {1.0, 0.5, SegmentCoefficients::Zero()};
  p.segments()[1] = {1.5, 0.5, SegmentCoefficients::Zero()};
  double* data = p.segments()[1].coefficients.data();
  data[2 * 6 + 5] = 0.4;  // z: constant 0.4
  data[0 * 6 + 4] = 2.0;  // x: 2 t
  data[4 * 6 + 3] = 3.0;  // pitch: 3 t^2
  const MotionState s = p.evaluate(1.7);
  EXPECT_DOUBLE_EQ(s.position(kZ), 0.4);
  EXPECT_NEAR(s.position(kX), 2.0 * 0.2, 1e-15);
  EXPECT_NEAR(s.velocity(kX), 2.0, 1e-15);
  EXPECT_NEAR(s.position(kPitch), 3.0 * 0.04, 1e-15);
  EXPECT_NEAR(s.acceleration(kPitch), 6.0, 1e-15);
  EXPECT_EQ(p.segmentAt(1.2), 0);
  EXPECT_EQ(p.segmentAt(1.5), 1);
  EXPECT_DOUBLE_EQ(p.endTime(), 2.0);
}

TEST(PiecewiseQuintic, DropBeforeKeepsTheSameMotionFromTheCut) {
  // Random coefficients on three segments; cutting inside the second leaves two segments that
  // start at the cut and give the original state (position, velocity, acceleration) everywhere
  // after it. Cuts outside (before the start, after the end) change nothing.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PiecewiseQuintic p;
  for (int k = 0; k < 3; ++k) {
    QuinticSegment s{0.3 + 0.25 * k, 0.25, SegmentCoefficients::Zero()};
    for (int i = 0; i < s.coefficients.size(); ++i) s.coefficients.data()[i] = u(rng);
    p.segments().push_back(s);
  }
  PiecewiseQuintic q = p;
  q.dropBefore(0.2);
  q.dropBefore(2.0);
  EXPECT_EQ(q.segments().size(), 3u);
  q.dropBefore(0.61);
  ASSERT_EQ(q.segments().size(), 2u);
  EXPECT_DOUBLE_EQ(q.startTime(), 0.61);
  EXPECT_DOUBLE_EQ(q.endTime(), p.endTime());
  EXPECT_NEAR(q.segments()[0].duration, 0.8 - 0.61, 1e-15);
  for (double t = 0.61; t <= p.endTime() + 1e-12; t += 0.01) {
    const MotionState a = p.evaluate(t), b = q.evaluate(t);
    EXPECT_LT((a.position - b.position).cwiseAbs().maxCoeff(), 1e-13) << t;
    EXPECT_LT((a.velocity - b.velocity).cwiseAbs().maxCoeff(), 1e-12) << t;
    EXPECT_LT((a.acceleration - b.acceleration).cwiseAbs().maxCoeff(), 1e-11) << t;
  }
  // A cut on a junction drops the segments before it and leaves the rest as they were.
  PiecewiseQuintic r = p;
  r.dropBefore(0.8);
  ASSERT_EQ(r.segments().size(), 1u);
  EXPECT_EQ(r.segments()[0].coefficients, p.segments()[2].coefficients);
}

}  // namespace
}  // namespace stride::motion
