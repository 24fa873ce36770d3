#include "stride/sim/simulation.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "stride/robot/configuration.hpp"
#include "stride/robot/kinematics.hpp"
#include "stride/robot/rnea.hpp"
#include "stride/robot/robot_error.hpp"
#include "stride/robot/robot_model.hpp"
#include "stride/robot/stance_torques.hpp"
#include "stride/robot/urdf_loader.hpp"
#include "stride/sim/depth_sensor.hpp"
#include "stride/sim/heightfield.hpp"
#include "stride/sim/heightfield_ray_caster.hpp"
#include "stride/sim/multibody_builder.hpp"
#include "stride/sim/sensor_mount.hpp"
#include "stride/sim/world.hpp"

namespace stride::sim {
namespace {

// Clearance (m) between the lowest foot sphere and the terrain when the scenario lets the
// simulator choose the initial base height: the robot drops onto its feet from just above.
constexpr double kDropClearance = 1e-3;
constexpr double kTimeEps = 1e-9;

std::string fixed(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// The camera's optical frame when the scenario names no link: the first link whose name holds
// "optical", else "camera".
int findCameraLink(const MultiBody& mb) {
  for (const char* token : {"optical", "camera"})
    for (std::size_t i = 0; i < mb.links().size(); ++i)
      if (mb.links()[i].name.find(token) != std::string::npos) return static_cast<int>(i);
  return -1;
}

}  // namespace

struct Simulation::Impl {
  std::unique_ptr<robot::RobotModel> model;
  Heightfield heightfield;
  std::unique_ptr<HeightfieldRayCaster> caster;
  std::unique_ptr<MultiBody> mb;  // declared before the world: the world removes it on exit
  std::unique_ptr<World> world;
  std::unique_ptr<DepthSensor> sensor;
  int sensor_link = -1;
  std::string sensor_link_name;
  std::vector<int> joint_map;                  // model joint -> MultiBody joint
  std::vector<int> joint_link;                 // model joint -> Bullet link index
  std::vector<const btCollisionObject*> feet;  // per leg: the foot link's collider
  std::vector<int> foot_link;                  // per leg: index into mb->links()
  VectorX tau_max, damping, q, qd, tau;
  std::vector<BodyShape> shapes;   // the bodies' primitives, for the depth sensor
  std::vector<Vector3> force_sum;  // per leg, over a tick's steps
  int steps_per_tick = 1;
  double dt = 0.0;
};

Simulation::Simulation(const Scenario& scenario)
    : scenario_(scenario), impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  const Scenario& s = scenario_;
  if (s.robot.urdf_text.empty())
    throw ScenarioError("robot.urdf", "no robot given (scenario robot.urdf or --robot)");
  try {
    m.model = std::make_unique<robot::RobotModel>(
        robot::loadRobotModel(s.robot.urdf_text, s.robot.config_text));
  } catch (const robot::RobotModelError& e) {
    const bool config = e.kind() == robot::RobotModelError::Kind::kInvalidConfig;
    throw ScenarioError(config ? "robot.config" : "robot.urdf", e.what(),
                        ScenarioError::kDataError);
  }
  const robot::RobotModel& model = *m.model;
  if (!scenario_.fall.min_height) scenario_.fall.min_height = model.parameters().fall_min_height;
  if (!scenario_.fall.max_tilt) scenario_.fall.max_tilt = model.parameters().fall_max_tilt;
  {
    const robot::RobotParameters& p = model.parameters();
    if (!scenario_.hold.kp) scenario_.hold.kp = kDefaultHoldKp * p.joint_gain_scale;
    if (!scenario_.hold.kd) {
      scenario_.hold.kd = kDefaultHoldKd * p.joint_gain_scale / p.task_frequency_scale;
    }
  }
  const int nj = model.numJoints();

  // The terrain, sampled, shared by Bullet and the depth sensor.
  const ScenarioTerrain& t = s.terrain;
  m.heightfield =
      Heightfield::sample(t.terrain, Heightfield::covering(t.center, t.size, t.resolution));
  m.caster = std::make_unique<HeightfieldRayCaster>(m.heightfield);

