#pragma once
// Plain inputs, options and outputs of the CoM motion optimization (thesis 4.2-4.3). The tool
// (`com-plan`) fills MotionInput from ContactSchedule, Footholds, RobotState and VelocityCommand
// frames and writes MotionResult as a MotionPlan frame; nothing here knows about streams.
#include <cstdint>
#include <string>
#include <vector>

#include "stride/common/types.hpp"
#include "stride/motion/kinematic_constraint.hpp"
#include "stride/motion/quintic_spline.hpp"
#include "stride/motion/torso_control.hpp"

namespace stride::motion {

// A foot on the ground during a support phase.
struct StanceFoot {
  int leg = 0;                            // index into the robot's legs (LF, RF, LH, RH)
  Vector3 p_w_foot = Vector3::Zero();     // foot position in W (m)
  Vector3 r_b_com_hip = Vector3::Zero();  // hip offset from the CoM, base frame (m)
};

// One support phase of the contact schedule, consecutive in time from the plan start.
struct SupportPhase {
  double duration = 0.0;           // s, > 0
  std::vector<Vector3> polygon;    // support polygon, CCW seen from above, in W; 0 vertices =
                                   // flight, 1 = point, 2 = line, >= 3 = polygon
  std::vector<StanceFoot> stance;  // the feet on the ground
};

// Per leg: where it last stood and how far through its swing it is now (torso control's adapted
// plane needs both for a leg that is already in the air when the plan starts).
struct LegStatus {
  bool known = false;
  Vector3 p_w_last_stance = Vector3::Zero();
  double swing_phase = 0.0;  // alpha in [0, 1]; 0 in stance
};

struct MotionInput {
  double time = 0.0;                 // plan start, simulation time (s)
  std::vector<SupportPhase> phases;  // the horizon, from `time` on
  // Measured state zeta = (x, y, z, psi, theta, phi) of the CoM / base in W and its derivative
  // (Euler rates; eulerRateToWorldRate converts from an angular velocity).
  Vector6 zeta = Vector6::Zero();
  Vector6 zeta_dot = Vector6::Zero();
  // Reference velocity: linear (x, y) in the heading frame (yaw of zeta), yaw rate (rad/s).
  Vector2 v_ref = Vector2::Zero();
  double yaw_rate_ref = 0.0;
  std::vector<LegStatus> legs;  // optional, per leg index
};

// The robot as the optimization sees it.
struct MotionModel {
  double mass = 30.0;                     // kg
  Matrix3 inertia = Matrix3::Identity();  // composite inertia about the CoM, base frame
  double d_min = 0.2;                     // m, shortest hip-to-foot distance
  double d_max = 0.6;                     // m, longest hip-to-foot distance
};

enum class DofSelection { kTranslation, kFull };  // {x, y, z} or all six (Table 6.2)
enum class SolverKind { kSqp, kSlsqp };
enum class PlanMode { kOptimization, kTorso };

// Mirrors formats/frame.fbs SolveStatus.
enum class SolveStatus : std::uint8_t {
  kNotRun = 0,
  kOptimal,
  kMaxIterations,
  kTimeLimit,
  kInfeasible,
  kFailed,
  kRelaxed,  // elastic mode: the best the hard rows allow, max_violation says by how much
};

// Mirrors formats/frame.fbs SolveInfo field by field.
struct SolveInfo {
  SolveStatus status = SolveStatus::kNotRun;
  std::uint32_t iterations = 0;  // SQP iterations (NLopt evaluations for SLSQP)
  double cost = 0.0;
  double max_violation = 0.0;
  std::uint32_t variables = 0;     // spline coefficients of the optimized DoFs + slacks (4.17)
  std::uint32_t equalities = 0;    // junction continuity and ballistic flight (Eq. 4.15)
  std::uint32_t inequalities = 0;  // every inequality row, softened ones included
  std::string solver;              // "sqp", "slsqp", "torso"
  // Not on the wire, for Table 6.3 and the tool's --timing.
  std::uint32_t qp_iterations = 0;           // total active-set iterations over the SQP
  std::uint32_t linear_inequalities = 0;     // "QP constraints"
  std::uint32_t zmp_inequalities = 0;        // "SQP constraints" (nonlinear ZMP rows)
  std::uint32_t kinematic_inequalities = 0;  // leg-extension rows
  double solve_time = 0.0;                   // s, wall clock of the solver
};

// Diagonal weights of a position/velocity tracking cost (W0, W1 of Eq. 4.10-4.14).
struct TrackingWeights {
  Vector6 position = Vector6::Zero();
  Vector6 velocity = Vector6::Zero();
};

struct MotionConfig {
  PlanMode mode = PlanMode::kOptimization;
  DofSelection dofs = DofSelection::kFull;
  KinematicConstraints kinematics = KinematicConstraints::kFull;
  SolverKind solver = SolverKind::kSqp;

  // Transcription.
  double max_segment_duration = 0.2;  // s; a phase longer than this gets several splines
  double min_phase_duration = 0.04;   // s; a last phase shorter than this is left out
  double sample_interval = 0.07;      // s, spacing of the cost and kinematic samples
  // s, the most between ZMP and normal-force samples (a refinement of the cost grid, at least
  // kMinZmpSamplesPerSegment per segment): 50 Hz, the rate the report checks plans at.
  double zmp_sample_interval = 0.02;

