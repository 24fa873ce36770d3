// The solvers and the planner against independent references: the default SQP (lib/qp, knot
// states) against NLopt's SLSQP (coefficients with explicit equalities) on every gait; the ZMP of
// a static walk checked densely against each support polygon; leg extension over a 14 cm step
// with and without kinematic constraints; junction continuity of the returned splines; warm
// starts against cold starts; the normal-force floor against the free fall it rules out.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include "gait_fixtures.hpp"
#include "stride/motion/horizon.hpp"
#include "stride/motion/motion_planner.hpp"

namespace stride::motion {
namespace {

TEST(MotionPlanner, SqpAgreesWithSlsqpOnEveryGait) {
  // Half a gait cycle of horizon keeps SLSQP (dense, cubic in the variables) within the test
  // budget; the benchmark table runs full cycles.
  for (test::GaitSpec gait : test::allGaits()) {
    gait.horizon_cycles = 0.5;
    for (DofSelection dofs : {DofSelection::kTranslation, DofSelection::kFull}) {
      SCOPED_TRACE(gait.name);
      const test::Scenario s = test::makeScenario(gait);
      MotionConfig config = test::configFor(gait);
      config.dofs = dofs;
      MotionPlanner sqp(s.robot.model, config);
      const MotionResult a = sqp.plan(s.input);
      config.solver = SolverKind::kSlsqp;
      MotionPlanner slsqp(s.robot.model, config);
      const MotionResult b = slsqp.plan(s.input);
      std::printf(
          "%-22s %d sqp: st %d it %u qp %u cost %.9g viol %.2e t %.2f ms | slsqp: st %d it %u cost "
          "%.9g viol %.2e t %.1f ms  n=%u m=%u\n",
          gait.name.c_str(), dofs == DofSelection::kFull ? 6 : 3, static_cast<int>(a.solve.status),
          a.solve.iterations, a.solve.qp_iterations, a.solve.cost, a.solve.max_violation,
          a.solve.solve_time * 1e3, static_cast<int>(b.solve.status), b.solve.iterations,
          b.solve.cost, b.solve.max_violation, b.solve.solve_time * 1e3, a.solve.variables,
          a.solve.inequalities);
      EXPECT_EQ(a.solve.status, SolveStatus::kOptimal);
      EXPECT_EQ(b.solve.status, SolveStatus::kOptimal);
      EXPECT_NEAR(a.solve.cost, b.solve.cost, 1e-6 * (1.0 + std::abs(b.solve.cost)));
      double dmax = 0.0;
      for (double t = s.input.time; t <= a.trajectory.endTime(); t += 0.01) {
        dmax =
            std::max(dmax, (a.trajectory.evaluate(t).position - b.trajectory.evaluate(t).position)
                               .cwiseAbs()
                               .maxCoeff());
      }
      EXPECT_LT(dmax, 1e-4);
    }
  }
}

}  // namespace
}  // namespace stride::motion

