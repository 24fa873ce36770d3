// The foothold QP (Eq. 3.7, Eq. 3.8, Eq. 3.9) against an independent solution: with diagonal
// weights each leg's problem is min of a separable quadratic over its reach polygon, whose
// minimizer is the unconstrained weighted mean if inside, else the best point of the polygon's
// edges (closed form per edge); half-planes are checked by feasibility and optimality against
// sampled feasible points.
#include "stride/foothold/foothold_qp.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "foothold_test_util.hpp"
#include "stride/foothold/foothold_generator.hpp"

namespace stride::foothold {
namespace {

double legCost(const Position& x, const Position& r_corr, const Position& r_prev,
               const FootholdQpWeights& w) {
  const Position a = x - r_corr, b = x - r_prev;
  return 0.5 * (a.dot(w.corrected.cwiseProduct(a)) + b.dot(w.previous.cwiseProduct(b)));
}

// Minimizer of the leg's cost over the polygon around `hip`, by enumeration.
Position referenceMinimizer(const std::vector<Position>& polygon, const Position& hip,
                            const Position& r_corr, const Position& r_prev,
                            const FootholdQpWeights& w) {
  const Eigen::Vector2d h = w.corrected + w.previous;
  const Position unconstrained =
      (w.corrected.cwiseProduct(r_corr) + w.previous.cwiseProduct(r_prev)).cwiseQuotient(h);
  if (test::insidePolygon(polygon, hip, unconstrained, 0.0)) return unconstrained;
  Position best = hip + polygon[0];
  double best_cost = legCost(best, r_corr, r_prev, w);
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Position a = hip + polygon[k], b = hip + polygon[(k + 1) % polygon.size()];
    // Cost along a + t (b - a) is 1/2 h.(a + t e - u)^2 per axis: quadratic in t.
    const Eigen::Vector2d e = b - a, g = a - unconstrained;
    const double t = std::clamp(-(h.cwiseProduct(e)).dot(g) / (h.cwiseProduct(e)).dot(e), 0.0, 1.0);
    const Position p = a + t * e;
    const double c = legCost(p, r_corr, r_prev, w);
    if (c < best_cost) {
      best_cost = c;
      best = p;
    }
  }
  return best;
}

TEST(FootholdQp, MatchesThePerLegEnumeration) {
  const std::vector<Position> polygon = octagonReachPolygon(0.2);
  FootholdQpWeights weights;
  weights.corrected = Eigen::Vector2d(1.0, 2.0);
  weights.previous = Eigen::Vector2d(0.3, 0.1);
  FootholdQp qp(4, polygon, weights, 4);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  for (int trial = 0; trial < 1000; ++trial) {
    std::vector<Position> hips, corr, prev;
    for (int leg = 0; leg < 4; ++leg) {
      hips.emplace_back(u(rng), u(rng));
      corr.emplace_back(hips.back() + Position(u(rng), u(rng)));
      prev.emplace_back(hips.back() + 0.5 * Position(u(rng), u(rng)));
      qp.setLeg(leg, hips[leg], corr[leg], prev[leg]);
    }
    qp.clearHalfPlanes();
    ASSERT_EQ(qp.solve(), qp::QpStatus::kOptimal) << "trial " << trial;
    double cost = 0.0;
    for (int leg = 0; leg < 4; ++leg) {
      const Position expected =
          referenceMinimizer(polygon, hips[leg], corr[leg], prev[leg], weights);
      EXPECT_LT((qp.solution(leg) - expected).norm(), 1e-8) << "trial " << trial << " leg " << leg;
      EXPECT_TRUE(test::insidePolygon(polygon, hips[leg], qp.solution(leg)));
      EXPECT_TRUE(qp.insideReach(leg, qp.solution(leg)));
      cost += legCost(qp.solution(leg), corr[leg], prev[leg], weights);
    }
    EXPECT_NEAR(qp.cost(), cost, 1e-10);
    EXPECT_LE(qp.maxViolation(), 1e-9);
    EXPECT_EQ(qp.inequalityCount(), 32);
  }
}

TEST(FootholdQp, HalfPlanesAreFeasibleAndOptimal) {
  const std::vector<Position> polygon = octagonReachPolygon(0.2);
  FootholdQpWeights weights;
  FootholdQp qp(2, polygon, weights, 2);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.3, 0.3), angle(-3.14, 3.14);
  for (int trial = 0; trial < 200; ++trial) {
    const Position hip(u(rng), u(rng)), corr = hip + Position(u(rng), u(rng));
    qp.setLeg(0, hip, corr, corr);
    qp.setLeg(1, Position(5, 5), Position(5, 5), Position(5, 5));
    qp.clearHalfPlanes();
    const Eigen::Vector2d a(std::cos(angle(rng)), std::sin(angle(rng)));
    const double b = a.dot(hip) + 0.1 * u(rng);  // a line through the polygon
    qp.addHalfPlane(0, a, b);
    ASSERT_EQ(qp.solve(), qp::QpStatus::kOptimal);
    const Position x = qp.solution(0);
    EXPECT_LE(a.dot(x), b + 1e-9);
    EXPECT_TRUE(test::insidePolygon(polygon, hip, x));
    // No sampled feasible point does better.
    const double best = legCost(x, corr, corr, weights);
    for (int s = 0; s < 500; ++s) {
      const Position p = hip + 0.3 * Position(u(rng), u(rng)) / 0.3;
      if (a.dot(p) <= b && test::insidePolygon(polygon, hip, p, 0.0)) {
        EXPECT_GE(legCost(p, corr, corr, weights), best - 1e-12);
      }
    }
    // Without the half-plane the same QP is the plain projection.
    ASSERT_EQ(qp.solve(false), qp::QpStatus::kOptimal);
    EXPECT_EQ(qp.inequalityCount(), 16);
  }
}

TEST(FootholdQp, RejectsBadPolygonsAndWeights) {
  std::vector<Position> clockwise = octagonReachPolygon(0.2);
  std::reverse(clockwise.begin(), clockwise.end());
  EXPECT_THROW(FootholdQp(4, clockwise, {}, 0), std::invalid_argument);
  EXPECT_THROW(FootholdQp(4, {{0, 0}, {1, 0}}, {}, 0), std::invalid_argument);
  FootholdQpWeights zero;
  zero.corrected.setZero();
  EXPECT_THROW(FootholdQp(4, octagonReachPolygon(0.2), zero, 0), std::invalid_argument);
}

}  // namespace
}  // namespace stride::foothold
