#pragma once
// The foothold score of map-score (thesis 2.1.2):
//   s(x, y) = max(1 − Σᵢ wᵢ vᵢ(x, y) / v_crit,ᵢ, 0),   i ∈ {slope, curvature, roughness,
//                                                        uncertainty}          (Eq. 2.1)
//   ŝ(x, y) = 1 if s ≥ s_thresh, else 0  (1 = safe to step on)                 (Eq. 2.2)
// The thesis gives no numbers for wᵢ, v_crit,ᵢ or s_thresh; the defaults below are stride's,
// chosen for a quadruped's point foot (ANYmal class) on a 2 cm map with a 5 cm normal radius.
// With wᵢ = 1 − s_thresh = 0.5, v_crit,ᵢ is the value at which measure i alone makes a cell
// unsafe (ŝ = 0), and smaller values of several measures add up to it. (With wᵢ = 1 a
// measure alone reached ŝ = 0 at half its v_crit: the slope at 20°, so the plain inclines the
// robot can climb were unsafe, half their cells flagged by the sensor's noise.)
#include <algorithm>
#include <cmath>
#include <limits>

namespace stride::map {

struct ScoreConfig {
  // Slope (rad): ~40°, just past where a foot slips at a friction coefficient of 0.7 (35°).
  double slope_weight = 0.5;
  double slope_critical = 0.7;
  // Curvature (1/m): 20/m is a bump of 5 cm radius, about a foot's own size.
  double curvature_weight = 0.5;
  double curvature_critical = 20.0;
  // Roughness (m): 2.5 cm RMS off the local plane, about a foot's radius of unevenness.
  double roughness_weight = 0.5;
  double roughness_critical = 0.025;
  // Uncertainty (m) = upper − lower bound: 0.1 m is ±2.5 cm at 2σ bounds.
  double uncertainty_weight = 0.5;
  double uncertainty_critical = 0.1;
  // Uncertainty used for a cell that has a height but no bounds (a cell filled by inpainting),
  // when the map carries bounds at all. Without bound layers the uncertainty term is left out.
  double unknown_uncertainty = 0.05;
  // s_thresh of Eq. 2.2.
  double threshold = 0.5;
};

// Throws std::invalid_argument on a negative weight, a critical value ≤ 0, a negative unknown
// uncertainty or a threshold outside [0, 1].
void validate(const ScoreConfig& config);

// Eq. 2.1 for one cell. NaN when slope, curvature or roughness is NaN; a NaN uncertainty counts
// as config.unknown_uncertainty (pass 0 to leave the term out).
inline float footholdScore(const ScoreConfig& config, double slope, double curvature,
                           double roughness, double uncertainty) {
  if (std::isnan(slope) || std::isnan(curvature) || std::isnan(roughness)) {
    return std::numeric_limits<float>::quiet_NaN();
  }
  if (std::isnan(uncertainty)) uncertainty = config.unknown_uncertainty;
  const double sum = config.slope_weight * slope / config.slope_critical +
                     config.curvature_weight * curvature / config.curvature_critical +
                     config.roughness_weight * roughness / config.roughness_critical +
                     config.uncertainty_weight * uncertainty / config.uncertainty_critical;
  return static_cast<float>(std::max(1.0 - sum, 0.0));
}

// Eq. 2.2: 1 where s ≥ s_thresh, 0 below, NaN where s is NaN.
inline float binaryScore(const ScoreConfig& config, float score) {
  if (std::isnan(score)) return score;
  return score >= config.threshold ? 1.0f : 0.0f;
}

}  // namespace stride::map
