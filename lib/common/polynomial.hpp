#pragma once
// One segment of a piecewise polynomial as the stream carries it (formats/README.md,
// PolynomialSegment): per dimension d, the coefficients c_j of Σ_j c_j τ^(degree − j), highest
// power first (Eq. 4.3), τ the time since the segment's start.

namespace stride {

// The value and the first two derivatives at τ of the polynomial with coefficients c[0..degree],
// by Horner's scheme (one pass, no powers).
inline void evaluatePolynomial(const double* c, int degree, double tau, double& value,
                               double& first, double& second) {
  value = first = second = 0.0;
  for (int j = 0; j <= degree; ++j) {
    second = second * tau + 2.0 * first;
    first = first * tau + value;
    value = value * tau + c[j];
  }
}

}  // namespace stride