  // Costs (f = sum of weighted squares, thesis 4.2.3).
  Vector6 acceleration_weight = Vector6::Constant(1e-3);                         // Eq. 4.9
  TrackingWeights previous{Vector6::Constant(1.0), Vector6::Constant(0.01)};     // Eq. 4.10
  TrackingWeights initial{Vector6::Constant(1e3), Vector6::Constant(1e2)};       // Eq. 4.11
  TrackingWeights final_state{Vector6::Constant(10.0), Vector6::Constant(1.0)};  // Eq. 4.13
  TrackingWeights regularizer{(Vector6() << 1, 1, 10, 10, 10, 10).finished(),
                              Vector6::Constant(0.1)};  // Eq. 4.14
  double initial_blend = 0.5;  // weight of the previous plan in zeta_0 (Eq. 4.11), [0, 1]

  // Constraints.
  Vector6 final_box = (Vector6() << 0.1, 0.1, 0.05, 0.2, 0.1, 0.1).finished();  // Eq. 4.16
  double regularizer_slack_linear = 0.1;      // lambda_lin (Eq. 4.18)
  double regularizer_slack_quadratic = 10.0;  // lambda_quad (Eq. 4.18)
  double zmp_margin = 0.02;                   // m, inside polygons of >= 3 vertices
  // kappa: the stance feet's normal force at least kappa m g at every constraint sample
  // (unilateral contact; it bounds the CoM's downward acceleration by (1 - kappa) g on flat
  // ground). 0: no such rows. The ZMP rows are scaled by that force, so without a floor a plan
  // near free fall satisfies any of them. At 0.5 the rows made com-plan infeasible for 0.1 s
  // on one of 10 seeds of the 14 cm step (before the elastic mode), which then fell; 0.1 only
  // rules out plans that pull on the ground.
  double min_normal_force = 0.1;
  // Softened rows add weight * max(0, -h)^2 (h in m for the ZMP, m^2 for the kinematics).
  double zmp_soft_weight = 1e4;  // line and point support (4.2.5)
  // m: the ZMP of a line or point support within this distance of it at the ZMP samples, hard
  // (the softened rows' band; 0: none, the penalty alone). Half the report's 1 cm, which it
  // checks at 10 ms and on its own plane.
  double zmp_line_band = 0.005;
  int kinematic_soft_samples = 2;  // first samples with softened limits (4.3.3)
  // Extra inward margins at the samples, so that the limits also hold between samples.
  // m: [d_min + m, d_max - m] at the samples. 20 mm, not the 3 mm that only covers the
  // stretch between samples: in the closed loop the tracked leg overshoots the plan by up to
  // 1.6 cm where a front foot reaches down from the 14 cm step (3 mm: 0.584-0.590 m against a
  // 0.58 m limit on all 10 seeds; 15 mm: at most 0.5797 m, and 0.581 m on seed 10 once the
  // plans at phase-boundary ticks stopped lurching; 20 mm: at most 0.5767 m).
  double kinematic_margin = 0.02;
  double zmp_sample_margin = 0.001;     // m, added to zmp_margin at the samples
  double kinematic_soft_weight = 10.0;  // m^-4: small, the plan may start where the robot is
  Vector6 kinematic_gradient_weight = Vector6::Ones();  // selective weighting (4.3.2)

  // Torso control and path regularizer (4.1).
  TorsoControlConfig torso;

  // Solver.
  bool warm_start = true;               // start from the previous plan, else the regularizer
  int max_iterations = 30;              // SQP iterations
  double time_limit = 0.0;              // s, 0 = none
  double tolerance = 1e-5;              // step and KKT tolerance of the SQP
  double feasibility_tolerance = 1e-6;  // max constraint violation accepted as feasible
  // Elastic mode: when a QP subproblem is infeasible, the leg-reach and final-box rows it cannot
  // meet become softened rows with this weight (their units: m^2 for the kinematics, m or rad
  // for the final box) for the rest of the solve, and the plan minimizes their violation
  // (status Relaxed) instead of being dropped for the previous one. The ZMP and normal-force
  // rows are never relaxed. 0: no elastic mode.
  double elastic_weight = 1e5;
  // SLSQP's variables: knot states (false, the SQP's elimination; fast enough for tests) or the
  // coefficients of Eq. 4.5 with explicit junction equalities (true, the thesis' form).
  bool slsqp_coefficient_space = false;
  int slsqp_max_evaluations = 4000;
  double slsqp_tolerance = 1e-12;  // relative x and f tolerance of SLSQP
};

// A support phase as the plan used it (MotionPlan.support).
struct PlannedSupport {
  double start = 0.0;  // absolute time (s)
  double end = 0.0;
  std::vector<int> legs;
  std::vector<Vector3> vertices;
};

struct MotionResult {
  PiecewiseQuintic trajectory;   // the plan (or the previous one after a failure)
  PiecewiseQuintic regularizer;  // the path regularizer pi(t) on the same segments
  std::vector<PlannedSupport> support;
  SolveInfo solve;
  // True when this plan() did not produce a new plan (a failed solve, an empty horizon): the
  // trajectory is the previous plan from input.time on (or the path regularizer when there was
  // none), and the tool says so with an Event.
  bool kept_previous = false;
};

}  // namespace stride::motion
