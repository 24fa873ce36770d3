#include "stride/foothold/swing_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "stride/foothold/grid_line.hpp"

namespace stride::foothold {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Below this response of a sample's height to the apex height, raising the apex cannot help
// (the sample sits at the lift or approach knot).
constexpr double kMinApexResponse = 1e-3;
// Deficits smaller than this (m) are rounding, not obstacles: a quintic of a short segment
// has large coefficients, and evaluating it at its knots loses about 1e-9 m.
constexpr double kClearanceTolerance = 1e-6;

struct KnotState {
  Vector3 position;
  Vector3 velocity;
};

}  // namespace

Eigen::Matrix<double, kQuinticCoefficients, 1> quinticHermite(double p0, double v0, double a0,
                                                              double p1, double v1, double a1,
                                                              double T) {
  // Closed form of the quintic with the six boundary conditions (position, velocity,
  // acceleration at t = 0 and t = T); c_k multiplies t^k.
  const double dp = p1 - p0, T2 = T * T, T3 = T2 * T;
  const double c3 = (20.0 * dp - (8.0 * v1 + 12.0 * v0) * T - (3.0 * a0 - a1) * T2) / (2.0 * T3);
  const double c4 =
      (-30.0 * dp + (14.0 * v1 + 16.0 * v0) * T + (3.0 * a0 - 2.0 * a1) * T2) / (2.0 * T3 * T);
  const double c5 = (12.0 * dp - 6.0 * (v1 + v0) * T + (a1 - a0) * T2) / (2.0 * T3 * T2);
  Eigen::Matrix<double, kQuinticCoefficients, 1> c;
  c << c5, c4, c3, 0.5 * a0, v0, p0;  // highest power first
  return c;
}

double evaluateQuintic(const Eigen::Ref<const Eigen::Matrix<double, 1, kQuinticCoefficients>>& c,
                       double t, int derivative) {
  // Horner on the derivative's coefficients: d^k/dt^k of c_j t^(5-j).
  double value = 0.0;
  const int degree = kQuinticCoefficients - 1;
  for (int j = 0; j <= degree - derivative; ++j) {
    const int power = degree - j;
    double factor = 1.0;
    for (int k = 0; k < derivative; ++k) factor *= power - k;
    value = value * t + factor * c(j);
  }
  return value;
}

Vector3 SwingTrajectory::evaluate(double t, int derivative) const {
  const double clamped = std::clamp(t, start, start + duration);
  int s = kSwingSegments - 1;
  while (s > 0 && clamped < segments[s].start) --s;
  const double local = std::min(clamped - segments[s].start, segments[s].duration);
  Vector3 out;
  for (int d = 0; d < k3D; ++d) {
    out(d) = evaluateQuintic(segments[s].coefficients.row(d), local, derivative);
  }
  return out;
}

SwingPlanner::SwingPlanner(const SwingParams& params) : params_(params) {
  const SwingParams& p = params_;
  if (!(p.apex_height >= 0.0) || !(p.clearance >= 0.0) || !(p.normal_offset >= 0.0) ||
      !(p.normal_fraction > 0.0 && p.normal_fraction < 0.5) ||
      !(p.max_apex_height >= p.apex_height) || p.max_samples < 8) {
    throw std::invalid_argument(
        "SwingPlanner: need apex_height, clearance, normal_offset >= 0, normal_fraction in "
        "(0, 0.5), max_apex_height >= apex_height and max_samples >= 8");
  }
}

void SwingPlanner::buildSegments(SwingTrajectory& out, double apex_height) const {
  const double T = out.duration, f = params_.normal_fraction;
  const double h = std::max(params_.normal_offset, params_.clearance);
  const double t1 = f * T, t_mid = 0.5 * T, t2 = (1.0 - f) * T;
  const double normal_speed = h / t1;  // the lift's average speed: monotone, no overshoot

  std::array<KnotState, kSwingSegments + 1> knots;
  knots[0] = {out.liftoff, Vector3::Zero()};
  knots[1] = {out.liftoff + h * out.liftoff_normal, normal_speed * out.liftoff_normal};
  knots[3] = {out.touchdown + h * out.touchdown_normal, -normal_speed * out.touchdown_normal};
  knots[4] = {out.touchdown, Vector3::Zero()};
  // Apex: midway in x, y between the normal knots, with 1.5 times the transfer's mean horizontal
  // velocity (the peak of a bell-shaped profile that still moves monotonically); z at rest.
  const Vector3 across = knots[3].position - knots[1].position;
  knots[2].position << knots[1].position.head<2>() + 0.5 * across.head<2>(),
      std::max(out.liftoff.z(), out.touchdown.z()) + apex_height;
  knots[2].velocity << 1.5 * across.head<2>() / (t2 - t1), 0.0;

  const std::array<double, kSwingSegments + 1> times{0.0, t1, t_mid, t2, T};
  for (int s = 0; s < kSwingSegments; ++s) {
    SwingSegment& segment = out.segments[s];
    segment.start = out.start + times[s];
    segment.duration = times[s + 1] - times[s];
    for (int d = 0; d < k3D; ++d) {
      segment.coefficients.row(d) =
          quinticHermite(knots[s].position(d), knots[s].velocity(d), 0.0, knots[s + 1].position(d),
                         knots[s + 1].velocity(d), 0.0, segment.duration)
              .transpose();
    }
  }
  out.apex_height = apex_height;
}

