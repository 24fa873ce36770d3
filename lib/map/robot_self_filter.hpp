#pragma once
// The robot self-filter: a depth camera on the base sees the robot's own legs, and fusion (a
// higher point replaces a cell, a lower one is ignored) would keep a leg in the map as an
// obstacle after it moved away. Before fusion every point that lies inside one of the robot's
// collision shapes, each grown by a padding, is removed — as elevation_mapping's robot
// self-filter does.
//
// The shapes are lib/robot's CollisionShape (box, cylinder, sphere, each fixed to a body); only
// that struct is used (header only, no lib/robot code), so lib/map builds without lib/robot. The
// caller gives the bodies' world poses per cloud (lib/robot's forward kinematics at the
// RobotState's q: getBodyPose(kin, b)).
//
// Cost per cloud: one sphere test against the whole robot, then per shape a bounding-sphere
// test, then the exact test; no allocation once the buffer holds the largest cloud (reserve()).
#include <span>
#include <vector>

#include <Eigen/Core>

#include "stride/common/types.hpp"
#include "stride/robot/robot_model.hpp"

namespace stride::map {

struct SelfFilterConfig {
  // m: a point closer than this to a shape is removed too (joint encoder and calibration
  // errors, the sensor's noise on the leg's surface, and the parts of a real leg its primitives
  // miss).
  double padding = 0.03;
};

class RobotSelfFilter {
 public:
  // `shapes` as robot::RobotModel::collisionShapes(): each fixed to its `body` at `b_T_shape`.
  // Throws std::invalid_argument for a negative or non-finite padding.
  explicit RobotSelfFilter(std::span<const robot::CollisionShape> shapes,
                           const SelfFilterConfig& config = {});

  const SelfFilterConfig& config() const { return config_; }
  int numShapes() const { return static_cast<int>(shapes_.size()); }
  // The number of bodies filter() needs poses for (1 + the largest body index of a shape).
  int numBodies() const { return num_bodies_; }

  // Makes room for clouds of up to n points, so that filter() allocates nothing (start-up).
  void reserve(Eigen::Index n);

  // Removes the points p_s (3 × N, sensor frame S, m; the sensor at w_T_s) inside an inflated
  // shape, the bodies being at w_T_body[b] (world poses, at least numBodies() of them; throws
  // std::invalid_argument if fewer). Returns the kept points in S, in their order, valid until
  // the next call. Non-finite points are kept (CloudFilter drops them).
  Eigen::Map<const Eigen::Matrix3Xf> filter(const Eigen::Ref<const Eigen::Matrix3Xf>& p_s,
                                            const Isometry3& w_T_s,
                                            std::span<const Isometry3> w_T_body);

  // Points removed by the last filter().
  Eigen::Index lastRemoved() const { return last_removed_; }

  // Whether p (in the shape's own frame) is within `padding` of the shape: the exact test of
  // filter(), for tests.
  static bool insideInflated(const robot::CollisionShape& shape, const Vector3& p_shape,
                             double padding);

 private:
  // A shape placed for the current cloud, in S, in float like the points.
  struct Placed {
    Eigen::Matrix3f shape_R_s;  // rotation S -> shape frame
    Eigen::Vector3f s_p_shape;  // shape centre in S
    Eigen::Vector3f half;       // box half extents; cylinder (r, r, half length); sphere (r, r, r)
    float bound2;               // squared radius of the inflated shape's bounding sphere
    robot::ShapeType type;
  };

  SelfFilterConfig config_;
  std::vector<robot::CollisionShape> shapes_;
  std::vector<Placed> placed_;
  int num_bodies_ = 0;
  Eigen::Matrix3Xf kept_;  // capacity: the largest cloud so far
  Eigen::Index last_removed_ = 0;
};

}  // namespace stride::map
