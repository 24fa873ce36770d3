#pragma once
// The dynamic stability constraint of thesis 4.2.5: the zero-moment point (Eq. 4.19-4.20) on the
// support plane inside each edge of the support polygon (Eq. 4.21).
//
// Choice: the constraint is multiplied by the (positive) normal contact force n^T F_c and divided
// by m g, h = (d^T p_ZMP + r)(n^T F_c)/(m g), so it is a smooth polynomial in the spline
// coefficients (no division by a force that vanishes at lift-off) and reads in metres: for a
// robot at rest on flat ground h is the distance of the CoM's ground projection to the edge
// minus the margin.
#include <vector>

#include "stride/common/types.hpp"
#include "stride/motion/euler_zyx.hpp"
#include "stride/motion/quintic_spline.hpp"

namespace stride::motion {

// Gradient of a sample constraint with respect to the sample's state (position, velocity and
// acceleration of the 6 coordinates); the chain rule to spline coefficients happens later.
struct SampleGradient {
  Vector6 d_position = Vector6::Zero();
  Vector6 d_velocity = Vector6::Zero();
  Vector6 d_acceleration = Vector6::Zero();
};

// The plane the ZMP lives on: unit normal n (n_z > 0) through point origin (O of Eq. 4.19).
struct SupportPlane {
  Vector3 normal = Vector3::UnitZ();
  Vector3 origin = Vector3::Zero();
};

// One half plane d^T (p - v) >= margin of the support polygon, d the inward unit edge normal in
// the support plane (Eq. 4.21: d = [p q 0] and r on flat ground).
struct ZmpHalfPlane {
  Vector3 d = Vector3::UnitX();
  Vector3 w = Vector3::Zero();  // d x n, so that d^T (n x M) = w^T M
  double c = 0.0;               // d^T (O - v) - margin
};

// The half planes of a support polygon (vertices CCW seen from above, in W). Vertices are
// projected onto the plane along its normal. 3 or more vertices: one half plane per edge with
// the margin. 2 (line): the two sides of the line and its two end caps, margin 0. 1 (point):
// four half planes through the point, margin 0. 0 (flight): none. Line and point supports are
// meant to be softened by the caller (thesis 4.2.5, "softened zmp inequality constraints"); the
// motion problem softens the sides of a line and all four rows of a point, not a line's caps.
std::vector<ZmpHalfPlane> supportHalfPlanes(const std::vector<Vector3>& polygon,
                                            const SupportPlane& plane, double margin);
// The same into out; `scratch` holds the projected vertices (both reuse their storage).
void supportHalfPlanes(const std::vector<Vector3>& polygon, const SupportPlane& plane,
                       double margin, std::vector<ZmpHalfPlane>& out,
                       std::vector<Vector3>& scratch);

// The ZMP (Eq. 4.19) as a point in W on the support plane. L_dot from angularMomentumRate.
Vector3 zmpPosition(const SupportPlane& plane, const MotionState& state, const Vector3& L_dot,
                    double mass);

// h of one half plane at one sample (see above); gradient optional.
double zmpConstraint(const ZmpHalfPlane& half_plane, const SupportPlane& plane,
                     const MotionState& state, const AngularMomentumRate& L_dot, double mass,
                     SampleGradient* gradient);

}  // namespace stride::motion