  m.steps_per_tick = s.physicsStepsPerTick();
  m.dt = 1.0 / s.physics_rate;
  WorldSettings ws;
  ws.time_step = m.dt;
  ws.solver_iterations = s.physics.solver_iterations;
  ws.erp = s.physics.erp;
  ws.contact_erp = s.physics.contact_erp;
  ws.friction_erp = s.physics.friction_erp;
  ws.cfm = s.physics.cfm;
  m.world = std::make_unique<World>(m.heightfield, t.terrain, ws);

  // The robot: colliders of friction 1 so the terrain's coefficient is the contact's.
  MultiBodyOptions options;
  options.friction = 1.0;
  options.restitution = 0.0;
  try {
    m.mb = buildMultiBody(s.robot.urdf_text, options);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError("robot.urdf", e.what(), ScenarioError::kDataError);
  }
  m.world->addRobot(*m.mb);

  // Joints: model order -> Bullet; limits, damping, friction.
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(s.robot.urdf_text);
  m.joint_map.resize(nj);
  m.joint_link.resize(nj);
  m.tau_max = model.torqueLimits();
  m.damping = VectorX::Zero(nj);
  for (int j = 0; j < nj; ++j) {
    const std::string& name = model.jointName(j);
    const int b = m.mb->findJoint(name);
    if (b < 0) throw ScenarioError("robot.urdf", "joint " + name + " is not in the multibody");
    m.joint_map[j] = b;
    m.joint_link[j] = m.mb->joints()[b].link;
    const double lo = model.jointLowerLimits()(j), hi = model.jointUpperLimits()(j);
    if (std::isfinite(lo) && std::isfinite(hi) && lo < hi) m.world->addJointLimit(b, lo, hi);
    double damping = 0.0, friction = 0.0;
    if (urdf) {
      const urdf::JointConstSharedPtr uj = urdf->getJoint(name);
      if (uj && uj->dynamics) {
        damping = uj->dynamics->damping;
        friction = uj->dynamics->friction;
      }
    }
    if (s.physics.joint_damping) damping = *s.physics.joint_damping;
    if (s.physics.joint_friction) friction = *s.physics.joint_friction;
    m.damping(j) = damping;
    m.world->addJointFriction(b, friction);
  }

  // Feet: the collider of each leg's foot link.
  for (int leg = 0; leg < model.numLegs(); ++leg) {
    const int link = m.mb->findLink(model.leg(leg).foot_link);
    if (link < 0)
      throw ScenarioError("robot.urdf", "foot link " + model.leg(leg).foot_link + " not found");
    const int index = m.mb->links()[link].index;
    const btMultiBody& body = m.mb->body();
    const btCollisionObject* collider =
        index < 0 ? body.getBaseCollider() : body.getLink(index).m_collider;
    m.foot_link.push_back(link);
    m.feet.push_back(collider);
  }

  // Initial state: the nominal stance with the scenario's joints, the base pose.
  VectorX q_j = model.nominalJointPositions();
  for (const auto& [name, value] : s.robot.joints) {
    const int j = model.findJoint(name);
    if (j < 0) throw ScenarioError("robot.joints." + name, "the robot has no such joint");
    q_j(j) = value;
  }
  Position3 w_p_b = s.robot.position;
  const Quaternion w_q_b = s.robot.orientation;
  robot::KinematicsWorkspace kin(model);
  if (s.robot.auto_height) {
    // Base height that puts the lowest foot sphere kDropClearance above the terrain under it.
    w_p_b.z() = 0.0;
    robot::computeForwardKinematics(model, kin, robot::makeConfiguration(model, w_p_b, w_q_b, q_j));
    double z = -std::numeric_limits<double>::infinity();
    for (int leg = 0; leg < model.numLegs(); ++leg) {
      const Position3 p = robot::getFootPositionWorld(model, kin, leg);
      const double ground = m.heightfield.heightAt(p.head<2>());
      if (std::isnan(ground))
        throw ScenarioError("robot.position", "foot " + model.leg(leg).name +
                                                  " is outside the terrain's heightfield");
      z = std::max(z, ground + model.leg(leg).foot_radius - p.z());
    }
    w_p_b.z() = z + kDropClearance;
  }
  m.mb->setBaseState(w_p_b, w_q_b, Vector3::Zero(), Vector3::Zero());
  for (int j = 0; j < nj; ++j) m.mb->setJointState(m.joint_map[j], q_j(j), 0.0);
  m.mb->updateLinkTransforms();

