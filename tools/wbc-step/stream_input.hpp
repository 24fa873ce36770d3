#pragma once
// wbc-step's conversion from the stream to lib/wbc: checks the frames it consumes against the
// robot model (a size that disagrees is malformed input, exit 65) and fills a wbc::WbcInput per
// tick from the RobotState (q, u, and through lib/robot M, h, Jacobians), the MotionPlan and
// SwingTrajectories sampled at the state's stamp, the ContactSchedule and the ElevationMap's
// normal layers; and turns the controller's output into a JointCommand payload.
//
// Without a MotionPlan the torso reference is the base pose of the first tick, held with zero
// velocity and acceleration (a constant standing plan); without a ContactSchedule every leg is
// planned in stance; a swinging leg without a SwingTrajectory is held where it is (zero
// velocity reference).
#include <vector>

#include "common/tool.hpp"
#include "stride/robot/dynamics_workspace.hpp"
#include "stride/robot/kinematics.hpp"
#include "stride/robot/robot_model.hpp"
#include "stride/wbc/whole_body_controller.hpp"

namespace stride::wbcstep {

// What the last build() used, for --stats and the tool's events.
struct InputSources {
  bool plan = false;           // a MotionPlan gave the torso reference (else the held first pose)
  bool schedule = false;       // a ContactSchedule gave the planned contacts (else all stance)
  int swing_trajectories = 0;  // swinging legs with a sampled SwingTrajectory
  bool map_normals = false;    // an ElevationMap with normal_x/y/z layers was looked up
};

class StreamInput {
 public:
  explicit StreamInput(const robot::RobotModel& model);

  // Semantic checks of a consumed frame (framing and finiteness are the reader's): sizes that
  // disagree with the robot model, a non-unit quaternion, a polynomial whose coefficient count
  // is not dimensions * (degree + 1). Throw ToolError(65) naming the frame.
  void checkState(const io::Frame& f) const;
  void checkPlan(const io::Frame& f) const;
  void checkSwings(const io::Frame& f) const;
  void checkSchedule(const io::Frame& f) const;
  void checkMap(const io::Frame& f) const;

  // Fills `in` for the tick: the state from tick.state(), the other inputs from the latest
  // frames (any may be nullptr).
  void build(const tool::Tick& tick, wbc::WbcInput& in);
  const InputSources& sources() const { return sources_; }

 private:
  const robot::RobotModel& model_;
  robot::KinematicsWorkspace kin_;
  robot::DynamicsWorkspace dyn_;
  VectorX q_, u_;
  bool have_hold_ = false;
  Position3 p_hold_ = Position3::Zero();
  Matrix3 R_hold_ = Matrix3::Identity();
  double last_stamp_ = 0.0;
  bool have_stamp_ = false;
  InputSources sources_;
};

// Samples a PiecewisePolynomial (formats/frame.fbs) of `dims` coordinates at time t: value,
// first and second derivative. Before the first segment it holds the first value, after the
// last one the last value, both with zero derivatives. False when it has no segments.
bool samplePolynomial(const fb::PiecewisePolynomial& p, double t, int dims, double* value,
                      double* first, double* second);

// The JointCommand payload of a controller output.
flatbuffers::Offset<fb::JointCommand> buildJointCommand(flatbuffers::FlatBufferBuilder& fbb,
                                                        const wbc::WbcOutput& out);

}  // namespace stride::wbcstep