namespace stride::motion {
namespace {

// The segments of a returned plan, relative to its start: what sampleHorizon needs to place
// the planner's own samples on it.
std::vector<Segment> planSegments(const MotionResult& r) {
  std::vector<Segment> segments;
  for (const QuinticSegment& q : r.trajectory.segments()) {
    segments.push_back({q.start - r.trajectory.startTime(), q.duration, 0, false});
  }
  return segments;
}

// Signed distances of p to the edges of a CCW polygon (flat ground).
double minEdgeDistance(const std::vector<Vector3>& poly, const Vector3& p) {
  double d = 1e9;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vector3 e = (poly[(i + 1) % poly.size()] - poly[i]).normalized();
    d = std::min(d, Vector3(-e.y(), e.x(), 0.0).dot(p - poly[i]));
  }
  return d;
}

TEST(MotionPlanner, StaticWalkZmpStaysInsideEverySupportPolygonDensely) {
  // Static walk on flat ground: the ZMP of the plan (Eq. 4.19, Eq. 4.20, evaluated at 1 ms steps,
  // not only at the constraint samples) stays inside each phase's polygon by the configured margin.
  const test::GaitSpec gait = test::staticWalk();
  const test::Scenario s = test::makeScenario(gait);
  MotionConfig config = test::configFor(gait);
  MotionPlanner planner(s.robot.model, config);
  const MotionResult& r = planner.plan(s.input);
  ASSERT_EQ(r.solve.status, SolveStatus::kOptimal);
  double worst = 1e9;
  int checked = 0;
  for (const PlannedSupport& sup : r.support) {
    ASSERT_GE(sup.vertices.size(), 3u);  // a static walk always has a polygon
    for (double t = sup.start; t <= std::min(sup.end, r.trajectory.endTime()) + 1e-12; t += 0.001) {
      const MotionState st = r.trajectory.evaluate(std::min(t, r.trajectory.endTime()));
      const AngularMomentumRate L =
          angularMomentumRate(s.robot.model.inertia, st.position.tail<3>(), st.velocity.tail<3>(),
                              st.acceleration.tail<3>());
      const Vector3 zmp = zmpPosition(SupportPlane{}, st, L.value, s.robot.model.mass);
      worst = std::min(worst, minEdgeDistance(sup.vertices, zmp));
      ++checked;
    }
  }
  std::printf("static walk: worst ZMP edge distance %.5f m (margin %.3f m), %d instants\n", worst,
              config.zmp_margin, checked);
  EXPECT_GT(checked, 2000);
  EXPECT_GE(worst, config.zmp_margin - 1e-6);
}

// Largest and smallest hip-to-foot distance over the stance legs of the whole plan (1 ms).
std::pair<double, double> legExtensionRange(const MotionResult& r, const MotionInput& in) {
  double lo = 1e9, hi = 0.0;
  double t0 = in.time;
  for (const SupportPhase& phase : in.phases) {
    for (double t = t0; t <= t0 + phase.duration + 1e-12 && t <= r.trajectory.endTime();
         t += 0.001) {
      const MotionState st = r.trajectory.evaluate(t);
      for (const StanceFoot& f : phase.stance) {
        const Vector3 hip =
            st.position.head<3>() + rotationZyx(st.position.tail<3>()) * f.r_b_com_hip;
        const double d = (hip - f.p_w_foot).norm();
        lo = std::min(lo, d);
        hi = std::max(hi, d);
      }
    }
    t0 += phase.duration;
  }
  return {lo, hi};
}

TEST(MotionPlanner, KinematicConstraintsKeepLegsWithinLimitsOverAStep) {
  // Trot onto a 14 cm step with tight leg limits: with the full kinematic constraints every
  // stance hip-to-foot distance stays in [d_min, d_max] at every millisecond of the plan; without
  // them (the same problem otherwise) a leg leaves that range.
  test::GaitSpec gait = test::trot();
  gait.horizon_cycles = 1.5;
  test::Scenario s = test::makeScenario(gait, test::step(0.35, 0.14));
  s.robot.model.d_min = 0.40;
  s.robot.model.d_max = 0.48;
  MotionConfig config = test::configFor(gait);
  config.kinematic_soft_samples = 0;
  config.kinematics = KinematicConstraints::kFull;
  MotionPlanner with(s.robot.model, config);
  const MotionResult on = with.plan(s.input);
  config.kinematics = KinematicConstraints::kNone;
  MotionPlanner without(s.robot.model, config);
  const MotionResult off = without.plan(s.input);
  const auto [lo_on, hi_on] = legExtensionRange(on, s.input);
  const auto [lo_off, hi_off] = legExtensionRange(off, s.input);
  std::printf(
      "step: with kinematic constraints [%.4f, %.4f], without [%.4f, %.4f], limits "
      "[%.2f, %.2f]\n",
      lo_on, hi_on, lo_off, hi_off, s.robot.model.d_min, s.robot.model.d_max);
  ASSERT_EQ(on.solve.status, SolveStatus::kOptimal);
  ASSERT_EQ(off.solve.status, SolveStatus::kOptimal);
  EXPECT_GE(lo_on, s.robot.model.d_min - 1e-6);
  EXPECT_LE(hi_on, s.robot.model.d_max + 1e-6);
  EXPECT_TRUE(lo_off < s.robot.model.d_min - 1e-3 || hi_off > s.robot.model.d_max + 1e-3);
}

TEST(MotionPlanner, SoftenedFirstSamplesLetThePlanStartAtAnOverextendedState) {
  // 4.3.3: measured with the legs 3 cm beyond d_max, softened limits on the first samples let
  // the plan start at the measured height (Eq. 4.11) and come back within the limits, hard
  // limits force the start away from it.
  const test::GaitSpec gait = test::trot();
  test::Scenario s = test::makeScenario(gait);
  s.robot.model.d_max = 0.47;
  s.input.zeta(kZ) += 0.05;
  MotionConfig config = test::configFor(gait);
  config.kinematic_soft_samples = 3;
  MotionPlanner soft(s.robot.model, config);
  const MotionResult a = soft.plan(s.input);
  config.kinematic_soft_samples = 0;
  MotionPlanner hard(s.robot.model, config);
  const MotionResult b = hard.plan(s.input);
  ASSERT_EQ(a.solve.status, SolveStatus::kOptimal);
  ASSERT_EQ(b.solve.status, SolveStatus::kOptimal);
  const double z_soft = a.trajectory.evaluate(s.input.time).position(kZ);
  const double z_hard = b.trajectory.evaluate(s.input.time).position(kZ);
  EXPECT_LT(std::abs(z_soft - s.input.zeta(kZ)), 0.5 * std::abs(z_hard - s.input.zeta(kZ)));
  // Later in the plan the limits hold again.
  const MotionState late = a.trajectory.evaluate(s.input.time + 0.5);
  EXPECT_LT(late.position(kZ), s.input.zeta(kZ) - 0.03);
}

TEST(MotionPlanner, TrotZmpStaysOnTheDiagonalBetweenSamples) {
  // A trot pushed sideways and planned 60 ms and 40 ms before a diagonal switch, so the plan
  // starts with a short segment: the ZMP (Eq. 4.19-4.20 with L_dot), evaluated every 1 ms over
  // the whole plan, stays within 1 cm of each two-foot phase's support line (the report's band).
  // With ZMP rows on the cost grid alone (3 per short segment, 0.07 s apart) it was 0.69 m off
  // the line here, and 10-40 cm in the closed loop.
  for (double before_switch : {0.06, 0.04}) {
    const test::GaitSpec gait = test::trot();
    test::Scenario s = test::makeScenario(gait, test::flat(), 0.4 - before_switch);
    s.input.zeta_dot(kY) += 0.3;  // pushed sideways: the line support must catch it
    s.input.zeta_dot(kX) += 0.2;
    const MotionConfig config = test::configFor(gait);
    MotionPlanner planner(s.robot.model, config);
    const MotionResult& r = planner.plan(s.input);
    ASSERT_EQ(r.solve.status, SolveStatus::kOptimal)
        << int(r.solve.status) << " it " << r.solve.iterations << " viol " << r.solve.max_violation;
    double worst = 0.0;
    int checked = 0;
    for (const PlannedSupport& sup : r.support) {
      if (sup.vertices.size() != 2) continue;
      const Vector3 e = (sup.vertices[1] - sup.vertices[0]).normalized();
      const Vector3 side(-e.y(), e.x(), 0.0);
      const double end = std::min(sup.end, r.trajectory.endTime());
      for (double t = std::max(sup.start, r.trajectory.startTime()); t <= end + 1e-12; t += 0.001) {
        const MotionState st = r.trajectory.evaluate(std::min(t, r.trajectory.endTime()));
        const AngularMomentumRate L =
            angularMomentumRate(s.robot.model.inertia, st.position.tail<3>(), st.velocity.tail<3>(),
                                st.acceleration.tail<3>());
        const Vector3 zmp = zmpPosition(SupportPlane{}, st, L.value, s.robot.model.mass);
        worst = std::max(worst, std::abs(side.dot(zmp - sup.vertices[0])));
        ++checked;
      }
    }
    std::printf("trot %.0f ms before a switch: ZMP at most %.4f m off the line, %d instants\n",
                1e3 * before_switch, worst, checked);
    EXPECT_GT(checked, 500);
    EXPECT_LT(worst, 0.01) << before_switch;
  }
}

TEST(MotionPlanner, LateralWalkZmpStaysInTheLineBandAtTheSamples) {
  // The dynamic lateral walk alternates triangles and two-foot lines. With a penalty too weak
  // to centre it, at every ZMP sample of a line phase (the planner's own grid over the returned
  // segments) the ZMP (Eq. 4.19-4.20 with L_dot) is within zmp_line_band of the line, and
  // without the band (0) it is not: the band binds.
  const test::GaitSpec gait = test::dynamicLateralWalk();
  test::Scenario s = test::makeScenario(gait);
  s.input.zeta_dot(kY) += 0.3;  // pushed sideways: the supports must catch it
  const auto farthestOffTheLine = [&](double band) {
    MotionConfig config = test::configFor(gait);
    config.zmp_line_band = band;
    // A penalty too weak to centre the ZMP: the band alone bounds it.
    config.zmp_soft_weight = 1e-2;
    MotionPlanner planner(s.robot.model, config);
    const MotionResult r = planner.plan(s.input);
    EXPECT_EQ(r.solve.status, SolveStatus::kOptimal) << "band " << band;
    const std::vector<Segment> segments = planSegments(r);
    double farthest = 0.0;
    for (const Sample& sample :
         sampleHorizon(segments, config.sample_interval, config.zmp_sample_interval)) {
      const double t = r.trajectory.startTime() + sample.t;
      for (const PlannedSupport& sup : r.support) {
        // Inside the phase only: at a switch the sample belongs to both phases.
        if (sup.vertices.size() != 2 || !(sup.start + 1e-9 < t && t < sup.end - 1e-9)) continue;
        const MotionState st = r.trajectory.evaluate(t);
        const AngularMomentumRate L =
            angularMomentumRate(s.robot.model.inertia, st.position.tail<3>(), st.velocity.tail<3>(),
                                st.acceleration.tail<3>());
        const Vector3 zmp = zmpPosition(SupportPlane{}, st, L.value, s.robot.model.mass);
        const Vector3 e = (sup.vertices[1] - sup.vertices[0]).normalized();
        farthest =
            std::max(farthest, std::abs(Vector3(-e.y(), e.x(), 0.0).dot(zmp - sup.vertices[0])));
      }
    }
    return farthest;
  };
  const double with_band = farthestOffTheLine(0.005);
  const double without = farthestOffTheLine(0.0);
  std::printf("lateral walk: ZMP at most %.4f m off the line with a 5 mm band, %.4f m without\n",
              with_band, without);
  EXPECT_LE(with_band, 0.005 + 1e-6);
  EXPECT_GT(without, 0.01);
}

TEST(MotionPlanner, StanceFeetPushAtLeastKappaTimesTheWeight) {
  // A trot started with a 0.6 m/s sideways velocity: keeping the ZMP on the diagonal support
  // lines is cheapest by unloading the feet, since the ZMP rows scale with the normal force.
  // Without a floor on that force the plan accelerates the CoM down at g (no contact force at
  // all); with kappa = 0.5, at every constraint sample (every sample here:
  // a trot has no flight) z_ddot >= -(1 - kappa) g on flat ground. Between samples the rows do
  // not reach; the samples are the planner's own (sampleHorizon over the returned segments).
  const test::GaitSpec gait = test::trot();
  test::Scenario s = test::makeScenario(gait);
  s.input.zeta_dot(kY) += 0.6;
  MotionConfig config = test::configFor(gait);
  const auto lowestSampledZAcceleration = [&](double kappa) {
    config.min_normal_force = kappa;
    MotionPlanner planner(s.robot.model, config);
    const MotionResult r = planner.plan(s.input);
    EXPECT_EQ(r.solve.status, SolveStatus::kOptimal) << "kappa " << kappa;
    const std::vector<Segment> segments = planSegments(r);
    double lowest = std::numeric_limits<double>::infinity();
    for (const Sample& sample :
         sampleHorizon(segments, config.sample_interval, config.zmp_sample_interval)) {
      const double t = r.trajectory.startTime() + sample.t;
      lowest = std::min(lowest, r.trajectory.evaluate(t).acceleration(kZ));
    }
    return lowest;
  };
  const double with_floor = lowestSampledZAcceleration(0.5);
  const double without = lowestSampledZAcceleration(0.0);
  std::printf("lowest planned z acceleration at the samples: kappa 0.5 %.2f, kappa 0 %.2f m/s^2\n",
              with_floor, without);
  EXPECT_GE(with_floor, -0.5 * kGravity - 1e-6);
  EXPECT_LT(without, -0.5 * kGravity - 1.0);  // the floor binds, by far
}

TEST(MotionPlanner, ReturnedSplinesAreC2AndBallisticInFlight) {
  // Junction continuity (Eq. 4.15 plus acceleration) of the solved 6-DoF flying trot to 1e-9,
  // and z'' = -g, x'' = y'' = 0 during each full flight phase.
  const test::GaitSpec gait = test::flyingTrot();
  const test::Scenario s = test::makeScenario(gait);
  MotionPlanner planner(s.robot.model, test::configFor(gait));
  const MotionResult& r = planner.plan(s.input);
  ASSERT_EQ(r.solve.status, SolveStatus::kOptimal);
  const auto& segs = r.trajectory.segments();
  for (std::size_t k = 0; k + 1 < segs.size(); ++k) {
    for (int q = 0; q < 3; ++q) {
      const Vector6 end = segs[k].coefficients * splineBasis(segs[k].duration, q);
      const Vector6 begin = segs[k + 1].coefficients * splineBasis(0.0, q);
      EXPECT_LT((end - begin).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + end.cwiseAbs().maxCoeff()));
    }
  }
  int flight_checks = 0;
  for (const PlannedSupport& sup : r.support) {
    if (!sup.vertices.empty()) continue;
    for (double t = sup.start; t <= sup.end; t += 0.005) {
      const MotionState st = r.trajectory.evaluate(t);
      EXPECT_NEAR(st.acceleration(kZ), -kGravity, 1e-8);
      EXPECT_NEAR(st.acceleration(kX), 0.0, 1e-8);
      EXPECT_NEAR(st.acceleration(kY), 0.0, 1e-8);
      ++flight_checks;
    }
  }
  EXPECT_GT(flight_checks, 5);
}

