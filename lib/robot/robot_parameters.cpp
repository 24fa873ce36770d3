#include "stride/robot/robot_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "stride/robot/configuration.hpp"
#include "stride/robot/kinematics.hpp"
#include "stride/robot/leg_inverse_kinematics.hpp"
#include "stride/robot/robot_config.hpp"
#include "stride/robot/robot_error.hpp"
#include "stride/robot/robot_model.hpp"
#include "stride/robot/urdf_loader.hpp"

namespace stride::robot {

namespace {

constexpr double kIkTolerance = 1e-7;  // m: a target closer than this is reached

// The joint whose origin is the knee (the leg's last joint) and the pitch joint before it.
int kneeBody(const Leg& leg) {
  return leg.bodies.back();
}
int pitchBody(const Leg& leg) {
  return leg.bodies.size() >= 2 ? leg.bodies[leg.bodies.size() - 2] : leg.bodies.front();
}

// Positions in the base frame of every body of the robot for joint positions q_j (level base).
KinematicsWorkspace& kinematicsAt(const RobotModel& model, KinematicsWorkspace& kin,
                                  const VectorX& q_j) {
  computeForwardKinematics(
      model, kin, makeConfiguration(model, Position3::Zero(), Quaternion::Identity(), q_j));
  return kin;
}

double segmentLength(const RobotModel& model, const Leg& leg) {
  if (leg.bodies.size() < 2) return leg.foot_offset.norm();
  return model.body(kneeBody(leg)).p_p_j.norm() + leg.foot_offset.norm();
}

}  // namespace

std::string_view toString(ParameterSource source) {
  switch (source) {
    case ParameterSource::kUrdf:
      return "urdf";
    case ParameterSource::kConfig:
      return "config";
    case ParameterSource::kDerived:
      return "derived";
    case ParameterSource::kDefault:
      return "default";
    case ParameterSource::kStream:
      return "stream";
  }
  return "derived";
}

bool legReaches(const RobotModel& model, int leg, const Position3& b_p_foot,
                const VectorX& q_leg_guess, VectorX* q_leg) {
  LegIkWorkspace ws(model);
  LegIkOptions options;
  options.tolerance = kIkTolerance;
  options.max_iterations = 200;
  const LegIkResult& r =
      computeLegInverseKinematics(model, ws, leg, b_p_foot, q_leg_guess, options);
  if (q_leg != nullptr) *q_leg = r.q_leg;
  return r.converged;
}

namespace detail {

// The derived nominal joints of one leg (robot_parameters.hpp); false when no knee branch
// reaches the target within the joint limits.
bool deriveNominalLeg(const RobotModel& model, int l, VectorX& q_leg) {
  const Leg& leg = model.leg(l);
  const int n = static_cast<int>(leg.joints.size());
  // The rule needs a pitch joint and a knee: the leg's last two joints, revolute.
  if (n < 2 || model.body(kneeBody(leg)).joint_type != JointType::kRevolute ||
      model.body(pitchBody(leg)).joint_type != JointType::kRevolute) {
    return false;
  }
  KinematicsWorkspace kin(model);
  VectorX q_j = VectorX::Zero(model.numJoints());
  for (int j = 0; j < model.numJoints(); ++j) {
    q_j(j) = std::clamp(0.0, model.jointLowerLimits()(j), model.jointUpperLimits()(j));
  }
  kinematicsAt(model, kin, q_j);
  const Position3 b_p_pitch = getBodyPose(kin, pitchBody(leg)).translation();
  const Position3 b_p_foot0 = getFootPositionBase(model, kin, l);
  const double depth = kNominalDepthFraction * segmentLength(model, leg);
  const Position3 target(b_p_pitch.x(), b_p_foot0.y(), leg.b_p_hip.z() - depth);

  // Two starting guesses, one per knee branch: pitch +a with knee -2a, and the mirror.
  bool found = false;
  double best_knee_behind = -std::numeric_limits<double>::infinity();
  for (const double a : {0.6, -0.6}) {
    VectorX guess = VectorX::Zero(n);
    if (n >= 2) {
      guess(n - 2) = a;
      guess(n - 1) = -2.0 * a;
    }
    VectorX q_sol;
    if (!legReaches(model, l, target, guess, &q_sol)) continue;
    for (int k = 0; k < n; ++k) q_j(leg.joints[k]) = q_sol(k);
    kinematicsAt(model, kin, q_j);
    const double knee_x = getBodyPose(kin, kneeBody(leg)).translation().x();
    // Prefer the knee behind the foot (the common choice when limits allow both).
    const double knee_behind = target.x() - knee_x;
    if (!found || knee_behind > best_knee_behind + 1e-9) {
      best_knee_behind = knee_behind;
      q_leg = q_sol;
      found = true;
    }
  }
  return found;
}

// Radius, along direction u from the nominal foot, of the footholds on the ground at nominal
// height that the leg reaches within its limits and within [d_min, d_max].
double reachRadius(const RobotModel& model, int l, const Position3& b_p_foot, const VectorX& q_leg,
                   const Position& u, double d_min, double d_max) {
  const Leg& leg = model.leg(l);
  LegIkWorkspace ws(model);
  LegIkOptions options;
  options.tolerance = kIkTolerance;
  options.max_iterations = 200;
  // Each solve starts from the last reached point's joints (a continuation along the ray):
  // a few iterations each instead of a solve from the stance, and it stays on the branch.
  VectorX q_reached = q_leg;
  const auto feasible = [&](double r) {
    const Position3 p(b_p_foot.x() + r * u.x(), b_p_foot.y() + r * u.y(), b_p_foot.z());
    const double d = (p - leg.b_p_hip).norm();
    if (d < d_min || d > d_max) return false;
    const LegIkResult& result = computeLegInverseKinematics(model, ws, l, p, q_reached, options);
    if (result.converged) q_reached = result.q_leg;
    return result.converged;
  };
  if (!feasible(0.0)) return 0.0;
  double lo = 0.0, hi = d_max;
  // March outwards in steps first, so a region that is not star-shaped from the foot is cut at
  // its first boundary, not at a later one the bisection might find.
  const double step = 0.02 * d_max;
  for (double r = step; r <= d_max; r += step) {
    if (!feasible(r)) {
      hi = r;
      break;
    }
    lo = r;
  }
  for (int it = 0; it < 14; ++it) {  // to 0.02 d_max / 2^14, a few micrometres
    const double mid = 0.5 * (lo + hi);
    (feasible(mid) ? lo : hi) = mid;
  }
  return lo;
}

// Pulls reflex vertices of a star-shaped polygon (vertices r_k u_k around the origin) inwards
// onto the chord of their neighbours until the polygon is convex.
std::vector<Position> convexInside(const std::vector<double>& radius) {
  const int n = static_cast<int>(radius.size());
  std::vector<Position> v(n);
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * M_PI * k / n;
    v[k] = radius[k] * Position(std::cos(a), std::sin(a));
  }
  for (int pass = 0; pass < 4 * n; ++pass) {
    bool changed = false;
    for (int k = 0; k < n; ++k) {
      const Position& a = v[(k + n - 1) % n];
      const Position& b = v[(k + 1) % n];
      const Position e = b - a;
      const Position w = v[k] - a;
      const double cross = e.x() * w.y() - e.y() * w.x();
      // Counter-clockwise around the origin: a convex vertex lies right of the chord from its
      // predecessor to its successor, a reflex one left of it.
      if (cross <= 1e-12) continue;
      // v_k = t u_k on the chord a + s e: solve t u - s e = a.
      const Position u = v[k].norm() > 0.0 ? Position(v[k].normalized()) : Position::UnitX();
      const double det = -u.x() * e.y() + u.y() * e.x();
      if (std::abs(det) < 1e-15) continue;
      const double t = (-a.x() * e.y() + a.y() * e.x()) / det;
      v[k] = std::max(t, 0.0) * u;
      changed = true;
    }
    if (!changed) break;
  }
  return v;
}

}  // namespace detail

