// Horner's value and derivatives of a segment against the sum of powers and against central
// differences of the value.
#include "stride/common/polynomial.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace stride {
namespace {

TEST(Polynomial, ValueAndDerivativesMatchTheSumOfPowers) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coefficient(-2.0, 2.0), time(0.0, 0.8);
  for (int degree : {0, 1, 2, 3, 5}) {
    std::vector<double> c(static_cast<std::size_t>(degree) + 1);
    for (double& x : c) x = coefficient(rng);
    const double tau = time(rng);
    double value = 0.0, first = 0.0, second = 0.0;
    evaluatePolynomial(c.data(), degree, tau, value, first, second);
    double v = 0.0, d1 = 0.0, d2 = 0.0;
    for (int j = 0; j <= degree; ++j) {
      const int p = degree - j;  // highest power first
      v += c[j] * std::pow(tau, p);
      if (p >= 1) d1 += c[j] * p * std::pow(tau, p - 1);
      if (p >= 2) d2 += c[j] * p * (p - 1) * std::pow(tau, p - 2);
    }
    EXPECT_NEAR(value, v, 1e-13) << degree;
    EXPECT_NEAR(first, d1, 1e-13) << degree;
    EXPECT_NEAR(second, d2, 1e-12) << degree;
    // The derivatives are the value's rates of change.
    const double h = 1e-5;
    double vp, vm, unused1, unused2;
    evaluatePolynomial(c.data(), degree, tau + h, vp, unused1, unused2);
    evaluatePolynomial(c.data(), degree, tau - h, vm, unused1, unused2);
    EXPECT_NEAR(first, (vp - vm) / (2 * h), 1e-8) << degree;
    EXPECT_NEAR(second, (vp - 2 * value + vm) / (h * h), 1e-3) << degree;
  }
}

}  // namespace
}  // namespace stride
