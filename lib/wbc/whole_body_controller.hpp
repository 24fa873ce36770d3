#pragma once
// The whole-body controller of the thesis' chapter 5 (lib/wbc/README.md states it), after
// Bellicoso et al. 2016. Decision variables x = (u̇, λ): generalized accelerations (6 base +
// n_j joints, in lib/robot's convention u = [b_v_b, b_ω_b, q̇_j]) and the 3D ground forces on
// the stance feet, in W. Priorities (hierarchical_optimization.hpp):
//
//   1 (hard)  floating-base equations of motion, unactuated rows:
//                 M_b u̇ + h_b = J_c,bᵀ λ                       (S = [0 I]: τ eliminated)
//             no motion of the stance feet:  J_c u̇ + J̇_c u = 0
//             torque limits through the actuated rows:
//                 |M_j u̇ + h_j − J_c,jᵀ λ| ≤ τ_max
//             friction pyramid of each stance foot about its terrain normal, λ_n ≥ f_min (5.2)
//   2         torso linear and angular motion: J_torso u̇ + J̇_torso u = a_ref + K_p e + K_d ė
//             swing feet:                       J_foot u̇ + J̇_foot u = a_ref + K_p e + K_d ė
//   3         contact-force minimization: λ = 0
//
// (the task priorities and weights are configurable, WbcConfig; priority 1 is fixed). The joint
// torques are the actuated rows of the equations of motion, τ = M_j u̇ + h_j − J_c,jᵀ λ, so
// M u̇ + h = Sᵀτ + J_cᵀλ holds exactly for every command.
//
// Per tick the caller (the wbc-step tool) fills a WbcInput from lib/robot (M, h, foot Jacobians
// and J̇u, the torso Jacobian) and the stream (references, contacts, terrain normals) and calls
// step(); nothing allocates after construction. A failed priority 1 or invalid input gives a
// safe command (previous torques and a damped joint-level hold), never NaN; the status says
// which, for the tool's Event.
#include <Eigen/Core>
#include <vector>

#include "stride/common/types.hpp"
#include "stride/wbc/contact_logic.hpp"
#include "stride/wbc/friction_pyramid.hpp"
#include "stride/wbc/hierarchical_optimization.hpp"
#include "stride/wbc/terrain_normal.hpp"

namespace stride::wbc {

// A task's place in the stack: priority ≥ 2 (1 holds the physical constraints), and the weight
// its rows are scaled by among the tasks of the same priority (its objective by weight²).
struct TaskPriority {
  int priority = 2;
  double weight = 1.0;
};

// The thesis' Table 5.1 (README.md documents each entry and its default).
struct WbcConfig {
  TaskPriority torso_linear{2, 1.0};
  TaskPriority torso_angular{2, 1.0};
  TaskPriority swing_foot{2, 1.0};
  TaskPriority contact_force{3, 1.0};
  // PD gains of the task-space references, per world axis (1/s², 1/s).
  Vector3 torso_linear_kp = Vector3::Constant(100.0);
  Vector3 torso_linear_kd = Vector3::Constant(20.0);
  Vector3 torso_angular_kp = Vector3::Constant(100.0);
  Vector3 torso_angular_kd = Vector3::Constant(20.0);
  Vector3 swing_kp = Vector3::Constant(400.0);
  Vector3 swing_kd = Vector3::Constant(40.0);

  FrictionPyramidSettings friction;  // μ, facets, f_min, f_max
  NormalSource normal_source = NormalSource::kMeasured;
  ContactLogicSettings contact;
  double late_touchdown_speed = 0.2;  // m/s, downward, of a foot that is late
  double torque_limit_scale = 1.0;    // τ_max = scale · the model's limits

  // Joint-level PD around the command's references (JointCommand.kp, kd).
  double joint_kp = 0.0;  // N m/rad
  double joint_kd = 0.0;  // N m s/rad
  // Safe command after a failure: previous torques for up to hold_previous_ticks consecutive
  // failures (then zero feed-forward) and a damped hold of the posture at the first failure.
  int hold_previous_ticks = 10;
  double safe_kp = 60.0;  // N m/rad
  double safe_kd = 3.0;   // N m s/rad

  HoSettings ho;
};

// The config with its gains scaled to a robot by dynamic similarity (lib/robot's
// RobotParameters): task-space kp x frequency_scale^2 and kd x frequency_scale (they are
// accelerations per error, 1/s^2 and 1/s), joint-space and safe-command kp x joint_scale and
// kd x joint_scale / frequency_scale (torques per error, ~ m g h, and per rate).
WbcConfig withGainsScaled(WbcConfig config, double frequency_scale, double joint_scale);

// Everything step() reads; sized once by WbcInput(joints, feet), filled in place by the caller.
// Feet in the model's leg order; W = world frame.
struct WbcInput {
  WbcInput(int joints, int feet);

  double dt = 0.0025;  // s, control period (integrates the joint references)

  // Dynamics (lib/robot: computeMassMatrix, computeNonlinearEffects) at the measured state.
  MatrixX M;         // nv × nv
  VectorX h;         // nv
  VectorX u;         // nv, generalized velocity [b_v_b, b_ω_b, q̇_j]
  VectorX q_joints;  // nj, joint positions (for the joint references)

  // Feet (lib/robot: getFootJacobianWorld, getFootJdotU, getFootPositionWorld/VelocityWorld).
  MatrixX J_feet;       // 3F × nv, foot-point velocity in W = J u
  VectorX Jdot_u_feet;  // 3F, J̇u in W
  Matrix3X p_w_foot;    // 3 × F, m
  Matrix3X v_w_foot;    // 3 × F, m/s

