#pragma once
// Random strictly convex QPs for the lib/qp tests and benchmarks, feasible by construction:
// every constraint is built around a known point x_feasible (equalities through it, inequalities
// holding at it with a random slack, some with zero slack). A "planted" problem also chooses the
// multipliers and sets g so that x_feasible is the exact optimum (KKT by construction).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

namespace stride::qp::testing {

struct RandomQp {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd A_eq;
  Eigen::VectorXd b_eq;
  Eigen::MatrixXd D;
  Eigen::VectorXd f;
  Eigen::VectorXd x_feasible;
  bool planted = false;  // then x_feasible is the optimum and y_eq, y_in its multipliers
  Eigen::VectorXd y_eq;
  Eigen::VectorXd y_in;
};

struct RandomQpOptions {
  int n = 10;
  int m_eq = 3;
  int m_in = 20;
  double log10_condition = 3.0;  // eigenvalues of H log-uniform over this many decades
  double zero_slack_fraction = 0.3;
  bool planted = false;
  double g_scale = 3.0;  // non-planted: unconstrained minimum ~ this far from x_feasible
};

inline Eigen::MatrixXd randomGaussian(std::mt19937& rng, int rows, int cols) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd M(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) M(i, j) = normal(rng);
  return M;
}

inline RandomQp makeRandomQp(std::mt19937& rng, const RandomQpOptions& o) {
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  RandomQp qp;
  const int n = o.n;
  // H = Q diag(λ) Qᵀ with a random orthogonal Q and a controlled condition number.
  const Eigen::MatrixXd Q =
      Eigen::HouseholderQR<Eigen::MatrixXd>(randomGaussian(rng, n, n)).householderQ();
  Eigen::VectorXd lambda(n);
  for (int i = 0; i < n; ++i) lambda(i) = std::pow(10.0, o.log10_condition * (uniform(rng) - 0.5));
  qp.H = Q * lambda.asDiagonal() * Q.transpose();
  qp.H = 0.5 * (qp.H + qp.H.transpose()).eval();

  qp.x_feasible = randomGaussian(rng, n, 1);
  // Rows with random scale (0.1 .. 10) so that the solver's scaling invariance is exercised.
  const auto scaleRows = [&](Eigen::MatrixXd& M) {
    for (int i = 0; i < M.rows(); ++i) M.row(i) *= std::pow(10.0, 2.0 * uniform(rng) - 1.0);
  };
  qp.A_eq = randomGaussian(rng, o.m_eq, n);
  scaleRows(qp.A_eq);
  qp.b_eq = qp.A_eq * qp.x_feasible;
  qp.D = randomGaussian(rng, o.m_in, n);
  scaleRows(qp.D);
  Eigen::VectorXd slack(o.m_in);
  std::vector<int> zero_slack;
  for (int j = 0; j < o.m_in; ++j) {
    if (uniform(rng) < o.zero_slack_fraction && o.m_eq + static_cast<int>(zero_slack.size()) < n) {
      slack(j) = 0.0;
      zero_slack.push_back(j);
    } else {
      slack(j) = uniform(rng) * qp.D.row(j).norm();
    }
  }
  qp.f = qp.D * qp.x_feasible + slack;

  if (o.planted) {
    qp.planted = true;
    qp.y_eq = randomGaussian(rng, o.m_eq, 1);
    qp.y_in = Eigen::VectorXd::Zero(o.m_in);
    // Most zero-slack constraints get a positive multiplier; the others stay weakly active
    // (zero slack, zero multiplier), the degenerate case of strict complementarity failing.
    for (int j : zero_slack) qp.y_in(j) = uniform(rng) < 0.8 ? 0.1 + 2.0 * uniform(rng) : 0.0;
    qp.g = -qp.H * qp.x_feasible - qp.A_eq.transpose() * qp.y_eq - qp.D.transpose() * qp.y_in;
  } else {
    const Eigen::VectorXd x_target = qp.x_feasible + o.g_scale * randomGaussian(rng, n, 1);
    qp.g = -qp.H * x_target;
  }
  return qp;
}

// A random symmetric positive definite n × n matrix, eigenvalues log-uniform over
// log10_condition decades (the H of makeRandomQp without constraints).
inline Eigen::MatrixXd randomSpd(int n, unsigned seed, double log10_condition = 3.0) {
  std::mt19937 rng(seed);
  RandomQpOptions o;
  o.n = n;
  o.m_eq = 0;
  o.m_in = 0;
  o.log10_condition = log10_condition;
  return makeRandomQp(rng, o).H;
}

}  // namespace stride::qp::testing
