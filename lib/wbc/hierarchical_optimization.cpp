#include "stride/wbc/hierarchical_optimization.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stride::wbc {

const char* toString(HoStatus status) {
  switch (status) {
    case HoStatus::kOptimal:
      return "optimal";
    case HoStatus::kRelaxed:
      return "relaxed";
    case HoStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

namespace {

int atLeastOne(int n) {
  return std::max(n, 1);
}

}  // namespace

HierarchicalOptimization::HierarchicalOptimization(const HoDimensions& dimensions,
                                                   const HoSettings& settings)
    : dims_(dimensions),
      settings_(settings),
      level_(static_cast<std::size_t>(std::max(dimensions.levels_max, 0))),
      reports_(static_cast<std::size_t>(std::max(dimensions.levels_max, 0))),
      A_all_(MatrixX::Zero(atLeastOne(dimensions.equality_rows_max),
                           atLeastOne(dimensions.variables_max))),
      D_all_(MatrixX::Zero(atLeastOne(dimensions.inequality_rows_max),
                           atLeastOne(dimensions.variables_max))),
      b_all_(VectorX::Zero(atLeastOne(dimensions.equality_rows_max))),
      f_all_(VectorX::Zero(atLeastOne(dimensions.inequality_rows_max))),
      v_all_(VectorX::Zero(atLeastOne(dimensions.inequality_rows_max))),
      x_(VectorX::Zero(atLeastOne(dimensions.variables_max))),
      Z_(MatrixX::Zero(atLeastOne(dimensions.variables_max), atLeastOne(dimensions.variables_max))),
      Z_next_(MatrixX::Zero(atLeastOne(dimensions.variables_max),
                            atLeastOne(dimensions.variables_max))),
      B_(MatrixX::Zero(atLeastOne(dimensions.equality_rows_max),
                       atLeastOne(dimensions.variables_max))),
      r_(VectorX::Zero(atLeastOne(dimensions.equality_rows_max))),
      H_(MatrixX::Zero(atLeastOne(dimensions.variables_max + dimensions.inequality_rows_max),
                       atLeastOne(dimensions.variables_max + dimensions.inequality_rows_max))),
      C_(MatrixX::Zero(atLeastOne(2 * dimensions.inequality_rows_max),
                       atLeastOne(dimensions.variables_max + dimensions.inequality_rows_max))),
      g_(VectorX::Zero(atLeastOne(dimensions.variables_max + dimensions.inequality_rows_max))),
      d_(VectorX::Zero(atLeastOne(2 * dimensions.inequality_rows_max))),
      identity_(MatrixX::Identity(atLeastOne(dimensions.variables_max),
                                  atLeastOne(dimensions.variables_max))),
      sol_(VectorX::Zero(atLeastOne(dimensions.variables_max + dimensions.inequality_rows_max))),
      active_rows_(Eigen::VectorXi::Zero(atLeastOne(2 * dimensions.inequality_rows_max))),
      is_active_(Eigen::VectorXi::Zero(atLeastOne(2 * dimensions.inequality_rows_max))),
      CAt_(MatrixX::Zero(
          atLeastOne(dimensions.variables_max + dimensions.inequality_rows_max),
          atLeastOne(dimensions.equality_rows_max + 2 * dimensions.inequality_rows_max))),
      NA_(MatrixX::Zero(atLeastOne(dimensions.variables_max + dimensions.inequality_rows_max),
                        atLeastOne(dimensions.variables_max + dimensions.inequality_rows_max))),
      M_(MatrixX::Zero(atLeastOne(dimensions.equality_rows_max + dimensions.inequality_rows_max),
                       atLeastOne(dimensions.variables_max + dimensions.inequality_rows_max))),
      p0_(VectorX::Zero(atLeastOne(dimensions.variables_max + dimensions.inequality_rows_max))),
      p_(VectorX::Zero(atLeastOne(dimensions.variables_max + dimensions.inequality_rows_max))),
      rhs_(VectorX::Zero(atLeastOne(dimensions.equality_rows_max + dimensions.inequality_rows_max +
                                    dimensions.variables_max))),
      t_(VectorX::Zero(atLeastOne(dimensions.variables_max + dimensions.inequality_rows_max))),
      viol_(VectorX::Zero(atLeastOne(2 * dimensions.inequality_rows_max))),
      residual_(VectorX::Zero(atLeastOne(dimensions.equality_rows_max))),
      Cw_(MatrixX::Zero(atLeastOne(2 * dimensions.inequality_rows_max),
                        atLeastOne(dimensions.variables_max))),
      dw_(VectorX::Zero(atLeastOne(2 * dimensions.inequality_rows_max))),
      face_residual_(VectorX::Zero(
          atLeastOne(dimensions.equality_rows_max + 2 * dimensions.inequality_rows_max))),
      A_eq_(MatrixX::Zero(atLeastOne(dimensions.equality_rows_max),
                          atLeastOne(dimensions.variables_max + dimensions.inequality_rows_max))),
      qr_face_(dimensions.variables_max + dimensions.inequality_rows_max,
               dimensions.equality_rows_max + 2 * dimensions.inequality_rows_max),
      qr_ls_(dimensions.equality_rows_max + dimensions.inequality_rows_max,
             dimensions.variables_max + dimensions.inequality_rows_max),
      Rt_(MatrixX::Zero(atLeastOne(dimensions.variables_max + dimensions.inequality_rows_max),
                        atLeastOne(dimensions.variables_max + dimensions.inequality_rows_max))),
      u_(VectorX::Zero(atLeastOne(dimensions.variables_max + dimensions.inequality_rows_max))),
      qr_min_(dimensions.variables_max + dimensions.inequality_rows_max,
              dimensions.variables_max + dimensions.inequality_rows_max),
      factor_(atLeastOne(dimensions.variables_max + dimensions.inequality_rows_max)),
      identity_factor_(atLeastOne(dimensions.variables_max)),
      qp_(atLeastOne(dimensions.variables_max + dimensions.inequality_rows_max),
          std::max(dimensions.equality_rows_max, 0),
          std::max(2 * dimensions.inequality_rows_max, 0), settings.qp),
      null_space_(std::max(dimensions.equality_rows_max, 0),
                  std::max(dimensions.variables_max, 0)) {
  if (dimensions.variables_max < 1 || dimensions.levels_max < 1 ||
      dimensions.equality_rows_max < 0 || dimensions.inequality_rows_max < 0) {
    throw std::invalid_argument(
        "HierarchicalOptimization: need variables_max ≥ 1, levels_max ≥ 1, row counts ≥ 0");
  }
}

void HierarchicalOptimization::reset(int n) {
  if (n < 1 || n > dims_.variables_max) {
    throw std::invalid_argument("HierarchicalOptimization::reset: n must be in 1..variables_max");
  }
  n_ = n;
  levels_ = 0;
  eq_rows_ = 0;
  in_rows_ = 0;
  status_ = HoStatus::kOptimal;
  failed_level_ = -1;
}

int HierarchicalOptimization::addLevel(LevelMode mode) {
  if (n_ < 1) throw std::logic_error("HierarchicalOptimization::addLevel before reset");
  if (levels_ >= dims_.levels_max) {
    throw std::invalid_argument("HierarchicalOptimization::addLevel: more than levels_max");
  }
  Level& level = level_[static_cast<std::size_t>(levels_)];
  level.mode = mode;
  level.eq_begin = level.eq_end = eq_rows_;
  level.in_begin = level.in_end = in_rows_;
  return levels_++;
}

HierarchicalOptimization::EqualityRows HierarchicalOptimization::addEqualities(int rows) {
  if (levels_ == 0) throw std::logic_error("HierarchicalOptimization: addLevel first");
  if (rows < 0 || eq_rows_ + rows > dims_.equality_rows_max) {
    throw std::invalid_argument("HierarchicalOptimization: more than equality_rows_max rows");
  }
  const int begin = eq_rows_;
  eq_rows_ += rows;
  level_[static_cast<std::size_t>(levels_ - 1)].eq_end = eq_rows_;
  return {A_all_.block(begin, 0, rows, n_), b_all_.segment(begin, rows)};
}

HierarchicalOptimization::InequalityRows HierarchicalOptimization::addInequalities(int rows) {
  if (levels_ == 0) throw std::logic_error("HierarchicalOptimization: addLevel first");
  if (rows < 0 || in_rows_ + rows > dims_.inequality_rows_max) {
    throw std::invalid_argument("HierarchicalOptimization: more than inequality_rows_max rows");
  }
  const int begin = in_rows_;
  in_rows_ += rows;
  level_[static_cast<std::size_t>(levels_ - 1)].in_end = in_rows_;
  return {D_all_.block(begin, 0, rows, n_), f_all_.segment(begin, rows)};
}

void HierarchicalOptimization::addEqualities(const Eigen::Ref<const MatrixX>& A,
                                             const Eigen::Ref<const VectorX>& b, double weight) {
  if (A.cols() != n_ || A.rows() != b.size()) {
    throw std::invalid_argument("HierarchicalOptimization::addEqualities: size mismatch");
  }
  auto rows = addEqualities(static_cast<int>(A.rows()));
  rows.A = weight * A;
  rows.b = weight * b;
}

void HierarchicalOptimization::addInequalities(const Eigen::Ref<const MatrixX>& D,
                                               const Eigen::Ref<const VectorX>& f) {
  if (D.cols() != n_ || D.rows() != f.size()) {
    throw std::invalid_argument("HierarchicalOptimization::addInequalities: size mismatch");
  }
  auto rows = addInequalities(static_cast<int>(D.rows()));
  rows.D = D;
  rows.f = f;
}

Eigen::VectorBlock<const VectorX> HierarchicalOptimization::slacks(int level) const {
  const Level& l = level_.at(static_cast<std::size_t>(level));
  return v_all_.segment(l.in_begin, l.in_end - l.in_begin);
}
Eigen::Block<const MatrixX> HierarchicalOptimization::A(int level) const {
  const Level& l = level_.at(static_cast<std::size_t>(level));
  return A_all_.block(l.eq_begin, 0, l.eq_end - l.eq_begin, n_);
}
Eigen::VectorBlock<const VectorX> HierarchicalOptimization::b(int level) const {
  const Level& l = level_.at(static_cast<std::size_t>(level));
  return b_all_.segment(l.eq_begin, l.eq_end - l.eq_begin);
}
Eigen::Block<const MatrixX> HierarchicalOptimization::D(int level) const {
  const Level& l = level_.at(static_cast<std::size_t>(level));
  return D_all_.block(l.in_begin, 0, l.in_end - l.in_begin, n_);
}
Eigen::VectorBlock<const VectorX> HierarchicalOptimization::f(int level) const {
  const Level& l = level_.at(static_cast<std::size_t>(level));
  return f_all_.segment(l.in_begin, l.in_end - l.in_begin);
}

void HierarchicalOptimization::buildInequalitiesAbove(const Level& level) {
  // Rows of every higher priority, in the reduced variables: D_q Z z ≤ f_q + v*_q − D_q x.
  const int mh = level.in_begin;
  if (mh == 0) return;
  const auto Z = Z_.topLeftCorner(n_, nz_);
  const auto D = D_all_.topLeftCorner(mh, n_);
  if (z_identity_) {
    C_.topLeftCorner(mh, nz_) = D;
  } else {
    C_.topLeftCorner(mh, nz_).noalias() = D * Z;
  }
  d_.head(mh) = f_all_.head(mh) + v_all_.head(mh);
  d_.head(mh).noalias() -= D * x_.head(n_);
  // x satisfies these rows (v* was computed from it), so a negative entry is rounding: clamp it,
  // so that z = 0 stays feasible. The feasible set left to a lower priority can be the single
  // point z = 0 (rows through it whose normals span the null space, with zero right-hand
  // sides); lib/qp solves that exactly (its rounding term for x = 0, tests/wbc
  // SinglePointLeftByAboveNeedsNoRetry), so no margin is added here.
  for (int j = 0; j < mh; ++j) d_(j) = std::max(d_(j), 0.0);
}

qp::QpStatus HierarchicalOptimization::solveHard(const Level& level, LevelReport& report) {
  // The equalities are eliminated with the QR already taken for the null space (null_space_
  // holds B = A_p Z): z = z0 + N w with z0 = B⁺ r, the minimum-norm solution, and N = null(B).
  // As z0 ⟂ N, ‖z‖² = ‖z0‖² + ‖w‖²: the QP in w has H = I and only the inequalities, so the
  // dual active-set method spends no iterations on equalities.
  const int me = level.eq_end - level.eq_begin;
  const int mh = level.in_begin;
  const int mi = level.in_end - level.in_begin;
  const int nz = nz_;
  const int m = mh + mi;
  buildInequalitiesAbove(level);
  const auto Z = Z_.topLeftCorner(n_, nz);
  const auto Dp = D_all_.block(level.in_begin, 0, mi, n_);
  if (z_identity_) {
    C_.block(mh, 0, mi, nz) = Dp;
  } else {
    C_.block(mh, 0, mi, nz).noalias() = Dp * Z;
  }
  d_.segment(mh, mi) = f_all_.segment(level.in_begin, mi);
  d_.segment(mh, mi).noalias() -= Dp * x_.head(n_);
  const auto C = C_.topLeftCorner(m, nz);
  const auto d = d_.head(m);

  auto z0 = sol_.head(nz);
  int k = nz;
  if (me > 0) {
    k = static_cast<int>(null_space_.basis().cols());
    const double inconsistency = null_space_.minimumNormSolution(r_.head(me), z0);
    const double scale = 1.0 + r_.head(me).cwiseAbs().maxCoeff();
    if (inconsistency > 1e-9 * scale) return qp::QpStatus::kInfeasible;
  } else {
    z0.setZero();
  }
  report.qp_variables = k;
  report.qp_equalities = 0;
  report.qp_inequalities = m;
  auto dw = dw_.head(m);
  dw = d;
  dw.noalias() -= C * z0;
  if (k == 0) {
    // Nothing left to choose: z0 must satisfy the inequalities (to lib/qp's tolerance).
    const double z_norm = z0.norm();
    for (int j = 0; j < m; ++j) {
      const double tol =
          settings_.qp.feasibility_tolerance * (std::abs(d(j)) + C.row(j).norm() * z_norm) + 1e-12;
      if (dw(j) < -tol) return qp::QpStatus::kInfeasible;
    }
    return qp::QpStatus::kOptimal;
  }
  auto Cw = Cw_.topLeftCorner(m, k);
  if (me > 0) {
    Cw.noalias() = C * null_space_.basis();
  } else {
    Cw = C;
  }
  // J0 = I is reused while the size does not change.
  if (identity_factor_.size() != k) {
    identity_factor_.setInverseCholeskyFactor(identity_.topLeftCorner(k, k));
  }
  g_.head(k).setZero();
  const qp::QpStatus status =
      qp_.solve(identity_factor_, g_.head(k), Cw_.topLeftCorner(0, k), r_.head(0), Cw, dw);
  if (status != qp::QpStatus::kOptimal) return status;
  if (me > 0) {
    z0.noalias() += null_space_.basis() * qp_.x();
  } else {
    z0 = qp_.x();
  }
  return status;
}

bool HierarchicalOptimization::refineUnconstrained(int nz, int mi, int mc, double rho) {
  // No active rows: the regularized solution is the least-squares one up to O(ρ/σ²). One
  // step of iterative refinement with the factor at hand, p += (H₀ + ρ I_z)⁻¹ ρ (z, 0),
  // shrinks that to O(ρ²/σ⁴) for O(n²), instead of the QRs of polish.
  const int nq = nz + mi;
  const auto C = C_.topLeftCorner(mc, nq);
  const auto d = d_.head(mc);
  const auto p_gi = sol_.head(nq);
  auto p = p_.head(nq);
  p.setZero();
  p.head(nz) = rho * p_gi.head(nz);
  const auto L = factor_.L();
  L.triangularView<Eigen::Lower>().solveInPlace(p);
  L.transpose().triangularView<Eigen::Upper>().solveInPlace(p);
  p += p_gi;
  auto viol = viol_.head(mc);
  viol.noalias() = C * p;
  viol -= d;
  const double p_norm = p.norm();
  for (int j = 0; j < mc; ++j) {
    if (viol(j) > 1e-10 * (1.0 + std::abs(d(j)) + C.row(j).norm() * p_norm)) return false;
  }
  sol_.head(nq) = p;
  return true;
}

bool HierarchicalOptimization::nearestFacePoint(int nz, int mi, int mc, int qe, int q, double scale,
                                                int& rank) {
  const int nq = nz + mi;
  const auto C = C_.topLeftCorner(mc, nq);
  const auto d = d_.head(mc);
  const auto B = B_.topLeftCorner(qe, nz);
  const auto r = r_.head(qe);
  const auto p_gi = sol_.head(nq);
  auto CAt = CAt_.topLeftCorner(nq, qe + q);
  auto residual = face_residual_.head(qe + q);
  for (int i = 0; i < qe; ++i) {
    CAt.col(i).head(nz) = B.row(i).transpose();
    CAt.col(i).tail(mi).setZero();
    residual(i) = r(i) - B.row(i).dot(p_gi.head(nz));
  }
  for (int i = 0; i < q; ++i) {
    CAt.col(qe + i) = C.row(active_rows_(i)).transpose();
    residual(qe + i) = d(active_rows_(i)) - C.row(active_rows_(i)).dot(p_gi);
  }
  rank = qr_face_.compute(CAt, settings_.rank_tolerance);
  auto p0 = p0_.head(nq);
  // Dependent active rows must agree with the independent ones (they do, up to rounding, for
  // the active set of a feasible point).
  const double inconsistency = qr_face_.minimumNormSolveTransposed(residual, p0);
  if (inconsistency > 1e-9 * scale) return false;
  p0 += p_gi;
  return true;
}

void HierarchicalOptimization::leastSquaresOnFace(int nz, int mi, int mo, int rank) {
  const int nq = nz + mi;
  const auto B = B_.topLeftCorner(mo, nz);
  const auto r = r_.head(mo);
  const auto p0 = p0_.head(nq);
  auto p = p_.head(nq);
  p = p0;
  const int k = nq - rank;
  if (k <= 0) return;
  auto NA = NA_.topLeftCorner(nq, k);
  qr_face_.rangeComplement(NA);
  auto M = M_.topLeftCorner(mo + mi, k);
  M.topRows(mo).noalias() = B * NA.topRows(nz);
  M.bottomRows(mi) = NA.bottomRows(mi);
  auto rhs = rhs_.head(mo + mi);
  rhs.head(mo) = r;
  rhs.head(mo).noalias() -= B * p0.head(nz);
  rhs.tail(mi) = -p0.tail(mi);
  // M Π = Q [R₁₁ R₁₂; 0 0]: the least-squares t solve [R₁₁ R₁₂] Πᵀt = (Qᵀ rhs)₁, and the
  // minimum-norm one of those comes from the QR of [R₁₁ R₁₂]ᵀ.
  const int rank_ls = qr_ls_.compute(M, settings_.rank_tolerance);
  qr_ls_.applyQt(rhs);
  auto R = M_.topLeftCorner(rank_ls, k);  // M is factorized: its storage holds R now
  qr_ls_.copyR(R);
  auto Rt = Rt_.topLeftCorner(k, rank_ls);
  Rt = R.transpose();
  qr_min_.compute(Rt, 0.0);
  auto u_permuted = u_.head(k);
  qr_min_.minimumNormSolveTransposed(rhs.head(rank_ls), u_permuted);
  auto u = t_.head(k);
  for (int i = 0; i < k; ++i) u(qr_ls_.permutation(i)) = u_permuted(i);
  p.noalias() += NA * u;
}

bool HierarchicalOptimization::joinViolatedRows(int nq, int mc, int& q) {
  const auto C = C_.topLeftCorner(mc, nq);
  const auto d = d_.head(mc);
  const auto p = p_.head(nq);
  auto viol = viol_.head(mc);
  viol.noalias() = C * p;
  viol -= d;
  const double p_norm = p.norm();
  bool feasible = true;
  for (int j = 0; j < mc; ++j) {
    const double tol = 1e-10 * (1.0 + std::abs(d(j)) + C.row(j).norm() * p_norm);
    if (viol(j) > tol) {
      feasible = false;
      if (!is_active_(j)) {
        is_active_(j) = 1;
        active_rows_(q++) = j;
      }
    }
  }
  return feasible;
}

bool HierarchicalOptimization::polish(int me, int nz, int mi, int mc, bool hard_equalities,
                                      double rho) {
  // The face {p = (z, v) : C_A p = d_A} of the active rows A (and of B z = r when the
  // equalities are constraints). From the QR of C_Aᵀ, its point nearest the regularized
  // solution p_GI is p0 = p_GI + C_A⁺ (d_A − C_A p_GI), and N_A = Q₂ spans its directions. On
  // it, min ‖F p − e‖² with F p = (B z, v), e = (r, 0) (only v when B z = r is a constraint) is
  // the least-squares problem min ‖F N_A t − (e − F p0)‖², whose minimum-norm t keeps p near
  // p_GI along the directions the priority does not see (so rows inactive at p_GI stay
  // satisfied).
  const int nq = nz + mi;
  const int mo = hard_equalities ? 0 : me;  // objective rows of B
  const int qe = hard_equalities ? me : 0;  // face rows of B
  const auto d = d_.head(mc);
  const auto B = B_.topLeftCorner(me, nz);
  const auto r = r_.head(me);
  const auto objective = [&](const Eigen::Ref<const VectorX>& p) {
    auto e = residual_.head(mo);
    e.noalias() = B.topRows(mo) * p.head(nz);
    e -= r.head(mo);
    return e.squaredNorm() + p.tail(mi).squaredNorm();
  };
  int q = 0;
  for (int j = 0; j < mc; ++j) {
    is_active_(j) = qp_.isInequalityActive(j) ? 1 : 0;
    if (is_active_(j)) active_rows_(q++) = j;
  }
  if (q == 0 && qe == 0) return refineUnconstrained(nz, mi, mc, rho);
  const double f_regularized = objective(sol_.head(nq));
  double scale = 1.0 + (mc > 0 ? d.cwiseAbs().maxCoeff() : 0.0);
  if (qe > 0) scale += r.cwiseAbs().maxCoeff();
  for (int round = 0; round < settings_.polish_rounds; ++round) {
    int rank = 0;
    if (!nearestFacePoint(nz, mi, mc, qe, q, scale, rank)) return false;
    leastSquaresOnFace(nz, mi, mo, rank);
    const auto p = p_.head(nq);
    bool feasible = joinViolatedRows(nq, mc, q);
    if (feasible && qe > 0) {
      auto e = residual_.head(me);
      e.noalias() = B * p.head(nz);
      e -= r;
      feasible = e.cwiseAbs().maxCoeff() <= 1e-9 * scale;
      if (!feasible) return false;  // the face's own equalities: rounding, not the active set
    }
    if (feasible) {
      if (!(objective(p) <= f_regularized * (1.0 + 1e-12) + 1e-14)) return false;
      sol_.head(nq) = p;
      return true;
    }
  }
  return false;
}

qp::QpStatus HierarchicalOptimization::solveSoft(const Level& level, LevelReport& report,
                                                 bool hard_equalities) {
  const int me = level.eq_end - level.eq_begin;
  const int mh = level.in_begin;
  const int mi = level.in_end - level.in_begin;
  const int nz = nz_;
  const int nq = nz + mi;
  buildInequalitiesAbove(level);
  const auto Z = Z_.topLeftCorner(n_, nz);
  const auto Dp = D_all_.block(level.in_begin, 0, mi, n_);
  const auto B = B_.topLeftCorner(me, nz);

  // ½ [z; v]ᵀ H [z; v] + gᵀ [z; v] is half the objective of the header's QP. With hard
  // equalities, B z = r is a constraint and the objective is ‖v‖² + ρ‖z‖².
  auto H = H_.topLeftCorner(nq, nq);
  H.setZero();
  double scale = mi > 0 ? 1.0 : 0.0;
  if (!hard_equalities) {
    H.topLeftCorner(nz, nz).noalias() = B.transpose() * B;
    if (nz > 0) scale = std::max(scale, H.topLeftCorner(nz, nz).diagonal().maxCoeff());
  }
  if (!(scale > 0.0)) scale = 1.0;
  const double rho = settings_.regularization * scale;
  H.topLeftCorner(nz, nz).diagonal().array() += rho;
  H.bottomRightCorner(mi, mi).setIdentity();
  if (hard_equalities) {
    g_.head(nz).setZero();
  } else {
    g_.head(nz).noalias() = -B.transpose() * r_.head(me);
  }
  g_.segment(nz, mi).setZero();
  const int meq = hard_equalities ? me : 0;
  auto A_eq = A_eq_.topLeftCorner(meq, nq);
  if (hard_equalities) {
    A_eq.leftCols(nz) = B;
    A_eq.rightCols(mi).setZero();
  }

  // [D_q Z, 0] (above) ; [D_p Z, −I] ; [0, −I].
  const int mc = mh + 2 * mi;
  auto C = C_.topLeftCorner(mc, nq);
  C.topRightCorner(mh, mi).setZero();
  if (z_identity_) {
    C.block(mh, 0, mi, nz) = Dp;
  } else {
    C.block(mh, 0, mi, nz).noalias() = Dp * Z;
  }
  C.block(mh, nz, mi, mi).setIdentity();
  C.block(mh, nz, mi, mi) *= -1.0;
  C.block(mh + mi, 0, mi, nz).setZero();
  C.block(mh + mi, nz, mi, mi).setIdentity();
  C.block(mh + mi, nz, mi, mi) *= -1.0;
  d_.segment(mh, mi) = f_all_.segment(level.in_begin, mi);
  d_.segment(mh, mi).noalias() -= Dp * x_.head(n_);
  d_.segment(mh + mi, mi).setZero();

  report.qp_variables = nq;
  report.qp_equalities = meq;
  report.qp_inequalities = mc;
  const qp::QpStatus factor_status = factor_.compute(H);
  if (factor_status != qp::QpStatus::kOptimal) return factor_status;
  qp::QpStatus status = qp_.solve(factor_, g_.head(nq), A_eq, r_.head(meq), C, d_.head(mc));
  if (status != qp::QpStatus::kOptimal) return status;
  sol_.head(nq) = qp_.x();
  if (settings_.polish_rounds > 0 && (mc > 0 || meq > 0)) {
    report.polished = polish(me, nz, mi, mc, hard_equalities, rho);
  }
  return status;
}

HoStatus HierarchicalOptimization::solve() {
  if (n_ < 1) throw std::logic_error("HierarchicalOptimization::solve before reset");
  x_.head(n_).setZero();
  nz_ = n_;
  // Z_0 = I is kept implicit (z_identity_): the first priority's products with it are copies.
  z_identity_ = true;
  status_ = HoStatus::kOptimal;
  failed_level_ = -1;
  for (int p = 0; p < levels_; ++p) reports_[static_cast<std::size_t>(p)] = LevelReport{};

  for (int p = 0; p < levels_; ++p) {
    const Level& level = level_[static_cast<std::size_t>(p)];
    LevelReport& report = reports_[static_cast<std::size_t>(p)];
    bool null_space_ready = false;
    const int me = level.eq_end - level.eq_begin;
    const int mi = level.in_end - level.in_begin;
    report.mode = level.mode;
    report.equality_rows = me;
    report.inequality_rows = mi;
    report.null_space_before = nz_;
    const auto Ap = A_all_.block(level.eq_begin, 0, me, n_);
    const auto Dp = D_all_.block(level.in_begin, 0, mi, n_);

    if (nz_ > 0 && (me > 0 || mi > 0)) {
      const auto Z = Z_.topLeftCorner(n_, nz_);
      if (z_identity_) {
        B_.topLeftCorner(me, nz_) = Ap;
      } else {
        B_.topLeftCorner(me, nz_).noalias() = Ap * Z;
      }
      r_.head(me) = b_all_.segment(level.eq_begin, me);
      r_.head(me).noalias() -= Ap * x_.head(n_);
      // null(B): for the priorities below, and to eliminate a hard priority's equalities.
      null_space_ready = false;
      if (me > 0 &&
          (level.mode == LevelMode::kHard || p + 1 < levels_ || settings_.last_null_space)) {
        null_space_.compute(B_.topLeftCorner(me, nz_), settings_.rank_tolerance);
        null_space_ready = true;
      }

      qp::QpStatus qp_status;
      if (level.mode == LevelMode::kHard) {
        qp_status = solveHard(level, report);
        if (qp_status == qp::QpStatus::kInfeasible) {
          // Keep the equalities, slack the inequalities; if the equalities themselves conflict
          // with the rows above, slack everything (the Bellicoso formulation).
          report.relaxed = true;
          qp_status = solveSoft(level, report, true);
          if (qp_status == qp::QpStatus::kInfeasible) {
            report.relaxed_equalities = true;
            qp_status = solveSoft(level, report, false);
          }
        }
      } else {
        qp_status = solveSoft(level, report, false);
      }
      report.qp_status = qp_status;
      report.qp_iterations = qp_.iterations();
      if (qp_status != qp::QpStatus::kOptimal) {
        status_ = HoStatus::kFailed;
        failed_level_ = p;
        if (z_identity_) Z_.topLeftCorner(n_, n_).setIdentity();  // for nullSpace()
        return status_;
      }
      report.solved = true;
      if (report.relaxed) status_ = HoStatus::kRelaxed;
      if (z_identity_) {
        x_.head(n_) += sol_.head(nz_);
      } else {
        x_.head(n_).noalias() += Z * sol_.head(nz_);
      }
    }

    // v*_p = max(D_p x − f_p, 0): the QP's own slacks at its optimum, recomputed from x so the
    // bound handed down is exactly what x achieves.
    auto v = v_all_.segment(level.in_begin, mi);
    v.noalias() = Dp * x_.head(n_);
    v -= f_all_.segment(level.in_begin, mi);
    v = v.cwiseMax(0.0);

    // The last priority's null space is only needed on request (HoSettings).
    if (me > 0 && nz_ > 0 && (p + 1 < levels_ || settings_.last_null_space)) {
      if (!null_space_ready)
        null_space_.compute(B_.topLeftCorner(me, nz_), settings_.rank_tolerance);
      const int dim = static_cast<int>(null_space_.basis().cols());
      if (z_identity_) {
        Z_.topLeftCorner(n_, dim) = null_space_.basis();
        z_identity_ = false;
      } else {
        Z_next_.topLeftCorner(n_, dim).noalias() = Z_.topLeftCorner(n_, nz_) * null_space_.basis();
        Z_.swap(Z_next_);
      }
      nz_ = dim;
    }
    report.null_space_after = nz_;
  }
  if (z_identity_) Z_.topLeftCorner(n_, n_).setIdentity();  // for nullSpace()
  return status_;
}

}  // namespace stride::wbc