RobotParameters resolveRobotParameters(const RobotModel& model, const RobotConfig& config) {
  RobotParameters p;
  const int legs = model.numLegs();
  p.legs.resize(legs);
  VectorX q_j = model.nominalJointPositions();
  for (int l = 0; l < legs; ++l) {
    const Leg& leg = model.leg(l);
    LegParameters& lp = p.legs[l];
    lp.segment_length = segmentLength(model, leg);
    lp.foot_radius = leg.foot_radius;
    lp.nominal_joints.resize(static_cast<Eigen::Index>(leg.joints.size()));
    if (config.nominal_stance.count(leg.name) != 0) {
      lp.nominal_source = ParameterSource::kConfig;
      for (std::size_t k = 0; k < leg.joints.size(); ++k) lp.nominal_joints(k) = q_j(leg.joints[k]);
    } else {
      lp.nominal_source = ParameterSource::kDerived;
      if (!detail::deriveNominalLeg(model, l, lp.nominal_joints)) {
        // A leg the rule does not fit (no pitch joint and knee, or a target out of reach):
        // its joints at 0 clamped into their limits, as documented.
        lp.nominal_source = ParameterSource::kDefault;
        for (std::size_t k = 0; k < leg.joints.size(); ++k) {
          const int j = leg.joints[k];
          lp.nominal_joints(k) =
              std::clamp(0.0, model.jointLowerLimits()(j), model.jointUpperLimits()(j));
        }
      }
      for (std::size_t k = 0; k < leg.joints.size(); ++k) q_j(leg.joints[k]) = lp.nominal_joints(k);
    }
  }

  KinematicsWorkspace kin(model);
  kinematicsAt(model, kin, q_j);
  double lowest = std::numeric_limits<double>::infinity();
  double hip_z = 0.0;
  for (int l = 0; l < legs; ++l) {
    p.legs[l].b_p_nominal_foot = getFootPositionBase(model, kin, l);
    lowest = std::min(lowest, p.legs[l].b_p_nominal_foot.z() - model.leg(l).foot_radius);
    hip_z += model.leg(l).b_p_hip.z();
    p.leg_length += p.legs[l].segment_length;
  }
  if (legs > 0) {
    hip_z /= legs;
    p.leg_length /= legs;
    p.nominal_base_height = -lowest;
    p.nominal_hip_height = hip_z - lowest;
  }

  p.d_min = model.legExtensionMin();
  p.d_max = model.legExtensionMax();
  p.d_min_source = config.d_min ? ParameterSource::kConfig : ParameterSource::kDerived;
  p.d_max_source = config.d_max ? ParameterSource::kConfig : ParameterSource::kDerived;
  p.friction_coefficient = model.frictionCoefficient();
  p.friction_source =
      config.friction_coefficient ? ParameterSource::kConfig : ParameterSource::kDefault;
  p.torque_limit_source = config.default_torque_limit || !config.torque_limits.empty()
                              ? ParameterSource::kConfig
                              : ParameterSource::kUrdf;
  p.velocity_limit_source = ParameterSource::kUrdf;

  // Each leg's reach polygon: the kinematic radius per direction, shrunk, made convex.
  for (int l = 0; l < legs; ++l) {
    std::vector<double> radius(kReachDirections);
    for (int k = 0; k < kReachDirections; ++k) {
      const double a = 2.0 * M_PI * k / kReachDirections;
      radius[k] = kReachStanceShare * detail::reachRadius(model, l, p.legs[l].b_p_nominal_foot,
                                                          p.legs[l].nominal_joints,
                                                          Position(std::cos(a), std::sin(a)),
                                                          p.d_min, p.d_max);
    }
    p.legs[l].reach_polygon = detail::convexInside(radius);
  }

  p.swing_apex_height = kApexPerLegLength * p.leg_length;
  p.max_swing_apex_height = kMaxApexPerLegLength * p.leg_length;
  if (p.nominal_hip_height > 0.0) {
    p.gait_period_scale = std::sqrt(p.nominal_hip_height / kReferenceHipHeight);
    p.task_frequency_scale = 1.0 / p.gait_period_scale;
    p.joint_gain_scale =
        model.totalMass() * p.nominal_hip_height / (kReferenceMass * kReferenceHipHeight);
  }
  p.fall_min_height = kFallHeightFraction * p.nominal_base_height;
  p.fall_max_tilt = kFallMaxTilt;
  return p;
}

