// Foothold generation (chapter 3) against closed forms: on flat ground at zero velocity the
// footholds are the default stance; a commanded velocity moves them by exactly Eq. 3.1's
// feed-forward term and a velocity error by Eq. 3.2's feedback term; with an unsafe strip no
// optimized foothold comes within the safety margin of it and a foot within d_crit steps beyond
// it (Eq. 3.6); the reach constraints hold in every solution (invariant over random inputs);
// a foothold on a cell the map has not seen takes the lower of two closed-form guesses.
#include "stride/foothold/foothold_generator.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "foothold_test_util.hpp"

namespace stride::foothold {
namespace {

constexpr double kTight = 1e-12;

FootholdParams defaultParams() {
  return FootholdParams{};
}

TEST(FootholdGenerator, FlatGroundZeroVelocityGivesTheDefaultStance) {
  test::TestMap map(0.02, 100, 100, -1.0, -1.0);
  const TerrainMap view = map.view();
  for (const TerrainMap* m : {static_cast<const TerrainMap*>(nullptr), &view}) {
    FootholdGenerator generator(4, defaultParams());
    const FootholdInput in = test::standingInput(0.0, 0.0, 0.0);
    const FootholdResult& result = generator.compute(in, m);
    EXPECT_EQ(result.terrain, m != nullptr);
    EXPECT_EQ(result.solve.status, qp::QpStatus::kOptimal);
    EXPECT_TRUE(result.plane_position.isZero(kTight));
    EXPECT_TRUE(result.plane_orientation.isApprox(Quaternion::Identity(), kTight));
    for (int i = 0; i < 4; ++i) {
      const Vector3 under_hip(in.p_w_hip(0, i), in.p_w_hip(1, i), 0.0);
      const LegFoothold& leg = result.legs[i];
      EXPECT_TRUE(leg.nominal.isApprox(under_hip, kTight)) << leg.nominal.transpose();
      EXPECT_LT((leg.lip - under_hip).norm(), kTight);
      EXPECT_LT((leg.corrected - under_hip).norm(), kTight);
      EXPECT_LT((leg.optimized - under_hip).norm(), 1e-10);
      EXPECT_TRUE(leg.edge.array().isNaN().all());
      EXPECT_FALSE(leg.step_over);
      EXPECT_TRUE(leg.normal.isApprox(Vector3::UnitZ()));
      EXPECT_DOUBLE_EQ(leg.touchdown_time, 1.0);
    }
  }
}

TEST(FootholdGenerator, CommandedVelocityMovesFootholdsByTheFeedForwardTerm) {
  // Eq. 3.1 in P = heading frame of a yawed robot: r_FF - r_Def = w_FF ([v_x, v_y] +
  // omega_z e_z x r_BEE), with w_FF = 0.5 stance duration and r_BEE = r_Def - base.
  const double yaw = 0.6, stance = 0.4, w_ff = 0.5 * stance;
  const double vx = 0.4, vy = -0.15, wz = 0.7;
  const Matrix3 R = Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
  FootholdGenerator generator(4, defaultParams());
  FootholdInput in = test::standingInput(0.3, -0.2, yaw, stance);
  in.command << vx, vy, wz;
  in.v_w_base = R * Vector3(vx, vy, 0.0);  // measured = desired: no feedback
  const FootholdResult& result = generator.compute(in, nullptr);
  for (int i = 0; i < 4; ++i) {
    const LegFoothold& leg = result.legs[i];
    const Vector3 r_bee = R.transpose() * (leg.nominal - Vector3(0.3, -0.2, 0.0));  // in P
    const Vector3 expected_p = w_ff * (Vector3(vx, vy, 0.0) + Vector3(0.0, 0.0, wz).cross(r_bee));
    EXPECT_LT((leg.lip - leg.nominal - R * expected_p).norm(), kTight) << "leg " << i;
    EXPECT_LT((leg.feedforward - leg.lip).norm(), kTight);
    // Inside the reach polygon and tracked by the QP: optimized = LIP on the first tick.
    EXPECT_LT((leg.optimized - leg.lip).norm(), 1e-10);
  }
}

TEST(FootholdGenerator, VelocityErrorMovesFootholdsByTheFeedbackTerm) {
  // Eq. 3.2: r_FB = w_FB sqrt(h / g) (v - v_desired), h = hip height above the plane = 0.5 m.
  FootholdParams params;
  params.feedback_gain = 0.8;
  FootholdGenerator generator(4, params);
  FootholdInput in = test::standingInput(0.0, 0.0, 0.0);
  in.command << 0.3, 0.0, 0.0;
  in.v_w_base << 0.45, -0.1, 0.0;
  const FootholdResult& result = generator.compute(in, nullptr);
  const Vector3 expected = 0.8 * std::sqrt(0.5 / kGravity) * Vector3(0.45 - 0.3, -0.1, 0.0);
  for (int i = 0; i < 4; ++i) {
    const LegFoothold& leg = result.legs[i];
    EXPECT_LT((leg.lip - leg.feedforward - expected).norm(), kTight) << "leg " << i;
    EXPECT_LT((leg.feedforward - leg.nominal - Vector3(0.5 * 0.4 * 0.3, 0, 0)).norm(), kTight);
  }
}

TEST(FootholdGenerator, ReachConstraintsHoldInEverySolution) {
  // Invariant over random states, commands (up to far outside the reach) and ticks in a row,
  // checked with an independent point-in-polygon test around each default foothold (here the
  // projected hip: no default offset, touch-down at the tick).
  test::TestMap map(0.02, 150, 150, -1.5, -1.5);
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  map.forEachCell([&](std::size_t i, const Position& c) {
    if (std::sin(7.0 * c.x()) * std::cos(5.0 * c.y()) > 0.6) map.score[i] = 0.0f;
  });
  const TerrainMap view = map.view();
  for (bool terrain : {false, true}) {
    FootholdParams params;
    params.use_terrain = terrain;
    FootholdGenerator generator(4, params);
    const std::vector<Position> polygon = octagonReachPolygon(0.2);
    for (int tick = 0; tick < 400; ++tick) {
      FootholdInput in = test::standingInput(0.3 * u(rng), 0.3 * u(rng), 3.0 * u(rng),
                                             0.2 + 0.3 * std::abs(u(rng)),
                                             Vector3(0.1 * u(rng), 0.1 * u(rng), 0.0));
      in.command << 2.0 * u(rng), 2.0 * u(rng), 2.0 * u(rng);
      in.v_w_base << 2.0 * u(rng), 2.0 * u(rng), 0.0;
      for (int i = 0; i < 4; ++i) in.contact(i) = u(rng) > -0.3;
      const FootholdResult& result = generator.compute(in, &view);
      ASSERT_EQ(result.solve.status, qp::QpStatus::kOptimal) << "tick " << tick;
      EXPECT_LE(result.solve.max_violation, 1e-9);
      const VirtualPlane& plane = generator.plane();
      for (int i = 0; i < 4; ++i) {
        const Position hip_p = plane.toPlane(plane.projectVertically(in.p_w_hip.col(i).head<2>()));
        const Position xi =
            plane.toPlane(plane.projectVertically(result.legs[i].optimized.head<2>()));
        EXPECT_TRUE(test::insidePolygon(polygon, hip_p, xi, 1e-9))
            << "tick " << tick << " leg " << i;
      }
    }
  }
}

TEST(FootholdGenerator, DefaultFootholdIsUnderTheHipWhereTheCommandTakesItByTouchDown) {
  // A touch-down 0.4 s ahead: r_Def lies under the hip moved rigidly with the base at the
  // commanded twist for 0.4 s, against a small-step Euler integration of the unicycle (an
  // independent reference); r_FF - r_Def is still Eq. 3.1 with r_BEE from the moved base.
  // Before the fix, r_Def was under the hip now (lagging the command by v t_lead).
  const double lead = 0.4, stance = 0.4, w_ff = 0.5 * stance;
  for (const double wz : {0.0, 0.8}) {
    const double vx = 0.3, vy = 0.1, yaw = 0.5;
    const Matrix3 R = Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
    FootholdGenerator generator(4, defaultParams());
    FootholdInput in = test::standingInput(0.2, -0.1, yaw, stance);
    in.time = in.touchdown_time(0) - lead;
    in.command << vx, vy, wz;
    in.v_w_base = R * Vector3(vx, vy, 0.0);  // measured = desired: no feedback
    // The base pose after `lead` seconds of the commanded twist (heading-frame velocity).
    Vector3 p = in.p_w_base;
    double psi = yaw;
    const int steps = 100000;
    for (int k = 0; k < steps; ++k) {
      const double dt = lead / steps;
      const double psi_mid = psi + 0.5 * wz * dt;
      p += dt * Vector3(std::cos(psi_mid) * vx - std::sin(psi_mid) * vy,
                        std::sin(psi_mid) * vx + std::cos(psi_mid) * vy, 0.0);
      psi += wz * dt;
    }
    const Matrix3 R_td = Eigen::AngleAxisd(psi, Vector3::UnitZ()).toRotationMatrix();
    const FootholdResult& result = generator.compute(in, nullptr);
    const Matrix3X hips = test::hipOffsets();
    for (int i = 0; i < 4; ++i) {
      const LegFoothold& leg = result.legs[i];
      const Vector3 hip_td = p + R_td * hips.col(i);
      EXPECT_LT((leg.nominal - Vector3(hip_td.x(), hip_td.y(), 0.0)).norm(), 1e-9)
          << "leg " << i << " wz " << wz << ": " << leg.nominal.transpose();
      const Vector3 r_bee = R.transpose() * (leg.nominal - Vector3(p.x(), p.y(), 0.0));  // P
      const Vector3 expected_p = w_ff * (Vector3(vx, vy, 0.0) + Vector3(0.0, 0.0, wz).cross(r_bee));
      EXPECT_LT((leg.lip - leg.nominal - R * expected_p).norm(), 1e-9) << "leg " << i;
      EXPECT_LT((leg.optimized - leg.lip).norm(), 1e-10) << "inside the reach polygon";
    }
  }
  // predict_hip = false: under the hip now.
  FootholdParams params;
  params.predict_hip = false;
  FootholdGenerator generator(4, params);
  FootholdInput in = test::standingInput(0.0, 0.0, 0.0);
  in.time = 0.6;
  in.command << 0.3, 0.0, 0.0;
  in.v_w_base << 0.3, 0.0, 0.0;
  const FootholdResult& result = generator.compute(in, nullptr);
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT((result.legs[i].nominal - Vector3(in.p_w_hip(0, i), in.p_w_hip(1, i), 0.0)).norm(),
              kTight);
  }
}

TEST(FootholdGenerator, ReachPolygonIsCentredOnTheDefaultFoothold) {
  // A default offset of 0.15 m sideways plus a 0.1 m feed-forward step: 0.25 m from the hip,
  // outside an octagon of inner radius 0.2 around the hip, 0.1 m from r_Def, inside one around
  // it. The QP must leave the LIP foothold alone (it was clamped to the hip's octagon before).
  FootholdParams params;
  params.default_offset = {Position(0.0, 0.15), Position(0.0, -0.15), Position(0.0, 0.15),
                           Position(0.0, -0.15)};
  FootholdGenerator generator(4, params);
  FootholdInput in = test::standingInput(0.0, 0.0, 0.0, 0.4);
  in.command << 0.0, 0.5, 0.0;  // w_FF v = 0.2 s x 0.5 m/s = 0.1 m along +y
  in.v_w_base << 0.0, 0.5, 0.0;
  const FootholdResult& result = generator.compute(in, nullptr);
  ASSERT_EQ(result.solve.status, qp::QpStatus::kOptimal);
  for (int i = 0; i < 4; ++i) {
    const LegFoothold& leg = result.legs[i];
    EXPECT_NEAR(leg.lip.y() - leg.nominal.y(), 0.1, 1e-12);
    EXPECT_LT((leg.optimized - leg.lip).norm(), 1e-10) << "leg " << i;
    EXPECT_TRUE(test::insidePolygon(octagonReachPolygon(0.2), leg.nominal.head<2>(),
                                    leg.optimized.head<2>()));
  }
  EXPECT_GT((result.legs[0].optimized - Vector3(in.p_w_hip(0, 0), in.p_w_hip(1, 0), 0.0)).norm(),
            0.2);
}

class UnsafeStrip : public ::testing::Test {
 protected:
  // Flat ground, 2 cm cells over [-1, 3) x [-1, 1); unsafe for x in [0.60, 0.70).
  UnsafeStrip() : map_(0.02, 200, 100, -1.0, -1.0) { map_.unsafeStripX(kFrom, kTo); }
  static constexpr double kFrom = 0.60, kTo = 0.70;
  double distanceToStrip(double x) const {
    return x < kFrom ? kFrom - x : (x >= kTo ? x - kTo : -std::min(x - kFrom, kTo - x));
  }
  test::TestMap map_;
};

TEST_F(UnsafeStrip, NoOptimizedFootholdWithinTheSafetyMarginOfTheStrip) {
  // The robot walks across the strip at 0.5 m/s (ticks of 1 cm of base motion, feet some way
  // behind the hips); every optimized foothold of every tick keeps the margin.
  const TerrainMap view = map_.view();
  FootholdParams params;
  FootholdGenerator generator(4, params);
  int step_overs = 0, pull_backs = 0;
  for (double x = -0.4; x < 1.4; x += 0.01) {
    for (double lag : {0.05, 0.15, 0.25}) {
      FootholdInput in = test::standingInput(x, 0.02, 0.0, 0.4, Vector3(-lag, 0.0, 0.0));
      in.command << 0.5, 0.0, 0.0;
      in.v_w_base << 0.5, 0.0, 0.0;
      const FootholdResult& result = generator.compute(in, &view);
      ASSERT_EQ(result.solve.status, qp::QpStatus::kOptimal);
      if (result.solve.safety_dropped) {
        for (int i = 0; i < 4; ++i) {
          const LegFoothold& l = result.legs[i];
          ADD_FAILURE() << "x = " << x << " lag " << lag << " leg " << i << " lip " << l.lip.x()
                        << " edge " << l.edge.x() << " corr " << l.corrected.x() << " opt "
                        << l.optimized.x() << " step " << l.step_over;
        }
      }
      for (int i = 0; i < 4; ++i) {
        const LegFoothold& leg = result.legs[i];
        EXPECT_GE(distanceToStrip(leg.optimized.x()), params.safety_margin - 1e-9)
            << "x = " << x << " lag " << lag << " leg " << i << " at " << leg.optimized.x();
        step_overs += leg.step_over ? 1 : 0;
        pull_backs += (!leg.step_over && !std::isnan(leg.edge.x())) ? 1 : 0;
      }
    }
  }
  // Both corrections happened along the way.
  EXPECT_GT(step_overs, 0);
  EXPECT_GT(pull_backs, 0);
}

TEST_F(UnsafeStrip, FootWithinCriticalDistanceStepsBeyondTheEdge) {
  // Foot 6 cm before the strip (d_crit = 0.2 m), LIP foothold inside it: Eq. 3.6 puts the
  // corrected foothold w beyond the far end of the strip, r_hat = +x.
  const TerrainMap view = map_.view();
  FootholdParams params;
  params.reach_polygon = octagonReachPolygon(0.3);  // the step over lands 0.25 m ahead
  FootholdGenerator generator(4, params);
  // Base at x = 0.25: front hips at 0.55, hind hips at -0.05; r_Des = hip + w_FF v = hip + 0.1.
  FootholdInput in = test::standingInput(0.25, 0.0, 0.0, 0.4, Vector3(-0.01, 0.0, 0.0));
  in.command << 0.5, 0.0, 0.0;
  in.v_w_base << 0.5, 0.0, 0.0;
  const FootholdResult& result = generator.compute(in, &view);
  for (int i : {0, 1}) {  // front legs: foot at 0.54, r_Des at 0.65
    const LegFoothold& leg = result.legs[i];
    EXPECT_NEAR(leg.lip.x(), 0.65, kTight);
    ASSERT_TRUE(leg.step_over) << "leg " << i;
    EXPECT_NEAR(leg.edge.x(), kFrom, kTight);
    EXPECT_NEAR(leg.corrected.x(), kTo + params.edge_weight, kTight);  // Eq. 3.6
    EXPECT_NEAR(leg.corrected.y(), leg.lip.y(), kTight);
    EXPECT_NEAR(leg.optimized.x(), kTo + params.edge_weight, 1e-9);
  }
  // Hind legs far from the strip: no edge.
  for (int i : {2, 3}) EXPECT_TRUE(std::isnan(result.legs[i].edge.x()));
}

TEST_F(UnsafeStrip, FootBeyondCriticalDistanceIsPulledBackByTheGaussian) {
  // Foot 0.3 m before the strip, r_Des 5 cm into it: Eq. 3.4, Eq. 3.5 with r_hat = +x:
  // r_Corr = r_Des - w exp(-0.05^2 / (2 sigma^2)) e_x; the QP then keeps it the margin before.
  const TerrainMap view = map_.view();
  FootholdParams params;
  FootholdGenerator generator(4, params);
  FootholdInput in = test::standingInput(0.25, 0.0, 0.0, 0.4, Vector3(-0.25, 0.0, 0.0));
  in.command << 0.5, 0.0, 0.0;
  in.v_w_base << 0.5, 0.0, 0.0;
  const FootholdResult& result = generator.compute(in, &view);
  const double f =
      params.edge_weight * std::exp(-0.05 * 0.05 / (2.0 * params.edge_sigma * params.edge_sigma));
  for (int i : {0, 1}) {
    const LegFoothold& leg = result.legs[i];
    EXPECT_FALSE(leg.step_over);
    EXPECT_NEAR(leg.edge.x(), kFrom, kTight);
    EXPECT_NEAR(leg.corrected.x(), 0.65 - f, kTight);
    EXPECT_NEAR(leg.optimized.x(), kFrom - params.safety_margin, 1e-9);  // the half-plane
    EXPECT_TRUE(leg.safety_constrained);
  }
}

TEST_F(UnsafeStrip, AFootInTheAirKeepsTheSideOfTheEdgeItChose) {
  // Front feet 6 cm before the strip. At 0.5 m/s r_Des (0.65) lies in the strip: step over
  // (Eq. 3.6). At 0.1 m/s r_Des (0.57) lies before it: a standing foot is kept the margin before
  // the strip. A foot already in the air that chose the far side lands there, and the next
  // swing decides afresh.
  const TerrainMap view = map_.view();
  FootholdParams params;
  params.reach_polygon = octagonReachPolygon(0.3);
  auto input = [](double v, bool front_in_air) {
    FootholdInput in = test::standingInput(0.25, 0.0, 0.0, 0.4, Vector3(-0.01, 0.0, 0.0));
    in.command << v, 0.0, 0.0;
    in.v_w_base << v, 0.0, 0.0;
    in.contact(0) = in.contact(1) = !front_in_air;
    return in;
  };
  const double near_limit = kFrom - params.safety_margin, far_limit = kTo + params.safety_margin;

  FootholdGenerator standing(4, params);
  standing.compute(input(0.5, false), &view);
  const FootholdResult& fresh = standing.compute(input(0.1, false), &view);
  for (int i : {0, 1}) {
    EXPECT_FALSE(std::isnan(fresh.legs[i].edge.x())) << "leg " << i;
    EXPECT_FALSE(fresh.legs[i].step_over) << "leg " << i;
    EXPECT_LE(fresh.legs[i].optimized.x(), near_limit + 1e-9) << "leg " << i;
  }

  FootholdGenerator swinging(4, params);
  const FootholdResult& first = swinging.compute(input(0.5, true), &view);
  for (int i : {0, 1}) ASSERT_TRUE(first.legs[i].step_over) << "leg " << i;
  const FootholdResult& later = swinging.compute(input(0.1, true), &view);
  for (int i : {0, 1}) {
    EXPECT_TRUE(later.legs[i].step_over) << "leg " << i;
    EXPECT_GE(later.legs[i].optimized.x(), far_limit - 1e-9) << "leg " << i;
  }
  const FootholdResult& landed = swinging.compute(input(0.1, false), &view);
  for (int i : {0, 1}) {
    EXPECT_FALSE(landed.legs[i].step_over) << "leg " << i;
    EXPECT_LE(landed.legs[i].optimized.x(), near_limit + 1e-9) << "leg " << i;
  }
}

TEST_F(UnsafeStrip, BaselineIgnoresTheTerrain) {
  const TerrainMap view = map_.view();
  FootholdParams params;
  params.use_terrain = false;
  FootholdGenerator generator(4, params);
  FootholdInput in = test::standingInput(0.25, 0.0, 0.0, 0.4, Vector3(-0.01, 0.0, 0.0));
  in.command << 0.5, 0.0, 0.0;
  in.v_w_base << 0.5, 0.0, 0.0;
  const FootholdResult& result = generator.compute(in, &view);
  EXPECT_FALSE(result.terrain);
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(std::isnan(result.legs[i].edge.x()));
    EXPECT_LT((result.legs[i].optimized - result.legs[i].lip).norm(), 1e-10);
  }
  EXPECT_NEAR(result.legs[0].optimized.x(), 0.65, 1e-10);  // in the strip: no perception
}