  // --hold: PD on the initial joints with the static stance torques as feed-forward.
  const VectorX q0 = robot::makeConfiguration(model, w_p_b, w_q_b, q_j);
  robot::computeForwardKinematics(model, kin, q0);
  robot::computeFootJacobians(model, kin);
  robot::DynamicsWorkspace dyn(model);
  robot::computeGravityTerms(model, kin, dyn);
  robot::StanceTorquesWorkspace stance(model);
  std::vector<int> legs(model.numLegs());
  for (int leg = 0; leg < model.numLegs(); ++leg) legs[leg] = leg;
  hold_ = JointTargets::zero(nj);
  hold_.torque = robot::computeStanceTorques(model, kin, dyn, stance, legs);
  hold_.position = q_j;
  hold_.kp.setConstant(*s.hold.kp);
  hold_.kd.setConstant(*s.hold.kd);
  command_ = JointTargets::zero(nj);

  // The depth sensor on its link.
  if (s.sensor.enabled) {
    DepthSensorConfig config = s.sensor.config;
    m.sensor_link = config.link.empty() ? findCameraLink(*m.mb) : m.mb->findLink(config.link);
    if (m.sensor_link < 0 && !config.link.empty())
      throw ScenarioError("sensor.link", "the robot has no link " + config.link);
    if (m.sensor_link < 0) {
      // No camera link: on the base, at the scenario's offset if it gives one, else at the
      // guessed mount (sensor_mount.hpp), which the caller is told about.
      const SensorMount mount = defaultSensorMount(model);
      m.sensor_link = m.mb->findLink(mount.link);
      if (!s.sensor.has_offset) {
        config.link_T_sensor = mount.link_T_sensor;
        const Vector3 p = mount.link_T_sensor.translation();
        sensor_mount_warning_ =
            "the robot has no link named *optical* or *camera*: the depth sensor is mounted on " +
            mount.link + " at (" + fixed(p.x()) + ", " + fixed(p.y()) + ", " + fixed(p.z()) +
            ") m, looking forward 30 deg down (set sensor.link or sensor.offset to choose)";
      }
    }
    m.sensor_link_name = m.mb->links()[m.sensor_link].name;
    config.link = m.sensor_link_name;
    m.sensor = std::make_unique<DepthSensor>(config);
  }

  for (std::size_t i = 0; i < s.pushes.size(); ++i)
    if (!s.pushes[i].link.empty() && m.mb->findLink(s.pushes[i].link) < 0)
      throw ScenarioError("pushes[" + std::to_string(i) + "].link",
                          "the robot has no link " + s.pushes[i].link);

