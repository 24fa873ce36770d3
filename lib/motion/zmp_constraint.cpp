#include "stride/motion/zmp_constraint.hpp"

#include <cmath>

namespace stride::motion {

namespace {

const Vector3 kGravityW(0.0, 0.0, -kGravity);

ZmpHalfPlane makeHalfPlane(const Vector3& d, const Vector3& v, const SupportPlane& plane,
                           double margin) {
  ZmpHalfPlane h;
  h.d = d;
  h.w = d.cross(plane.normal);
  h.c = d.dot(plane.origin - v) - margin;
  return h;
}

}  // namespace

std::vector<ZmpHalfPlane> supportHalfPlanes(const std::vector<Vector3>& polygon,
                                            const SupportPlane& plane, double margin) {
  std::vector<ZmpHalfPlane> out;
  std::vector<Vector3> scratch;
  supportHalfPlanes(polygon, plane, margin, out, scratch);
  return out;
}

void supportHalfPlanes(const std::vector<Vector3>& polygon, const SupportPlane& plane,
                       double margin, std::vector<ZmpHalfPlane>& out, std::vector<Vector3>& v) {
  out.clear();
  v.clear();
  const Vector3& n = plane.normal;
  for (const Vector3& p : polygon) v.push_back(p - n * n.dot(p - plane.origin));
  const int m = static_cast<int>(v.size());
  if (m >= 3) {
    for (int i = 0; i < m; ++i) {
      const Vector3 e = v[(i + 1) % m] - v[i];
      const Vector3 inward = n.cross(e);   // left of a CCW edge
      if (inward.norm() < 1e-9) continue;  // repeated vertex
      out.push_back(makeHalfPlane(inward.normalized(), v[i], plane, margin));
    }
  } else if (m == 2) {
    const Vector3 e = v[1] - v[0];
    const Vector3 side = n.cross(e);
    if (side.norm() > 1e-9) {
      const Vector3 s = side.normalized(), t = e.normalized();
      out.push_back(makeHalfPlane(s, v[0], plane, 0.0));
      out.push_back(makeHalfPlane(-s, v[0], plane, 0.0));
      out.push_back(makeHalfPlane(t, v[0], plane, 0.0));
      out.push_back(makeHalfPlane(-t, v[1], plane, 0.0));
    } else {
      v.resize(1);
    }
  }
  if (v.size() == 1) {
    // Two tangent directions of the plane.
    Vector3 t1 = n.cross(Vector3::UnitY());
    if (t1.norm() < 1e-6) t1 = n.cross(Vector3::UnitX());
    t1.normalize();
    const Vector3 t2 = n.cross(t1);
    for (const Vector3& d : {t1, Vector3(-t1), t2, Vector3(-t2)}) {
      out.push_back(makeHalfPlane(d, v[0], plane, 0.0));
    }
  }
}

Vector3 zmpPosition(const SupportPlane& plane, const MotionState& state, const Vector3& L_dot,
                    double mass) {
  // Eq. 4.19-4.20 with moments about the plane origin O.
  const Vector3 r = state.position.head<3>() - plane.origin;
  const Vector3 a = kGravityW - state.acceleration.head<3>();
  const Vector3 M = mass * r.cross(a) - L_dot;
  const Vector3 F = mass * a;
  return plane.origin + plane.normal.cross(M) / plane.normal.dot(F);
}

double zmpConstraint(const ZmpHalfPlane& hp, const SupportPlane& plane, const MotionState& state,
                     const AngularMomentumRate& L_dot, double mass, SampleGradient* gradient) {
  // (d^T u + c) n^T F_c / (m g) with u = n x M_gi / (n^T F_gi), F_c = -F_gi:
  // h = [-w^T (r x a) - c n^T a + w^T L_dot / m] / g, r = p - O, a = g - p_ddot.
  const Vector3& n = plane.normal;
  const Vector3 r = state.position.head<3>() - plane.origin;
  const Vector3 a = kGravityW - state.acceleration.head<3>();
  const double h =
      (-hp.w.dot(r.cross(a)) - hp.c * n.dot(a) + hp.w.dot(L_dot.value) / mass) / kGravity;
  if (gradient != nullptr) {
    // -w^T (r x a) = -r^T (a x w) = -a^T (w x r).
    gradient->d_position.head<3>() = -a.cross(hp.w) / kGravity;
    gradient->d_acceleration.head<3>() = (hp.w.cross(r) + hp.c * n) / kGravity;
    const double s = 1.0 / (mass * kGravity);
    gradient->d_position.tail<3>() = s * L_dot.d_euler.transpose() * hp.w;
    gradient->d_velocity.head<3>().setZero();
    gradient->d_velocity.tail<3>() = s * L_dot.d_rate.transpose() * hp.w;
    gradient->d_acceleration.tail<3>() = s * L_dot.d_accel.transpose() * hp.w;
  }
  return h;
}

}  // namespace stride::motion