TEST(FootholdGenerator, HeightsAndNormalsComeFromTheMap) {
  // A 12 cm platform for x >= 0.5 with a tilted normal: footholds on it take its height and
  // normal; the baseline takes the plane's.
  test::TestMap map(0.02, 100, 100, -1.0, -1.0);
  map.stepX(0.5, 0.12);
  const Vector3 n = Vector3(0.1, 0.0, 1.0).normalized();
  map.forEachCell([&](std::size_t i, const Position& c) {
    if (c.x() >= 0.5) {
      map.normal_x[i] = static_cast<float>(n.x());
      map.normal_z[i] = static_cast<float>(n.z());
    }
  });
  const TerrainMap view = map.view();
  FootholdGenerator generator(4, FootholdParams{});
  FootholdInput in = test::standingInput(0.35, 0.0, 0.0, 0.4);  // front hips at 0.65
  const FootholdResult& result = generator.compute(in, &view);
  EXPECT_NEAR(result.legs[0].optimized.z(), 0.12, 1e-6);
  EXPECT_TRUE(result.legs[0].normal.isApprox(n, 1e-6));
  EXPECT_NEAR(result.legs[2].optimized.z(), 0.0, 1e-12);
  EXPECT_TRUE(result.legs[2].normal.isApprox(Vector3::UnitZ()));
  FootholdParams baseline;
  baseline.use_terrain = false;
  FootholdGenerator blind(4, baseline);
  EXPECT_NEAR(blind.compute(in, &view).legs[0].optimized.z(), 0.0, 1e-12);
}

