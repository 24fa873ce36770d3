#include "stride/motion/quintic_spline.hpp"

#include <algorithm>
#include <array>
#include <cassert>

namespace stride::motion {

SplineBasis splineBasis(double t, int order) {
  const double t2 = t * t;
  const double t3 = t2 * t;
  SplineBasis eta;
  switch (order) {
    case 0:  // Eq. 4.4
      eta << t3 * t2, t2 * t2, t3, t2, t, 1.0;
      break;
    case 1:  // Eq. 4.6
      eta << 5.0 * t2 * t2, 4.0 * t3, 3.0 * t2, 2.0 * t, 1.0, 0.0;
      break;
    case 2:
      eta << 20.0 * t3, 12.0 * t2, 6.0 * t, 2.0, 0.0, 0.0;
      break;
    default:
      assert(order == 3);
      eta << 60.0 * t2, 24.0 * t, 6.0, 0.0, 0.0, 0.0;
      break;
  }
  return eta;
}

Eigen::Matrix<double, kSplineCoefficients, kSplineCoefficients> accelerationCostMatrix(double dt) {
  // Eq. 4.9: Q_ij = integral over [0, dt] of eta''_i eta''_j, rows/columns (a5, a4, a3, a2).
  const double t2 = dt * dt;
  const double t3 = t2 * dt;
  const double t4 = t3 * dt;
  const double t5 = t4 * dt;
  const double t6 = t5 * dt;
  const double t7 = t6 * dt;
  Eigen::Matrix<double, kSplineCoefficients, kSplineCoefficients> Q;
  Q.setZero();
  Q(0, 0) = 400.0 / 7.0 * t7;
  Q(0, 1) = Q(1, 0) = 40.0 * t6;
  Q(0, 2) = Q(2, 0) = 24.0 * t5;
  Q(0, 3) = Q(3, 0) = 10.0 * t4;
  Q(1, 1) = 28.8 * t5;
  Q(1, 2) = Q(2, 1) = 18.0 * t4;
  Q(1, 3) = Q(3, 1) = 8.0 * t3;
  Q(2, 2) = 12.0 * t3;
  Q(2, 3) = Q(3, 2) = 6.0 * t2;
  Q(3, 3) = 4.0 * dt;
  return Q;
}

Eigen::Matrix<double, kSplineCoefficients, kSplineCoefficients> hermiteMatrix(double dt) {
  // a0 = p0, a1 = v0, a2 = a0/2; a3..a5 solve the three end conditions.
  const double T = dt;
  const double T2 = T * T;
  const double T3 = T2 * T;
  const double T4 = T3 * T;
  const double T5 = T4 * T;
  Eigen::Matrix<double, kSplineCoefficients, kSplineCoefficients> H;
  // columns: p0 v0 a0 p1 v1 a1
  H.row(0) << -12.0 / (2.0 * T5), -6.0 / (2.0 * T4), -1.0 / (2.0 * T3), 12.0 / (2.0 * T5),
      -6.0 / (2.0 * T4), 1.0 / (2.0 * T3);
  H.row(1) << 30.0 / (2.0 * T4), 16.0 / (2.0 * T3), 3.0 / (2.0 * T2), -30.0 / (2.0 * T4),
      14.0 / (2.0 * T3), -2.0 / (2.0 * T2);
  H.row(2) << -20.0 / (2.0 * T3), -12.0 / (2.0 * T2), -3.0 / (2.0 * T), 20.0 / (2.0 * T3),
      -8.0 / (2.0 * T2), 1.0 / (2.0 * T);
  H.row(3) << 0.0, 0.0, 0.5, 0.0, 0.0, 0.0;
  H.row(4) << 0.0, 1.0, 0.0, 0.0, 0.0, 0.0;
  H.row(5) << 1.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  return H;
}

double PiecewiseQuintic::startTime() const {
  return segments_.front().start;
}

double PiecewiseQuintic::endTime() const {
  return segments_.back().start + segments_.back().duration;
}

int PiecewiseQuintic::segmentAt(double t) const {
  // Segments are few (tens); a linear scan from the back is as fast as a binary search.
  const int n = static_cast<int>(segments_.size());
  for (int k = n - 1; k > 0; --k) {
    if (t >= segments_[k].start) return k;
  }
  return 0;
}

MotionState PiecewiseQuintic::evaluate(double t) const {
  const QuinticSegment& segment = segments_[segmentAt(t)];
  const double local = t - segment.start;
  MotionState state;
  state.position.noalias() = segment.coefficients * splineBasis(local, 0);
  state.velocity.noalias() = segment.coefficients * splineBasis(local, 1);
  state.acceleration.noalias() = segment.coefficients * splineBasis(local, 2);
  return state;
}

void PiecewiseQuintic::dropBefore(double t) {
  if (segments_.empty() || t <= startTime() || t >= endTime()) return;
  const int k = segmentAt(t);
  segments_.erase(segments_.begin(), segments_.begin() + k);
  QuinticSegment& s = segments_.front();
  const double dt = t - s.start;
  if (dt <= 0.0) return;
  // p(tau + dt) = sum_i a_i (tau + dt)^i = sum_j tau^j sum_{i >= j} C(i, j) a_i dt^(i - j).
  // Column c of a row multiplies t^(5 - c).
  static constexpr double kBinomial[6][6] = {{1, 0, 0, 0, 0, 0}, {1, 1, 0, 0, 0, 0},
                                             {1, 2, 1, 0, 0, 0}, {1, 3, 3, 1, 0, 0},
                                             {1, 4, 6, 4, 1, 0}, {1, 5, 10, 10, 5, 1}};
  std::array<double, kSplineCoefficients> dt_power{};
  dt_power[0] = 1.0;
  for (int i = 1; i < kSplineCoefficients; ++i) dt_power[i] = dt_power[i - 1] * dt;
  const SegmentCoefficients a = s.coefficients;
  for (int d = 0; d < kMotionDofs; ++d) {
    for (int j = 0; j <= 5; ++j) {
      double sum = 0.0;
      for (int i = j; i <= 5; ++i) sum += kBinomial[i][j] * a(d, 5 - i) * dt_power[i - j];
      s.coefficients(d, 5 - j) = sum;
    }
  }
  s.start = t;
  s.duration -= dt;
}

}  // namespace stride::motion
