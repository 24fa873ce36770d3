#pragma once
// The path regularizer pi(t) (thesis 4.2.3, "Tracking reference trajectory"): a coarse motion the
// optimization tracks (Eq. 4.14) and bounds the deviation from (Eq. 4.17). x, y follow the
// footholds (the mean of the feet, each blended from lift-off to touchdown by its swing phase,
// minus its rotated hip offset), falling back to the reference velocity when fewer than three
// legs are known; z and the orientation come from torso control (4.1): nominal height above and
// pitch along the adapted, low-pass filtered plane, yaw from the heading and the yaw rate, roll
// zero. Knot velocities are central differences, knot accelerations zero, segments quintic
// Hermite. The same path, alone, is the `--mode torso` plan.
#include <vector>

#include "stride/motion/horizon.hpp"
#include "stride/motion/motion_types.hpp"
#include "stride/motion/torso_control.hpp"

namespace stride::motion {

struct PathRegularizer {
  PiecewiseQuintic path;                 // absolute times, the segments of the plan
  Vector6 zeta_final = Vector6::Zero();  // Eq. 4.12 and the final orientation
  Vector6 zeta_dot_final = Vector6::Zero();
  std::vector<TerrainPlane> knot_planes;  // filtered torso planes at the knots
  // The knots (relative times) and the path's position and velocity there.
  std::vector<double> knot_times;
  std::vector<Vector6> knot_position, knot_velocity;
};

// The raw plane through the most recent stance position of every known leg at the plan start
// (Eq. 4.1-4.2); what the torso filter is updated with.
TerrainPlane stancePlaneAtStart(const MotionInput& input);

// The adapted plane (4.1.1) at time t (relative to the plan start).
TerrainPlane adaptedPlaneAt(const MotionInput& input, double t);

// zeta_0 is the initial state (Eq. 4.11's blend), torso holds the filtered plane at the start.
PathRegularizer buildPathRegularizer(const MotionInput& input, const std::vector<Segment>& segments,
                                     const TorsoControl& torso, const Vector6& zeta_0);
// The same into out, reusing its storage (per tick: no heap once it has grown).
void buildPathRegularizer(const MotionInput& input, const std::vector<Segment>& segments,
                          const TorsoControl& torso, const Vector6& zeta_0, PathRegularizer& out);

}  // namespace stride::motion