TEST(FootholdGenerator, UnmappedCellsTakeTheLowerOfTheLegsOwnHeightAndThePlanes) {
  // Front feet on a 14 cm step, hind feet on the floor 10 cm behind their hips, the floor under
  // the hind legs never seen (NaN). The plane through the feet rises 0.14 / 0.6 per metre, so
  // it puts the hind footholds (10 cm ahead) 2.3 cm above the floor; the leg's own last
  // stance height is the floor's. Exact: the lower guess.
  test::TestMap map(0.02, 100, 100, -1.0, -1.0);
  map.stepX(0.5, 0.14);
  map.forEachCell([&](std::size_t i, const Position& c) {
    if (c.x() < 0.2) map.elevation[i] = std::nanf("");
  });
  const TerrainMap view = map.view();
  FootholdInput in = test::standingInput(0.35, 0.0, 0.0, 0.4, Vector3(-0.1, 0.0, 0.0));
  in.p_w_foot(2, 0) = in.p_w_foot(2, 1) = 0.14;
  FootholdGenerator generator(4, FootholdParams{});
  const FootholdResult& result = generator.compute(in, &view);
  for (int i : {2, 3}) {
    EXPECT_GT(generator.plane().heightAt(result.legs[i].optimized.head<2>()), 0.02);
    EXPECT_NEAR(result.legs[i].optimized.z(), 0.0, 1e-12) << i;
    EXPECT_NEAR(result.legs[i].nominal.z(), 0.0, 1e-12) << i;
  }
  EXPECT_NEAR(result.legs[0].optimized.z(), 0.14, 1e-6);

  // Downhill, a uniform 20 % slope and no cell known: the plane is the lower guess, and exact.
  test::TestMap unseen(0.02, 100, 100, -1.0, -1.0);
  unseen.forEachCell([&](std::size_t i, const Position&) { unseen.elevation[i] = std::nanf(""); });
  const TerrainMap unseen_view = unseen.view();
  FootholdInput slope = test::standingInput(0.0, 0.0, 0.0, 0.4, Vector3(-0.1, 0.0, 0.0));
  for (int i = 0; i < 4; ++i) slope.p_w_foot(2, i) = -0.2 * slope.p_w_foot(0, i);
  FootholdGenerator downhill(4, FootholdParams{});
  for (const LegFoothold& leg : downhill.compute(slope, &unseen_view).legs) {
    EXPECT_NEAR(leg.optimized.z(), -0.2 * leg.optimized.x(), 1e-9);
  }
}