double SwingPlanner::highestCellAlong(const LayerView& elevation, const Position& a,
                                      const Position& b) {
  double highest = -std::numeric_limits<double>::infinity();
  traverseGridLine(elevation.geometry(), a, b, [&](const Index& cell, double, double) {
    const float z = elevation.at(cell);
    if (std::isfinite(z)) highest = std::max(highest, static_cast<double>(z));
    return true;
  });
  return highest;
}

void SwingPlanner::plan(int leg, double t_liftoff, const Vector3& p_w_liftoff,
                        const Vector3& n_w_liftoff, double t_touchdown,
                        const Vector3& p_w_touchdown, const Vector3& n_w_touchdown,
                        const LayerView* elevation, SwingTrajectory& out,
                        double foot_radius) const {
  if (!(t_touchdown > t_liftoff)) {
    throw std::invalid_argument("SwingPlanner::plan: touch-down must come after lift-off");
  }
  out.leg = leg;
  out.start = t_liftoff;
  out.duration = t_touchdown - t_liftoff;
  // A normal that is not a usable direction out of the ground falls back to vertical.
  auto unit_normal = [](const Vector3& n) {
    const double norm = n.norm();
    return std::isfinite(norm) && norm > 1e-6 && n.z() > 0.0 ? Vector3(n / norm)
                                                             : Vector3(Vector3::UnitZ());
  };
  out.liftoff_normal = unit_normal(n_w_liftoff);
  out.touchdown_normal = unit_normal(n_w_touchdown);
  const double r = std::isfinite(foot_radius) ? std::max(foot_radius, 0.0) : 0.0;
  out.liftoff = p_w_liftoff + r * out.liftoff_normal;
  out.touchdown = p_w_touchdown + r * out.touchdown_normal;
  const double h = std::max(params_.normal_offset, params_.clearance);
  double apex = std::max(params_.apex_height, h);
  buildSegments(out, apex);
  out.min_clearance = kNaN;
  out.clearance_met = true;
  if (elevation == nullptr) return;

  // The transfer's height is linear in the apex height: z(t) = z(t; apex) + (a - apex) phi(t)
  // with phi the response to a unit change (the apex knot is the only one that moves). So one
  // pass over the samples gives the apex that clears every sampled chord.
  const double t_from = out.transferStart(), t_to = out.transferEnd();
  const Vector3 from = out.position(t_from), to = out.position(t_to);
  const double spacing = 0.25 * elevation->geometry().resolution;
  const int samples =
      std::clamp(static_cast<int>(std::ceil((to - from).head<2>().norm() / spacing)) + 2, 16,
                 params_.max_samples);
  SwingTrajectory raised = out;
  buildSegments(raised, apex + 1.0);

  auto sample_time = [&](int j) { return t_from + (t_to - t_from) * j / (samples - 1); };
  double needed = apex;
  bool fixable = true;
  Vector3 p_prev = out.position(t_from);
  double phi_prev = raised.position(t_from).z() - p_prev.z();
  for (int j = 1; j < samples; ++j) {
    const double t = sample_time(j);
    const Vector3 p = out.position(t);
    const double phi = raised.position(t).z() - p.z();
    const double terrain = highestCellAlong(*elevation, p_prev.head<2>(), p.head<2>());
    // Conservative per chord: the lower end against the highest cell under it.
    const double deficit = terrain + params_.clearance + r - std::min(p_prev.z(), p.z());
    if (deficit > kClearanceTolerance) {
      const double response = std::min(phi_prev, phi);
      if (response > kMinApexResponse) {
        needed = std::max(needed, apex + deficit / response);
      } else {
        fixable = false;
      }
    }
    p_prev = p;
    phi_prev = phi;
  }
  if (needed > apex) {
    apex = std::min(needed, std::max(params_.max_apex_height, apex));
    buildSegments(out, apex);
  }

  // What the final trajectory achieves, with the same conservative chord test.
  double least = std::numeric_limits<double>::infinity();
  p_prev = out.position(t_from);
  for (int j = 1; j < samples; ++j) {
    const Vector3 p = out.position(sample_time(j));
    const double terrain = highestCellAlong(*elevation, p_prev.head<2>(), p.head<2>());
    if (std::isfinite(terrain)) {
      least = std::min(least, std::min(p_prev.z(), p.z()) - r - terrain);
    }
    p_prev = p;
  }
  out.min_clearance = std::isfinite(least) ? least : kNaN;
  out.clearance_met = fixable && !(least < params_.clearance - kClearanceTolerance);
}

}  // namespace stride::foothold
