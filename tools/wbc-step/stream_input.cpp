#include "wbc-step/stream_input.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/robot_state_check.hpp"
#include "stride/common/grid_view.hpp"
#include "stride/common/polynomial.hpp"
#include "stride/io/eigen_view.hpp"
#include "stride/map/elevation_map.hpp"
#include "stride/robot/configuration.hpp"
#include "stride/wbc/robot_input.hpp"
#include "stride/wbc/terrain_normal.hpp"
#include "stride/wbc/torso_reference.hpp"

namespace stride::wbcstep {
namespace {

constexpr double kDefaultPeriod = 1.0 / 400.0;  // simulate's default control rate
constexpr double kMaxPeriod = 0.1;              // a longer gap is a restart, not a period

using tool::malformed;

template <class V>
unsigned sizeOf(const V* v) {
  return v == nullptr ? 0u : v->size();
}

void checkPolynomial(const io::Frame& f, const std::string& what, const fb::PiecewisePolynomial* p,
                     int dims) {
  if (p == nullptr) malformed(f, what + " without trajectory");
  if (p->dimensions() != dims) {
    malformed(f, what + " has " + std::to_string(p->dimensions()) + " dimensions, not " +
                     std::to_string(dims));
  }
  const std::size_t n = static_cast<std::size_t>(dims) * (p->degree() + 1u);
  if (p->segments() == nullptr) return;
  for (const fb::PolynomialSegment* s : *p->segments()) {
    if (sizeOf(s->coefficients()) != n) {
      malformed(f, what + ": a segment has " + std::to_string(sizeOf(s->coefficients())) +
                       " coefficients, dimensions * (degree + 1) = " + std::to_string(n));
    }
    if (!(s->duration() > 0.0)) malformed(f, what + ": a segment with duration <= 0");
  }
}

}  // namespace

bool samplePolynomial(const fb::PiecewisePolynomial& p, double t, int dims, double* value,
                      double* first, double* second) {
  const auto* segments = p.segments();
  if (segments == nullptr || segments->size() == 0) return false;
  const int degree = p.degree();
  // The last segment that starts at or before t (the first one before the plan starts).
  unsigned k = 0;
  while (k + 1 < segments->size() && segments->Get(k + 1)->start() <= t) ++k;
  const fb::PolynomialSegment* s = segments->Get(k);
  double tau = t - s->start();
  bool hold = false;
  if (tau < 0.0) {
    tau = 0.0;
    hold = true;
  } else if (tau > s->duration()) {
    tau = s->duration();
    hold = k + 1 == segments->size();  // past the end of the plan
  }
  const double* c = s->coefficients()->data();
  for (int d = 0; d < dims; ++d) {
    double v, d1, d2;
    evaluatePolynomial(c + d * (degree + 1), degree, tau, v, d1, d2);
    value[d] = v;
    first[d] = hold ? 0.0 : d1;
    second[d] = hold ? 0.0 : d2;
  }
  return true;
}

StreamInput::StreamInput(const robot::RobotModel& model)
    : model_(model),
      kin_(model),
      dyn_(model),
      q_(VectorX::Zero(model.nq())),
      u_(VectorX::Zero(model.nv())) {}

void StreamInput::checkState(const io::Frame& f) const {
  tool::checkRobotState(f, model_, {.base_pose = true, .joint_positions = true, .feet = false});
}

void StreamInput::checkPlan(const io::Frame& f) const {
  checkPolynomial(f, "MotionPlan", f.payload<fb::MotionPlan>()->trajectory(), 6);
}

void StreamInput::checkSwings(const io::Frame& f) const {
  const fb::SwingTrajectories* s = f.payload<fb::SwingTrajectories>();
  if (s->legs() == nullptr) return;
  for (const fb::SwingTrajectory* leg : *s->legs()) {
    if (leg->leg() >= model_.numLegs()) {
      malformed(f, "SwingTrajectories names leg " + std::to_string(leg->leg()) +
                       ", the robot has " + std::to_string(model_.numLegs()) + " legs");
    }
    checkPolynomial(f, "SwingTrajectory of leg " + std::to_string(leg->leg()), leg->trajectory(),
                    3);
  }
}

void StreamInput::checkSchedule(const io::Frame& f) const {
  const fb::ContactSchedule* s = f.payload<fb::ContactSchedule>();
  const unsigned legs = static_cast<unsigned>(model_.numLegs());
  if (sizeOf(s->legs()) != legs) {
    malformed(f, "ContactSchedule has " + std::to_string(sizeOf(s->legs())) + " legs, the robot " +
                     std::to_string(legs));
  }
}

void StreamInput::checkMap(const io::Frame& f) const {
  // Layer sizes (nx * ny values each) and name order are the reader's checks (checkFrame).
  const fb::ElevationMap* m = f.payload<fb::ElevationMap>();
  if (io::findLayer(*m, "normal_x") != nullptr && !(m->resolution() > 0.0))
    malformed(f, "ElevationMap with resolution <= 0");
  if (io::findLayer(*m, "normal_x") != nullptr &&
      (m->resolution() < map::kMinResolution || m->resolution() > map::kMaxResolution))
    malformed(f,
              "payload.resolution must be between 0.001 and 1 m (map::kMinResolution, "
              "kMaxResolution), got " +
                  std::to_string(m->resolution()));
}

void StreamInput::build(const tool::Tick& tick, wbc::WbcInput& in) {
  const fb::RobotState& s = tick.robotState();
  const int nj = model_.numJoints();
  const int legs = model_.numLegs();
  sources_ = InputSources{};

  // q, u (lib/robot's convention: base velocities in base coordinates).
  const fb::Pose& pose = *s.base_pose();
  const Quaternion w_q_b = Quaternion(pose.orientation().w(), pose.orientation().x(),
                                      pose.orientation().y(), pose.orientation().z())
                               .normalized();
  robot::setBasePose(io::toEigen(pose.position()), w_q_b, q_);
  for (int j = 0; j < nj; ++j) q_(robot::kNqBase + j) = s.joint_position()->Get(j);
  Vector3 w_v_b = Vector3::Zero(), w_omega_b = Vector3::Zero();
  if (const fb::Twist* tw = s.base_twist()) {
    w_v_b = io::toEigen(tw->linear());
    w_omega_b = io::toEigen(tw->angular());
  }
  robot::baseVelocityFromWorld(q_, w_v_b, w_omega_b, u_);
  for (int j = 0; j < nj; ++j) {
    u_(kDofBase + j) = s.joint_velocity() != nullptr ? s.joint_velocity()->Get(j) : 0.0;
  }
  wbc::fillRobotInput(model_, kin_, dyn_, q_, u_, in);

  // Control period from the stamps.
  const double stamp = tick.stamp();
  in.dt = kDefaultPeriod;
  if (have_stamp_ && stamp > last_stamp_ && stamp - last_stamp_ <= kMaxPeriod)
    in.dt = stamp - last_stamp_;
  last_stamp_ = stamp;
  have_stamp_ = true;
  if (!have_hold_) {
    p_hold_ = in.p_w_torso;
    R_hold_ = in.w_R_b;
    have_hold_ = true;
  }

  // Torso: the MotionPlan's CoM motion moved to the base origin, or the held first pose.
  const fb::MotionPlan* plan = tick.latest<fb::MotionPlan>();
  Vector6 zeta, zeta_dot, zeta_ddot;
  if (plan != nullptr && plan->trajectory() != nullptr &&
      samplePolynomial(*plan->trajectory(), stamp, 6, zeta.data(), zeta_dot.data(),
                       zeta_ddot.data())) {
    const Vector3 b_p_com =
        in.w_R_b.transpose() * (robot::getCenterOfMassWorld(model_, kin_) - in.p_w_torso);
    wbc::setTorsoReference(
        wbc::shiftTorsoReference(wbc::torsoReferenceFromPlan(zeta, zeta_dot, zeta_ddot), -b_p_com),
        in);
    sources_.plan = true;
  } else {
    in.p_ref = p_hold_;
    in.R_ref = R_hold_;
    in.v_ref.setZero();
    in.omega_ref.setZero();
    in.a_ref.setZero();
    in.omegadot_ref.setZero();
  }

  // Contacts: the schedule (or all stance) and the sensor (or the plan when there is none).
  const fb::ContactSchedule* schedule = tick.latest<fb::ContactSchedule>();
  sources_.schedule = schedule != nullptr;
  for (int i = 0; i < legs; ++i) {
    const auto k = static_cast<std::size_t>(i);
    bool planned = true;
    double phase = 0.0;
    if (schedule != nullptr) {
      const fb::LegSchedule* leg = schedule->legs()->Get(static_cast<unsigned>(i));
      planned = leg->contact();
      phase = std::clamp(leg->phase(), 0.0, 1.0);
    }
    in.planned_contact[k] = planned ? 1 : 0;
    in.swing_phase(i) = planned ? 0.0 : phase;
    in.measured_contact[k] = s.feet() != nullptr
                                 ? (s.feet()->Get(static_cast<unsigned>(i))->contact() ? 1 : 0)
                                 : in.planned_contact[k];
    // Default swing reference: stay where the foot is.
    in.p_ref_foot.col(i) = in.p_w_foot.col(i);
    in.v_ref_foot.col(i).setZero();
    in.a_ref_foot.col(i).setZero();
  }
  if (const fb::SwingTrajectories* swings = tick.latest<fb::SwingTrajectories>();
      swings != nullptr && swings->legs() != nullptr) {
    for (const fb::SwingTrajectory* leg : *swings->legs()) {
      const int i = leg->leg();
      Vector3 p, v, a;
      if (samplePolynomial(*leg->trajectory(), stamp, 3, p.data(), v.data(), a.data())) {
        in.p_ref_foot.col(i) = p;
        in.v_ref_foot.col(i) = v;
        in.a_ref_foot.col(i) = a;
        ++sources_.swing_trajectories;
      }
    }
  }

  // Terrain normals at the feet from the map's normal layers (NaN: the controller falls back to
  // the plane through the feet).
  in.normal_w_foot.setConstant(std::numeric_limits<double>::quiet_NaN());
  if (const fb::ElevationMap* map = tick.latest<fb::ElevationMap>()) {
    const fb::MapLayer* nx = io::findLayer(*map, "normal_x");
    const fb::MapLayer* ny = io::findLayer(*map, "normal_y");
    const fb::MapLayer* nz = io::findLayer(*map, "normal_z");
    // A map without cells may leave the layers' data out.
    if (nx != nullptr && ny != nullptr && nz != nullptr && nx->data() != nullptr &&
        ny->data() != nullptr && nz->data() != nullptr) {
      GridGeometry g;
      g.resolution = map->resolution();
      g.nx = static_cast<int>(map->nx());
      g.ny = static_cast<int>(map->ny());
      if (map->origin() != nullptr) g.origin = Position(map->origin()->x(), map->origin()->y());
      const wbc::NormalLayers layers{LayerView(g, nx->data()->data()),
                                     LayerView(g, ny->data()->data()),
                                     LayerView(g, nz->data()->data())};
      for (int i = 0; i < legs; ++i) {
        in.normal_w_foot.col(i) = wbc::terrainNormalAt(layers, in.p_w_foot.col(i).head<2>());
      }
      sources_.map_normals = true;
    }
  }
}

flatbuffers::Offset<fb::JointCommand> buildJointCommand(flatbuffers::FlatBufferBuilder& fbb,
                                                        const wbc::WbcOutput& out) {
  const auto vec = [&](const VectorX& v) {
    return fbb.CreateVector(v.data(), static_cast<std::size_t>(v.size()));
  };
  const auto torque = vec(out.torque);
  const auto position = vec(out.position);
  const auto velocity = vec(out.velocity);
  const auto kp = vec(out.kp);
  const auto kd = vec(out.kd);
  return fb::CreateJointCommand(fbb, torque, position, velocity, kp, kd);
}

}  // namespace stride::wbcstep
