// The transcription of 4.2-4.3 against independent references: every inequality's analytic
// Jacobian (ZMP, kinematic, box, regularizer, slack rows; Eq. 4.21, Eq. 4.26, Eq. 4.27, Eq. 4.28
// chained to the variables) against central finite differences in both variable spaces; the
// assembled quadratic cost against a direct evaluation of each term on the trajectory (quadrature
// for Eq. 4.9); the knot-state elimination against the explicit junction and flight equalities; the
// ZMP row of a robot at rest against the distance to the polygon edge.
#include <gtest/gtest.h>

#include <random>

#include "gait_fixtures.hpp"

namespace stride::motion {
namespace {

using test::BuiltProblem;

VectorX perturbedStart(MotionProblem& p, unsigned seed, double scale) {
  VectorX x;
  p.initialPoint(nullptr, x);
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < x.size(); ++i) x(i) += scale * n(rng) * (1.0 + std::abs(x(i)));
  return x;
}

void expectJacobianMatchesFiniteDifferences(MotionProblem& p, const VectorX& x0) {
  VectorX c0, cp, cm;
  MatrixX J;
  p.evaluateInequalities(x0, c0, &J);
  const int m = static_cast<int>(c0.size());
  MatrixX J_fd(m, x0.size());
  for (int j = 0; j < x0.size(); ++j) {
    const double h = 1e-6 * (1.0 + std::abs(x0(j)));
    VectorX x = x0;
    x(j) += h;
    p.evaluateInequalities(x, cp, nullptr);
    x(j) = x0(j) - h;
    p.evaluateInequalities(x, cm, nullptr);
    J_fd.col(j) = (cp - cm) / (2 * h);
  }
  int bad = 0;
  for (int i = 0; i < m; ++i) {
    const double scale = std::max(1.0, J.row(i).cwiseAbs().maxCoeff());
    const double err = (J.row(i) - J_fd.row(i)).cwiseAbs().maxCoeff() / scale;
    if (err > 1e-6) {
      ++bad;
      ADD_FAILURE() << "row " << i << " type " << static_cast<int>(p.rows()[i].type)
                    << " relative error " << err;
      if (bad > 5) return;
    }
  }
}

struct Case {
  test::GaitSpec gait;
  DofSelection dofs;
  KinematicConstraints kin;
};

TEST(MotionProblem, InequalityJacobiansMatchFiniteDifferences) {
  const std::vector<Case> cases = {
      {test::trot(), DofSelection::kFull, KinematicConstraints::kFull},
      {test::flyingTrot(), DofSelection::kFull, KinematicConstraints::kFull},
      {test::staticWalk(), DofSelection::kFull, KinematicConstraints::kTranslational},
      {test::dynamicLateralWalk(), DofSelection::kTranslation, KinematicConstraints::kFull},
      {test::pace(), DofSelection::kFull, KinematicConstraints::kFull},
  };
  unsigned seed = 1;
  for (const Case& c : cases) {
    for (VariableSpace space : {VariableSpace::kKnotStates, VariableSpace::kCoefficients}) {
      SCOPED_TRACE(c.gait.name + (space == VariableSpace::kKnotStates ? " knots" : " coeffs"));
      const test::Scenario s = test::makeScenario(c.gait, test::step(0.3, 0.14));
      MotionConfig config = test::configFor(c.gait);
      config.dofs = c.dofs;
      config.kinematics = c.kin;
      BuiltProblem b;
      test::buildProblem(s, config, space, b);
      // Away from the start so orientation and accelerations are far from zero.
      expectJacobianMatchesFiniteDifferences(b.problem, perturbedStart(b.problem, seed++, 0.05));
    }
  }
}

TEST(MotionProblem, ObjectiveGradientMatchesFiniteDifferences) {
  // The objective SLSQP sees (quadratic cost plus the softened rows' penalty) and its analytic
  // gradient H x + g + sum 2 w e J_i, against central differences, 1e-6 relative.
  for (const auto& gait : {test::trot(), test::pace()}) {
    const test::Scenario s = test::makeScenario(gait, test::step(0.3, 0.14));
    const MotionConfig config = test::configFor(gait);
    BuiltProblem b;
    test::buildProblem(s, config, VariableSpace::kKnotStates, b);
    MotionProblem& p = b.problem;
    const VectorX x = perturbedStart(p, 17, 0.05);
    VectorX c;
    MatrixX J;
    p.evaluateInequalities(x, c, &J);
    VectorX grad = p.hessian() * x + p.linearCost();
    p.addPenaltyGradient(c, J, grad);
    EXPECT_GT(p.penalty(c), 0.0);  // the check covers the penalty
    double worst = 0.0;
    const double scale = std::max(1.0, grad.cwiseAbs().maxCoeff());
    for (int j = 0; j < x.size(); ++j) {
      const double h = 1e-6 * (1.0 + std::abs(x(j)));
      VectorX xp = x, xm = x;
      xp(j) += h;
      xm(j) -= h;
      const double fd = (p.cost(xp) - p.cost(xm)) / (2 * h);
      worst = std::max(worst, std::abs(fd - grad(j)) / scale);
    }
    EXPECT_LT(worst, 1e-6) << gait.name;
  }
}

TEST(MotionProblem, SelectiveWeightingScalesTheKinematicGradient) {
  // 4.3.2: the kinematic rows' Jacobian with weights w equals the unweighted one with the
  // columns of each DoF scaled by w (checked through coefficient-space columns).
  const test::Scenario s = test::makeScenario(test::trot());
  MotionConfig config = test::configFor(test::trot());
  BuiltProblem a, b;
  test::buildProblem(s, config, VariableSpace::kCoefficients, a);
  config.kinematic_gradient_weight << 0.1, 0.2, 1.0, 0.5, 1.0, 0.7;
  test::buildProblem(s, config, VariableSpace::kCoefficients, b);
  VectorX x = perturbedStart(a.problem, 5, 0.02), ca, cb;
  MatrixX Ja, Jb;
  a.problem.evaluateInequalities(x, ca, &Ja);
  b.problem.evaluateInequalities(x, cb, &Jb);
  const int nd = 6;
  int checked = 0;
  for (int i = 0; i < static_cast<int>(ca.size()); ++i) {
    const RowType t = a.problem.rows()[i].type;
    if (t != RowType::kKinematicMin && t != RowType::kKinematicMax) continue;
    for (int j = 0; j < a.problem.splineVariables(); ++j) {
      const int dof = (j / kSplineCoefficients) % nd;
      EXPECT_NEAR(Jb(i, j), config.kinematic_gradient_weight(dof) * Ja(i, j), 1e-12);
    }
    EXPECT_DOUBLE_EQ(ca(i), cb(i));
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

// The cost written term by term on the trajectory of x (Eq. 4.9 by 5-point Gauss-Legendre).
double directCost(MotionProblem& p, const BuiltProblem& b, const MotionConfig& c,
                  const test::Scenario& s, const VectorX& x) {
  PiecewiseQuintic traj;
  p.trajectory(x, traj);
  const std::vector<int>& dofs = p.optimizedDofs();
  double f = 0.0;
  const double gx[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                        0.9061798459386640};
  const double gw[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                        0.4786286704993665, 0.2369268850561891};
  for (const QuinticSegment& seg : traj.segments()) {
    for (int i = 0; i < 5; ++i) {
      const double t = seg.start + 0.5 * seg.duration * (gx[i] + 1.0);
      const MotionState st = traj.evaluate(std::min(t, seg.start + seg.duration - 1e-12));
      for (int d : dofs) {
        f +=
            0.5 * seg.duration * gw[i] * c.acceleration_weight(d) * std::pow(st.acceleration(d), 2);
      }
    }
  }
  for (const Sample& smp : p.samples()) {
    if (!smp.cost) continue;
    const QuinticSegment& seg = traj.segments()[smp.segment];
    const SegmentCoefficients& A = seg.coefficients;
    const Vector6 pos = A * splineBasis(smp.t_local, 0), vel = A * splineBasis(smp.t_local, 1);
    const MotionState ref = b.regularizer.path.evaluate(s.input.time + smp.t);
    for (int d : dofs) {
      f += c.regularizer.position(d) * std::pow(pos(d) - ref.position(d), 2) +
           c.regularizer.velocity(d) * std::pow(vel(d) - ref.velocity(d), 2);
    }
  }
  const MotionState start = traj.evaluate(traj.startTime());
  const auto& last = traj.segments().back();
  const Vector6 pos_f = last.coefficients * splineBasis(last.duration, 0);
  const Vector6 vel_f = last.coefficients * splineBasis(last.duration, 1);
  for (int d : dofs) {
    f += c.initial.position(d) * std::pow(start.position(d) - s.input.zeta(d), 2) +
         c.initial.velocity(d) * std::pow(start.velocity(d) - s.input.zeta_dot(d), 2) +
         c.final_state.position(d) * std::pow(pos_f(d) - b.regularizer.zeta_final(d), 2) +
         c.final_state.velocity(d) * std::pow(vel_f(d) - b.regularizer.zeta_dot_final(d), 2);
  }
  for (int i = 0; i < p.variables() - p.splineVariables(); ++i) {
    const double e = x(p.splineVariables() + i);
    f += c.regularizer_slack_linear * e + c.regularizer_slack_quadratic * e * e;
  }
  // Softened rows: w max(0, -h)^2, with h from the rows (checked against FD elsewhere).
  VectorX h;
  p.evaluateInequalities(x, h, nullptr);
  for (int i = 0; i < static_cast<int>(h.size()); ++i) {
    const InequalityRow& r = p.rows()[i];
    if (r.penalty > 0.0) f += r.penalty * std::pow(r.two_sided ? h(i) : std::min(0.0, h(i)), 2);
  }
  return f;
}

TEST(MotionProblem, QuadraticCostEqualsTheSumOfItsTerms) {
  for (const auto& gait : {test::trot(), test::flyingTrot()}) {
    for (VariableSpace space : {VariableSpace::kKnotStates, VariableSpace::kCoefficients}) {
      const test::Scenario s = test::makeScenario(gait);
      const MotionConfig config = test::configFor(gait);
      BuiltProblem b;
      test::buildProblem(s, config, space, b);
      const VectorX x = perturbedStart(b.problem, 11, 0.05);
      const double direct = directCost(b.problem, b, config, s, x);
      EXPECT_NEAR(b.problem.cost(x), direct, 1e-9 * (1.0 + direct)) << gait.name;
    }
  }
}

TEST(MotionProblem, KnotStatesSatisfyJunctionAndFlightEqualities) {
  // Any knot-state point gives a C2 trajectory, ballistic across flights: the coefficient-space
  // equalities A_eq alpha = b_eq hold for its coefficients (to 1e-9).
  const test::GaitSpec gait = test::flyingTrot();
  const test::Scenario s = test::makeScenario(gait);
  const MotionConfig config = test::configFor(gait);
  BuiltProblem knots, coeffs;
  test::buildProblem(s, config, VariableSpace::kKnotStates, knots);
  test::buildProblem(s, config, VariableSpace::kCoefficients, coeffs);
  const VectorX x = perturbedStart(knots.problem, 2, 0.3);
  PiecewiseQuintic traj;
  knots.problem.trajectory(x, traj);
  VectorX alpha(coeffs.problem.splineVariables());
  const auto& segs = traj.segments();
  for (std::size_t k = 0; k < segs.size(); ++k) {
    for (int d = 0; d < 6; ++d) {
      alpha.segment<6>((k * 6 + d) * 6) = segs[k].coefficients.row(d).transpose();
    }
  }
  ASSERT_GT(coeffs.problem.equalityMatrix().rows(), 0);
  const VectorX r = coeffs.problem.equalityMatrix() * alpha - coeffs.problem.equalityVector();
  EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-9);
  // And directly: continuity of position, velocity and acceleration at every junction.
  for (std::size_t k = 0; k + 1 < segs.size(); ++k) {
    for (int q = 0; q < 3; ++q) {
      const Vector6 end = segs[k].coefficients * splineBasis(segs[k].duration, q);
      const Vector6 begin = segs[k + 1].coefficients * splineBasis(0.0, q);
      EXPECT_LT((end - begin).cwiseAbs().maxCoeff(), 1e-9) << k << " " << q;
    }
  }
  int flights = 0;
  for (std::size_t k = 0; k < segs.size(); ++k) {
    if (!knots.segments[k].flight) continue;
    ++flights;
    const Vector6 acc = segs[k].coefficients * splineBasis(0.5 * segs[k].duration, 2);
    EXPECT_NEAR(acc(kZ), -kGravity, 1e-9);
    EXPECT_NEAR(acc(kX), 0.0, 1e-9);
  }
  EXPECT_GT(flights, 0);
  EXPECT_EQ(knots.problem.formulationEqualities(), coeffs.problem.equalityMatrix().rows());
}

TEST(MotionProblem, ZmpRowAtRestIsTheDistanceToTheEdgeMinusTheMargin) {
  // A robot at rest over a four-leg support: h = d^T (p_CoM - v) - margin for every edge.
  test::GaitSpec g = test::staticWalk();
  g.speed = 0.0;
  g.start_phase = 0.9;  // all four feet on the ground for a while
  test::Scenario s = test::makeScenario(g);
  s.input.zeta_dot.setZero();
  MotionConfig config = test::configFor(g);
  BuiltProblem b;
  test::buildProblem(s, config, VariableSpace::kKnotStates, b);
  // x with the CoM standing still at (0.05, 0.02, 0.45).
  VectorX x;
  b.problem.initialPoint(nullptr, x);
  PiecewiseQuintic still;
  still.segments() = b.regularizer.path.segments();
  for (auto& seg : still.segments()) {
    seg.coefficients.setZero();
    seg.coefficients(kX, 5) = 0.05;
    seg.coefficients(kY, 5) = 0.02;
    seg.coefficients(kZ, 5) = 0.45;
  }
  b.problem.initialPoint(&still, x);
  VectorX c;
  b.problem.evaluateInequalities(x, c, nullptr);
  int checked = 0;
  for (int i = 0; i < static_cast<int>(c.size()); ++i) {
    const InequalityRow& r = b.problem.rows()[i];
    if (r.type != RowType::kZmp) continue;
    const auto& poly = s.input.phases[r.phase].polygon;
    if (poly.size() < 3) continue;
    const Vector3 v0 = poly[r.item], v1 = poly[(r.item + 1) % poly.size()];
    const Vector3 e = (v1 - v0).normalized();
    const Vector3 inward(-e.y(), e.x(), 0.0);
    const double expected =
        inward.dot(Vector3(0.05, 0.02, 0.0) - v0) - config.zmp_margin - config.zmp_sample_margin;
    EXPECT_NEAR(c(i), expected, 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

}  // namespace
}  // namespace stride::motion