TEST(MotionPlanner, WarmStartCutsIterations) {
  // The second tick, 20 ms later, with the robot on the plan: starting the SQP from the
  // time-shifted previous plan needs no more iterations than starting from the regularizer, and
  // both reach the same optimum.
  for (const test::GaitSpec& gait : {test::trot(), test::dynamicLateralWalk()}) {
    const test::Scenario first = test::makeScenario(gait, test::flat(), 0.0);
    test::Scenario next = test::makeScenario(gait, test::flat(), 0.02);
    MotionConfig config = test::configFor(gait);
    MotionPlanner warm(first.robot.model, config);
    warm.plan(first.input);
    const MotionPlanner::State state = warm.state();
    const MotionState m = state.previous.evaluate(next.input.time);
    next.input.zeta = m.position;
    next.input.zeta_dot = m.velocity;
    const MotionResult w = warm.plan(next.input);
    config.warm_start = false;
    MotionPlanner cold(first.robot.model, config);
    cold.setState(state);
    const MotionResult c = cold.plan(next.input);
    std::printf("%s: warm %u SQP / %u QP iterations, cold %u / %u\n", gait.name.c_str(),
                w.solve.iterations, w.solve.qp_iterations, c.solve.iterations,
                c.solve.qp_iterations);
    ASSERT_EQ(w.solve.status, SolveStatus::kOptimal);
    ASSERT_EQ(c.solve.status, SolveStatus::kOptimal);
    // With the KKT test the trot converges in 3 iterations from either start; the lateral
    // walk's line supports are where the warm start saves iterations.
    EXPECT_LE(w.solve.iterations, c.solve.iterations) << gait.name;
    if (gait.name == "dynamic_lateral_walk") {
      EXPECT_LT(w.solve.iterations, c.solve.iterations);
    }
    EXPECT_NEAR(w.solve.cost, c.solve.cost, 1e-6 * (1.0 + c.solve.cost));
  }
}

