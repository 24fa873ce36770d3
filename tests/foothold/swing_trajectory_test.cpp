// Swing trajectories against their definition: the quintic Hermite meets its six boundary
// conditions (closed form), the swing is C2 with rest at both ends, leaves and arrives along
// the terrain normals (points of the first and last segment on the normal lines), reaches the
// apex, and over a 15 cm step clears the elevation map by the configured clearance at every one
// of 20000 instants of the transfer (dense check against the map's cells).
#include "stride/foothold/swing_trajectory.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "foothold_test_util.hpp"

namespace stride::foothold {
namespace {

TEST(QuinticHermite, MeetsItsBoundaryConditions) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 100; ++trial) {
    const double p0 = u(rng), v0 = u(rng), a0 = u(rng), p1 = u(rng), v1 = u(rng), a1 = u(rng);
    const double T = 0.1 + std::abs(u(rng));
    const Eigen::Matrix<double, 1, 6> c = quinticHermite(p0, v0, a0, p1, v1, a1, T).transpose();
    EXPECT_NEAR(evaluateQuintic(c, 0.0, 0), p0, 1e-12);
    EXPECT_NEAR(evaluateQuintic(c, 0.0, 1), v0, 1e-12);
    EXPECT_NEAR(evaluateQuintic(c, 0.0, 2), a0, 1e-12);
    EXPECT_NEAR(evaluateQuintic(c, T, 0), p1, 1e-9);
    EXPECT_NEAR(evaluateQuintic(c, T, 1), v1, 1e-9);
    EXPECT_NEAR(evaluateQuintic(c, T, 2), a1, 1e-8);
    // Derivatives against central differences.
    const double t = 0.37 * T, h = 1e-6;
    EXPECT_NEAR(evaluateQuintic(c, t, 1),
                (evaluateQuintic(c, t + h, 0) - evaluateQuintic(c, t - h, 0)) / (2 * h), 1e-6);
    EXPECT_NEAR(evaluateQuintic(c, t, 2),
                (evaluateQuintic(c, t + h, 1) - evaluateQuintic(c, t - h, 1)) / (2 * h), 1e-5);
  }
}

void expectContinuousAtKnots(const SwingTrajectory& swing) {
  for (int s = 1; s < kSwingSegments; ++s) {
    const SwingSegment& left = swing.segments[s - 1];
    const SwingSegment& right = swing.segments[s];
    EXPECT_NEAR(left.start + left.duration, right.start, 1e-12);
    for (int d = 0; d < 3; ++d) {
      for (int order = 0; order <= 2; ++order) {
        EXPECT_NEAR(evaluateQuintic(left.coefficients.row(d), left.duration, order),
                    evaluateQuintic(right.coefficients.row(d), 0.0, order), 1e-8)
            << "knot " << s << " coordinate " << d << " order " << order;
      }
    }
  }
}

TEST(SwingPlanner, FlatSwingStartsAndEndsAtRestAndReachesTheApex) {
  SwingParams params;
  SwingPlanner planner(params);
  SwingTrajectory swing;
  const Vector3 p0(0.1, 0.2, 0.0), p1(0.35, 0.25, 0.03);
  planner.plan(2, 1.0, p0, Vector3::UnitZ(), 1.4, p1, Vector3::UnitZ(), nullptr, swing);
  EXPECT_EQ(swing.leg, 2);
  EXPECT_TRUE(swing.position(1.0).isApprox(p0, 1e-12));
  EXPECT_TRUE(swing.position(1.4).isApprox(p1, 1e-12));
  EXPECT_TRUE(swing.velocity(1.0).isZero(1e-12));
  EXPECT_LT(swing.velocity(1.4).norm(), 1e-9);
  EXPECT_NEAR(swing.position(1.2).z(), 0.03 + params.apex_height, 1e-12);
  EXPECT_TRUE(swing.clearance_met);
  EXPECT_TRUE(std::isnan(swing.min_clearance));
  expectContinuousAtKnots(swing);
  // Never below the lower foothold, and monotone in x (no backtracking).
  double last_x = p0.x();
  for (int j = 0; j <= 1000; ++j) {
    const Vector3 p = swing.position(1.0 + 0.4 * j / 1000);
    EXPECT_GE(p.z(), -1e-12);
    EXPECT_GE(p.x(), last_x - 1e-12);
    last_x = p.x();
  }
}

