#pragma once
// Contact force limits of one stance foot (thesis 5.2, after Bellicoso et al. 2016): the
// friction cone ‖λ_t‖ ≤ μ λ_n, linearized as a pyramid of k facets built around a given unit
// terrain normal n, and a minimum normal force λ_n ≥ f_min (so the foot stays loaded and the
// contact assumption holds). Written as rows D λ ≤ f with λ the foot's 3D contact force in W.
//
// The tangent directions t_j = cos(θ_j) t₁ + sin(θ_j) t₂, θ_j = 2πj/k, span the tangent plane
// (t₁ is the reference direction projected onto it). Facet j is t_jᵀλ ≤ μ' nᵀλ, with
// μ' = μ cos(π/k) for the inscribed pyramid (its facets touch the cone from inside, so every
// admissible force is inside the true cone) or μ' = μ for the circumscribed one (the classic
// |λ_x| ≤ μ λ_z box, slightly outside the cone between the facets).
#include <Eigen/Core>

#include "stride/common/friction.hpp"
#include "stride/common/types.hpp"

namespace stride::wbc {

struct FrictionPyramidSettings {
  // The robot model's default too, so a controller without a robot config agrees with
  // wbc-step, which takes the robot's coefficient.
  double mu = kDefaultFrictionCoefficient;
  int facets = 4;                 // k ≥ 3
  bool inscribed = true;          // μ' = μ cos(π/k) (true) or μ (false)
  double min_normal_force = 5.0;  // N, f_min ≥ 0
  double max_normal_force = 0.0;  // N; ≤ 0 means no upper bound
};

// Rows per foot: k facets, one minimum normal force, one maximum if configured.
int frictionPyramidRows(const FrictionPyramidSettings& settings);

// Orthonormal tangents (t₁, t₂) of the plane ⟂ normal, with t₁ along reference projected onto
// the plane (falls back to another world axis when reference is almost parallel to normal).
void tangentBasis(const Vector3& normal, const Vector3& reference, Vector3& t1, Vector3& t2);

// Writes the rows (frictionPyramidRows × 3) and the right-hand side for a foot with unit normal
// `normal` into D and f: D λ ≤ f. Allocation-free; D and f may be blocks.
void frictionPyramid(const Vector3& normal, const FrictionPyramidSettings& settings,
                     Eigen::Ref<MatrixX> D, Eigen::Ref<VectorX> f,
                     const Vector3& reference = Vector3::UnitX());

// Largest violation max_j (D λ − f)_j of the pyramid about `normal` (≤ 0 when inside); for tests
// and logs.
double frictionPyramidViolation(const Vector3& normal, const FrictionPyramidSettings& settings,
                                const Vector3& lambda, const Vector3& reference = Vector3::UnitX());

}  // namespace stride::wbc