  // The tracked torso point (base origin or CoM) and the base orientation, measured, with the
  // rows mapping u to their velocities in W: (linear; angular) = J_torso u (baseTorsoJacobian).
  MatrixX J_torso;  // 6 × nv
  Vector6 Jdot_u_torso = Vector6::Zero();
  Position3 p_w_torso = Position3::Zero();
  Matrix3 w_R_b = Matrix3::Identity();
  Vector3 v_w_torso = Vector3::Zero();
  Vector3 w_omega_b = Vector3::Zero();

  // References (the MotionPlan sampled now), W.
  Position3 p_ref = Position3::Zero();
  Matrix3 R_ref = Matrix3::Identity();
  Vector3 v_ref = Vector3::Zero();
  Vector3 omega_ref = Vector3::Zero();
  Vector3 a_ref = Vector3::Zero();
  Vector3 omegadot_ref = Vector3::Zero();
  // Swing-foot references (SwingTrajectories sampled now), 3 × F; read for swinging feet only.
  Matrix3X p_ref_foot, v_ref_foot, a_ref_foot;

  // Contacts: the schedule's flag and swing phase, the sensor's flag (ContactSchedule,
  // RobotState.feet).
  std::vector<char> planned_contact;   // F
  Eigen::VectorXd swing_phase;         // F, [0, 1]
  std::vector<char> measured_contact;  // F
  // Terrain normal at each foot from the map (terrainNormalAt; NaN where unknown), 3 × F.
  Matrix3X normal_w_foot;
};

// Rows of J_torso and J̇_torso u for tracking the base origin and orientation with lib/robot's
// local base velocities: w_v_b = w_R_b b_v_b, w_ω_b = w_R_b b_ω_b, so J = [w_R_b 0 0; 0 w_R_b 0]
// and J̇u = (w_R_b (b_ω_b × b_v_b), 0). J_torso must be 6 × nv.
void baseTorsoJacobian(const Matrix3& w_R_b, const Eigen::Ref<const VectorX>& u,
                       Eigen::Ref<MatrixX> J_torso, Vector6& Jdot_u_torso);

enum class WbcStatus {
  kOk,        // every priority solved
  kRelaxed,   // priority 1 infeasible: torque limits / pyramids violated least (warning)
  kDegraded,  // a lower priority failed: the command satisfies priority 1 only (warning)
  kSafe,      // priority 1 failed or the input was invalid: safe command (error)
};
const char* toString(WbcStatus status);

struct WbcOutput {
  WbcOutput(int joints, int feet);

  // The JointCommand: τ = torque + kp (position − q) + kd (velocity − q̇) at the joints.
  VectorX torque, position, velocity, kp, kd;  // nj each

  // The solution behind it (zeros for swing feet's forces).
  VectorX u_dot;                  // nv
  Matrix3X lambda;                // 3 × F, force of the ground on each foot, W
  std::vector<ContactMode> mode;  // F
  Matrix3X normal;                // 3 × F, the pyramid normal used per stance foot
  WbcStatus status = WbcStatus::kOk;
  HoStatus ho_status = HoStatus::kOptimal;
  int failed_priority = 0;      // 1-based priority that failed (kDegraded, kSafe), else 0
  bool torque_clamped = false;  // a relaxed solution's torque exceeded τ_max and was clamped
};

class WholeBodyController {
 public:
  // tau_max: the model's joint torque limits (+∞ for none), nj entries.
  WholeBodyController(int joints, int feet, const VectorX& tau_max, const WbcConfig& config = {});

  const WbcOutput& step(const WbcInput& input);

  const WbcOutput& output() const { return out_; }
  const WbcConfig& config() const { return config_; }
  // The last tick's optimization, e.g. for the QP sizes of each level (report(l)); level 0 is
  // priority 1, the others follow the task priorities in use this tick (levelPriority).
  const HierarchicalOptimization& optimization() const { return ho_; }
  int joints() const { return nj_; }
  int feet() const { return feet_; }
  int levels() const { return levels_; }
  int levelPriority(int level) const { return level_priority_.at(static_cast<std::size_t>(level)); }
  // The normal of the plane through the last stance positions of the feet (NormalSource).
  const Vector3& planeNormal() const { return plane_normal_; }

 private:
  bool inputValid(const WbcInput& in) const;
  void updateContacts(const WbcInput& in);
  void buildPriorityOne(const WbcInput& in);
  void addTaskRows(const WbcInput& in, int priority);
  void extractCommand(const WbcInput& in);
  void safeCommand(const WbcInput& in);

  int nj_, nv_, feet_;
  WbcConfig config_;
  VectorX tau_max_;
  int levels_ = 1;  // HO levels: priority 1 plus one per task priority in use
  int friction_rows_ = 0;
  HierarchicalOptimization ho_;
  WbcOutput out_;
  std::vector<int> level_priority_;  // the config priority of each HO level this tick

  // Contact state and memory.
  std::vector<int> stance_;  // stance feet this tick (leg indices)
  int nc_ = 0;
  Matrix3X last_stance_position_;  // per foot, for the plane through the feet
  std::vector<char> seen_stance_;
  Vector3 plane_normal_ = Vector3::UnitZ();
  Matrix3X late_anchor_;  // x, y held by a late foot
  std::vector<char> was_late_;

  // Safe-command memory.
  VectorX previous_torque_;
  bool have_previous_ = false;
  int failures_ = 0;
  VectorX hold_position_;

  // Scratch.
  Matrix3X stance_points_;
  MatrixX pyramid_D_;
  VectorX pyramid_f_;
};

}  // namespace stride::wbc
