#pragma once
// Foothold correction with terrain knowledge (thesis 3.3.2-3.3.3), in W (x, y), m.
#include <cmath>

#include "stride/common/types.hpp"

namespace stride::foothold {

// Eq. 3.4: f = w exp(-|r_des - r_edge|^2 / (2 sigma^2)). stride's choice: max f = w, as the thesis
// says (its 1/sqrt(2 pi sigma^2) factor dropped), so w is the largest pull-back in metres.
inline double gaussianEdgeWeight(const Position& r_des, const Position& r_edge, double sigma,
                                 double w) {
  return w * std::exp(-(r_des - r_edge).squaredNorm() / (2.0 * sigma * sigma));
}

// Eq. 3.5: r_Corr = r_Des - f r_hat, r_hat the unit vector from the previous foothold towards
// r_Des: the foothold is pulled back from an edge ahead.
inline Position avoidEdge(const Position& r_des, const Position& r_edge,
                          const Eigen::Vector2d& r_hat, double sigma, double w) {
  return r_des - gaussianEdgeWeight(r_des, r_edge, sigma, w) * r_hat;
}

// Eq. 3.6: r_Corr = r_Edge + w r_hat: a safe distance w beyond the edge. stride passes the far
// end of the unsafe run as r_edge (the edge's size, 3.3.1), so the foot clears the whole unsafe
// region, not only its first cell.
inline Position stepOverEdge(const Position& r_edge, const Eigen::Vector2d& r_hat, double w) {
  return r_edge + w * r_hat;
}

}  // namespace stride::foothold
