#include "stride/wbc/whole_body_controller.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace stride::wbc {

WbcConfig withGainsScaled(WbcConfig c, double frequency_scale, double joint_scale) {
  const double s2 = frequency_scale * frequency_scale;
  c.torso_linear_kp *= s2;
  c.torso_angular_kp *= s2;
  c.swing_kp *= s2;
  c.torso_linear_kd *= frequency_scale;
  c.torso_angular_kd *= frequency_scale;
  c.swing_kd *= frequency_scale;
  // Joint gains are torques per error: kp ~ m g h, kd ~ m g h times a time, 1 / frequency.
  c.joint_kp *= joint_scale;
  c.safe_kp *= joint_scale;
  if (frequency_scale > 0.0) {
    c.joint_kd *= joint_scale / frequency_scale;
    c.safe_kd *= joint_scale / frequency_scale;
  }
  return c;
}

const char* toString(WbcStatus status) {
  switch (status) {
    case WbcStatus::kOk:
      return "ok";
    case WbcStatus::kRelaxed:
      return "relaxed";
    case WbcStatus::kDegraded:
      return "degraded";
    case WbcStatus::kSafe:
      return "safe";
  }
  return "unknown";
}

WbcInput::WbcInput(int joints, int feet)
    : M(MatrixX::Zero(kDofBase + joints, kDofBase + joints)),
      h(VectorX::Zero(kDofBase + joints)),
      u(VectorX::Zero(kDofBase + joints)),
      q_joints(VectorX::Zero(joints)),
      J_feet(MatrixX::Zero(k3D * feet, kDofBase + joints)),
      Jdot_u_feet(VectorX::Zero(k3D * feet)),
      p_w_foot(Matrix3X::Zero(3, feet)),
      v_w_foot(Matrix3X::Zero(3, feet)),
      J_torso(MatrixX::Zero(kDofBase, kDofBase + joints)),
      p_ref_foot(Matrix3X::Zero(3, feet)),
      v_ref_foot(Matrix3X::Zero(3, feet)),
      a_ref_foot(Matrix3X::Zero(3, feet)),
      planned_contact(static_cast<std::size_t>(feet), 1),
      swing_phase(Eigen::VectorXd::Zero(feet)),
      measured_contact(static_cast<std::size_t>(feet), 1),
      normal_w_foot(Matrix3X::Constant(3, feet, std::numeric_limits<double>::quiet_NaN())) {}

WbcOutput::WbcOutput(int joints, int feet)
    : torque(VectorX::Zero(joints)),
      position(VectorX::Zero(joints)),
      velocity(VectorX::Zero(joints)),
      kp(VectorX::Zero(joints)),
      kd(VectorX::Zero(joints)),
      u_dot(VectorX::Zero(kDofBase + joints)),
      lambda(Matrix3X::Zero(3, feet)),
      mode(static_cast<std::size_t>(feet), ContactMode::kStance),
      normal(Matrix3X::Zero(3, feet)) {}

void baseTorsoJacobian(const Matrix3& w_R_b, const Eigen::Ref<const VectorX>& u,
                       Eigen::Ref<MatrixX> J_torso, Vector6& Jdot_u_torso) {
  if (J_torso.rows() != kDofBase || J_torso.cols() != u.size() || u.size() < kDofBase) {
    throw std::invalid_argument("baseTorsoJacobian: J_torso must be 6 × nv");
  }
  J_torso.setZero();
  J_torso.block<3, 3>(0, 0) = w_R_b;
  J_torso.block<3, 3>(3, 3) = w_R_b;
  // d/dt (w_R_b b_v_b) = w_R_b (b_v̇_b + b_ω_b × b_v_b); d/dt (w_R_b b_ω_b) = w_R_b b_ω̇_b.
  const Vector3 b_v_b = u.head<3>();
  const Vector3 b_omega_b = u.segment<3>(3);
  Jdot_u_torso.head<3>() = w_R_b * b_omega_b.cross(b_v_b);
  Jdot_u_torso.tail<3>().setZero();
}

