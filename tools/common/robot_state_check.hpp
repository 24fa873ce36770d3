#pragma once
// One check of a RobotState against the robot model for every stage that consumes it
// (footholds, com-plan, wbc-step, map-fuse's self-filter): what a stage needs must be there, and
// what is there must fit the model. Malformed input throws ToolError(65) naming the frame.
#include <string_view>

#include "stride/io/frame.hpp"
#include "stride/robot/robot_model.hpp"

namespace stride::tool {

// What the consuming stage cannot do without. Everything given is checked either way.
struct RobotStateNeeds {
  bool base_pose = true;         // absent: "RobotState without base_pose"
  bool joint_positions = false;  // one per joint (else none or one per joint)
  bool feet = false;             // one per leg (else none or one per leg)
};

// The rules (the strictest of the four stages' former checks, each a property of a correct
// RobotState): a base pose with a unit quaternion (|norm - 1| <= 1e-3, NaN fails); joint
// positions and velocities none or one per joint; feet none or one per leg, each with a
// position; a finite pose and finite joint values. `joints_why` is appended to the message of
// missing joint positions (e.g. what the stage needs them for).
void checkRobotState(const io::Frame& frame, const robot::RobotModel& model,
                     const RobotStateNeeds& needs, std::string_view joints_why = {});

}  // namespace stride::tool
