#include "com-plan/plan_input.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/robot_state_check.hpp"
#include "stride/gait/gait_scheduler.hpp"
#include "stride/io/eigen_view.hpp"
#include "stride/motion/euler_zyx.hpp"
#include "stride/motion/storage_reuse.hpp"
#include "stride/robot/composite_inertia.hpp"
#include "stride/robot/configuration.hpp"

namespace stride::complan {

namespace {

using tool::malformed;

// A leg's stance index at time t (lib/gait's ContactSchedule::stance): 0 the stance it is in at
// the schedule's time, m >= 1 the stance after its m-th touch-down from then.
int stanceIndex(const fb::LegSchedule& leg, double t) {
  int started = 0;
  if (leg.contacts() != nullptr) {
    for (const fb::Interval* c : *leg.contacts()) {
      if (c->start() <= t + 1e-9) ++started;
    }
  }
  return std::max(0, started - (leg.contact() ? 1 : 0));
}

}  // namespace

RobotGeometry robotGeometry(const robot::RobotModel& model) {
  RobotGeometry g;
  robot::KinematicsWorkspace kin(model);
  const VectorX q = robot::nominalConfiguration(model);  // level base, feet on z = 0
  robot::computeForwardKinematics(model, kin, q);
  const robot::CompositeInertia composite = robot::computeCompositeInertia(model, kin);
  const Vector3& p_w_com = composite.p_w_com;
  g.model.mass = composite.mass;
  g.model.inertia = composite.I_b;  // the base is level and unrotated: W and B axes coincide
  g.model.d_min = model.legExtensionMin();
  g.model.d_max = model.legExtensionMax();
  double foot_z = 0.0;
  for (int l = 0; l < model.numLegs(); ++l) {
    g.b_p_hip.push_back(model.leg(l).b_p_hip);
    foot_z += robot::getFootPositionWorld(model, kin, l).z();
  }
  if (model.numLegs() > 0) foot_z /= model.numLegs();
  g.nominal_height = p_w_com.z() - foot_z;
  return g;
}

PlanInputBuilder::PlanInputBuilder(const robot::RobotModel& model)
    : model_(model),
      geometry_(robotGeometry(model)),
      kin_(model),
      q_(robot::nominalConfiguration(model)),
      u_(VectorX::Zero(model.nv())),
      p_w_foot_(model.numLegs(), Vector3::Zero()),
      p_w_last_stance_(model.numLegs(), Vector3::Zero()) {}

void PlanInputBuilder::checkState(const io::Frame& f) const {
  tool::checkRobotState(f, model_, {.base_pose = true, .joint_positions = false, .feet = false});
}

void PlanInputBuilder::checkSchedule(const io::Frame& f) const {
  const fb::ContactSchedule* s = f.payload<fb::ContactSchedule>();
  const unsigned legs = static_cast<unsigned>(model_.numLegs());
  const unsigned n = s->legs() == nullptr ? 0u : s->legs()->size();
  if (n != legs) {
    malformed(
        f, "ContactSchedule has " + std::to_string(n) + " legs, the robot " + std::to_string(legs));
  }
  for (unsigned l = 0; l < n; ++l) {
    const fb::LegSchedule* leg = s->legs()->Get(l);
    double last = -std::numeric_limits<double>::infinity();
    if (leg->contacts() == nullptr) continue;
    for (const fb::Interval* c : *leg->contacts()) {
      if (!(c->end() >= c->start()) || c->start() < last - 1e-9) {
        malformed(f, "ContactSchedule leg " + std::to_string(l) +
                         ": contact intervals must be ordered, each with end >= start");
      }
      last = c->end();
    }
  }
  if (s->support() == nullptr) return;
  // The plan's size follows the support phases' span: bounded where it enters.
  if (s->support()->size() > 0) {
    const fb::SupportPolygon* first = s->support()->Get(0);
    const fb::SupportPolygon* final = s->support()->Get(s->support()->size() - 1);
    if (first->interval() != nullptr && final->interval() != nullptr &&
        final->interval()->end() - first->interval()->start() > gait::kMaxHorizon + 1e-6) {
      malformed(f, "ContactSchedule support phases span " +
                       std::to_string(final->interval()->end() - first->interval()->start()) +
                       " s, more than com-plan's limit of 4 s (gait::kMaxHorizon)");
    }
  }
  double last = -std::numeric_limits<double>::infinity();
  for (unsigned k = 0; k < s->support()->size(); ++k) {
    const fb::SupportPolygon* p = s->support()->Get(k);
    if (p->interval() == nullptr) {
      malformed(f, "ContactSchedule support " + std::to_string(k) + " has no interval");
    }
    const fb::Interval& i = *p->interval();
    if (!(i.end() >= i.start()) || i.start() < last - 1e-6) {
      malformed(f, "ContactSchedule support " + std::to_string(k) +
                       ": support phases must be consecutive, each with end >= start");
    }
    last = i.end();
    if (p->legs() != nullptr) {
      for (const std::uint8_t leg : *p->legs()) {
        if (leg >= legs) {
          malformed(f, "ContactSchedule support " + std::to_string(k) + " names leg " +
                           std::to_string(leg) + ", the robot has " + std::to_string(legs));
        }
      }
    }
    const unsigned vertices = p->vertices() == nullptr ? 0u : p->vertices()->size();
    const unsigned stance = p->legs() == nullptr ? 0u : p->legs()->size();
    if (vertices > stance) {
      malformed(f, "ContactSchedule support " + std::to_string(k) + " has " +
                       std::to_string(vertices) + " vertices for " + std::to_string(stance) +
                       " legs in contact");
    }
  }
}

void PlanInputBuilder::checkFootholds(const io::Frame& f) const {
  const fb::Footholds* s = f.payload<fb::Footholds>();
  const unsigned legs = static_cast<unsigned>(model_.numLegs());
  const unsigned n = s->legs() == nullptr ? 0u : s->legs()->size();
  if (n != legs) {
    malformed(f, "Footholds has " + std::to_string(n) + " legs, the robot " + std::to_string(legs));
  }
}

void PlanInputBuilder::measure(const fb::RobotState& s) {
  const fb::Pose& pose = *s.base_pose();
  const Vector3 p_w_base = io::toEigen(pose.position());
  const Quaternion w_q_b(pose.orientation().w(), pose.orientation().x(), pose.orientation().y(),
                         pose.orientation().z());
  robot::setBasePose(p_w_base, w_q_b.normalized(), q_);
  if (s.joint_position() != nullptr && s.joint_position()->size() > 0) {
    for (int j = 0; j < model_.numJoints(); ++j)
      q_(robot::kNqBase + j) = s.joint_position()->Get(j);
  } else {
    q_.tail(model_.numJoints()) = model_.nominalJointPositions();
  }
  robot::computeForwardKinematics(model_, kin_, q_);
  const Matrix3 w_R_b = w_q_b.normalized().toRotationMatrix();
  const Vector3 p_w_com = robot::getCenterOfMassWorld(model_, kin_);
  b_p_com_ = w_R_b.transpose() * (p_w_com - p_w_base);
  const bool feet = s.feet() != nullptr && s.feet()->size() > 0;
  for (int l = 0; l < model_.numLegs(); ++l) {
    const fb::Vec3* p = feet ? s.feet()->Get(l)->position() : nullptr;
    p_w_foot_[l] = p != nullptr ? io::toEigen(*p) : robot::getFootPositionWorld(model_, kin_, l);
  }

  // zeta: CoM position and base Euler angles; zeta-dot: the CoM velocity, the joints' share
  // included (the rigid-base v + omega x r left it out: stance legs lag the base, so it read
  // up to 0.4 m/s above the CoM plan it tracked, and Eq. 4.11 fed that back into every plan),
  // and the Euler rates of omega_W = E_W(psi, theta) Phi-dot.
  const Vector3 euler = eulerZyx(w_R_b);
  Vector3 v = Vector3::Zero(), omega = Vector3::Zero();
  if (const fb::Twist* t = s.base_twist()) {
    v = io::toEigen(t->linear());
    omega = io::toEigen(t->angular());
  }
  robot::baseVelocityFromWorld(q_, v, omega, u_);
  if (s.joint_velocity() != nullptr && s.joint_velocity()->size() > 0) {
    for (int j = 0; j < model_.numJoints(); ++j) u_(kDofBase + j) = s.joint_velocity()->Get(j);
  } else {
    u_.tail(model_.numJoints()).setZero();
  }
  robot::updateBodyVelocities(model_, kin_, u_);
  zeta_.head<3>() = p_w_com;
  zeta_.tail<3>() = euler;
  zeta_dot_.head<3>() = robot::getCenterOfMassVelocityWorld(model_, kin_);
  const Matrix3 E_W = motion::eulerRateToWorldRate(euler(0), euler(1));
  zeta_dot_.tail<3>() = E_W.fullPivLu().solve(omega);
  if (!zeta_dot_.allFinite()) zeta_dot_.tail<3>().setZero();  // pitch at +-90 deg
}

void PlanInputBuilder::build(const io::Frame& state_frame, const io::Frame& schedule_frame,
                             const io::Frame* footholds_frame, const fb::VelocityCommand* command,
                             motion::MotionInput& input) {
  const fb::RobotState& state = *state_frame.payload<fb::RobotState>();
  const fb::ContactSchedule& schedule = *schedule_frame.payload<fb::ContactSchedule>();
  const fb::Footholds* footholds =
      footholds_frame != nullptr ? footholds_frame->payload<fb::Footholds>() : nullptr;
  measure(state);
  const int legs = model_.numLegs();
  const double now = state_frame.stamp();

  // Where each leg last stood: where it is while the schedule has it on the ground.
  for (int l = 0; l < legs; ++l) {
    if (!have_last_stance_ || schedule.legs()->Get(l)->contact()) {
      p_w_last_stance_[l] = p_w_foot_[l];
    }
  }
  have_last_stance_ = true;

  input.time = now;
  input.zeta = zeta_;
  input.zeta_dot = zeta_dot_;
  input.v_ref.setZero();
  input.yaw_rate_ref = 0.0;
  if (command != nullptr) {
    input.v_ref = Vector2(command->v_x(), command->v_y());
    input.yaw_rate_ref = command->omega_z();
  }
  input.legs.resize(legs);
  for (int l = 0; l < legs; ++l) {
    const fb::LegSchedule& leg = *schedule.legs()->Get(l);
    motion::LegStatus& st = input.legs[l];
    st.known = true;
    st.p_w_last_stance = p_w_last_stance_[l];
    st.swing_phase = leg.contact() ? 0.0 : std::clamp(leg.phase(), 0.0, 1.0);
  }

  // Support phases from the tick on (a schedule made at an earlier tick is cut at now).
  int count = 0;
  const unsigned n = schedule.support() == nullptr ? 0u : schedule.support()->size();
  if (input.phases.size() < n) motion::resizeKeepingStorage(input.phases, spare_phases_, n);
  for (unsigned k = 0; k < n; ++k) {
    const fb::SupportPolygon& p = *schedule.support()->Get(k);
    const double start = std::max(p.interval()->start(), now);
    const double end = p.interval()->end();
    if (end - start <= 1e-9) continue;
    motion::SupportPhase& phase = input.phases[count++];
    phase.duration = end - start;
    phase.polygon.clear();
    if (p.vertices() != nullptr) {
      for (const fb::Vec3* v : *p.vertices()) phase.polygon.push_back(io::toEigen(*v));
    }
    phase.stance.clear();
    if (p.legs() == nullptr) continue;
    const double mid = 0.5 * (start + end);
    for (const std::uint8_t l : *p.legs()) {
      motion::StanceFoot foot;
      foot.leg = l;
      foot.r_b_com_hip = geometry_.b_p_hip[l] - b_p_com_;
      const int m = stanceIndex(*schedule.legs()->Get(l), mid);
      if (m == 0) {
        foot.p_w_foot = p_w_foot_[l];
      } else if (footholds != nullptr && footholds->legs()->Get(l)->optimized() != nullptr) {
        // Footholds are ground points, the kinematics' feet are foot centres (as measured):
        // the centre stands the foot's radius above its foothold (vertically: within the
        // 2 cm kinematic margin of the normal's direction on slopes up to 30 degrees).
        const Vector3 target = io::toEigen(*footholds->legs()->Get(l)->optimized()) +
                               model_.leg(l).foot_radius * Vector3::UnitZ();
        foot.p_w_foot = target + (m - 1) * (target - p_w_last_stance_[l]);
      } else {
        foot.p_w_foot = p_w_last_stance_[l];  // no footholds yet: it lands where it lifted off
      }
      phase.stance.push_back(foot);
    }
  }
  motion::resizeKeepingStorage(input.phases, spare_phases_, count);
}

flatbuffers::Offset<fb::MotionPlan> buildMotionPlan(flatbuffers::FlatBufferBuilder& fbb,
                                                    const motion::MotionResult& r, bool torso) {
  std::vector<flatbuffers::Offset<fb::PolynomialSegment>> segments;
  segments.reserve(r.trajectory.segments().size());
  for (const motion::QuinticSegment& s : r.trajectory.segments()) {
    const auto c = fbb.CreateVector(s.coefficients.data(), s.coefficients.size());
    segments.push_back(fb::CreatePolynomialSegment(fbb, s.start, s.duration, c));
  }
  const auto trajectory = fb::CreatePiecewisePolynomial(
      fbb, motion::kMotionDofs, motion::kSplineCoefficients - 1, fbb.CreateVector(segments));
  std::vector<flatbuffers::Offset<fb::SupportPolygon>> support;
  support.reserve(r.support.size());
  std::vector<std::uint8_t> legs;
  std::vector<fb::Vec3> vertices;
  for (const motion::PlannedSupport& s : r.support) {
    legs.assign(s.legs.begin(), s.legs.end());
    vertices.clear();
    for (const Vector3& v : s.vertices) vertices.emplace_back(v.x(), v.y(), v.z());
    const fb::Interval interval(s.start, s.end);
    const auto l = fbb.CreateVector(legs);
    const auto v = fbb.CreateVectorOfStructs(vertices);
    support.push_back(fb::CreateSupportPolygon(fbb, &interval, l, v));
  }
  const auto support_vector = fbb.CreateVector(support);
  const motion::SolveInfo& i = r.solve;
  const auto solve = fb::CreateSolveInfo(
      fbb, static_cast<fb::SolveStatus>(i.status), i.iterations,
      std::isfinite(i.cost) ? i.cost : 0.0, std::isfinite(i.max_violation) ? i.max_violation : 0.0,
      i.variables, i.equalities, i.inequalities, fbb.CreateString(i.solver));
  return fb::CreateMotionPlan(fbb, fbb.CreateString(torso ? "torso" : "optimization"), trajectory,
                              support_vector, solve);
}

bool isFinite(const motion::PiecewiseQuintic& p) {
  for (const motion::QuinticSegment& s : p.segments()) {
    if (!std::isfinite(s.start) || !(s.duration > 0.0) || !std::isfinite(s.duration) ||
        !s.coefficients.allFinite()) {
      return false;
    }
  }
  return true;
}

}  // namespace stride::complan