namespace {

void checkPriority(const TaskPriority& task, const char* name) {
  if (task.priority < 2 || task.priority > 9 || !(task.weight > 0.0)) {
    throw std::invalid_argument(std::string("WbcConfig: ") + name +
                                " needs priority in 2..9 and weight > 0");
  }
}

int countFinite(const VectorX& v) {
  int n = 0;
  for (Eigen::Index i = 0; i < v.size(); ++i) n += std::isfinite(v(i)) ? 1 : 0;
  return n;
}

HoDimensions hoDimensions(int nj, int feet, int levels, int torque_rows, int friction_rows) {
  const int nv = kDofBase + nj;
  HoDimensions d;
  d.variables_max = nv + k3D * feet;
  d.levels_max = levels;
  // EoM base rows, stance feet, torso (6), swing feet, forces.
  d.equality_rows_max = kDofBase + k3D * feet + kDofBase + k3D * feet + k3D * feet;
  d.inequality_rows_max = torque_rows + friction_rows * feet;
  return d;
}

}  // namespace

WholeBodyController::WholeBodyController(int joints, int feet, const VectorX& tau_max,
                                         const WbcConfig& config)
    : nj_(joints),
      nv_(kDofBase + joints),
      feet_(feet),
      config_(config),
      tau_max_(config.torque_limit_scale * tau_max),
      levels_(1),
      friction_rows_(frictionPyramidRows(config.friction)),
      ho_(hoDimensions(joints, feet, 5, 2 * countFinite(tau_max),
                       frictionPyramidRows(config.friction)),
          config.ho),
      out_(joints, feet),
      level_priority_(5, 1),
      stance_(static_cast<std::size_t>(feet), 0),
      last_stance_position_(Matrix3X::Zero(3, feet)),
      seen_stance_(static_cast<std::size_t>(feet), 0),
      late_anchor_(Matrix3X::Zero(3, feet)),
      was_late_(static_cast<std::size_t>(feet), 0),
      previous_torque_(VectorX::Zero(joints)),
      hold_position_(VectorX::Zero(joints)),
      stance_points_(Matrix3X::Zero(3, feet)),
      pyramid_D_(MatrixX::Zero(frictionPyramidRows(config.friction), k3D)),
      pyramid_f_(VectorX::Zero(frictionPyramidRows(config.friction))) {
  if (joints < 0 || feet < 0 || tau_max.size() != joints) {
    throw std::invalid_argument("WholeBodyController: tau_max must have one entry per joint");
  }
  if (!(config.torque_limit_scale > 0.0)) {
    throw std::invalid_argument("WbcConfig: torque_limit_scale must be > 0");
  }
  checkPriority(config.torso_linear, "torso_linear");
  checkPriority(config.torso_angular, "torso_angular");
  checkPriority(config.swing_foot, "swing_foot");
  checkPriority(config.contact_force, "contact_force");
  // One HO level per distinct task priority, below the hard priority 1.
  for (int p = 2; p <= 9; ++p) {
    if (config.torso_linear.priority == p || config.torso_angular.priority == p ||
        config.swing_foot.priority == p || config.contact_force.priority == p) {
      ++levels_;
    }
  }
  // Validates the pyramid settings once (throws on bad ones), so step() cannot.
  frictionPyramid(Vector3::UnitZ(), config.friction, pyramid_D_, pyramid_f_);
}

bool WholeBodyController::inputValid(const WbcInput& in) const {
  if (in.M.rows() != nv_ || in.M.cols() != nv_ || in.h.size() != nv_ || in.u.size() != nv_ ||
      in.q_joints.size() != nj_ || in.J_feet.rows() != k3D * feet_ || in.J_feet.cols() != nv_ ||
      in.Jdot_u_feet.size() != k3D * feet_ || in.p_w_foot.cols() != feet_ ||
      in.v_w_foot.cols() != feet_ || in.J_torso.rows() != kDofBase || in.J_torso.cols() != nv_ ||
      in.p_ref_foot.cols() != feet_ || in.v_ref_foot.cols() != feet_ ||
      in.a_ref_foot.cols() != feet_ || static_cast<int>(in.planned_contact.size()) != feet_ ||
      in.swing_phase.size() != feet_ || static_cast<int>(in.measured_contact.size()) != feet_ ||
      in.normal_w_foot.cols() != feet_) {
    throw std::invalid_argument("WholeBodyController::step: WbcInput sized for another robot");
  }
  return std::isfinite(in.dt) && in.M.allFinite() && in.h.allFinite() && in.u.allFinite() &&
         in.q_joints.allFinite() && in.J_feet.allFinite() && in.Jdot_u_feet.allFinite() &&
         in.p_w_foot.allFinite() && in.v_w_foot.allFinite() && in.J_torso.allFinite() &&
         in.Jdot_u_torso.allFinite() && in.p_w_torso.allFinite() && in.w_R_b.allFinite() &&
         in.v_w_torso.allFinite() && in.w_omega_b.allFinite() && in.p_ref.allFinite() &&
         in.R_ref.allFinite() && in.v_ref.allFinite() && in.omega_ref.allFinite() &&
         in.a_ref.allFinite() && in.omegadot_ref.allFinite();
}

