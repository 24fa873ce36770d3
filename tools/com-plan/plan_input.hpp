#pragma once
// com-plan's frame <-> lib/motion conversion: the robot model as the motion optimization sees
// it, MotionInput from the tick's RobotState, ContactSchedule, Footholds and VelocityCommand, and
// MotionResult as a MotionPlan payload. Semantic checks of the consumed frames against the robot
// (sizes, leg indices, intervals) throw ToolError(65) naming the frame.
#include <vector>

#include <flatbuffers/flatbuffers.h>

#include "common/tool.hpp"
#include "stride/common/euler_zyx.hpp"
#include "stride/motion/motion_types.hpp"
#include "stride/robot/kinematics.hpp"
#include "stride/robot/robot_model.hpp"

namespace stride::complan {

// The robot's constants for the plan, at its nominal stance (robot config) with a level base.
struct RobotGeometry {
  motion::MotionModel model;     // total mass, composite inertia about the CoM in B, d_min, d_max
  std::vector<Vector3> b_p_hip;  // per leg, hip in B (m)
  double nominal_height = 0.0;   // CoM height above the mean foot point at the nominal stance
};
RobotGeometry robotGeometry(const robot::RobotModel& model);

// ZYX Euler angles (psi, theta, phi) of R = Rz(psi) Ry(theta) Rx(phi) (Eq. 4.24).
using stride::eulerZyx;

class PlanInputBuilder {
 public:
  explicit PlanInputBuilder(const robot::RobotModel& model);

  const RobotGeometry& geometry() const { return geometry_; }

  // Frames that disagree with the robot (or with themselves) exit 65; call on arrival.
  void checkState(const io::Frame& f) const;
  void checkSchedule(const io::Frame& f) const;
  void checkFootholds(const io::Frame& f) const;

  // The plan input at the tick of `state` (reusing input's storage). footholds and command
  // may be null. Feet that touch down within the horizon stand on their optimized foothold
  // (the m-th touch-down repeats the step, as lib/gait's SupportPolygons places it); without
  // Footholds, where they stand now.
  void build(const io::Frame& state, const io::Frame& schedule, const io::Frame* footholds,
             const fb::VelocityCommand* command, motion::MotionInput& input);

  // The measured CoM (zeta, zeta-dot) of the last build() (for tests and --stats).
  const Vector6& zeta() const { return zeta_; }

 private:
  void measure(const fb::RobotState& state);

  const robot::RobotModel& model_;
  RobotGeometry geometry_;
  robot::KinematicsWorkspace kin_;
  VectorX q_;
  VectorX u_;                          // measured generalized velocity (lib/robot convention)
  Vector3 b_p_com_ = Vector3::Zero();  // CoM in B at the measured joint positions
  std::vector<Vector3> p_w_foot_;      // measured foot positions, W
  std::vector<Vector3> p_w_last_stance_;
  bool have_last_stance_ = false;
  Vector6 zeta_ = Vector6::Zero();
  Vector6 zeta_dot_ = Vector6::Zero();
  std::vector<motion::SupportPhase> spare_phases_;  // phases' storage kept between ticks
};

// The MotionPlan payload of a result: mode "optimization" or "torso", the 6-D quintic
// trajectory, the support polygons it was constrained by, and the solve.
flatbuffers::Offset<fb::MotionPlan> buildMotionPlan(flatbuffers::FlatBufferBuilder& fbb,
                                                    const motion::MotionResult& result, bool torso);

// True when every coefficient of the trajectory is finite.
bool isFinite(const motion::PiecewiseQuintic& p);

}  // namespace stride::complan