TEST(SwingPlanner, LeavesAndArrivesAlongTheTerrainNormals) {
  SwingPlanner planner;
  SwingTrajectory swing;
  const Vector3 n0 = Vector3(0.2, -0.1, 1.0).normalized();
  const Vector3 n1 = Vector3(-0.3, 0.2, 1.0).normalized();
  const Vector3 p0(0.0, 0.0, 0.0), p1(0.3, 0.05, 0.1);
  planner.plan(0, 0.0, p0, n0, 0.5, p1, n1, nullptr, swing);
  const double t1 = swing.transferStart(), t2 = swing.transferEnd();
  for (int j = 0; j <= 200; ++j) {
    const Vector3 lift = swing.position(t1 * j / 200) - p0;
    EXPECT_LT(lift.cross(n0).norm(), 1e-12);  // on the line p0 + s n0
    EXPECT_GE(lift.dot(n0), -1e-12);
    const Vector3 land = swing.position(t2 + (0.5 - t2) * j / 200) - p1;
    EXPECT_LT(land.cross(n1).norm(), 1e-12);
    EXPECT_GE(land.dot(n1), -1e-12);
  }
  // Just before touch-down the foot moves along -n1.
  const Vector3 v = swing.velocity(0.5 - 1e-3);
  EXPECT_GT(-v.normalized().dot(n1), 1.0 - 1e-9);
  expectContinuousAtKnots(swing);
}

TEST(SwingPlanner, ClearsAFifteenCentimetreStepByTheClearance) {
  // Step of 0.15 m at x = 0.50 on a 1 cm map; the foot goes from 0.40 (below) to 0.62 (on top).
  test::TestMap map(0.01, 120, 40, 0.0, -0.2);
  map.stepX(0.50, 0.15);
  const LayerView elevation(map.geometry, map.elevation.data());
  for (double clearance : {0.03, 0.05, 0.08}) {
    for (double apex : {0.02, 0.10}) {  // a low nominal apex must be raised
      SCOPED_TRACE(testing::Message() << "clearance " << clearance << " apex " << apex);
      SwingParams params;
      params.clearance = clearance;
      params.normal_offset = clearance;
      params.apex_height = apex;
      SwingPlanner planner(params);
      SwingTrajectory swing;
      const Vector3 p0(0.405, 0.0, 0.0), p1(0.625, 0.0, 0.15);
      planner.plan(1, 2.0, p0, Vector3::UnitZ(), 2.35, p1, Vector3::UnitZ(), &elevation, swing);
      // To 1 um: evaluating a short quintic at its knots rounds at about 1e-9 m.
      EXPECT_TRUE(swing.clearance_met);
      EXPECT_GE(swing.min_clearance, clearance - 1e-6);
      constexpr int kSamples = 20000;
      double least = 1e9;
      for (int j = 0; j <= kSamples; ++j) {
        const double t =
            swing.transferStart() + (swing.transferEnd() - swing.transferStart()) * j / kSamples;
        const Vector3 p = swing.position(t);
        const double ground = elevation.atPosition(p.head<2>());
        least = std::min(least, p.z() - ground);
      }
      EXPECT_GE(least, clearance - 1e-6);
      // And nowhere in the whole swing does the foot go into the map.
      for (int j = 0; j <= kSamples; ++j) {
        const Vector3 p = swing.position(2.0 + 0.35 * j / kSamples);
        EXPECT_GE(p.z() - elevation.atPosition(p.head<2>()), -1e-6);
      }
      EXPECT_GE(swing.apex_height, apex);
    }
  }
}