void WholeBodyController::updateContacts(const WbcInput& in) {
  nc_ = 0;
  for (int i = 0; i < feet_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const ContactMode mode = contactMode(in.planned_contact[k] != 0, in.swing_phase(i),
                                         in.measured_contact[k] != 0, config_.contact);
    out_.mode[k] = mode;
    if (isStance(mode)) {
      stance_[static_cast<std::size_t>(nc_++)] = i;
      last_stance_position_.col(i) = in.p_w_foot.col(i);
      seen_stance_[k] = 1;
    } else if (!seen_stance_[k]) {
      // Before a foot's first stance its current position stands in for its last foothold.
      last_stance_position_.col(i) = in.p_w_foot.col(i);
      seen_stance_[k] = 1;
    }
    if (mode == ContactMode::kLateTouchdown && !was_late_[k]) {
      late_anchor_.col(i) = in.p_w_foot.col(i);
    }
    was_late_[k] = mode == ContactMode::kLateTouchdown ? 1 : 0;
  }
  // The plane through the feet's most recent stance positions (Eq. 4.1, Eq. 4.2); kept when the
  // feet are collinear.
  Vector3 n;
  if (wbc::planeNormal(last_stance_position_, n)) plane_normal_ = n;
  for (int i = 0; i < feet_; ++i) out_.normal.col(i).setZero();
  for (int k = 0; k < nc_; ++k) {
    const int i = stance_[static_cast<std::size_t>(k)];
    // Thesis 5.2: the terrain normal measured at the foot; the plane's where the map has none.
    out_.normal.col(i) = config_.normal_source == NormalSource::kMeasured
                             ? selectNormal(in.normal_w_foot.col(i), plane_normal_)
                             : plane_normal_;
  }
}

void WholeBodyController::buildPriorityOne(const WbcInput& in) {
  const int nl = k3D * nc_;
  level_priority_[static_cast<std::size_t>(ho_.addLevel(LevelMode::kHard))] = 1;

  // Unactuated rows of M u̇ + h = Sᵀτ + J_cᵀλ: M_b u̇ − J_c,bᵀ λ = −h_b.
  auto eom = ho_.addEqualities(kDofBase);
  eom.A.leftCols(nv_) = in.M.topRows(kDofBase);
  for (int k = 0; k < nc_; ++k) {
    const int i = stance_[static_cast<std::size_t>(k)];
    eom.A.block(0, nv_ + k3D * k, kDofBase, k3D) =
        -in.J_feet.block(k3D * i, 0, k3D, kDofBase).transpose();
  }
  eom.b = -in.h.head(kDofBase);

  // Stance feet do not move: J_c u̇ = −J̇_c u.
  auto contact = ho_.addEqualities(nl);
  contact.A.setZero();
  for (int k = 0; k < nc_; ++k) {
    const int i = stance_[static_cast<std::size_t>(k)];
    contact.A.block(k3D * k, 0, k3D, nv_) = in.J_feet.middleRows(k3D * i, k3D);
    contact.b.segment(k3D * k, k3D) = -in.Jdot_u_feet.segment(k3D * i, k3D);
  }

  // Torque limits through the actuated rows, τ = M_j u̇ + h_j − J_c,jᵀ λ: ±τ ≤ τ_max.
  int rows = 0;
  for (int j = 0; j < nj_; ++j) rows += std::isfinite(tau_max_(j)) ? 2 : 0;
  auto limits = ho_.addInequalities(rows);
  int r = 0;
  for (int j = 0; j < nj_; ++j) {
    if (!std::isfinite(tau_max_(j))) continue;
    auto row = limits.D.row(r);
    row.head(nv_) = in.M.row(kDofBase + j);
    for (int k = 0; k < nc_; ++k) {
      const int i = stance_[static_cast<std::size_t>(k)];
      row.segment(nv_ + k3D * k, k3D) = -in.J_feet.block(k3D * i, kDofBase + j, k3D, 1).transpose();
    }
    limits.f(r) = tau_max_(j) - in.h(kDofBase + j);
    limits.D.row(r + 1) = -limits.D.row(r);
    limits.f(r + 1) = tau_max_(j) + in.h(kDofBase + j);
    r += 2;
  }

  // Friction pyramids about each stance foot's normal, aligned with the base heading.
  auto friction = ho_.addInequalities(friction_rows_ * nc_);
  friction.D.setZero();
  const Vector3 heading = in.w_R_b.col(0);
  for (int k = 0; k < nc_; ++k) {
    const int i = stance_[static_cast<std::size_t>(k)];
    frictionPyramid(out_.normal.col(i), config_.friction, pyramid_D_, pyramid_f_, heading);
    friction.D.block(friction_rows_ * k, nv_ + k3D * k, friction_rows_, k3D) = pyramid_D_;
    friction.f.segment(friction_rows_ * k, friction_rows_) = pyramid_f_;
  }
}

