#include "map-fuse/self_filter_stage.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "common/robot_state_check.hpp"
#include "common/tool.hpp"
#include "stride/robot/configuration.hpp"

namespace stride::mapfuse {

void SelfFilterStage::setModel(const robot::RobotModel& model) {
  model_ = &model;
  filter_ = std::make_unique<map::RobotSelfFilter>(model.collisionShapes(), config_);
  kin_ = std::make_unique<robot::KinematicsWorkspace>(model);
  w_T_body_.assign(static_cast<std::size_t>(model.numBodies()), Isometry3::Identity());
  current_ = State{VectorX::Zero(model.nq()), 0.0, false, false};
  previous_ = current_;
}

void SelfFilterStage::addState(const io::Frame& frame) {
  if (model_ == nullptr) return;
  tool::checkRobotState(frame, *model_,
                        {.base_pose = false, .joint_positions = true, .feet = false},
                        " (the self-filter needs them; --no-self-filter maps without it)");
  const fb::RobotState& s = *frame.payload<fb::RobotState>();
  const unsigned joints = static_cast<unsigned>(model_->numJoints());
  std::swap(previous_, current_);
  current_.stamp = frame.stamp();
  current_.seen = true;
  current_.valid = s.base_pose() != nullptr;
  if (!current_.valid) return;
  const fb::Pose& pose = *s.base_pose();
  robot::setBasePose(io::toEigen(pose.position()), io::toEigen(pose.orientation()).normalized(),
                     current_.q);
  for (unsigned j = 0; j < joints; ++j) {
    current_.q(robot::kNqBase + j) = s.joint_position()->Get(j);
  }
}

Eigen::Map<const Eigen::Matrix3Xf> SelfFilterStage::filter(const io::PointsView& p_s,
                                                           const Isometry3& w_T_s, double stamp) {
  last_removed_ = 0;
  if (model_ == nullptr) return p_s;
  // The latest state at or before the cloud; if both are later, the earlier one.
  const State* state = &current_;
  if (current_.stamp > stamp && previous_.seen &&
      (previous_.stamp <= stamp || previous_.stamp < current_.stamp)) {
    state = &previous_;
  }
  if (!state->seen || !state->valid) return p_s;
  robot::computeForwardKinematics(*model_, *kin_, state->q);
  for (int b = 0; b < model_->numBodies(); ++b) w_T_body_[b] = robot::getBodyPose(*kin_, b);
  const auto kept = filter_->filter(p_s, w_T_s, w_T_body_);
  last_removed_ = filter_->lastRemoved();
  return kept;
}

}  // namespace stride::mapfuse