double scaledCycleTime(const RobotParameters& parameters, double cycle_time) {
  const double scaled = cycle_time * parameters.gait_period_scale;
  return std::max(1.0, std::round(scaled / kGaitPeriodQuantum)) * kGaitPeriodQuantum;
}

std::vector<ParameterEntry> parameterEntries(const RobotModel& model) {
  const RobotParameters& p = model.parameters();
  std::vector<ParameterEntry> e;
  const auto scalar = [&](std::string name, std::string unit, double v, ParameterSource s,
                          std::string rule) {
    e.push_back({std::move(name), std::move(unit), {v}, s, std::move(rule)});
  };
  const auto fraction = [](double f) {
    std::ostringstream o;
    o << f;
    return o.str();
  };
  const ParameterSource derived = ParameterSource::kDerived;
  for (int l = 0; l < model.numLegs(); ++l) {
    const LegParameters& lp = p.legs[l];
    const std::string& leg = model.leg(l).name;
    e.push_back({leg + ".nominal_joints", "rad",
                 std::vector<double>(lp.nominal_joints.data(),
                                     lp.nominal_joints.data() + lp.nominal_joints.size()),
                 lp.nominal_source,
                 lp.nominal_source == ParameterSource::kConfig
                     ? "nominal_stance." + leg + " of the robot config"
                 : lp.nominal_source == ParameterSource::kDefault
                     ? "joints at 0 clamped into their limits (the leg cannot take the derived "
                       "stance)"
                     : "foot below the pitch joint at " + fraction(kNominalDepthFraction) +
                           " x (thigh + shank) below the hip, by inverse kinematics"});
    e.push_back({leg + ".nominal_foot",
                 "m",
                 {lp.b_p_nominal_foot.x(), lp.b_p_nominal_foot.y(), lp.b_p_nominal_foot.z()},
                 derived,
                 "foot point in the base frame at the nominal stance"});
    scalar(leg + ".segment_length", "m", lp.segment_length, derived,
           "pitch joint to knee plus knee to foot");
    scalar(leg + ".foot_radius", "m", lp.foot_radius, ParameterSource::kUrdf,
           "the foot link's collision sphere");
    std::vector<double> polygon;
    for (const Position& v : lp.reach_polygon) {
      polygon.push_back(v.x());
      polygon.push_back(v.y());
    }
    e.push_back({leg + ".reach_polygon", "m", polygon, derived,
                 "x, y pairs around the default foothold: " + fraction(kReachStanceShare) +
                     " of the ground positions the leg reaches at nominal height within its "
                     "joint limits and [d_min, d_max], made convex"});
  }
  scalar("nominal_base_height", "m", p.nominal_base_height, derived,
         "base origin above flat ground at the nominal stance, level base");
  scalar("nominal_hip_height", "m", p.nominal_hip_height, derived,
         "mean hip above flat ground at the nominal stance");
  scalar("leg_length", "m", p.leg_length, derived, "mean thigh + shank length");
  scalar(
      "d_min", "m", p.d_min, p.d_min_source,
      p.d_min_source == ParameterSource::kConfig
          ? "leg_extension.d_min of the robot config"
          : "min(" + fraction(kDefaultExtensionMinFraction) + " L, d_max / 2), L the shortest leg");
  scalar("d_max", "m", p.d_max, p.d_max_source,
         p.d_max_source == ParameterSource::kConfig
             ? "leg_extension.d_max of the robot config"
             : fraction(kDefaultExtensionMaxFraction) + " L, L the shortest leg's length at q = 0");
  scalar("swing_apex_height", "m", p.swing_apex_height, derived,
         fraction(kApexPerLegLength) + " x leg_length");
  scalar("max_swing_apex_height", "m", p.max_swing_apex_height, derived,
         fraction(kMaxApexPerLegLength) + " x leg_length");
  scalar("gait_period_scale", "1", p.gait_period_scale, derived,
         "sqrt(nominal_hip_height / " + fraction(kReferenceHipHeight) +
             " m), Froude similarity with the reference robot");
  scalar("task_frequency_scale", "1", p.task_frequency_scale, derived,
         "1 / gait_period_scale: task-space kp x s^2, kd x s");
  scalar("joint_gain_scale", "1", p.joint_gain_scale, derived,
         "mass x nominal_hip_height / (" + fraction(kReferenceMass) + " kg x " +
             fraction(kReferenceHipHeight) + " m)");
  scalar("fall_min_height", "m", p.fall_min_height, derived,
         fraction(kFallHeightFraction) + " x nominal_base_height");
  scalar("fall_max_tilt", "rad", p.fall_max_tilt, ParameterSource::kDefault,
         "base z axis from vertical");
  scalar("friction_coefficient", "1", p.friction_coefficient, p.friction_source,
         p.friction_source == ParameterSource::kConfig ? "friction_coefficient of the robot config"
                                                       : "default");
  scalar("mass", "kg", model.totalMass(), ParameterSource::kUrdf, "sum of the links' masses");
  const auto vec = [](const VectorX& v) {
    return std::vector<double>(v.data(), v.data() + v.size());
  };
  e.push_back({"torque_limits", "N m", vec(model.torqueLimits()), p.torque_limit_source,
               "per joint in joint order; <limit effort>, or the robot config's torque_limits"});
  e.push_back({"velocity_limits", "rad/s", vec(model.velocityLimits()), p.velocity_limit_source,
               "per joint in joint order; <limit velocity>"});
  for (ParameterEntry& entry : e) {
    if (p.stream_overrides.count(entry.name) != 0) entry.source = ParameterSource::kStream;
  }
  return e;
}

