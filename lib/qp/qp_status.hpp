#pragma once
// Outcome of a dense QP solve (lib/qp). Only kOptimal carries a meaningful solution; the others
// say why the caller should keep its previous solution (a failing solver is not an
// error, the tool emits an Event and goes on).
#include <string_view>

namespace stride::qp {

enum class QpStatus {
  kOptimal,           // KKT point found (unique: the problem is strictly convex)
  kInfeasible,        // the constraints have no common point (detected by the dual method)
  kMaxIterations,     // iteration limit reached; x is the last dual iterate, not feasible
  kNotConvex,         // H (+ regularization) is not positive definite to working precision
  kNumericalFailure,  // NaN/Inf in the inputs or the iterates
};

constexpr std::string_view toString(QpStatus status) {
  switch (status) {
    case QpStatus::kOptimal:
      return "optimal";
    case QpStatus::kInfeasible:
      return "infeasible";
    case QpStatus::kMaxIterations:
      return "max-iterations";
    case QpStatus::kNotConvex:
      return "not-convex";
    case QpStatus::kNumericalFailure:
      return "numerical-failure";
  }
  return "unknown";
}

}  // namespace stride::qp