void WholeBodyController::addTaskRows(const WbcInput& in, int priority) {
  const int n = nv_ + k3D * nc_;
  int swing = 0;
  for (int i = 0; i < feet_; ++i) swing += isStance(out_.mode[static_cast<std::size_t>(i)]) ? 0 : 1;
  const bool linear = config_.torso_linear.priority == priority;
  const bool angular = config_.torso_angular.priority == priority;
  const bool feet = config_.swing_foot.priority == priority && swing > 0;
  const bool forces = config_.contact_force.priority == priority && nc_ > 0;
  if (!linear && !angular && !feet && !forces) return;
  const int level = ho_.addLevel(LevelMode::kSoft);
  level_priority_[static_cast<std::size_t>(level)] = priority;

  if (linear) {
    // Plan reference plus PD on the error, W.
    const double w = config_.torso_linear.weight;
    const Vector3 a_des = in.a_ref + config_.torso_linear_kp.cwiseProduct(in.p_ref - in.p_w_torso) +
                          config_.torso_linear_kd.cwiseProduct(in.v_ref - in.v_w_torso);
    auto rows = ho_.addEqualities(k3D);
    rows.A.leftCols(nv_) = w * in.J_torso.topRows(k3D);
    rows.A.rightCols(n - nv_).setZero();
    rows.b = w * (a_des - in.Jdot_u_torso.head<3>());
  }
  if (angular) {
    // Orientation error as the rotation vector of R_ref R_bᵀ, in W.
    const Eigen::AngleAxisd error(in.R_ref * in.w_R_b.transpose());
    const Vector3 e_R = error.angle() * error.axis();
    const double w = config_.torso_angular.weight;
    const Vector3 a_des = in.omegadot_ref + config_.torso_angular_kp.cwiseProduct(e_R) +
                          config_.torso_angular_kd.cwiseProduct(in.omega_ref - in.w_omega_b);
    auto rows = ho_.addEqualities(k3D);
    rows.A.leftCols(nv_) = w * in.J_torso.bottomRows(k3D);
    rows.A.rightCols(n - nv_).setZero();
    rows.b = w * (a_des - in.Jdot_u_torso.tail<3>());
  }
  if (feet) {
    const double w = config_.swing_foot.weight;
    for (int i = 0; i < feet_; ++i) {
      const ContactMode mode = out_.mode[static_cast<std::size_t>(i)];
      if (isStance(mode)) continue;
      Vector3 a_des;
      if (mode == ContactMode::kLateTouchdown) {
        // Hold x, y where lateness began and descend at late_touchdown_speed until contact.
        const Vector3 v_des(0.0, 0.0, -config_.late_touchdown_speed);
        a_des = config_.swing_kd.cwiseProduct(v_des - in.v_w_foot.col(i));
        a_des.head<2>() += config_.swing_kp.head<2>().cwiseProduct(late_anchor_.col(i).head<2>() -
                                                                   in.p_w_foot.col(i).head<2>());
      } else {
        a_des = in.a_ref_foot.col(i) +
                config_.swing_kp.cwiseProduct(in.p_ref_foot.col(i) - in.p_w_foot.col(i)) +
                config_.swing_kd.cwiseProduct(in.v_ref_foot.col(i) - in.v_w_foot.col(i));
      }
      if (!a_des.allFinite()) a_des = -config_.swing_kd.cwiseProduct(in.v_w_foot.col(i));
      auto rows = ho_.addEqualities(k3D);
      rows.A.leftCols(nv_) = w * in.J_feet.middleRows(k3D * i, k3D);
      rows.A.rightCols(n - nv_).setZero();
      rows.b = w * (a_des - in.Jdot_u_feet.segment<3>(k3D * i));
    }
  }
  if (forces) {
    const double w = config_.contact_force.weight;
    auto rows = ho_.addEqualities(k3D * nc_);
    rows.A.setZero();
    rows.A.rightCols(k3D * nc_).diagonal().setConstant(w);
    rows.b.setZero();
  }
}