void applyParameterEntries(RobotModel& model, const std::vector<ParameterEntry>& entries) {
  RobotParameters& p = model.parameters_;
  const auto fail = [](const std::string& name, const std::string& why) {
    throw RobotModelError(RobotModelError::Kind::kInvalidConfig,
                          "RobotModel parameter " + name + ": " + why);
  };
  // Sets `target` from the entry's values (count checked), marking the source when it changes.
  const auto take = [&](const ParameterEntry& e, std::size_t count, double* target,
                        ParameterSource* source, double min, double max) {
    if (e.values.size() != count) {
      fail(e.name,
           "expected " + std::to_string(count) + " values, got " + std::to_string(e.values.size()));
    }
    bool changed = false;
    for (std::size_t k = 0; k < count; ++k) {
      const double v = e.values[k];
      if (!std::isfinite(v) || v < min || v > max) {
        fail(e.name, "value " + std::to_string(v) + " is not finite in [" + std::to_string(min) +
                         ", " + std::to_string(max) + "]");
      }
      changed = changed || target[k] != v;
      target[k] = v;
    }
    if (changed) {
      if (source != nullptr) *source = ParameterSource::kStream;
      p.stream_overrides.insert(e.name);
    }
  };
  const double inf = std::numeric_limits<double>::infinity();
  for (const ParameterEntry& e : entries) {
    const std::string& n = e.name;
    const std::size_t dot = n.find('.');
    if (dot != std::string::npos) {
      const int l = model.findLeg(n.substr(0, dot));
      if (l < 0) fail(n, "the robot has no leg " + n.substr(0, dot));
      const std::string key = n.substr(dot + 1);
      LegParameters& lp = p.legs[l];
      const Leg& leg = model.leg(l);
      if (key == "nominal_joints") {
        take(e, leg.joints.size(), lp.nominal_joints.data(), &lp.nominal_source, -inf, inf);
        for (std::size_t k = 0; k < leg.joints.size(); ++k) {
          const int j = leg.joints[k];
          if (lp.nominal_joints(k) < model.q_min_(j) || lp.nominal_joints(k) > model.q_max_(j)) {
            fail(n, "puts joint " + model.jointName(j) + " outside its limits");
          }
          model.q_nominal_(j) = lp.nominal_joints(k);
        }
      } else if (key == "reach_polygon") {
        if (e.values.size() < 6 || e.values.size() % 2 != 0) {
          fail(n, "expected x, y pairs of at least three vertices");
        }
        std::vector<double> flat(e.values.size(), std::numeric_limits<double>::quiet_NaN());
        if (flat.size() == 2 * lp.reach_polygon.size()) {
          for (std::size_t k = 0; k < lp.reach_polygon.size(); ++k) {
            flat[2 * k] = lp.reach_polygon[k].x();
            flat[2 * k + 1] = lp.reach_polygon[k].y();
          }
        }
        take(e, e.values.size(), flat.data(), nullptr, -10.0, 10.0);
        std::vector<Position> polygon;
        for (std::size_t k = 0; k < flat.size(); k += 2) polygon.emplace_back(flat[k], flat[k + 1]);
        // Convex and counter-clockwise, as the foothold QP needs it: every vertex on the inner
        // side of every edge (collinear vertices allowed), no repeated vertex.
        const std::size_t m = polygon.size();
        for (std::size_t k = 0; k < m; ++k) {
          const Position e = polygon[(k + 1) % m] - polygon[k];
          if (!(e.norm() > 0.0)) fail(n, "repeats a vertex");
          const Position outward = Position(e.y(), -e.x()) / e.norm();
          for (std::size_t j = 0; j < m; ++j) {
            if (outward.dot(polygon[j] - polygon[k]) > 1e-12) {
              fail(n, "must be a convex polygon with its vertices counter-clockwise");
            }
          }
        }
        lp.reach_polygon = polygon;
      } else if (key != "nominal_foot" && key != "segment_length" && key != "foot_radius") {
        fail(n, "not a robot parameter");
      }
      continue;
    }
    if (n == "d_min") {
      take(e, 1, &p.d_min, &p.d_min_source, 0.0, inf);
      model.d_min_ = p.d_min;
    } else if (n == "d_max") {
      take(e, 1, &p.d_max, &p.d_max_source, 0.0, inf);
      model.d_max_ = p.d_max;
    } else if (n == "swing_apex_height") {
      take(e, 1, &p.swing_apex_height, nullptr, 0.0, 10.0);
    } else if (n == "max_swing_apex_height") {
      take(e, 1, &p.max_swing_apex_height, nullptr, 0.0, 10.0);
    } else if (n == "gait_period_scale") {
      take(e, 1, &p.gait_period_scale, nullptr, 1e-3, 1e3);
    } else if (n == "task_frequency_scale") {
      take(e, 1, &p.task_frequency_scale, nullptr, 1e-3, 1e3);
    } else if (n == "joint_gain_scale") {
      take(e, 1, &p.joint_gain_scale, nullptr, 1e-6, 1e6);
    } else if (n == "fall_min_height") {
      take(e, 1, &p.fall_min_height, nullptr, 0.0, 100.0);
    } else if (n == "fall_max_tilt") {
      take(e, 1, &p.fall_max_tilt, nullptr, 0.0, M_PI);
    } else if (n == "friction_coefficient") {
      take(e, 1, &p.friction_coefficient, &p.friction_source, 0.0, 100.0);
      model.mu_ = p.friction_coefficient;
    } else if (n == "torque_limits") {
      take(e, model.numJoints(), model.tau_max_.data(), &p.torque_limit_source, 0.0, inf);
    } else if (n == "velocity_limits") {
      take(e, model.numJoints(), model.v_max_.data(), &p.velocity_limit_source, 0.0, inf);
    } else if (n != "nominal_base_height" && n != "nominal_hip_height" && n != "leg_length" &&
               n != "mass") {
      fail(n, "not a robot parameter");
    }
  }
  if (!(p.d_min < p.d_max)) fail("d_min", "must be below d_max");
}

}  // namespace stride::robot
