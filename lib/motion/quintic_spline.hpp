#pragma once
// Quintic splines of the CoM motion plan (thesis 4.2.1, Eq. 4.3-4.6): per coordinate
// xi(t) = eta(t)^T alpha with eta(t) = [t^5 t^4 t^3 t^2 t 1] (highest power first) and t local to
// the segment. A PiecewiseQuintic stacks 6 coordinates (CoM x, y, z in W, then yaw psi, pitch
// theta, roll phi) per segment in exactly the coefficient layout of formats/frame.fbs
// PiecewisePolynomial: coefficients[d * 6 + j] multiplies t^(5 - j) of coordinate d.
#include <vector>

#include <Eigen/Core>

#include "stride/common/types.hpp"

namespace stride::motion {

inline constexpr int kSplineCoefficients = 6;  // quintic: a5 .. a0
inline constexpr int kMotionDofs = 6;          // x, y, z, psi, theta, phi

// Indices of the CoM coordinates in zeta (Eq. 4.5).
enum Dof : int { kX = 0, kY = 1, kZ = 2, kYaw = 3, kPitch = 4, kRoll = 5 };

using SplineCoefficients = Eigen::Matrix<double, kSplineCoefficients, 1>;  // [a5 .. a0]
using SplineBasis = Eigen::Matrix<double, kSplineCoefficients, 1>;         // eta or a derivative
// One row per coordinate, highest power first; row-major so data() is the wire layout.
using SegmentCoefficients =
    Eigen::Matrix<double, kMotionDofs, kSplineCoefficients, Eigen::RowMajor>;
// Boundary state of one coordinate: position, velocity, acceleration.
using KnotState = Eigen::Vector3d;

// eta^(order)(t) for order 0 (Eq. 4.4), 1 and 2 (Eq. 4.6).
SplineBasis splineBasis(double t, int order);

// Integrated squared acceleration of one coordinate over [0, dt]: integral of xi''(t)^2 dt =
// alpha^T Q alpha with Q from Eq. 4.9 (non-zero only on a5..a2).
Eigen::Matrix<double, kSplineCoefficients, kSplineCoefficients> accelerationCostMatrix(double dt);

// The quintic that starts in state s0 and ends in state s1 after dt (quintic Hermite
// interpolation). Maps [p0 v0 a0 p1 v1 a1] to [a5 .. a0]: alpha = hermiteMatrix(dt) * [s0; s1].
Eigen::Matrix<double, kSplineCoefficients, kSplineCoefficients> hermiteMatrix(double dt);

// The state (position, velocity, acceleration) of all 6 coordinates at one instant.
struct MotionState {
  Vector6 position = Vector6::Zero();      // zeta
  Vector6 velocity = Vector6::Zero();      // zeta-dot
  Vector6 acceleration = Vector6::Zero();  // zeta-ddot
};

struct QuinticSegment {
  double start = 0.0;     // absolute start time (s)
  double duration = 0.0;  // > 0 (s)
  SegmentCoefficients coefficients = SegmentCoefficients::Zero();
};

// A sequence of consecutive quintic segments in 6 coordinates.
class PiecewiseQuintic {
 public:
  std::vector<QuinticSegment>& segments() { return segments_; }
  const std::vector<QuinticSegment>& segments() const { return segments_; }
  bool empty() const { return segments_.empty(); }
  double startTime() const;  // requires !empty()
  double endTime() const;    // requires !empty()

  // Index of the segment that covers absolute time t (clamped to the first/last segment).
  int segmentAt(double t) const;
  // State at absolute time t; outside [startTime, endTime] the first/last polynomial is
  // extrapolated. Requires !empty().
  MotionState evaluate(double t) const;
  // Makes the spline start at t (startTime() < t < endTime()): drops the segments that end at
  // or before t and re-expresses the one covering t in its local time from t (the same
  // polynomial, coefficients of p(tau + dt) by the binomial theorem). A plan kept after a failed
  // solve is written this way, from the tick on. Allocates nothing.
  void dropBefore(double t);

 private:
  std::vector<QuinticSegment> segments_;
};

}  // namespace stride::motion
