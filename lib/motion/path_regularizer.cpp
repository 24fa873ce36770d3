#include "stride/motion/path_regularizer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace stride::motion {

namespace {

struct LegAt {
  Vector3 p_stance;     // lift-off (or current stance) position
  Vector3 p_touchdown;  // target foothold (= p_stance when none)
  double alpha = 0.0;
  Vector3 r_b_com_hip = Vector3::Zero();
};

int legCount(const MotionInput& input) {
  int n = static_cast<int>(input.legs.size());
  for (const SupportPhase& phase : input.phases) {
    for (const StanceFoot& f : phase.stance) n = std::max(n, f.leg + 1);
  }
  return n;
}

const StanceFoot* footInPhase(const SupportPhase& phase, int leg) {
  for (const StanceFoot& f : phase.stance) {
    if (f.leg == leg) return &f;
  }
  return nullptr;
}

// Phase index that covers relative time t (the last one at or beyond the end).
int phaseAt(const MotionInput& input, double t) {
  double start = 0.0;
  const int n = static_cast<int>(input.phases.size());
  for (int p = 0; p < n; ++p) {
    const double end = start + input.phases[p].duration;
    if (t < end - 1e-9) return p;
    start = end;
  }
  return n - 1;
}

double phaseStart(const MotionInput& input, int phase) {
  double t = 0.0;
  for (int p = 0; p < phase; ++p) t += input.phases[p].duration;
  return t;
}

// What torso control knows about one leg at time t.
std::optional<LegAt> legAt(const MotionInput& input, int leg, double t) {
  const int n = static_cast<int>(input.phases.size());
  if (n == 0) return std::nullopt;
  const int p = phaseAt(input, t);
  Vector3 r_hip = Vector3::Zero();
  bool hip_known = false;
  for (const SupportPhase& phase : input.phases) {
    if (const StanceFoot* f = footInPhase(phase, leg)) {
      r_hip = f->r_b_com_hip;
      hip_known = true;
      break;
    }
  }
  if (!hip_known) return std::nullopt;
  LegAt out;
  out.r_b_com_hip = r_hip;
  if (const StanceFoot* f = footInPhase(input.phases[p], leg)) {
    out.p_stance = out.p_touchdown = f->p_w_foot;
    return out;
  }
  // In swing: lift-off before, touchdown after.
  std::optional<Vector3> lift, touchdown;
  double t_lift = 0.0, t_touchdown = 0.0;
  for (int q = p - 1; q >= 0 && !lift; --q) {
    if (const StanceFoot* f = footInPhase(input.phases[q], leg)) {
      lift = f->p_w_foot;
      t_lift = phaseStart(input, q + 1);
    }
  }
  for (int q = p + 1; q < n && !touchdown; ++q) {
    if (const StanceFoot* f = footInPhase(input.phases[q], leg)) {
      touchdown = f->p_w_foot;
      t_touchdown = phaseStart(input, q);
    }
  }
  double alpha = 0.0;
  if (!lift) {
    const bool status = leg < static_cast<int>(input.legs.size()) && input.legs[leg].known;
    if (status) {
      lift = input.legs[leg].p_w_last_stance;
      const double a0 = std::clamp(input.legs[leg].swing_phase, 0.0, 1.0);
      alpha = touchdown && t_touchdown > 0.0 ? a0 + (1.0 - a0) * t / t_touchdown : a0;
    } else if (touchdown) {
      lift = touchdown;  // nothing known before: stand where it will land
    } else {
      return std::nullopt;
    }
  } else if (touchdown && t_touchdown > t_lift) {
    alpha = (t - t_lift) / (t_touchdown - t_lift);
  }
  out.p_stance = *lift;
  out.p_touchdown = touchdown ? *touchdown : *lift;
  out.alpha = touchdown ? std::clamp(alpha, 0.0, 1.0) : 0.0;
  return out;
}

Matrix3 yawRotation(double yaw) {
  return Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
}

}  // namespace

TerrainPlane stancePlaneAtStart(const MotionInput& input) {
  const int n = legCount(input);
  if (n > kMaxPlanePoints) {
    std::vector<Vector3> points;
    for (int leg = 0; leg < n; ++leg) {
      if (auto l = legAt(input, leg, 0.0)) points.push_back(l->p_stance);
    }
    return fitPlane(points);
  }
  std::array<Vector3, kMaxPlanePoints> points;  // per tick: no heap
  int count = 0;
  for (int leg = 0; leg < n; ++leg) {
    if (auto l = legAt(input, leg, 0.0)) points[count++] = l->p_stance;
  }
  return fitPlane(points.data(), count);
}

TerrainPlane adaptedPlaneAt(const MotionInput& input, double t) {
  const int n = legCount(input);
  if (n > kMaxPlanePoints) {
    std::vector<AdaptedPlaneLeg> legs;
    for (int leg = 0; leg < n; ++leg) {
      if (auto l = legAt(input, leg, t)) {
        legs.push_back({l->p_stance, l->p_touchdown.z(), l->alpha});
      }
    }
    return adaptedPlane(legs);
  }
  std::array<AdaptedPlaneLeg, kMaxPlanePoints> legs;  // per tick: no heap
  int count = 0;
  for (int leg = 0; leg < n; ++leg) {
    if (auto l = legAt(input, leg, t)) legs[count++] = {l->p_stance, l->p_touchdown.z(), l->alpha};
  }
  return adaptedPlane(legs.data(), count);
}

