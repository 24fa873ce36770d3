#pragma once
// The evaluation of one recorded run (a `simulate --record` file): did the robot fall, did it
// reach the goal, how well it tracked the commanded velocity, how far the ZMP of the executed
// motion (Eq. 4.19, Eq. 4.20) and the centre of pressure stayed inside the support polygon, how
// many accepted plans had a ZMP outside theirs, the hip-to-foot distances against the limits of
// Eq. 4.22, how fast the feet's contact points slid, and (records made with --timing) the
// per-stage compute time. README.md defines every number precisely; frames(1) `report` prints them.
//
// Usage: feed the frames of a record in stream order to add(), then call finish(). No I/O: the
// caller reads the frames. The robot comes from the record's RobotModel frame (or setRobot()).
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "stride/common/types.hpp"
#include "stride/io/frame.hpp"
#include "stride/report/scenario_info.hpp"
#include "stride/report/stage_timing.hpp"
#include "stride/robot/robot_model.hpp"

namespace stride::report {

struct ReportOptions {
  // Fall limits when neither the record's scenario Event nor `scenario` gives them (simulate's
  // defaults, lib/sim FallLimits).
  double fall_min_height = 0.15;  // m, base origin above the ground under the feet in contact
  double fall_max_tilt = 1.0;     // rad
  // Seconds after each VelocityCommand left out of vel_rms (the robot accelerating to it).
  double settle_time = 1.0;
  // The scenario when the record has no scenario Event (frames report --scenario FILE).
  std::optional<ScenarioInfo> scenario;
  // Keep one TickSample per RobotState (frames report --series).
  bool keep_series = false;
  // slip_max and zmp_margin_min leave out this long after the first RobotState: simulate drops
  // the robot from 1 mm, and the first foot down slides a few tenths of a millimetre as it
  // lands (up to 0.5 m/s over 2-3 ticks; the old foot-centre measure's 0.263 m/s of every run)
  // while the landing's accelerations put the executed ZMP up to 0.4 m off the feet.
  double startup_time = 0.1;  // s
  // The executed ZMP's CoM acceleration and angular acceleration: central differences over
  // this time either side of the tick (a shorter one amplifies the impacts of touch-down).
  double zmp_difference_time = 0.02;  // s
  // zmp_violations: a plan's ZMP, sampled every plan_sample_interval over the plan, more than
  // zmp_tolerance outside a support polygon of >= 3 vertices, or more than zmp_line_band from
  // a line (two feet) or point support (one foot), or a normal force <= 0.
  double plan_sample_interval = 0.01;  // s (100 Hz)
  double zmp_tolerance = 0.01;         // m
  double zmp_line_band = 0.01;         // m
};

// One RobotState's derived values (frames report --series); NaN where not defined.
struct TickSample {
  double stamp = 0.0;
  std::uint64_t seq = 0;
  Position3 base = Position3::Zero();         // base origin in W, m
  Position3 com = Position3::Zero();          // centre of mass in W, m (NaN without a robot model)
  double roll = 0.0, pitch = 0.0, yaw = 0.0;  // rad, w_R_b = Rz(yaw) Ry(pitch) Rx(roll)
  Vector3 v_heading = Vector3::Zero();        // measured base velocity in the heading frame, m/s
  double omega_z = 0.0;                       // measured yaw rate, rad/s
  double cmd_v_x = 0.0, cmd_v_y = 0.0, cmd_omega_z = 0.0;  // commanded (NaN before any)
  bool in_vel_rms = false;                                 // this tick counts in vel_rms
  double height = 0.0;              // base above the ground estimate, m (NaN when unknown)
  std::vector<double> hip_foot;     // per leg, m (NaN without a robot model)
  std::vector<bool> contact;        // per leg, measured
  std::vector<double> slip;         // per leg: tangential speed of the contact point, m/s
  Position cop = Position::Zero();  // measured centre of pressure, W (m)
  double cop_margin = 0.0;          // m (NaN when no foot pushes)
  Position zmp = Position::Zero();  // ZMP of the executed motion, x, y in W (m)
  double zmp_margin = 0.0;          // m (NaN: no robot model, no contact or the ends of the record)
};

struct Report {
  std::optional<std::string> scenario;  // name, from the scenario Event or ReportOptions
  std::optional<bool> success;          // nullopt: the record cannot tell (README.md)
  bool fell = false;
  std::string fell_reason;               // one line: the Event's text or the criterion that fired
  std::optional<double> fell_time;       // s, first tick that fell
  std::uint64_t ticks = 0;               // RobotState frames
  double sim_time = 0.0;                 // s, last minus first RobotState stamp
  double distance = 0.0;                 // m, horizontal, first to last base position
  std::optional<double> vel_rms;         // m/s
  std::optional<double> yaw_rate_rms;    // rad/s
  std::optional<double> zmp_margin_min;  // m, executed motion
  std::uint64_t motion_plans = 0;        // MotionPlan frames (the plans com-plan accepted)
  std::uint64_t zmp_violations = 0;      // of those, plans with a ZMP or normal-force violation
  std::optional<double> zmp_violation_first;  // s, the sample time of the first violation
  // Plans with a violation in the time they were in force: from their start until the next
  // MotionPlan (the last one: until the last RobotState), what wbc-step tracked of them.
  std::uint64_t zmp_violations_tracked = 0;
  std::optional<double> cop_margin_min;         // m
  std::optional<double> hip_foot_min;           // m, over legs in contact
  std::optional<double> hip_foot_max;           // m
  std::uint64_t hip_foot_violations = 0;        // (tick, leg in contact) outside [d_min, d_max]
  std::optional<double> d_min, d_max;           // m, the robot model's Eq. 4.22 limits
  std::optional<double> slip_max;               // m/s, contact point's tangential speed
  std::optional<double> slip_max_time;          // s, the tick of slip_max
  std::map<std::string, std::uint64_t> events;  // Event code -> count
  // Only for records with compute_time (--timing).
  std::optional<double> rtf;          // sim_time / the run's wall-clock time (simulate's run_time)
  std::optional<double> compute_rtf;  // sim_time / compute time of all stages
  std::map<std::string, StageTime> stage_ms;  // per Frame.source
};

class RecordEvaluator {
 public:
  explicit RecordEvaluator(ReportOptions options = {});
  ~RecordEvaluator();
  RecordEvaluator(const RecordEvaluator&) = delete;
  RecordEvaluator& operator=(const RecordEvaluator&) = delete;

  // Uses this robot instead of the record's RobotModel frames.
  void setRobot(const robot::RobotModel& model);
  // The next frame of the record. Throws std::invalid_argument when a frame contradicts the
  // robot model (joint or foot counts) or a scenario Event is malformed, and
  // robot::RobotModelError for a RobotModel frame the loader rejects.
  void add(const io::Frame& frame);
  Report finish() const;
  // One sample per RobotState, with options.keep_series.
  const std::vector<TickSample>& series() const;
  // Leg names (from the robot model; "leg0", ... without one).
  std::vector<std::string> legNames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stride::report
