// Tests of lib/robot/robot_parameters: every derived parameter against an independent truth —
// forward kinematics for the derived stance, joint-space sampling for the reach polygons, the
// closed forms of the scalings — and the sources (URDF, config, derivation) each value reports.
#include "stride/robot/robot_parameters.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "stride/robot/kinematics.hpp"
#include "stride/robot/leg_inverse_kinematics.hpp"
#include "stride/robot/robot_error.hpp"
#include "test_robots.hpp"

namespace stride::robot {
namespace {

using testing::examplePath;

RobotModel urdfOnly(const std::string& name) {
  return loadRobotModel(readRobotDescription(examplePath(name + ".urdf"), "").urdf_text);
}
RobotModel withConfig(const std::string& name) {
  const RobotDescription d =
      readRobotDescription(examplePath(name + ".urdf"), examplePath(name + ".yaml"));
  return loadRobotModel(d.urdf_text, d.config_text);
}

// Whether a point lies inside a counter-clockwise convex polygon, within tolerance (m).
bool insidePolygon(const std::vector<Position>& polygon, const Position& p, double tolerance) {
  const int n = static_cast<int>(polygon.size());
  for (int k = 0; k < n; ++k) {
    const Position e = polygon[(k + 1) % n] - polygon[k];
    const Position outward(e.y(), -e.x());
    if (outward.normalized().dot(p - polygon[k]) > tolerance) return false;
  }
  return true;
}

double distanceToPolygon(const std::vector<Position>& polygon, const Position& p) {
  if (insidePolygon(polygon, p, 0.0)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  const int n = static_cast<int>(polygon.size());
  for (int k = 0; k < n; ++k) {
    const Position a = polygon[k], b = polygon[(k + 1) % n];
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - p).norm());
  }
  return best;
}

// The nominal stance a config gives is kept as it is and reported as the config's.
TEST(RobotParameters, ConfigStanceIsKeptAndSaysSo) {
  const RobotModel model = withConfig("anymal_class");
  const RobotParameters& p = model.parameters();
  ASSERT_EQ(p.legs.size(), 4u);
  EXPECT_EQ(p.legs[0].nominal_source, ParameterSource::kConfig);
  EXPECT_NEAR(p.legs[0].nominal_joints(1), 0.7, 1e-12);
  EXPECT_NEAR(p.legs[0].nominal_joints(2), -0.9, 1e-12);
  EXPECT_NEAR(p.legs[2].nominal_joints(1), -0.7, 1e-12);
  EXPECT_EQ(p.d_max_source, ParameterSource::kConfig);
  EXPECT_EQ(p.friction_source, ParameterSource::kConfig);
}

// Without a config the stance is derived: by forward kinematics, each foot is straight below its
// leg's pitch joint (x) at the lateral position of q = 0 (y), at the stated depth below the hip,
// with every joint inside its limits; the model's nominal joints are these.
TEST(RobotParameters, DerivedStancePutsTheFootBelowThePitchJoint) {
  for (const char* name : {"anymal_class", "small_quad"}) {
    SCOPED_TRACE(name);
    const RobotModel model = urdfOnly(name);
    const RobotParameters& p = model.parameters();
    KinematicsWorkspace kin(model);
    VectorX q_zero = VectorX::Zero(model.numJoints());
    for (int j = 0; j < model.numJoints(); ++j) {
      q_zero(j) = std::clamp(0.0, model.jointLowerLimits()(j), model.jointUpperLimits()(j));
    }
    computeForwardKinematics(
        model, kin, makeConfiguration(model, Position3::Zero(), Quaternion::Identity(), q_zero));
    for (int l = 0; l < model.numLegs(); ++l) {
      const Leg& leg = model.leg(l);
      const LegParameters& lp = p.legs[l];
      EXPECT_EQ(lp.nominal_source, ParameterSource::kDerived);
      const Position3 foot = computeLegFootPosition(model, l, lp.nominal_joints);
      const Position3 pitch = getBodyPose(kin, leg.bodies[leg.bodies.size() - 2]).translation();
      const Position3 foot0 = getFootPositionBase(model, kin, l);
      EXPECT_NEAR(foot.x(), pitch.x(), 1e-6);
      EXPECT_NEAR(foot.y(), foot0.y(), 1e-6);
      EXPECT_NEAR(leg.b_p_hip.z() - foot.z(), kNominalDepthFraction * lp.segment_length, 1e-6);
      for (std::size_t k = 0; k < leg.joints.size(); ++k) {
        const int j = leg.joints[k];
        EXPECT_GE(lp.nominal_joints(k), model.jointLowerLimits()(j));
        EXPECT_LE(lp.nominal_joints(k), model.jointUpperLimits()(j));
        EXPECT_EQ(model.nominalJointPositions()(j), lp.nominal_joints(k));
      }
      EXPECT_NEAR((lp.b_p_nominal_foot - foot).norm(), 0.0, 1e-9);
    }
  }
}

// The derivation reproduces the hand-tuned stance of the reference robot: ANYmal's config puts
// the feet 0.486 m below the hips with HFE = +-0.7 and KFE = -+0.9; the derived stance is on
// the same knee branches within 0.1 rad.
TEST(RobotParameters, DerivedStanceIsCloseToTheReferenceRobotsConfig) {
  const RobotModel derived = urdfOnly("anymal_class");
  const RobotModel tuned = withConfig("anymal_class");
  for (int l = 0; l < derived.numLegs(); ++l) {
    const VectorX& a = derived.parameters().legs[l].nominal_joints;
    const VectorX& b = tuned.parameters().legs[l].nominal_joints;
    for (int k = 1; k < 3; ++k) EXPECT_NEAR(a(k), b(k), 0.1) << "leg " << l << " joint " << k;
  }
  EXPECT_NEAR(derived.parameters().nominal_hip_height, tuned.parameters().nominal_hip_height, 0.02);
}

// Base and hip heights: the closed form from the foot positions and radii (feet on z = 0).
TEST(RobotParameters, NominalHeightsPutTheFeetOnTheGround) {
  const RobotModel model = withConfig("anymal_class");
  const RobotParameters& p = model.parameters();
  KinematicsWorkspace kin(model);
  computeForwardKinematics(model, kin, nominalConfiguration(model));
  for (int l = 0; l < model.numLegs(); ++l) {
    EXPECT_NEAR(getFootPositionWorld(model, kin, l).z() - model.leg(l).foot_radius, 0.0, 1e-9);
    EXPECT_NEAR(getHipPositionWorld(model, kin, l).z(), p.nominal_hip_height, 1e-9);
  }
  EXPECT_NEAR(nominalConfiguration(model)(2), p.nominal_base_height, 1e-12);
  // The reference robot's scales are exactly 1: its runs are those the gains were tuned on.
  EXPECT_EQ(p.gait_period_scale, 1.0);
  EXPECT_EQ(p.task_frequency_scale, 1.0);
  EXPECT_EQ(p.joint_gain_scale, 1.0);
  EXPECT_NEAR(p.swing_apex_height, 0.10, 1e-15);
  EXPECT_DOUBLE_EQ(scaledCycleTime(p, 0.8), 0.8);
}

// Froude similarity: T ~ sqrt(h), task frequencies ~ 1 / sqrt(h), joint gains ~ m h; the fall
// height a fixed share of the base height; the cycle rounded to whole quanta.
TEST(RobotParameters, ScalingsFollowTheirClosedForms) {
  const RobotModel model = urdfOnly("small_quad");
  const RobotParameters& p = model.parameters();
  const double h = p.nominal_hip_height;
  EXPECT_NEAR(p.gait_period_scale, std::sqrt(h / kReferenceHipHeight), 1e-12);
  EXPECT_NEAR(p.task_frequency_scale * p.gait_period_scale, 1.0, 1e-12);
  EXPECT_NEAR(p.joint_gain_scale, model.totalMass() * h / (kReferenceMass * kReferenceHipHeight),
              1e-12);
  EXPECT_NEAR(p.fall_min_height, kFallHeightFraction * p.nominal_base_height, 1e-12);
  EXPECT_NEAR(p.swing_apex_height, kApexPerLegLength * p.leg_length, 1e-12);
  const double cycle = scaledCycleTime(p, 0.8);
  EXPECT_NEAR(cycle, 0.8 * p.gait_period_scale, 0.5 * kGaitPeriodQuantum + 1e-12);
  EXPECT_NEAR(std::remainder(cycle, kGaitPeriodQuantum), 0.0, 1e-12);
  EXPECT_LT(p.gait_period_scale, 1.0);  // a smaller robot steps faster
}

// The reach polygon is inside what the leg reaches: every point of its boundary, grown back by
// 1 / kReachStanceShare, is reached by inverse kinematics within the joint limits (checked by
// forward kinematics) and within [d_min, d_max].
TEST(RobotParameters, ReachPolygonHoldsNoPointTheLegCannotReach) {
  for (const char* name : {"anymal_class", "small_quad"}) {
    SCOPED_TRACE(name);
    const RobotModel model = urdfOnly(name);
    const RobotParameters& p = model.parameters();
    for (int l = 0; l < model.numLegs(); ++l) {
      const LegParameters& lp = p.legs[l];
      ASSERT_EQ(static_cast<int>(lp.reach_polygon.size()), kReachDirections);
      const int n = kReachDirections;
      for (int k = 0; k < n; ++k) {
        for (double t : {0.0, 0.25, 0.5, 0.75}) {
          const Position v = (1 - t) * lp.reach_polygon[k] + t * lp.reach_polygon[(k + 1) % n];
          const Position3 target =
              lp.b_p_nominal_foot + Position3(v.x(), v.y(), 0.0) / kReachStanceShare * (1.0 - 1e-6);
          VectorX q;
          ASSERT_TRUE(legReaches(model, l, target, lp.nominal_joints, &q)) << "leg " << l;
          EXPECT_LT((computeLegFootPosition(model, l, q) - target).norm(), 1e-6);
          const double d = (target - model.leg(l).b_p_hip).norm();
          EXPECT_GE(d, p.d_min - 1e-9);
          EXPECT_LE(d, p.d_max + 1e-9);
        }
      }
    }
  }
}

// ... and holds nearly all of it: foot positions sampled uniformly from the joint limits that
// land on the ground plane at nominal height within [d_min, d_max], on the stance's knee branch,
// lie inside the grown polygon or within 10 % of its radius of it (a 16-gon's chords, the
// corners that joint limits cut and the convex hull's pulled-in vertices), and 95 % of them
// within 2 cm.
TEST(RobotParameters, ReachPolygonHoldsTheSampledReachableFootPositions) {
  std::mt19937 rng(7);
  for (const char* name : {"anymal_class", "small_quad"}) {
    SCOPED_TRACE(name);
    const RobotModel model = urdfOnly(name);
    const RobotParameters& p = model.parameters();
    for (int l = 0; l < model.numLegs(); ++l) {
      const Leg& leg = model.leg(l);
      const LegParameters& lp = p.legs[l];
      std::vector<Position> grown;
      double radius = 0.0;
      for (const Position& v : lp.reach_polygon) {
        grown.push_back(v / kReachStanceShare);
        radius = std::max(radius, grown.back().norm());
      }
      const double knee_sign = lp.nominal_joints(2);
      int checked = 0, near = 0;
      for (int s = 0; s < 200000 && checked < 300; ++s) {
        VectorX q(3);
        for (int k = 0; k < 3; ++k) {
          const int j = leg.joints[k];
          q(k) = std::uniform_real_distribution<double>(model.jointLowerLimits()(j),
                                                        model.jointUpperLimits()(j))(rng);
        }
        if (q(2) * knee_sign <= 0.0) continue;  // the other knee branch
        const Position3 foot = computeLegFootPosition(model, l, q);
        if (std::abs(foot.z() - lp.b_p_nominal_foot.z()) > 0.002) continue;
        const double d = (foot - leg.b_p_hip).norm();
        if (d < p.d_min || d > p.d_max) continue;
        const Position offset = (foot - lp.b_p_nominal_foot).head<2>();
        ++checked;
        const double distance = distanceToPolygon(grown, offset);
        if (distance < 0.02) ++near;
        EXPECT_LT(distance, 0.1 * radius) << "leg " << l << " at " << offset.transpose();
      }
      EXPECT_GT(checked, 50) << "leg " << l;
      EXPECT_GE(near, 0.95 * checked) << "leg " << l;
    }
  }
}

// The table names every value with a source and as many values as it says.
TEST(RobotParameters, EntriesCarryEveryValueWithItsSource) {
  const RobotModel model = withConfig("small_quad");
  const std::vector<ParameterEntry> entries = parameterEntries(model);
  const auto find = [&](const std::string& name) -> const ParameterEntry* {
    for (const ParameterEntry& e : entries) {
      if (e.name == name) return &e;
    }
    return nullptr;
  };
  ASSERT_NE(find("LF.nominal_joints"), nullptr);
  EXPECT_EQ(find("LF.nominal_joints")->source, ParameterSource::kConfig);
  EXPECT_EQ(find("LF.nominal_joints")->values.size(), 3u);
  ASSERT_NE(find("LF.reach_polygon"), nullptr);
  EXPECT_EQ(find("LF.reach_polygon")->values.size(), 2u * kReachDirections);
  ASSERT_NE(find("torque_limits"), nullptr);
  EXPECT_EQ(find("torque_limits")->source, ParameterSource::kConfig);
  EXPECT_EQ(find("torque_limits")->values.size(), static_cast<std::size_t>(model.numJoints()));
  ASSERT_NE(find("gait_period_scale"), nullptr);
  EXPECT_EQ(find("gait_period_scale")->source, ParameterSource::kDerived);
  ASSERT_NE(find("friction_coefficient"), nullptr);
  EXPECT_DOUBLE_EQ(find("friction_coefficient")->values[0], 0.6);
  for (const ParameterEntry& e : entries) {
    EXPECT_FALSE(e.values.empty()) << e.name;
    for (double v : e.values) EXPECT_FALSE(std::isnan(v)) << e.name;
  }
}

// A RobotModel frame's values replace the resolved ones where they differ, and say so; the
// model's own accessors follow; values that are not parameters or out of range are errors.
TEST(RobotParameters, FrameEntriesOverrideTheResolvedValues) {
  for (const char* name : {"anymal_class", "small_quad"}) {
    RobotModel own = urdfOnly(name);  // derived polygons may have collinear vertices
    applyParameterEntries(own, parameterEntries(own));  // the writer's values change nothing
    for (const ParameterEntry& e : parameterEntries(own)) {
      EXPECT_NE(e.source, ParameterSource::kStream) << name << " " << e.name;
    }
  }
  RobotModel model = withConfig("anymal_class");
  applyParameterEntries(model, {{"d_max", "m", {0.55}, ParameterSource::kStream, ""},
                                {"LF.nominal_joints", "rad", {0.1, 0.6, -1.0}, {}, ""},
                                {"gait_period_scale", "1", {0.9}, {}, ""}});
  EXPECT_EQ(model.legExtensionMax(), 0.55);
  EXPECT_EQ(model.parameters().d_max_source, ParameterSource::kStream);
  EXPECT_EQ(model.nominalJointPositions()(model.leg(0).joints[0]), 0.1);
  EXPECT_EQ(model.parameters().legs[0].nominal_source, ParameterSource::kStream);
  EXPECT_EQ(model.parameters().gait_period_scale, 0.9);
  for (const ParameterEntry& e : parameterEntries(model)) {
    const bool edited =
        e.name == "d_max" || e.name == "LF.nominal_joints" || e.name == "gait_period_scale";
    EXPECT_EQ(e.source == ParameterSource::kStream, edited) << e.name;
  }
  EXPECT_THROW(applyParameterEntries(model, {{"no_such", "m", {1.0}, {}, ""}}), RobotModelError);
  EXPECT_THROW(applyParameterEntries(model, {{"d_max", "m", {std::nan("")}, {}, ""}}),
               RobotModelError);
  EXPECT_THROW(applyParameterEntries(model, {{"LF.nominal_joints", "rad", {0, 9, 0}, {}, ""}}),
               RobotModelError);  // outside the joint limits
  EXPECT_THROW(
      applyParameterEntries(model, {{"LF.reach_polygon", "m", {0, 0, 0, 1, 1, 0}, {}, ""}}),
      RobotModelError);  // clockwise
}

}  // namespace
}  // namespace stride::robot