TEST(MotionPlanner, FailureKeepsThePreviousPlan) {
  // Without the elastic mode, an infeasible tick (d_max < d_min) and a tick out of time both
  // report their status and return the previous plan unchanged (a failing solver is not an
  // error).
  const test::GaitSpec gait = test::trot();
  const test::Scenario s = test::makeScenario(gait);
  MotionConfig config = test::configFor(gait);
  MotionPlanner planner(s.robot.model, config);
  const PiecewiseQuintic first = planner.plan(s.input).trajectory;
  const test::Scenario next = test::makeScenario(gait, test::flat(), 0.02);

  MotionModel broken = s.robot.model;
  broken.d_min = 0.6;
  broken.d_max = 0.3;
  config.kinematic_soft_samples = 0;
  config.elastic_weight = 0.0;
  MotionPlanner infeasible(broken, config);
  infeasible.setState(planner.state());
  const MotionResult a = infeasible.plan(next.input);
  EXPECT_TRUE(a.solve.status == SolveStatus::kInfeasible || a.solve.status == SolveStatus::kFailed)
      << static_cast<int>(a.solve.status);

  config.time_limit = 1e-12;
  MotionPlanner late(s.robot.model, config);
  late.setState(planner.state());
  const MotionResult b = late.plan(next.input);
  EXPECT_EQ(b.solve.status, SolveStatus::kTimeLimit);

  std::printf("failure: infeasible tick status %d, late tick status %d (%u iterations)\n",
              static_cast<int>(a.solve.status), static_cast<int>(b.solve.status),
              b.solve.iterations);
  // The kept plan is the previous one from the new tick on: it starts at the tick, ends where
  // the previous one ended and has the previous plan's state at every instant (to rounding of
  // the re-expansion about the tick).
  for (const MotionResult* r : {&a, &b}) {
    EXPECT_TRUE(r->kept_previous);
    ASSERT_FALSE(r->trajectory.empty());
    EXPECT_EQ(r->trajectory.startTime(), next.input.time);
    EXPECT_NEAR(r->trajectory.endTime(), first.endTime(), 1e-12);
    EXPECT_LE(r->trajectory.segments().size(), first.segments().size());
    for (double t = next.input.time; t <= first.endTime(); t += 0.005) {
      const MotionState x = r->trajectory.evaluate(t), y = first.evaluate(t);
      EXPECT_LT((x.position - y.position).cwiseAbs().maxCoeff(), 1e-9) << t;
      EXPECT_LT((x.velocity - y.velocity).cwiseAbs().maxCoeff(), 1e-8) << t;
      EXPECT_LT((x.acceleration - y.acceleration).cwiseAbs().maxCoeff(), 1e-7) << t;
    }
  }
}

