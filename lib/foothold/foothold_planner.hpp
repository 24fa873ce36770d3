#pragma once
// The whole `footholds` stage behind one call per control tick, so the tool's main only moves
// frames: the contact schedule (lib/gait), the footholds of chapter 3 (FootholdGenerator), the
// support polygons over the horizon and the swing trajectories of the legs in the air. Plain
// Eigen in, plain structs out (each maps onto a formats/frame.fbs table: ContactSchedule,
// Footholds, SwingTrajectories). tick() allocates nothing.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "stride/common/types.hpp"
#include "stride/foothold/foothold_generator.hpp"
#include "stride/foothold/swing_trajectory.hpp"
#include "stride/foothold/terrain_map.hpp"
#include "stride/gait/gait_pattern.hpp"
#include "stride/gait/gait_scheduler.hpp"
#include "stride/gait/support_polygon.hpp"

namespace stride::foothold {

struct PlannerConfig {
  double horizon = 1.0;  // s, planning horizon of the schedule and support
  std::string initial_gait = "stand";
  FootholdParams footholds;
  SwingParams swing;
};

// One tick's measurements and command, all in W.
struct PlannerInput {
  double time = 0.0;                                  // s, simulation time of the tick
  Vector3 p_w_base = Vector3::Zero();                 // base position (m)
  Quaternion w_q_b = Quaternion::Identity();          // base orientation
  Vector3 v_w_base = Vector3::Zero();                 // measured base linear velocity (m/s)
  Eigen::Vector3d command = Eigen::Vector3d::Zero();  // v_x, v_y (m/s, heading frame), omega_z
  Matrix3X p_w_hip;   // 3 x legs (m), e.g. from the robot model's forward kinematics
  // 3 x legs (m): each foot's ground contact point (a spherical foot's centre minus its radius
  // along the ground normal), the convention of the map, the footholds and the support polygons.
  Matrix3X p_w_foot;
  // Per leg (m): the foot sphere's radius. Swing trajectories are for the foot centre, this far
  // along the normals off the ground points (SwingPlanner::plan). Zero: a point foot.
  Eigen::VectorXd foot_radius;
  // Measured contact per leg; empty: trust the schedule. A leg counts as standing (its
  // position updates the plane and the edge search's start) when both agree.
  Eigen::Array<bool, Eigen::Dynamic, 1> foot_contact;

  void resize(int legs);
};

class FootholdPlanner {
 public:
  // The gaits all need the robot's leg count. Throws std::invalid_argument on bad parameters
  // or an unknown initial gait.
  FootholdPlanner(std::vector<gait::GaitPattern> gaits, const PlannerConfig& config,
                  double start_time);

  int legCount() const { return legs_; }
  // Switch gait at the next cycle boundary (VelocityCommand.gait); false if unknown.
  bool requestGait(const std::string& name, double now) {
    return scheduler_.requestGait(name, now);
  }

  // One control tick. `map` may be null (no map yet, or --no-terrain).
  void tick(const PlannerInput& input, const TerrainMap* map);

  const gait::ContactSchedule& schedule() const { return scheduler_.schedule(); }
  const gait::SupportPolygons& support() const { return support_; }  // support().count() valid
  const FootholdResult& footholds() const { return generator_.result(); }
  int swingCount() const { return swing_count_; }
  const SwingTrajectory& swing(int k) const { return swings_[k]; }  // k < swingCount()

  const gait::GaitScheduler& scheduler() const { return scheduler_; }
  const FootholdGenerator& generator() const { return generator_; }

 private:
  int legs_;
  gait::GaitScheduler scheduler_;
  FootholdGenerator generator_;
  gait::SupportPolygons support_;
  SwingPlanner swing_planner_;
  FootholdInput foothold_input_;
  Matrix3X footholds_;
  std::vector<SwingTrajectory> swings_;
  int swing_count_ = 0;
};

}  // namespace stride::foothold