  m.q = VectorX::Zero(nj);
  m.qd = VectorX::Zero(nj);
  m.tau = VectorX::Zero(nj);
  state_.feet.resize(model.numLegs());
  m.force_sum.assign(model.numLegs(), Vector3::Zero());
  last_tick_ = static_cast<std::uint64_t>(std::llround(s.duration * s.control_rate));
  std::vector<Vector3> zero(model.numLegs(), Vector3::Zero());
  readState(zero.data());
  // Commands that start at t_0.
  while (next_command_ < s.commands.size() && s.commands[next_command_].time <= kTimeEps)
    command_now_ = next_command_++;
}

Simulation::~Simulation() = default;

const robot::RobotModel& Simulation::model() const {
  return *impl_->model;
}
const Heightfield& Simulation::heightfield() const {
  return impl_->heightfield;
}
int Simulation::numJoints() const {
  return impl_->model->numJoints();
}

double Simulation::time() const {
  return static_cast<double>(tick_) / scenario_.control_rate;
}

bool Simulation::sensorDue() const {
  if (!impl_->sensor) return false;
  if (tick_ == 0) return true;
  const double r = impl_->sensor->config().rate / scenario_.control_rate;
  return std::floor(tick_ * r + kTimeEps) > std::floor((tick_ - 1) * r + kTimeEps);
}

void Simulation::capture(std::vector<float>& points_s, Isometry3& w_T_s) {
  Impl& m = *impl_;
  if (!m.sensor) throw std::logic_error("simulation: capture without a sensor");
  w_T_s = m.mb->linkPose(m.sensor_link) * m.sensor->config().link_T_sensor;
  m.world->bodyShapes(m.shapes);
  const DepthCaptureStats stats =
      m.sensor->capture(w_T_s, *m.caster, m.shapes, scenario_.seed, clouds_, points_s);
  ++clouds_;
  body_rays_ += static_cast<std::uint64_t>(stats.body_rays);
}

const DepthSensorConfig& Simulation::sensorConfig() const {
  static const DepthSensorConfig none;
  return impl_->sensor ? impl_->sensor->config() : none;
}

const std::string& Simulation::sensorLink() const {
  return impl_->sensor_link_name;
}

const VelocityCommandEntry* Simulation::commandChange() const {
  return command_now_ ? &scenario_.commands[*command_now_] : nullptr;
}

void Simulation::setCommand(std::span<const double> torque, std::span<const double> position,
                            std::span<const double> velocity, std::span<const double> kp,
                            std::span<const double> kd) {
  const int n = numJoints();
  auto take = [n](const char* field, std::span<const double> in, VectorX& out, bool gain) {
    if (in.empty()) {
      out.setZero();
      return;
    }
    if (static_cast<int>(in.size()) != n)
      throw std::invalid_argument(std::string("JointCommand.") + field + " has " +
                                  std::to_string(in.size()) + " values, the robot has " +
                                  std::to_string(n) + " joints");
    for (int j = 0; j < n; ++j) {
      if (!std::isfinite(in[j]) || (gain && in[j] < 0.0))
        throw std::invalid_argument(std::string("JointCommand.") + field + "[" + std::to_string(j) +
                                    "] = " + std::to_string(in[j]) +
                                    (gain ? " (gains must be finite and >= 0)" : " (not finite)"));
      out(j) = in[j];
    }
  };
  take("torque", torque, command_.torque, false);
  take("position", position, command_.position, false);
  take("velocity", velocity, command_.velocity, false);
  take("kp", kp, command_.kp, true);
  take("kd", kd, command_.kd, true);
}

void Simulation::setHold() {
  command_ = hold_;
}

void Simulation::advance() {
  if (finished()) throw std::logic_error("simulation: advance after the end");
  Impl& m = *impl_;
  events_.clear();
  btMultiBody& body = m.mb->body();
  const int nj = numJoints();
  const int legs = m.model->numLegs();
  std::vector<Vector3>& force_sum = m.force_sum;
  std::fill(force_sum.begin(), force_sum.end(), Vector3::Zero());
  for (int step = 0; step < m.steps_per_tick; ++step) {
    const double t_step =
        static_cast<double>(tick_ * m.steps_per_tick + step) / scenario_.physics_rate;
    for (int j = 0; j < nj; ++j) {
      m.q(j) = m.mb->jointPosition(m.joint_map[j]);
      m.qd(j) = m.mb->jointVelocity(m.joint_map[j]);
    }
    computeJointTorques(command_, m.q, m.qd, m.tau_max, m.tau);
    // Applied before each single step: Bullet clears them after it.
    for (int j = 0; j < nj; ++j)
      body.addJointTorque(m.joint_link[j], m.tau(j) - m.damping(j) * m.qd(j));
    // A push acts as a constant force over the step that holds its time: F = impulse / dt at
    // the link's centre of mass.
    while (next_push_ < scenario_.pushes.size() &&
           scenario_.pushes[next_push_].time < t_step + m.dt - kTimeEps) {
      const Push& p = scenario_.pushes[next_push_++];
      const btVector3 f(p.impulse.x() / m.dt, p.impulse.y() / m.dt, p.impulse.z() / m.dt);
      const int index = m.mb->links()[p.link.empty() ? 0 : m.mb->findLink(p.link)].index;
      if (index < 0)
        body.addBaseForce(f);
      else
        body.addLinkForce(index, f);
      events_.push_back({EventLevel::kInfo, "push",
                         "push of " + fixed(p.impulse.norm(), 2) + " N s on " +
                             (p.link.empty() ? m.mb->links()[0].name : p.link) +
                             " at t = " + fixed(t_step, 4) + " s"});
    }
    m.world->step();
    for (int leg = 0; leg < legs; ++leg) force_sum[leg] += m.world->contactOn(m.feet[leg]).force;
  }
  ++tick_;
  command_now_.reset();
  while (next_command_ < scenario_.commands.size() &&
         scenario_.commands[next_command_].time <= time() + kTimeEps)
    command_now_ = next_command_++;
  for (auto& f : force_sum) f /= m.steps_per_tick;
  readState(force_sum.data());
  checkFall();
  if (!finished() && tick_ >= last_tick_) {
    const Goal& goal = scenario_.goal;
    const Position xy = state_.base_position.head<2>();
    if (!goal.enabled) {
      outcome_ = Outcome::kCompleted;
      events_.push_back(
          {EventLevel::kInfo, "completed", "scenario completed at t = " + fixed(time(), 3) + " s"});
    } else if (goal.region.contains(xy)) {
      outcome_ = Outcome::kCompleted;
      events_.push_back({EventLevel::kInfo, "goal_reached",
                         "goal reached: base at (" + fixed(xy.x()) + ", " + fixed(xy.y()) +
                             ") at t = " + fixed(time(), 3) + " s"});
    } else {
      outcome_ = Outcome::kGoalMissed;
      events_.push_back({EventLevel::kError, "goal_missed",
                         "goal missed: base at (" + fixed(xy.x()) + ", " + fixed(xy.y()) +
                             ") at t = " + fixed(time(), 3) + " s, outside the goal region"});
    }
  }
}

void Simulation::readState(const Vector3* mean_forces) {
  Impl& m = *impl_;
  m.mb->updateLinkTransforms();
  m.mb->getBaseState(state_.base_position, state_.base_orientation, state_.base_linear_velocity,
                     state_.base_angular_velocity);
  const int nj = numJoints();
  state_.joint_position.resize(nj);
  state_.joint_velocity.resize(nj);
  for (int j = 0; j < nj; ++j) {
    state_.joint_position(j) = m.mb->jointPosition(m.joint_map[j]);
    state_.joint_velocity(j) = m.mb->jointVelocity(m.joint_map[j]);
  }
  state_.joint_torque = m.tau;
  for (std::size_t leg = 0; leg < m.feet.size(); ++leg) {
    FootState& f = state_.feet[leg];
    const ContactResult c = m.world->contactOn(m.feet[leg]);
    f.position = m.mb->linkPose(m.foot_link[leg]).translation();
    f.contact = c.contact;
    f.force = c.contact ? mean_forces[leg] : Vector3::Zero();
    f.normal = c.contact ? c.normal : Vector3::Zero();
  }
}

void Simulation::checkFall() {
  const Position xy = state_.base_position.head<2>();
  const double ground = impl_->heightfield.heightAt(xy);
  if (std::isnan(ground)) {
    outcome_ = Outcome::kFell;
    events_.push_back({EventLevel::kError, "left_terrain",
                       "the base left the terrain at (" + fixed(xy.x()) + ", " + fixed(xy.y()) +
                           ") at t = " + fixed(time(), 3) + " s"});
    return;
  }
  const double height = state_.base_position.z() - ground;
  const double cos_tilt = state_.base_orientation.toRotationMatrix()(2, 2);
  const double tilt = std::acos(std::clamp(cos_tilt, -1.0, 1.0));
  if (height < *scenario_.fall.min_height || tilt > *scenario_.fall.max_tilt) {
    outcome_ = Outcome::kFell;
    events_.push_back({EventLevel::kError, "fell",
                       "fell at t = " + fixed(time(), 3) + " s: base " + fixed(height) +
                           " m above the terrain (fall.min_height " +
                           fixed(*scenario_.fall.min_height) + "), tilt " + fixed(tilt) +
                           " rad (fall.max_tilt " + fixed(*scenario_.fall.max_tilt) + ")"});
  }
}

}  // namespace stride::sim