void WholeBodyController::extractCommand(const WbcInput& in) {
  const auto x = ho_.x();
  out_.u_dot = x.head(nv_);
  out_.lambda.setZero();
  // Actuated rows of the equations of motion: τ = M_j u̇ + h_j − J_c,jᵀ λ.
  out_.torque.noalias() = in.M.bottomRows(nj_) * out_.u_dot;
  out_.torque += in.h.tail(nj_);
  for (int k = 0; k < nc_; ++k) {
    const int i = stance_[static_cast<std::size_t>(k)];
    out_.lambda.col(i) = x.segment<3>(nv_ + k3D * k);
    out_.torque.noalias() -=
        in.J_feet.block(k3D * i, kDofBase, k3D, nj_).transpose() * out_.lambda.col(i);
  }
  out_.torque_clamped = false;
  for (int j = 0; j < nj_; ++j) {
    const double clamped = std::clamp(out_.torque(j), -tau_max_(j), tau_max_(j));
    out_.torque_clamped |= clamped != out_.torque(j);
    out_.torque(j) = clamped;
  }
  // Joint references: the solution integrated over one period, for the joint-level PD.
  const double dt = in.dt;
  const auto qd = in.u.tail(nj_);
  const auto qdd = out_.u_dot.tail(nj_);
  out_.position = in.q_joints + dt * qd + (0.5 * dt * dt) * qdd;
  out_.velocity = qd + dt * qdd;
  out_.kp.setConstant(config_.joint_kp);
  out_.kd.setConstant(config_.joint_kd);
}

void WholeBodyController::safeCommand(const WbcInput& in) {
  ++failures_;
  if (failures_ == 1 && in.q_joints.size() == nj_ && in.q_joints.allFinite()) {
    hold_position_ = in.q_joints;
  }
  if (have_previous_ && failures_ <= config_.hold_previous_ticks) {
    out_.torque = previous_torque_;
  } else {
    out_.torque.setZero();
  }
  out_.position = hold_position_;
  out_.velocity.setZero();
  out_.kp.setConstant(config_.safe_kp);
  out_.kd.setConstant(config_.safe_kd);
  out_.u_dot.setZero();
  out_.lambda.setZero();
  out_.status = WbcStatus::kSafe;
}

const WbcOutput& WholeBodyController::step(const WbcInput& in) {
  out_.failed_priority = 0;
  out_.torque_clamped = false;
  if (!inputValid(in)) {
    out_.ho_status = HoStatus::kFailed;
    safeCommand(in);
    return out_;
  }
  updateContacts(in);
  ho_.reset(nv_ + k3D * nc_);
  buildPriorityOne(in);
  for (int p = 2; p <= 9; ++p) addTaskRows(in, p);
  out_.ho_status = ho_.solve();

  if (out_.ho_status == HoStatus::kFailed && ho_.failedLevel() == 0) {
    out_.failed_priority = 1;
    safeCommand(in);
    return out_;
  }
  extractCommand(in);
  if (!(out_.torque.allFinite() && out_.position.allFinite() && out_.velocity.allFinite() &&
        out_.u_dot.allFinite() && out_.lambda.allFinite())) {
    out_.failed_priority = 1;
    safeCommand(in);
    return out_;
  }
  if (out_.ho_status == HoStatus::kFailed) {
    // The priorities above the failed one hold (the command is their solution).
    out_.failed_priority = level_priority_[static_cast<std::size_t>(ho_.failedLevel())];
    out_.status = WbcStatus::kDegraded;
  } else {
    out_.status = out_.ho_status == HoStatus::kRelaxed ? WbcStatus::kRelaxed : WbcStatus::kOk;
  }
  failures_ = 0;
  previous_torque_ = out_.torque;
  have_previous_ = true;
  return out_;
}

}  // namespace stride::wbc