TEST(MotionPlanner, ElasticModeRelaxesAnInfeasibleTickAndNothingElse) {
  // The default elastic mode: the same infeasible tick gives a new plan, status Relaxed, that
  // says how far it violates the rows it could not meet; a feasible tick is solved exactly as
  // without the elastic mode.
  const test::GaitSpec gait = test::trot();
  const test::Scenario s = test::makeScenario(gait);
  MotionConfig config = test::configFor(gait);
  config.kinematic_soft_samples = 0;
  ASSERT_GT(config.elastic_weight, 0.0);
  MotionPlanner planner(s.robot.model, config);
  planner.plan(s.input);
  const test::Scenario next = test::makeScenario(gait, test::flat(), 0.02);

  MotionModel broken = s.robot.model;
  broken.d_min = 0.6;
  broken.d_max = 0.3;
  MotionPlanner infeasible(broken, config);
  infeasible.setState(planner.state());
  const MotionResult a = infeasible.plan(next.input);
  EXPECT_EQ(a.solve.status, SolveStatus::kRelaxed) << static_cast<int>(a.solve.status);
  EXPECT_FALSE(a.kept_previous);
  EXPECT_GT(a.solve.max_violation, 1e-3);  // no plan meets d_min > d_max
  ASSERT_FALSE(a.trajectory.empty());
  EXPECT_EQ(a.trajectory.startTime(), next.input.time);
  for (const QuinticSegment& seg : a.trajectory.segments()) {
    EXPECT_TRUE(seg.coefficients.allFinite());
  }

  MotionConfig plain = config;
  plain.elastic_weight = 0.0;
  MotionPlanner with(s.robot.model, config), without(s.robot.model, plain);
  with.setState(planner.state());
  without.setState(planner.state());
  const MotionResult b = with.plan(next.input);
  const MotionResult c = without.plan(next.input);
  EXPECT_EQ(b.solve.status, SolveStatus::kOptimal);
  EXPECT_EQ(b.solve.iterations, c.solve.iterations);
  ASSERT_EQ(b.trajectory.segments().size(), c.trajectory.segments().size());
  for (std::size_t k = 0; k < b.trajectory.segments().size(); ++k) {
    EXPECT_EQ(b.trajectory.segments()[k].coefficients, c.trajectory.segments()[k].coefficients);
  }
}

