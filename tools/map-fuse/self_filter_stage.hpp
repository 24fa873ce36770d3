#pragma once
// map-fuse's robot self-filter: the robot model and its latest states from the stream, turned
// into the bodies' world poses (lib/robot forward kinematics) for lib/map's RobotSelfFilter.
//
// Which state a cloud is filtered with: the latest RobotState whose stamp is at or before the
// cloud's (simulate writes a tick's cloud just before the tick's RobotState, with the same
// stamp, so that is the state the cloud was taken in); when the two states kept are both later
// than the cloud (a cloud written before any state), the earlier of them. A state without a
// base pose filters nothing: where the robot is in W is unknown.
#include <memory>
#include <vector>

#include "stride/common/types.hpp"
#include "stride/io/eigen_view.hpp"
#include "stride/io/frame.hpp"
#include "stride/map/robot_self_filter.hpp"
#include "stride/robot/kinematics.hpp"
#include "stride/robot/robot_model.hpp"

namespace stride::mapfuse {

class SelfFilterStage {
 public:
  explicit SelfFilterStage(const map::SelfFilterConfig& config) : config_(config) {}

  // A (new) robot model; it must outlive the stage or be replaced by the next setModel.
  void setModel(const robot::RobotModel& model);
  bool hasModel() const { return model_ != nullptr; }
  // A RobotState as it ends a tick. Joint positions that disagree with the model are malformed
  // input (ToolError 65 naming the frame).
  void addState(const io::Frame& state);

  // The points of p_s (sensor frame, the sensor at w_T_s) off the robot as it was at `stamp`;
  // p_s itself when there is no model or no usable state. Valid until the next call.
  Eigen::Map<const Eigen::Matrix3Xf> filter(const io::PointsView& p_s, const Isometry3& w_T_s,
                                            double stamp);
  Eigen::Index lastRemoved() const { return last_removed_; }

 private:
  struct State {
    VectorX q;  // configuration, robot::configuration.hpp's layout
    double stamp = 0.0;
    bool seen = false;   // a RobotState arrived
    bool valid = false;  // and it has a base pose
  };

  map::SelfFilterConfig config_;
  const robot::RobotModel* model_ = nullptr;
  std::unique_ptr<map::RobotSelfFilter> filter_;
  std::unique_ptr<robot::KinematicsWorkspace> kin_;
  std::vector<Isometry3> w_T_body_;
  State current_, previous_;
  Eigen::Index last_removed_ = 0;
};

}  // namespace stride::mapfuse
