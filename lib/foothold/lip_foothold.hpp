#pragma once
// Perception-less footholds from the linear inverted pendulum (thesis 3.2), in the virtual plane
// frame P: a feed-forward term from the desired base velocity (Eq. 3.1) plus a capture-point
// feedback term on the velocity error (Eq. 3.2), summed (Eq. 3.3).
#include <algorithm>
#include <cmath>

#include "stride/common/types.hpp"

namespace stride::foothold {

// Eq. 3.1: r_FF = r_Def + w_FF ([v_x, v_y] + [0, 0, omega_z] x r_BEE), all (x, y) in P.
// r_def: default foothold, r_bee: base-to-foot vector, v_desired: desired base velocity (m/s),
// omega_desired: desired yaw rate (rad/s), w_ff: scale (s).
inline Position feedForwardFoothold(const Position& r_def, const Position& r_bee,
                                    const Eigen::Vector2d& v_desired, double omega_desired,
                                    double w_ff) {
  // [0, 0, w] x [x, y, 0] = [-w y, w x, 0]
  const Eigen::Vector2d rotation(-omega_desired * r_bee.y(), omega_desired * r_bee.x());
  return r_def + w_ff * (v_desired + rotation);
}

// Eq. 3.2: r_FB = w_FB sqrt(h / g) (v - v_desired): measured minus desired (stride's
// choice where the thesis' text lost which velocity carries the bar; the capture-point sign: a
// robot faster than commanded steps further ahead). h: hip height above the terrain along gravity
// (m), clamped at 0.
inline Eigen::Vector2d feedbackOffset(const Eigen::Vector2d& v_measured,
                                      const Eigen::Vector2d& v_desired, double hip_height,
                                      double w_fb, double gravity = kGravity) {
  return w_fb * std::sqrt(std::max(hip_height, 0.0) / gravity) * (v_measured - v_desired);
}

}  // namespace stride::foothold
