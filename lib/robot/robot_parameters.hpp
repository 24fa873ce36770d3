#pragma once
// Every robot-dependent number the planners, the controller and the simulator's fall detector
// use, resolved once per robot, in one place: from the URDF, else the robot config, else a
// derivation from the model's kinematics and inertias. Each value keeps its source, so that
// `frames robot URDF` can print it and the RobotModel frame can record what a run used.
//
// The derivations (README.md, "Robot parameters", has the reasoning):
// - nominal stance: for each leg the config does not give, the joint positions that put the foot
//   point straight below the leg's pitch joint, at a depth below the hip of
//   kNominalDepthFraction x (thigh + shank length), with no abduction (the lateral offset the leg
//   has at q = 0), found by the leg's inverse kinematics on the knee branch the joint limits
//   allow (knee behind the foot when both are allowed); a leg that cannot take it keeps its
//   joints at 0 clamped into their limits (source kDefault);
// - nominal base and hip heights: above flat ground, feet (spheres) touching it, base level;
// - reach region of the footholds: the convex polygon, around the nominal foot, of the foot
//   positions on the ground at nominal height that the leg reaches within its joint limits and
//   within [d_min, d_max] (Eq. 4.22), shrunk by kReachStanceShare for the tracking error and
//   the body's sway (the foothold QP also keeps the foot in reach over the stance that follows,
//   lib/foothold); one polygon per leg;
// - swing apex scaled by leg length, gait period by Froude similarity (T ~ sqrt(h / g)), the
//   whole-body controller's task-space gains (1/s^2, 1/s) by the same similarity (frequencies
//   ~ sqrt(g / h)), joint-space gains (N m/rad) by m g h, fall height from the nominal base height.
// The reference values below are those of the ANYmal-class robot the gait files, the swing
// apex and the gains were tuned on, so that robot's scales are 1.
#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "stride/common/types.hpp"

namespace stride::robot {

class RobotModel;
struct RobotConfig;

// Where a value came from: the URDF, the robot config, a derivation from the model, a
// documented constant, or a RobotModel frame that carried it (an override).
enum class ParameterSource : std::uint8_t { kUrdf, kConfig, kDerived, kDefault, kStream };
std::string_view toString(ParameterSource source);

// Design constants of the derivations (README.md, "Robot parameters").
inline constexpr double kNominalDepthFraction = 0.78;  // foot depth / (thigh + shank)
inline constexpr double kReachStanceShare = 0.9;       // share of the kinematic reach kept
inline constexpr int kReachDirections = 16;            // vertices of the reach polygon
inline constexpr double kFallHeightFraction = 0.3;     // of the nominal base height
inline constexpr double kFallMaxTilt = 1.0;            // rad, base z axis from vertical
// The reference robot (ANYmal class, examples/robots/anymal_class with its config): the
// gait files' cycle times, the swing apex and the controller's gains were tuned on it. Its
// values to the last digit, so that its scales are exactly 1 and its runs stay as they were.
inline constexpr double kReferenceHipHeight = 0.5169449852286546;        // m, hip above the ground
inline constexpr double kReferenceLegLength = 0.609538838505952;         // m, thigh + shank
inline constexpr double kReferenceMass = 30.399999999999995;             // kg, its links' masses
inline constexpr double kApexPerLegLength = 0.10 / kReferenceLegLength;  // swing apex
inline constexpr double kMaxApexPerLegLength = 0.40 / kReferenceLegLength;
// Scaled cycle times are rounded to this (a whole number of control ticks at 100-400 Hz).
inline constexpr double kGaitPeriodQuantum = 0.01;  // s

struct LegParameters {
  VectorX nominal_joints;  // hip to foot, rad (or m)
  ParameterSource nominal_source = ParameterSource::kDerived;
  Position3 b_p_nominal_foot = Position3::Zero();  // foot point, base frame, nominal stance
  double segment_length = 0.0;  // m, thigh + shank: the distances pitch joint-knee-foot
  double foot_radius = 0.0;     // m, the foot's collision sphere (URDF), 0 if none
  // Reach polygon of the leg's footholds (m): counter-clockwise xy offsets, in the base frame
  // of a level base, from the nominal foot (the default foothold), kReachDirections vertices.
  std::vector<Position> reach_polygon;
};

struct RobotParameters {
  std::vector<LegParameters> legs;   // model leg order
  double nominal_base_height = 0.0;  // m, base origin above flat ground, nominal stance
  double nominal_hip_height = 0.0;   // m, mean hip (first leg joint) above the ground
  double leg_length = 0.0;           // m, mean segment_length: the scale of the geometry
  double d_min = 0.0, d_max = 0.0;   // m, Eq. 4.22
  ParameterSource d_min_source = ParameterSource::kDerived;
  ParameterSource d_max_source = ParameterSource::kDerived;
  double swing_apex_height = 0.0;       // m, above the higher of lift-off and touch-down
  double max_swing_apex_height = 0.0;   // m, the apex is never raised beyond this
  double gait_period_scale = 1.0;       // gait files' cycle times are multiplied by this
  double task_frequency_scale = 1.0;    // task-space kp x scale^2, kd x scale
  double joint_gain_scale = 1.0;        // joint-space kp, kd x scale
  double fall_min_height = 0.0;         // m, base origin above the terrain under it
  double fall_max_tilt = kFallMaxTilt;  // rad
  double friction_coefficient = 0.0;
  ParameterSource friction_source = ParameterSource::kDerived;
  ParameterSource torque_limit_source = ParameterSource::kUrdf;
  ParameterSource velocity_limit_source = ParameterSource::kUrdf;
  std::set<std::string> stream_overrides;  // entry names a RobotModel frame changed
};

// One named value of the table `frames robot` prints and the RobotModel frame carries.
struct ParameterEntry {
  std::string name;  // e.g. "nominal_base_height", "LF.nominal_joints", "reach_polygon"
  std::string unit;  // "m", "rad", "1", "N m", ...
  std::vector<double> values;
  ParameterSource source = ParameterSource::kDerived;
  std::string rule;  // how it was found, one line
};

// Resolves every parameter of `model` as loaded with `config` (urdf_loader.cpp calls this once;
// model.parameters() holds the result).
RobotParameters resolveRobotParameters(const RobotModel& model, const RobotConfig& config);

// A gait file's cycle time for this robot: cycle_time x gait_period_scale, rounded to
// kGaitPeriodQuantum (at least one quantum).
double scaledCycleTime(const RobotParameters& parameters, double cycle_time);

// The resolved parameters as a table, in the documentation's order.
std::vector<ParameterEntry> parameterEntries(const RobotModel& model);

// Takes the values of a RobotModel frame's parameters (a record, or a hand-edited stream) into
// the model: a value that differs from the resolved one replaces it and its source becomes
// kStream. Entries that only record a derivation's inputs (nominal_foot, segment_length,
// foot_radius, nominal heights, leg_length, mass) are not read: they follow from the URDF.
// Throws RobotModelError (kInvalidConfig) naming the entry on an unknown name, a wrong count
// of values, a value that is not finite or out of range.
void applyParameterEntries(RobotModel& model, const std::vector<ParameterEntry>& entries);

// The foot depth, nominal joints and reach polygon derivations, public for the tests.
// Joint positions of `leg` that put its foot at `b_p_foot` (base frame) on the knee branch of
// the nominal stance; false when unreachable within the joint limits.
bool legReaches(const RobotModel& model, int leg, const Position3& b_p_foot,
                const VectorX& q_leg_guess, VectorX* q_leg = nullptr);

}  // namespace stride::robot
