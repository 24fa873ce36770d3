#pragma once
// Where the depth camera goes on a robot whose URDF has no camera link (no link named *optical*
// or *camera*) and whose scenario names none: a guessed mount, documented in simulate(1).
//
// The rule: on the base (the root link), at the centre of the front face of the bounding box of
// the base body's collision shapes (in the base frame, links fixed to the base included), the
// optical axis forward and kDefaultMountPitch below the horizontal, image x to the robot's right.
// A base without collision shapes uses the box of its hips (the legs' first joint origins)
// instead, at the base origin's height. The camera then sits on the base's own box, which the
// sensor's rays ignore (a camera does not see its housing).
#include <string>

#include "stride/common/types.hpp"

namespace stride::robot {
class RobotModel;
}

namespace stride::sim {

// Pitch of the guessed mount below the horizontal (rad): 30 degrees, as the example robots'
// cameras, so that a 87-degree camera sees from just above the horizon to the ground in front of
// the front feet.
inline constexpr double kDefaultMountPitch = 0.5235987755982988;

struct SensorMount {
  std::string link;                                 // the URDF link the sensor is fixed to
  Isometry3 link_T_sensor = Isometry3::Identity();  // optical frame S in that link's frame
};

// The guessed mount of the rule above.
SensorMount defaultSensorMount(const robot::RobotModel& model);

// The optical frame S (z along the optical axis, x right, y down) of a camera looking along the
// base's +x axis pitched `pitch` below it, in the base frame, at `position`.
Isometry3 forwardLookingOpticalFrame(const Vector3& position, double pitch);

}  // namespace stride::sim