TEST(MotionPlanner, TorsoModeReturnsTheRegularizer) {
  // --mode torso (4.1): no solver; the plan is the path regularizer, its pitch the scaled
  // pitch of the plane through the feet on a 10 % ramp (within 5 %: the adapted plane lifts
  // swinging feet to their targets at their lift-off x, y), its yaw the heading.
  const test::GaitSpec gait = test::trot();
  const test::Terrain ramp = [](double x, double) { return 0.1 * x; };
  const test::Scenario s = test::makeScenario(gait, ramp);
  MotionConfig config = test::configFor(gait);
  config.mode = PlanMode::kTorso;
  config.torso.pitch_scale = 0.5;
  MotionPlanner planner(s.robot.model, config);
  const MotionResult& r = planner.plan(s.input);
  EXPECT_EQ(r.solve.status, SolveStatus::kNotRun);
  EXPECT_EQ(r.solve.solver, "torso");
  const MotionState st = r.trajectory.evaluate(s.input.time + 0.3);
  EXPECT_NEAR(st.position(kPitch), -0.5 * std::atan(0.1), 0.05 * 0.5 * std::atan(0.1));
  EXPECT_NEAR(st.position(kYaw), 0.0, 1e-12);
  EXPECT_NEAR(st.position(kRoll), 0.0, 1e-12);
  // Height: nominal above the plane under the CoM, lowered until no hip stands higher above the
  // ramp than on flat ground (torso.limit_leg_extension): with half the ramp's pitch the hind
  // hips do, by extensionExcess (checked against direct geometry in torso_control_test).
  double drop = 0.0;
  for (const StanceFoot& f : s.input.phases.front().stance) {
    drop = std::max(drop, extensionExcess(TerrainPlane{0.1, 0.0, 0.0}, 0.0, st.position(kPitch),
                                          f.r_b_com_hip));
  }
  EXPECT_GT(drop, 0.005);
  EXPECT_NEAR(st.position(kZ), 0.1 * st.position(kX) + config.torso.nominal_height - drop, 5e-3);
  // Without the limit: nominal above the plane.
  config.torso.limit_leg_extension = false;
  MotionPlanner unlimited(s.robot.model, config);
  const MotionState su = unlimited.plan(s.input).trajectory.evaluate(s.input.time + 0.3);
  EXPECT_NEAR(su.position(kZ), 0.1 * su.position(kX) + config.torso.nominal_height, 5e-3);
}

TEST(MotionPlanner, CoefficientSpaceSlsqpAgreesWithTheSqp) {
  // SLSQP on the thesis' own form (Eq. 4.5 coefficients, explicit C2 junction equalities)
  // reaches the SQP's optimum: the knot-state elimination changes nothing.
  test::GaitSpec gait = test::trot();
  gait.horizon_cycles = 0.5;
  const test::Scenario s = test::makeScenario(gait);
  MotionConfig config = test::configFor(gait);
  config.dofs = DofSelection::kTranslation;
  MotionPlanner sqp(s.robot.model, config);
  const MotionResult a = sqp.plan(s.input);
  config.solver = SolverKind::kSlsqp;
  config.slsqp_coefficient_space = true;
  MotionPlanner slsqp(s.robot.model, config);
  const MotionResult b = slsqp.plan(s.input);
  ASSERT_EQ(b.solve.status, SolveStatus::kOptimal);
  EXPECT_GT(b.solve.equalities, 0u);
  EXPECT_NEAR(a.solve.cost, b.solve.cost, 1e-6 * (1.0 + b.solve.cost));
}

}  // namespace
}  // namespace stride::motion
