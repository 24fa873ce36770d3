#include "stride/motion/motion_problem.hpp"

#include <algorithm>
#include <cmath>

#include "stride/motion/kinematic_constraint.hpp"
#include "stride/motion/storage_reuse.hpp"

namespace stride::motion {

void MotionProblem::Affine::add(const Affine& other, double scale) {
  constant += scale * other.constant;
  for (int i = 0; i < other.count; ++i) {
    int j = 0;
    while (j < count && index[j] != other.index[i]) ++j;
    if (j == count) {
      index[count] = other.index[i];
      weight[count] = 0.0;
      ++count;
    }
    weight[j] += scale * other.weight[i];
  }
}

void MotionProblem::build(const MotionInput& input, const MotionModel& model,
                          const MotionConfig& config, const std::vector<Segment>& segments,
                          const PathRegularizer& regularizer, const PiecewiseQuintic* previous,
                          const Vector6& zeta_0, const Vector6& zeta_dot_0, VariableSpace space) {
  space_ = space;
  // input_ = input, keeping the phases' storage (per tick: no heap once grown).
  input_.time = input.time;
  input_.zeta = input.zeta;
  input_.zeta_dot = input.zeta_dot;
  input_.v_ref = input.v_ref;
  input_.yaw_rate_ref = input.yaw_rate_ref;
  input_.legs = input.legs;
  resizeKeepingStorage(input_.phases, spare_phases_, input.phases.size());
  for (std::size_t p = 0; p < input.phases.size(); ++p) {
    input_.phases[p].duration = input.phases[p].duration;
    input_.phases[p].polygon = input.phases[p].polygon;
    input_.phases[p].stance = input.phases[p].stance;
  }
  model_ = model;
  config_ = config;
  segments_ = segments;
  regularizer_ = regularizer;
  previous_ = (previous != nullptr && !previous->empty()) ? previous : nullptr;
  zeta_0_ = zeta_0;
  zeta_dot_0_ = zeta_dot_0;

  dofs_.clear();
  const int n_dofs = config.dofs == DofSelection::kFull ? kMotionDofs : 3;
  for (int d = 0; d < n_dofs; ++d) dofs_.push_back(d);

  sampleHorizon(segments_, config.sample_interval, config.zmp_sample_interval, samples_);
  const int ns = static_cast<int>(samples_.size());
  basis_.resize(ns);
  reference_.resize(ns);
  states_.resize(ns);
  L_dot_.resize(ns);
  for (int j = 0; j < ns; ++j) {
    for (int q = 0; q < 3; ++q) basis_[j][q] = splineBasis(samples_[j].t_local, q);
    // The regularizer at the cost grid only (its costs, slack rows and translational leg
    // limits); the ZMP-only samples never read it.
    if (samples_[j].cost || samples_[j].kinematic) {
      reference_[j] = regularizer_.path.evaluate(input_.time + samples_[j].t);
    }
  }
  alpha_.resize(segments_.size());

  // Support planes and half planes per phase (Eq. 4.19-4.21). The plane is the least-squares
  // plane through the most recent stance positions of all legs at the phase start (Eq. 4.2).
  resizeKeepingStorage(phases_, spare_phase_data_, input_.phases.size());
  double t_phase = 0.0;
  for (std::size_t p = 0; p < input_.phases.size(); ++p) {
    const SupportPhase& phase = input_.phases[p];
    PhaseData& data = phases_[p];
    const TerrainPlane plane = adaptedPlaneAt(input_, t_phase + 1e-9);
    data.plane.normal = plane.normal();
    Vector3 centroid = Vector3::Zero();
    for (const Vector3& v : phase.polygon) centroid += v;
    if (!phase.polygon.empty()) centroid /= static_cast<double>(phase.polygon.size());
    data.plane.origin = centroid;
    supportHalfPlanes(phase.polygon, data.plane, config_.zmp_margin + config_.zmp_sample_margin,
                      data.half_planes, vertex_scratch_);
    data.soft = phase.polygon.size() < 3;
    data.base_half_planes = static_cast<int>(data.half_planes.size());
    if (data.soft && config_.zmp_line_band > 0.0) {
      // The band: each softened side row again, hard, moved out by the band (Eq. 4.21 with a
      // negative margin), so the penalty centres the ZMP and the band bounds it. A line's sides
      // are its first two rows (its caps stay hard as they are), a point's are all four.
      const int sides =
          phase.polygon.size() == 1 ? data.base_half_planes : std::min(2, data.base_half_planes);
      for (int h = 0; h < sides; ++h) {
        ZmpHalfPlane band = data.half_planes[h];
        band.c += config_.zmp_line_band;
        data.half_planes.push_back(band);
      }
    }
    t_phase += phase.duration;
  }
  // A polygon's edge that is a neighbouring phase's support line gets no margin: the ZMP is
  // continuous, so at the switch it must be on that line (within the band), where the margin
  // would keep it zmp_margin inside. In the lateral walk the triangle's margin and the line's
  // penalty met there, and the ZMP was 2-8 cm off the line 10-30 ms into every two-foot phase.
  const double polygon_margin = config_.zmp_margin + config_.zmp_sample_margin;
  for (std::size_t p = 0; p < input_.phases.size(); ++p) {
    if (input_.phases[p].polygon.size() < 3) continue;
    PhaseData& data = phases_[p];
    for (const std::size_t q : {p - 1, p + 1}) {
      if (q >= input_.phases.size() || input_.phases[q].polygon.size() != 2) continue;
      for (ZmpHalfPlane& hp : data.half_planes) {
        bool on_edge = true;
        for (const Vector3& x : input_.phases[q].polygon) {
          on_edge =
              on_edge && std::abs(hp.d.dot(x - data.plane.origin) + hp.c + polygon_margin) < 1e-4;
        }
        if (on_edge) hp.c += polygon_margin;
      }
    }
  }

  buildParameterization();
  buildRows();  // assigns the slack variables
  buildCost();
}

void MotionProblem::buildParameterization() {
  const int n = static_cast<int>(segments_.size());
  const int nd = static_cast<int>(dofs_.size());
  maps_.assign(n * nd, CoefficientMap{});
  n_formulation_equalities_ = 0;
  int n_flight = 0;
  for (const Segment& s : segments_) n_flight += s.flight ? 1 : 0;
  n_formulation_equalities_ = nd * (3 * std::max(0, n - 1) + 4 * n_flight);

  if (space_ == VariableSpace::kCoefficients) {
    n_spline_ = n * nd * kSplineCoefficients;
    for (int k = 0; k < n; ++k) {
      for (int dd = 0; dd < nd; ++dd) {
        CoefficientMap& m = maps_[k * nd + dd];
        m.count = kSplineCoefficients;
        for (int j = 0; j < kSplineCoefficients; ++j) m.index[j] = (k * nd + dd) * 6 + j;
        m.Z.setIdentity();
        m.offset.setZero();
      }
    }
    // Explicit equalities: C2 junctions (Eq. 4.15 + acceleration) and ballistic flights.
    A_eq_.setZero(n_formulation_equalities_, n_spline_);
    b_eq_.setZero(n_formulation_equalities_);
    int row = 0;
    for (int dd = 0; dd < nd; ++dd) {
      for (int k = 0; k + 1 < n; ++k) {
        for (int q = 0; q < 3; ++q) {
          const SplineBasis end = splineBasis(segments_[k].duration, q);
          const SplineBasis begin = splineBasis(0.0, q);
          A_eq_.block<1, 6>(row, (k * nd + dd) * 6) = end.transpose();
          A_eq_.block<1, 6>(row, ((k + 1) * nd + dd) * 6) = -begin.transpose();
          ++row;
        }
      }
      for (int k = 0; k < n; ++k) {
        if (!segments_[k].flight) continue;
        for (int j = 0; j < 4; ++j) {
          A_eq_(row, (k * nd + dd) * 6 + j) = 1.0;
          b_eq_(row) = j == 3 ? 0.5 * flightAcceleration(dofs_[dd]) : 0.0;
          ++row;
        }
      }
    }
    return;
  }

  // Knot states: free unless fixed by a flight phase next to the knot.
  A_eq_.resize(0, 0);
  b_eq_.resize(0);
  resizeKeepingStorage(knot_affine_, spare_affine_, nd);
  for (std::vector<Affine>& K : knot_affine_) K.assign(3 * (n + 1), Affine{});
  int next = 0;
  knot_owner_.clear();
  int owner_dof = 0, owner_knot = 0;
  auto freeVar = [&](int quantity) {
    Affine a;
    a.count = 1;
    a.index[0] = next++;
    a.weight[0] = 1.0;
    knot_owner_.push_back({owner_dof, owner_knot, quantity});
    return a;
  };
  for (int dd = 0; dd < nd; ++dd) {
    const double g_d = flightAcceleration(dofs_[dd]);
    std::vector<Affine>& K = knot_affine_[dd];
    for (int i = 0; i <= n; ++i) {
      owner_dof = dd;
      owner_knot = i;
      const bool flight_before = i > 0 && segments_[i - 1].flight;
      const bool flight_after = i < n && segments_[i].flight;
      Affine& p = K[3 * i];
      Affine& v = K[3 * i + 1];
      Affine& a = K[3 * i + 2];
      if (flight_before) {
        // Ballistic image of the previous knot: p + v T + g T^2 / 2, v + g T.
        const double T = segments_[i - 1].duration;
        p = Affine{};
        p.add(K[3 * (i - 1)], 1.0);
        p.add(K[3 * (i - 1) + 1], T);
        p.constant += 0.5 * g_d * T * T;
        v = Affine{};
        v.add(K[3 * (i - 1) + 1], 1.0);
        v.constant += g_d * T;
      } else {
        p = freeVar(0);
        v = freeVar(1);
      }
      if (flight_before || flight_after) {
        a = Affine{};
        a.constant = g_d;
      } else {
        a = freeVar(2);
      }
    }
  }
  n_spline_ = next;
  for (int k = 0; k < n; ++k) {
    const auto Hm = hermiteMatrix(segments_[k].duration);
    for (int dd = 0; dd < nd; ++dd) {
      CoefficientMap& m = maps_[k * nd + dd];
      const std::vector<Affine>& K = knot_affine_[dd];
      for (int e = 0; e < 6; ++e) {
        const Affine& q = K[3 * k + e];
        m.offset += Hm.col(e) * q.constant;
        for (int t = 0; t < q.count; ++t) {
          int c = 0;
          while (c < m.count && m.index[c] != q.index[t]) ++c;
          if (c == m.count) m.index[m.count++] = q.index[t];
          m.Z.col(c) += Hm.col(e) * q.weight[t];
        }
      }
    }
  }
}

void MotionProblem::addTrackingTerm(int k, int dd, const SplineBasis& b, double w, double r) {
  if (w == 0.0) return;
  // w (b^T alpha - r)^2 = 1/2 alpha^T (2 w b b^T) alpha - 2 w r b^T alpha + w r^2.
  const int i = k * static_cast<int>(dofs_.size()) + dd;
  Q_block_[i].noalias() += 2.0 * w * b * b.transpose();
  c_block_[i] -= 2.0 * w * r * b;
  f0_ += w * r * r;
}

void MotionProblem::buildCost() {
  const int n = static_cast<int>(segments_.size());
  const int nd = static_cast<int>(dofs_.size());
  Q_block_.assign(n * nd, Eigen::Matrix<double, 6, 6>::Zero());
  c_block_.assign(n * nd, SplineCoefficients::Zero());
  f0_ = 0.0;

  for (int k = 0; k < n; ++k) {
    const auto Qacc = accelerationCostMatrix(segments_[k].duration);  // Eq. 4.9
    for (int dd = 0; dd < nd; ++dd) {
      Q_block_[k * nd + dd] += 2.0 * config_.acceleration_weight(dofs_[dd]) * Qacc;
    }
  }
  const int ns = static_cast<int>(samples_.size());
  for (int j = 0; j < ns; ++j) {
    const Sample& s = samples_[j];
    const int k = s.segment;
    if (s.cost) {
      const MotionState& ref = reference_[j];  // Eq. 4.14
      bool have_prev = false;
      MotionState prev;
      const double t_abs = input_.time + s.t;
      if (previous_ != nullptr && t_abs >= previous_->startTime() - 1e-9 &&
          t_abs <= previous_->endTime() + 1e-9) {
        prev = previous_->evaluate(t_abs);  // Eq. 4.10
        have_prev = true;
      }
      for (int dd = 0; dd < nd; ++dd) {
        const int d = dofs_[dd];
        addTrackingTerm(k, dd, basis_[j][0], config_.regularizer.position(d), ref.position(d));
        addTrackingTerm(k, dd, basis_[j][1], config_.regularizer.velocity(d), ref.velocity(d));
        if (have_prev) {
          addTrackingTerm(k, dd, basis_[j][0], config_.previous.position(d), prev.position(d));
          addTrackingTerm(k, dd, basis_[j][1], config_.previous.velocity(d), prev.velocity(d));
        }
      }
    }
  }
  // Eq. 4.11 at the plan start, Eq. 4.13 at its end.
  const SplineBasis e0 = splineBasis(0.0, 0), e1 = splineBasis(0.0, 1);
  const double T_end = segments_[n - 1].duration;
  const SplineBasis f0b = splineBasis(T_end, 0), f1b = splineBasis(T_end, 1);
  for (int dd = 0; dd < nd; ++dd) {
    const int d = dofs_[dd];
    addTrackingTerm(0, dd, e0, config_.initial.position(d), zeta_0_(d));
    addTrackingTerm(0, dd, e1, config_.initial.velocity(d), zeta_dot_0_(d));
    addTrackingTerm(n - 1, dd, f0b, config_.final_state.position(d), regularizer_.zeta_final(d));
    addTrackingTerm(n - 1, dd, f1b, config_.final_state.velocity(d),
                    regularizer_.zeta_dot_final(d));
  }

  // Map to the variable space: H += Z^T Q Z, g += Z^T (Q offset + c).
  H_.setZero(n_variables_, n_variables_);
  g_.setZero(n_variables_);
  for (int i = 0; i < n * nd; ++i) {
    const CoefficientMap& m = maps_[i];
    const auto Z = m.Z.leftCols(m.count);
    // At most 6 x 6: storage of fixed maximum size, no heap.
    using Block = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
    const Block ZtQ = Z.transpose() * Q_block_[i];
    const Block ZtQZ = ZtQ * Z;
    const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> gz =
        ZtQ * m.offset + Z.transpose() * c_block_[i];
    for (int a = 0; a < m.count; ++a) {
      g_(m.index[a]) += gz(a);
      for (int b = 0; b < m.count; ++b) H_(m.index[a], m.index[b]) += ZtQZ(a, b);
    }
    f0_ += 0.5 * m.offset.dot(Q_block_[i] * m.offset) + c_block_[i].dot(m.offset);
  }
  // Slack costs lambda_lin eps + lambda_quad eps^2 (Eq. 4.18).
  for (int i = 0; i < static_cast<int>(slack_kind_.size()); ++i) {
    const int v = n_spline_ + i;
    H_(v, v) += 2.0 * config_.regularizer_slack_quadratic;
    g_(v) += config_.regularizer_slack_linear;
  }
}

void MotionProblem::buildRows() {
  rows_.clear();
  const int nd = static_cast<int>(dofs_.size());
  const int ns = static_cast<int>(samples_.size());
  int next_slack = n_spline_;
  std::vector<std::pair<int, RowType>>& slacks = slacks_;  // (variable, what it softens)
  slacks.clear();
  auto newSlack = [&](RowType what) {
    slacks.emplace_back(next_slack, what);
    return next_slack++;
  };
  n_linear_ = n_zmp_ = n_kinematic_ = 0;

  // Eq. 4.16: box on the final position.
  const int last = ns - 1;
  for (int dd = 0; dd < nd; ++dd) {
    const int d = dofs_[dd];
    for (double sign : {-1.0, 1.0}) {
      InequalityRow r;
      r.type = RowType::kFinalBox;
      r.sample = last;
      r.dof = d;
      r.sign = sign;
      r.target = regularizer_.zeta_final(d);
      r.bound = config_.final_box(d);
      rows_.push_back(r);
      ++n_linear_;
    }
  }
  // Eq. 4.17: |xi - pi_xi| <= eps_xi for xi in {z, theta, phi}.
  for (int d : {static_cast<int>(kZ), static_cast<int>(kPitch), static_cast<int>(kRoll)}) {
    if (d >= nd) continue;
    const int eps = newSlack(RowType::kRegularizer);
    for (int j = 0; j < ns; ++j) {
      // At the knots only: rows where xi = pi exactly are all weakly active (degenerate) when
      // the optimum follows the regularizer, and between knots Eq. 4.14 keeps xi near pi.
      if (!samples_[j].cost || !(samples_[j].first_of_segment || j == ns - 1)) continue;
      for (double sign : {-1.0, 1.0}) {
        InequalityRow r;
        r.type = RowType::kRegularizer;
        r.sample = j;
        r.dof = d;
        r.sign = sign;
        r.target = reference_[j].position(d);
        r.slack = eps;
        rows_.push_back(r);
        ++n_linear_;
      }
    }
  }
  // Eq. 4.21 and Eq. 4.22 at the constraint samples.
  int kinematic_sample = 0;
  for (int j = 0; j < ns; ++j) {
    const Sample& s = samples_[j];
    if (!s.constraint) continue;
    const int p = segments_[s.segment].phase;
    const PhaseData& phase = phases_[p];
    const int n_half = static_cast<int>(phase.half_planes.size());
    for (int h = 0; h < n_half; ++h) {
      // Line: [side, -side, cap, cap]; point: [t1, -t1, t2, -t2] (supportHalfPlanes), then the
      // hard band rows. The negated sides are covered by their two-sided partner.
      const bool band = h >= phase.base_half_planes;
      const bool point = input_.phases[p].polygon.size() == 1;
      if (!band && phase.soft && (h == 1 || (point && h == 3))) continue;
      InequalityRow r;
      r.type = RowType::kZmp;
      r.sample = j;
      r.phase = p;
      r.item = h;
      // A line's end caps stay hard: the ZMP can always stay between the two feet, and a
      // one-sided penalty would have a kink the SQP's Gauss-Newton model does not see.
      r.two_sided = !band && phase.soft && (h == 0 || (point && h == 2));
      // The weight is per cost-grid sample, spread over the finer ZMP grid: the penalty
      // approximates the same time integral whatever the grid (and the Hessian's conditioning
      // does not grow with it).
      r.penalty = r.two_sided ? config_.zmp_soft_weight * s.share : 0.0;
      rows_.push_back(r);
      ++n_zmp_;
    }
    if (!input_.phases[p].polygon.empty() && config_.min_normal_force > 0.0) {
      // Unilateral contact: the feet push, n^T F_c >= kappa m g. The ZMP rows are scaled by
      // this force (smooth in alpha); without a floor on it a plan near free fall (z_ddot ~ -g)
      // satisfies any ZMP row (in the lateral walk's two-foot phases the planned ZMP was up to
      // a metre outside the support line).
      InequalityRow r;
      r.type = RowType::kNormalForce;
      r.sample = j;
      r.phase = p;
      rows_.push_back(r);
      ++n_linear_;
    }
    const std::vector<StanceFoot>& stance = input_.phases[p].stance;
    if (s.kinematic && config_.kinematics != KinematicConstraints::kNone && !stance.empty()) {
      const bool soft = kinematic_sample < config_.kinematic_soft_samples;
      ++kinematic_sample;
      for (int f = 0; f < static_cast<int>(stance.size()); ++f) {
        for (RowType type : {RowType::kKinematicMin, RowType::kKinematicMax}) {
          InequalityRow r;
          r.type = type;
          r.sample = j;
          r.phase = p;
          r.item = f;
          r.penalty = soft ? config_.kinematic_soft_weight : 0.0;
          rows_.push_back(r);
          ++n_kinematic_;
        }
      }
    }
  }
  // The regularizer's slacks sit in pairs of rows (+d + eps >= 0, -d + eps >= 0) that already
  // imply eps >= 0; a bound row would only make the active set degenerate.
  slack_kind_.assign(next_slack - n_spline_, RowType::kRegularizer);
  for (const auto& [var, what] : slacks) slack_kind_[var - n_spline_] = what;
  n_soft_ = 0;
  for (const InequalityRow& r : rows_) n_soft_ += r.penalty > 0.0 ? 1 : 0;
  n_variables_ = next_slack;
}

void MotionProblem::computeStates(const VectorX& x) {
  const int n = static_cast<int>(segments_.size());
  const int nd = static_cast<int>(dofs_.size());
  const auto& reg = regularizer_.path.segments();
  for (int k = 0; k < n; ++k) {
    alpha_[k] = reg[k].coefficients;
    for (int dd = 0; dd < nd; ++dd) {
      const CoefficientMap& m = maps_[k * nd + dd];
      SplineCoefficients a = m.offset;
      for (int c = 0; c < m.count; ++c) a += m.Z.col(c) * x(m.index[c]);
      alpha_[k].row(dofs_[dd]) = a.transpose();
    }
  }
  const int ns = static_cast<int>(samples_.size());
  for (int j = 0; j < ns; ++j) {
    const SegmentCoefficients& A = alpha_[samples_[j].segment];
    MotionState& st = states_[j];
    st.position.noalias() = A * basis_[j][0];
    st.velocity.noalias() = A * basis_[j][1];
    st.acceleration.noalias() = A * basis_[j][2];
    if (samples_[j].constraint) {
      L_dot_[j] = angularMomentumRate(model_.inertia, st.position.tail<3>(), st.velocity.tail<3>(),
                                      st.acceleration.tail<3>());
    }
  }
}

double MotionProblem::quadraticCost(const VectorX& x) const {
  Hx_.noalias() = H_ * x;  // into scratch: no temporary
  return 0.5 * x.dot(Hx_) + g_.dot(x) + f0_;
}

double MotionProblem::penalty(const VectorX& c) const {
  double p = 0.0;
  for (int i = 0; i < static_cast<int>(rows_.size()); ++i) {
    const double e = penaltyResidual(i, c(i));
    p += rows_[i].penalty * e * e;
  }
  return p;
}

void MotionProblem::addPenaltyGradient(const VectorX& c, const MatrixX& J,
                                       VectorX& gradient) const {
  for (int i = 0; i < static_cast<int>(rows_.size()); ++i) {
    const double e = penaltyResidual(i, c(i));
    if (e != 0.0) gradient += 2.0 * rows_[i].penalty * e * J.row(i).transpose();
  }
}

void MotionProblem::relaxRow(int i, double weight) {
  InequalityRow& r = rows_[i];
  if (r.penalty > 0.0) return;
  r.penalty = weight;
  r.relaxed = true;
  ++n_soft_;
}

double MotionProblem::cost(const VectorX& x) {
  evaluateInequalities(x, c_scratch_, nullptr);
  return quadraticCost(x) + penalty(c_scratch_);
}

void MotionProblem::chainRule(const SampleGradient& gr, int j, int row, MatrixX& J,
                              const Vector6* w) const {
  const int nd = static_cast<int>(dofs_.size());
  const int k = samples_[j].segment;
  for (int dd = 0; dd < nd; ++dd) {
    const int d = dofs_[dd];
    const double scale = w != nullptr ? (*w)(d) : 1.0;
    const double g0 = gr.d_position(d) * scale, g1 = gr.d_velocity(d) * scale,
                 g2 = gr.d_acceleration(d) * scale;
    if (g0 == 0.0 && g1 == 0.0 && g2 == 0.0) continue;
    const SplineCoefficients b = g0 * basis_[j][0] + g1 * basis_[j][1] + g2 * basis_[j][2];
    const CoefficientMap& m = maps_[k * nd + dd];
    for (int c = 0; c < m.count; ++c) J(row, m.index[c]) += b.dot(m.Z.col(c));
  }
}

void MotionProblem::evaluateInequalities(const VectorX& x, VectorX& c, MatrixX* J) {
  computeStates(x);
  const int m = static_cast<int>(rows_.size());
  c.resize(m);
  if (J != nullptr) J->setZero(m, n_variables_);
  const double d_min = model_.d_min + config_.kinematic_margin;
  const double d_max = model_.d_max - config_.kinematic_margin;
  const double d2_min = d_min * d_min;
  const double d2_max = d_max * d_max;
  const bool rotational_kin =
      config_.kinematics == KinematicConstraints::kFull && config_.dofs == DofSelection::kFull;
  SampleGradient gr;
  for (int i = 0; i < m; ++i) {
    const InequalityRow& r = rows_[i];
    double value = 0.0;
    switch (r.type) {
      case RowType::kFinalBox:
      case RowType::kRegularizer: {
        const double xi = states_[r.sample].position(r.dof);
        value = r.sign * (xi - r.target) + r.bound;
        if (J != nullptr) {
          gr = SampleGradient{};
          gr.d_position(r.dof) = r.sign;
          chainRule(gr, r.sample, i, *J, nullptr);
        }
        break;
      }
      case RowType::kZmp: {
        const PhaseData& ph = phases_[r.phase];
        value = zmpConstraint(ph.half_planes[r.item], ph.plane, states_[r.sample], L_dot_[r.sample],
                              model_.mass, J != nullptr ? &gr : nullptr);
        if (J != nullptr) chainRule(gr, r.sample, i, *J, nullptr);
        break;
      }
      case RowType::kNormalForce: {
        // n^T F_c / (m g) - kappa, F_c = m (p_ddot - g_W), g_W = (0, 0, -g).
        const Vector3& n = phases_[r.phase].plane.normal;
        const Vector3 p_ddot = states_[r.sample].acceleration.head<3>();
        value = n.dot(p_ddot) / kGravity + n.z() - config_.min_normal_force;
        if (J != nullptr) {
          gr = SampleGradient{};
          gr.d_acceleration.head<3>() = n / kGravity;
          chainRule(gr, r.sample, i, *J, nullptr);
        }
        break;
      }
      case RowType::kKinematicMin:
      case RowType::kKinematicMax: {
        const StanceFoot& foot = input_.phases[r.phase].stance[r.item];
        const MotionState& st = states_[r.sample];
        const Vector3 euler = rotational_kin ? Vector3(st.position.tail<3>())
                                             : Vector3(reference_[r.sample].position.tail<3>());
        const double h =
            legExtensionSquared(st.position.head<3>(), euler, foot.r_b_com_hip, foot.p_w_foot,
                                rotational_kin, J != nullptr ? &gr : nullptr);
        const double sign = r.type == RowType::kKinematicMin ? 1.0 : -1.0;
        value = r.type == RowType::kKinematicMin ? h - d2_min : d2_max - h;
        if (J != nullptr) {
          gr.d_position *= sign;
          chainRule(gr, r.sample, i, *J, &config_.kinematic_gradient_weight);
        }
        break;
      }
    }
    if (r.slack >= 0) {
      value += x(r.slack);
      if (J != nullptr) (*J)(i, r.slack) += 1.0;
    }
    c(i) = value;
  }
}

double MotionProblem::maxViolation(const VectorX& x) {
  evaluateInequalities(x, c_scratch_, nullptr);
  double v = 0.0;
  for (int i = 0; i < static_cast<int>(rows_.size()); ++i) {
    if (rows_[i].penalty == 0.0 || rows_[i].relaxed) v = std::max(v, -c_scratch_(i));
  }
  if (A_eq_.rows() > 0) v = std::max(v, (A_eq_ * x.head(n_spline_) - b_eq_).cwiseAbs().maxCoeff());
  return v;
}

void MotionProblem::trajectory(const VectorX& x, PiecewiseQuintic& out) const {
  const int n = static_cast<int>(segments_.size());
  const int nd = static_cast<int>(dofs_.size());
  const auto& reg = regularizer_.path.segments();
  auto& segs = out.segments();
  segs.resize(n);
  for (int k = 0; k < n; ++k) {
    segs[k].start = input_.time + segments_[k].start;
    segs[k].duration = segments_[k].duration;
    segs[k].coefficients = reg[k].coefficients;
    for (int dd = 0; dd < nd; ++dd) {
      const CoefficientMap& m = maps_[k * nd + dd];
      SplineCoefficients a = m.offset;
      for (int c = 0; c < m.count; ++c) a += m.Z.col(c) * x(m.index[c]);
      segs[k].coefficients.row(dofs_[dd]) = a.transpose();
    }
  }
}

void MotionProblem::initialPoint(const PiecewiseQuintic* guess, VectorX& x) {
  const int n = static_cast<int>(segments_.size());
  const int nd = static_cast<int>(dofs_.size());
  x.setZero(n_variables_);
  if (guess != nullptr && guess->empty()) guess = nullptr;
  // Knot states of the guess (regularizer where the guess does not reach).
  std::vector<MotionState>& knots = knot_states_;
  knots.resize(n + 1);
  for (int i = 0; i <= n; ++i) {
    const double t_rel =
        i < n ? segments_[i].start : segments_[n - 1].start + segments_[n - 1].duration;
    const double t = input_.time + t_rel;
    if (guess != nullptr && t >= guess->startTime() - 1e-9 && t <= guess->endTime() + 1e-9) {
      knots[i] = guess->evaluate(t);
    } else {
      knots[i] = regularizer_.path.evaluate(t);
    }
  }
  if (space_ == VariableSpace::kCoefficients) {
    for (int k = 0; k < n; ++k) {
      const auto Hm = hermiteMatrix(segments_[k].duration);
      for (int dd = 0; dd < nd; ++dd) {
        const int d = dofs_[dd];
        Eigen::Matrix<double, 6, 1> s;
        s << knots[k].position(d), knots[k].velocity(d), knots[k].acceleration(d),
            knots[k + 1].position(d), knots[k + 1].velocity(d), knots[k + 1].acceleration(d);
        x.segment<6>((k * nd + dd) * 6) = Hm * s;
      }
    }
  } else {
    for (int v = 0; v < n_spline_; ++v) {
      const auto& [dd, i, q] = knot_owner_[v];
      const int d = dofs_[dd];
      const MotionState& st = knots[i];
      x(v) = q == 0 ? st.position(d) : (q == 1 ? st.velocity(d) : st.acceleration(d));
    }
  }
  // Slacks: just large enough for their rows (each row has its slack with coefficient 1).
  evaluateInequalities(x, c_scratch_, nullptr);
  for (int i = 0; i < static_cast<int>(rows_.size()); ++i) {
    const InequalityRow& r = rows_[i];
    if (r.slack >= 0) {
      x(r.slack) = std::max(x(r.slack), -c_scratch_(i));
    }
  }
}

}  // namespace stride::motion
