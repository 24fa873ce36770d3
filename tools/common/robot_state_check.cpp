#include "common/robot_state_check.hpp"

#include <cmath>
#include <string>

#include "common/tool.hpp"

namespace stride::tool {
namespace {

template <class V>
unsigned sizeOf(const V* v) {
  return v == nullptr ? 0u : v->size();
}

}  // namespace

void checkRobotState(const io::Frame& f, const robot::RobotModel& model,
                     const RobotStateNeeds& needs, std::string_view joints_why) {
  const fb::RobotState* s = f.payload<fb::RobotState>();
  const unsigned joints = static_cast<unsigned>(model.numJoints());
  const unsigned legs = static_cast<unsigned>(model.numLegs());
  const fb::Pose* pose = s->base_pose();
  if (pose == nullptr && needs.base_pose) malformed(f, "RobotState without base_pose");
  double norm = 1.0;
  if (pose != nullptr) {
    const fb::Quat& o = pose->orientation();
    norm = std::sqrt(o.w() * o.w() + o.x() * o.x() + o.y() * o.y() + o.z() * o.z());
    if (!(std::abs(norm - 1.0) <= 1e-3)) {
      malformed(f, "RobotState base_pose orientation is not a unit quaternion (norm " +
                       std::to_string(norm) + ")");
    }
  }
  const unsigned positions = sizeOf(s->joint_position());
  if (positions != joints && (positions != 0 || needs.joint_positions)) {
    malformed(f, "RobotState has " + std::to_string(positions) + " joint positions, the robot " +
                     std::to_string(joints) + " joints" + std::string(joints_why));
  }
  const unsigned velocities = sizeOf(s->joint_velocity());
  if (velocities != 0 && velocities != joints) {
    malformed(f, "RobotState has " + std::to_string(velocities) + " joint velocities, the robot " +
                     std::to_string(joints) + " joints");
  }
  const unsigned feet = sizeOf(s->feet());
  if (feet != legs && (feet != 0 || needs.feet)) {
    malformed(f, "RobotState has " + std::to_string(feet) + " feet, the robot " +
                     std::to_string(legs) + " legs");
  }
  for (unsigned leg = 0; leg < feet; ++leg) {
    if (s->feet()->Get(leg)->position() == nullptr)
      malformed(f, "RobotState foot " + std::to_string(leg) + " without position");
  }
  // The reader rejects non-finite numbers already; this keeps a NaN from any other path out of
  // the stages too.
  bool finite = std::isfinite(norm);
  if (pose != nullptr) {
    finite = finite && std::isfinite(pose->position().x()) && std::isfinite(pose->position().y()) &&
             std::isfinite(pose->position().z());
  }
  if (s->joint_position() != nullptr)
    for (double v : *s->joint_position()) finite = finite && std::isfinite(v);
  if (s->joint_velocity() != nullptr)
    for (double v : *s->joint_velocity()) finite = finite && std::isfinite(v);
  if (!finite) malformed(f, "RobotState with a non-finite pose or joint value");
}

}  // namespace stride::tool