PathRegularizer buildPathRegularizer(const MotionInput& input, const std::vector<Segment>& segments,
                                     const TorsoControl& torso, const Vector6& zeta_0) {
  PathRegularizer out;
  buildPathRegularizer(input, segments, torso, zeta_0, out);
  return out;
}

void buildPathRegularizer(const MotionInput& input, const std::vector<Segment>& segments,
                          const TorsoControl& torso, const Vector6& zeta_0, PathRegularizer& out) {
  const int n = static_cast<int>(segments.size());
  out.path.segments().clear();
  out.knot_planes.clear();
  out.zeta_final.setZero();
  out.zeta_dot_final.setZero();
  if (n == 0) return;
  std::vector<double>& knots = out.knot_times;
  knots.resize(n + 1);
  for (int k = 0; k < n; ++k) knots[k] = segments[k].start;
  knots[n] = segments[n - 1].start + segments[n - 1].duration;

  const double psi_0 = zeta_0(kYaw);
  const double omega = input.yaw_rate_ref;
  const Vector3 v_heading(input.v_ref.x(), input.v_ref.y(), 0.0);
  const int legs = legCount(input);

  // Knot positions of the six coordinates.
  std::vector<Vector6>& pos = out.knot_position;
  pos.resize(n + 1);
  out.knot_planes.resize(n + 1);
  TerrainPlane plane = torso.initialized() ? torso.plane() : adaptedPlaneAt(input, 0.0);
  for (int i = 0; i <= n; ++i) {
    const double t = knots[i];
    if (i > 0) plane = torso.propagate(plane, adaptedPlaneAt(input, t), t - knots[i - 1]);
    out.knot_planes[i] = plane;
    const double psi = psi_0 + omega * t;
    // x, y from the footholds.
    Vector2 xy = Vector2::Zero();
    int count = 0;
    const Matrix3 Rz = yawRotation(psi);
    const Vector3 ypr = torso.orientation(plane, psi);
    double drop = 0.0;
    for (int leg = 0; leg < legs; ++leg) {
      if (auto l = legAt(input, leg, t)) {
        const Vector3 p = (1.0 - l->alpha) * l->p_stance + l->alpha * l->p_touchdown;
        xy += (p - Rz * l->r_b_com_hip).head<2>();
        ++count;
        if (torso.config().limit_leg_extension)
          drop = std::max(drop, extensionExcess(plane, ypr(0), ypr(1), l->r_b_com_hip));
      }
    }
    if (count >= 3) {
      xy /= count;
    } else {
      // Unicycle at the reference velocity.
      Vector3 d;
      if (std::abs(omega) > 1e-9) {
        Matrix3 J = Matrix3::Zero();
        J(0, 1) = 1.0;  // -J of the planar rotation generator
        J(1, 0) = -1.0;
        d = (yawRotation(psi) - yawRotation(psi_0)) * J * v_heading / omega;
      } else {
        d = t * (yawRotation(psi_0) * v_heading);
      }
      xy = zeta_0.head<2>() + d.head<2>();
    }
    pos[i] << xy, torso.height(plane, xy.x(), xy.y()) - drop, ypr;
  }

  // Central differences for the velocities.
  std::vector<Vector6>& vel = out.knot_velocity;
  vel.resize(n + 1);
  for (int i = 0; i <= n; ++i) {
    const int a = std::max(0, i - 1), b = std::min(n, i + 1);
    vel[i] = (pos[b] - pos[a]) / (knots[b] - knots[a]);
    vel[i](kYaw) = omega;
    vel[i](kRoll) = 0.0;
  }

  auto& segs = out.path.segments();
  segs.resize(n);
  for (int k = 0; k < n; ++k) {
    const auto H = hermiteMatrix(segments[k].duration);
    segs[k].start = input.time + segments[k].start;
    segs[k].duration = segments[k].duration;
    for (int d = 0; d < kMotionDofs; ++d) {
      Eigen::Matrix<double, 6, 1> s;
      s << pos[k](d), vel[k](d), 0.0, pos[k + 1](d), vel[k + 1](d), 0.0;
      segs[k].coefficients.row(d) = (H * s).transpose();
    }
  }

  // Eq. 4.12: p_f = p_init + R_z(tau omega) (tau v), v in the heading frame at the start.
  const double tau = knots[n];
  const Vector3 p_f = yawRotation(psi_0) * yawRotation(tau * omega) * (tau * v_heading);
  out.zeta_final = pos[n];
  out.zeta_final.head<2>() = zeta_0.head<2>() + p_f.head<2>();
  out.zeta_dot_final = vel[n];
  out.zeta_dot_final.head<2>() = (yawRotation(psi_0 + tau * omega) * v_heading).head<2>();
}

}  // namespace stride::motion
