#pragma once
// What the viewers (Foxglove's MCAP channels, frames view's page) draw, computed from a record's
// frames: the robot's link poses from a RobotState through the URDF's kinematics (lib/robot),
// piecewise polynomials sampled (swing paths, the CoM plan), the plan's ZMP and the support
// polygon active at a time.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "stride/common/types.hpp"
#include "stride/formats/frame_generated.h"
#include "stride/robot/kinematics.hpp"
#include "stride/robot/robot_model.hpp"

namespace stride::viz {

// The robot of a RobotModel frame and the world poses of its bodies at a RobotState.
class RobotPoses {
 public:
  // Throws robot::RobotModelError (a std::runtime_error) for a URDF lib/robot rejects.
  explicit RobotPoses(const fb::RobotModel& model);
  const robot::RobotModel& model() const { return *model_; }
  // Forward kinematics at the state's base pose and joint positions (joints matched by name
  // from the RobotModel frame's joint list, so any order on the wire works).
  void update(const fb::RobotState& state);
  // After update(): the world pose of body b, of URDF frame f, and of body b in its parent body.
  Isometry3 body(int b) const;
  Isometry3 frame(int f) const;
  Isometry3 bodyInParent(int b) const;

 private:
  std::unique_ptr<robot::RobotModel> model_;
  std::unique_ptr<robot::KinematicsWorkspace> kin_;
  std::vector<int> wire_to_model_;  // wire joint index -> model joint index (-1: unknown)
  VectorX q_;
};

// The value and the first two time derivatives of a PiecewisePolynomial at t (the segment
// covering t; clamped to the first or last segment outside them); false without segments.
bool evaluate(const fb::PiecewisePolynomial& p, double t, VectorX& value,
              VectorX* velocity = nullptr, VectorX* acceleration = nullptr);

// Points of the first three coordinates every dt over the polynomial's whole time span (the
// last point at its end).
std::vector<Vector3> samplePath(const fb::PiecewisePolynomial& p, double dt);

// The planned ZMP along a MotionPlan's CoM trajectory every dt: Eq. 4.19 with a point mass
// (L-dot neglected) on the horizontal plane at the height of the plan's support polygon active
// at each time, p_zmp = p_xy - (p_z - z_0) / (a_z + g) a_xy, as frames report evaluates it.
// Samples without a support polygon or with a_z + g <= 0 are left out.
std::vector<Vector3> zmpPath(const fb::MotionPlan& plan, double dt);

// Base64 (RFC 4648) of n bytes appended to out: how JSON carries binary arrays to Foxglove and
// to the page.
void appendBase64(std::string& out, const void* bytes, std::size_t n);

// The support polygon whose interval contains t, or nullptr.
const fb::SupportPolygon* supportAt(
    const flatbuffers::Vector<flatbuffers::Offset<fb::SupportPolygon>>* polygons, double t);

}  // namespace stride::viz
