#pragma once
// The closed-loop simulation of one scenario, tick by tick, without I/O: the `simulate` tool
// turns what this class produces into frames and the controller's JointCommand back into
// setCommand. One control tick k covers [t_k, t_k+1) with t_k = k / control_rate:
//
//   sensorDue() / capture()   the PointCloud of tick k, when the sensor fires
//   commandChange()           the VelocityCommand that starts at tick k, if any
//   state()                   the ground-truth RobotState at t_k, which ends the tick
//   setCommand() / setHold()  the JointCommand for tick k
//   advance()                 physics_rate / control_rate Bullet steps to t_k+1, pushes applied,
//                             then the fall detector; events() says what happened
//
// The joint-level controller (joint_controller.hpp) runs at the physics rate on the command of
// the tick, then joint damping (-d qdot) and Coulomb joint friction (a bounded velocity
// constraint) act; joint limits are constraints. Everything is deterministic: the same scenario
// gives the same states and clouds, bit for bit.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "stride/common/types.hpp"
#include "stride/sim/heightfield.hpp"
#include "stride/sim/joint_controller.hpp"
#include "stride/sim/scenario.hpp"

namespace stride::robot {
class RobotModel;
}

namespace stride::sim {

struct FootState {
  bool contact = false;
  Vector3 position = Vector3::Zero();  // foot point in W, m
  Vector3 force = Vector3::Zero();     // ground on foot, W, N (mean over the tick's steps)
  Vector3 normal = Vector3::Zero();    // contact normal, unit, W; zero without contact
};

struct RobotState {
  Position3 base_position = Position3::Zero();           // W
  Quaternion base_orientation = Quaternion::Identity();  // base to W
  Vector3 base_linear_velocity = Vector3::Zero();        // of the base origin, W
  Vector3 base_angular_velocity = Vector3::Zero();       // W
  VectorX joint_position;                                // RobotModel joint order
  VectorX joint_velocity;
  VectorX joint_torque;         // actuator torques of the last step (saturated), N m
  std::vector<FootState> feet;  // RobotModel leg order
};

enum class EventLevel { kInfo, kWarning, kError };

struct SimEvent {
  EventLevel level = EventLevel::kInfo;
  std::string code;  // lower_snake_case: fell, left_terrain, goal_reached, goal_missed, ...
  std::string text;
};

enum class Outcome { kRunning, kCompleted, kFell, kGoalMissed };

class Simulation {
 public:
  // Builds the robot model, the multibody, the terrain and the sensor. Throws ScenarioError
  // naming the key for a scenario that can't be simulated (no robot, unknown joint or link,
  // a URDF the model or the builder rejects).
  explicit Simulation(const Scenario& scenario);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  const Scenario& scenario() const { return scenario_; }
  const robot::RobotModel& model() const;
  // The sampled terrain the physics and the sensor share (the scenario's terrain.terrain is
  // its analytic definition).
  const Heightfield& heightfield() const;
  int numJoints() const;

  std::uint64_t tick() const { return tick_; }
  std::uint64_t lastTick() const { return last_tick_; }  // round(duration * control_rate)
  double time() const;                                   // t_k, s
  Outcome outcome() const { return outcome_; }
  bool finished() const { return outcome_ != Outcome::kRunning; }

  // The sensor fires on tick k (k = 0, then at its rate).
  bool sensorDue() const;
  // The cloud of tick k in the sensor frame S and the pose of S in W.
  void capture(std::vector<float>& points_s, Isometry3& w_T_s);
  const DepthSensorConfig& sensorConfig() const;
  const std::string& sensorLink() const;
  // Non-empty when the robot has no camera link and the scenario neither names a link nor gives
  // an offset, so the sensor sits at the guessed mount (sensor_mount.hpp): one line saying where.
  const std::string& sensorMountWarning() const { return sensor_mount_warning_; }
  // The velocity command that starts at tick k, or null.
  const VelocityCommandEntry* commandChange() const;
  // Ground truth at t_k.
  const RobotState& state() const { return state_; }

  // The command for tick k, per joint in RobotModel order; empty spans mean zeros. Throws
  // std::invalid_argument on a size mismatch or a negative gain (the message names the field).
  void setCommand(std::span<const double> torque, std::span<const double> position,
                  std::span<const double> velocity, std::span<const double> kp,
                  std::span<const double> kd);
  // The built-in joint PD of --hold: the initial joint positions, the scenario's hold gains and
  // the static stance torques of the initial pose as feed-forward.
  void setHold();
  const JointTargets& holdTargets() const { return hold_; }

  // Steps the physics to t_k+1 and moves to tick k+1; then the fall detector and, at the last
  // tick, the goal check. Events of this advance are in events() until the next advance.
  void advance();
  const std::vector<SimEvent>& events() const { return events_; }

  // Clouds taken so far and rays the depth sensor intersected with the bodies' shapes.
  std::uint64_t cloudsTaken() const { return clouds_; }
  std::uint64_t bodyRays() const { return body_rays_; }

 private:
  struct Impl;
  void readState(const Vector3* mean_forces);
  void checkFall();

  Scenario scenario_;
  std::unique_ptr<Impl> impl_;
  std::uint64_t tick_ = 0;
  std::uint64_t last_tick_ = 0;
  std::size_t next_command_ = 0;
  std::optional<std::size_t> command_now_;
  std::size_t next_push_ = 0;
  Outcome outcome_ = Outcome::kRunning;
  RobotState state_;
  JointTargets command_;
  JointTargets hold_;
  std::vector<SimEvent> events_;
  std::uint64_t clouds_ = 0;
  std::uint64_t body_rays_ = 0;
  std::string sensor_mount_warning_;
};

}  // namespace stride::sim
