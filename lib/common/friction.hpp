#pragma once
// The friction coefficient where no config gives one (a rubber foot on dry ground): one default
// for the robot model (lib/robot, a robot config's friction_coefficient) and the whole-body
// controller (lib/wbc, friction.mu), so the two cannot drift apart.

namespace stride {

inline constexpr double kDefaultFrictionCoefficient = 0.7;

}  // namespace stride