TEST(SwingPlanner, PlansTheFootCentreARadiusOffItsGroundPoints) {
  // A 3 cm spherical foot over the 15 cm step, arriving on a 20-degree slope: the trajectory
  // starts and ends at the ground points plus the radius along their normals, and its lowest
  // point (centre minus radius, densely sampled against the map) keeps the clearance.
  test::TestMap map(0.01, 120, 40, 0.0, -0.2);
  map.stepX(0.50, 0.15);
  const LayerView elevation(map.geometry, map.elevation.data());
  constexpr double kRadius = 0.03;
  SwingParams params;
  params.apex_height = 0.02;  // raised for the clearance, by more for the sphere
  SwingPlanner planner(params);
  SwingTrajectory swing;
  const Vector3 p0(0.405, 0.0, 0.0), p1(0.625, 0.0, 0.15);
  const double a = 20.0 * M_PI / 180.0;
  const Vector3 n1(-std::sin(a), 0.0, std::cos(a));
  planner.plan(1, 2.0, p0, Vector3::UnitZ(), 2.35, p1, n1, nullptr, swing, kRadius);
  EXPECT_LT((swing.position(2.0) - (p0 + kRadius * Vector3::UnitZ())).norm(), 1e-9);
  EXPECT_LT((swing.position(2.35) - (p1 + kRadius * n1)).norm(), 1e-9);
  EXPECT_LT((swing.touchdown - (p1 + kRadius * n1)).norm(), 1e-12);
  // Clearance (vertical normals: an approach along a tilted one starts h cos(tilt) above the
  // foothold, below the clearance whatever the radius).
  planner.plan(1, 2.0, p0, Vector3::UnitZ(), 2.35, p1, Vector3::UnitZ(), &elevation, swing,
               kRadius);
  EXPECT_TRUE(swing.clearance_met);
  EXPECT_GE(swing.min_clearance, params.clearance - 1e-6);
  double least = 1e9;
  for (int j = 0; j <= 20000; ++j) {
    const double t =
        swing.transferStart() + (swing.transferEnd() - swing.transferStart()) * j / 20000.0;
    const Vector3 p = swing.position(t);
    least = std::min(least, p.z() - kRadius - elevation.atPosition(p.head<2>()));
  }
  EXPECT_GE(least, params.clearance - 1e-6);
  // With vertical normals the sphere's swing is the point foot's, raised by the radius.
  SwingTrajectory point;
  planner.plan(1, 2.0, p0, Vector3::UnitZ(), 2.35, p1, Vector3::UnitZ(), &elevation, point);
  for (double t = 2.0; t <= 2.35; t += 0.001) {
    EXPECT_LT((swing.position(t) - point.position(t) - kRadius * Vector3::UnitZ()).norm(), 1e-9)
        << t;
  }
}

TEST(SwingPlanner, ReportsAClearanceItCannotReach) {
  // A 0.5 m wall between the footholds with the apex capped at 0.2 m.
  test::TestMap map(0.01, 120, 40, 0.0, -0.2);
  map.forEachCell([&](std::size_t i, const Position& c) {
    if (c.x() >= 0.5 && c.x() < 0.52) map.elevation[i] = 0.5f;
  });
  const LayerView elevation(map.geometry, map.elevation.data());
  SwingParams params;
  params.max_apex_height = 0.2;
  SwingPlanner planner(params);
  SwingTrajectory swing;
  planner.plan(0, 0.0, Vector3(0.4, 0, 0), Vector3::UnitZ(), 0.4, Vector3(0.62, 0, 0),
               Vector3::UnitZ(), &elevation, swing);
  EXPECT_FALSE(swing.clearance_met);
  EXPECT_NEAR(swing.apex_height, 0.2, 1e-12);
}

TEST(SwingPlanner, CoefficientLayoutIsTheWireLayout) {
  // formats/frame.fbs PolynomialSegment: coefficients[d * 6 + j] multiplies t^(5 - j).
  SwingPlanner planner;
  SwingTrajectory swing;
  planner.plan(0, 0.0, Vector3(0, 0, 0), Vector3::UnitZ(), 0.4, Vector3(0.2, 0.1, 0),
               Vector3::UnitZ(), nullptr, swing);
  const SwingSegment& s = swing.segments[2];
  const double* wire = s.coefficients.data();
  const double t = 0.3 * s.duration;
  for (int d = 0; d < 3; ++d) {
    double value = 0.0;
    for (int j = 0; j < 6; ++j) value += wire[d * 6 + j] * std::pow(t, 5 - j);
    EXPECT_NEAR(value, swing.position(s.start + t)(d), 1e-12);
  }
}

}  // namespace
}  // namespace stride::foothold