TEST(FootholdGenerator, PreviousSolutionDampsJumps) {
  // Eq. 3.9: with W_prev = W_corr, a jump of the target by d moves the solution by d / 2 on the
  // next tick (the minimizer of |x - r|^2 + |x - r_prev|^2).
  FootholdParams params;
  params.weights.corrected = Eigen::Vector2d(1.0, 1.0);
  params.weights.previous = Eigen::Vector2d(1.0, 1.0);
  FootholdGenerator generator(4, params);
  FootholdInput in = test::standingInput(0.0, 0.0, 0.0);
  const Vector3 before = generator.compute(in, nullptr).legs[0].optimized;
  in.command << 0.5, 0.0, 0.0;
  in.v_w_base << 0.5, 0.0, 0.0;
  const FootholdResult& result = generator.compute(in, nullptr);
  const Vector3 jump = result.legs[0].lip - before;
  EXPECT_LT((result.legs[0].optimized - (before + 0.5 * jump)).norm(), 1e-10);
}

TEST(FootholdGenerator, RejectsInputsOfTheWrongSize) {
  FootholdGenerator generator(3, FootholdParams{});
  EXPECT_THROW(generator.compute(test::standingInput(0, 0, 0), nullptr), std::invalid_argument);
  FootholdParams bad;
  bad.edge_sigma = 0.0;
  EXPECT_THROW(FootholdGenerator(4, bad), std::invalid_argument);
}

}  // namespace
}  // namespace stride::foothold
