#include "stride/report/record_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "stride/report/support_margin.hpp"
#include "stride/robot/kinematics.hpp"
#include "stride/robot/urdf_loader.hpp"

namespace stride::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A record "reached the scenario's end" when its last RobotState is this close to the
// scenario's duration (stamps are tick / control rate, exact to rounding).
constexpr double kEndTolerance = 1e-3;  // s

struct Polygon {
  double start = 0.0, end = 0.0;  // s
  std::vector<Position> xy;       // vertices, W (m)
  double z = 0.0;                 // mean vertex height, m
};

std::vector<Polygon> polygons(
    const flatbuffers::Vector<flatbuffers::Offset<fb::SupportPolygon>>* v) {
  std::vector<Polygon> out;
  if (v == nullptr) return out;
  for (const fb::SupportPolygon* s : *v) {
    Polygon p;
    if (s->interval() != nullptr) {
      p.start = s->interval()->start();
      p.end = s->interval()->end();
    }
    if (s->vertices() != nullptr) {
      for (const fb::Vec3* vert : *s->vertices()) {
        p.xy.emplace_back(vert->x(), vert->y());
        p.z += vert->z();
      }
      if (!p.xy.empty()) p.z /= static_cast<double>(p.xy.size());
    }
    out.push_back(std::move(p));
  }
  return out;
}

const Polygon* polygonAt(const std::vector<Polygon>& ps, double t) {
  for (const Polygon& p : ps)
    if (p.start <= t && t <= p.end) return &p;
  return nullptr;
}

// The CoM part (dimensions 0-2) of a MotionPlan trajectory, evaluated at a time.
struct Trajectory {
  struct Segment {
    double start = 0.0, duration = 0.0;
    std::vector<double> coefficients;
  };
  int dimensions = 0;
  int degree = 0;
  std::vector<Segment> segments;

  // Position and acceleration of the first three coordinates at t; false outside the plan.
  bool evaluate(double t, Vector3& p, Vector3& a) const {
    if (dimensions < 3) return false;
    for (const Segment& s : segments) {
      if (t < s.start || t > s.start + s.duration) continue;
      const double tau = t - s.start;
      for (int d = 0; d < 3; ++d) {
        double pos = 0.0, acc = 0.0;
        for (int j = 0; j <= degree; ++j) {
          const double c = s.coefficients[d * (degree + 1) + j];
          const int power = degree - j;  // highest power first (Eq. 4.3)
          pos += c * std::pow(tau, power);
          if (power >= 2) acc += c * power * (power - 1) * std::pow(tau, power - 2);
        }
        p(d) = pos;
        a(d) = acc;
      }
      return true;
    }
    return false;
  }
};

Vector3 vec(const fb::Vec3* v) {
  return v == nullptr ? Vector3::Zero() : Vector3(v->x(), v->y(), v->z());
}

}  // namespace

struct RecordEvaluator::Impl {
  ReportOptions options;
  std::optional<robot::RobotModel> model;
  bool model_fixed = false;
  std::unique_ptr<robot::KinematicsWorkspace> kin;
  VectorX q;

  std::optional<ScenarioInfo> scenario_event;

  bool has_command = false;
  double cmd_stamp = 0.0, cmd_vx = 0.0, cmd_vy = 0.0, cmd_wz = 0.0;

  std::vector<Polygon> schedule_support;
  std::vector<Polygon> plan_support;
  Trajectory plan;
  bool has_plan = false;

  std::vector<bool> prev_contact;
  std::vector<Position> prev_foot;
  double prev_stamp = 0.0;
  std::optional<double> ground;

  Report r;
  bool any_state = false;
  Position first_xy = Position::Zero(), last_xy = Position::Zero();
  double first_stamp = 0.0, last_stamp = 0.0;
  double vel_sq = 0.0, yaw_sq = 0.0;
  std::uint64_t vel_n = 0;
  StageTiming timing;
  std::optional<double> run_wall_time;  // simulate's "run_time" Event (--timing), s
  std::vector<TickSample> series;

  void setModel(robot::RobotModel m) {
    model.emplace(std::move(m));
    kin = std::make_unique<robot::KinematicsWorkspace>(*model);
    q = VectorX::Zero(model->nq());
  }
  const ScenarioInfo* scenario() const {
    if (scenario_event) return &*scenario_event;
    return options.scenario ? &*options.scenario : nullptr;
  }
  double fallMinHeight() const {
    const ScenarioInfo* s = scenario();
    return s && s->fall_min_height ? *s->fall_min_height : options.fall_min_height;
  }
  double fallMaxTilt() const {
    const ScenarioInfo* s = scenario();
    return s && s->fall_max_tilt ? *s->fall_max_tilt : options.fall_max_tilt;
  }
  void fall(double t, std::string reason) {
    if (r.fell) return;
    r.fell = true;
    r.fell_time = t;
    r.fell_reason = std::move(reason);
  }

  void event(const io::Frame& f, const fb::Event& e) {
    const std::string code = e.code() ? e.code()->str() : std::string();
    ++r.events[code];
    if (code == kScenarioEventCode && !scenario_event)
      scenario_event = parseScenarioEvent(e.text() ? e.text()->string_view() : "");
    if (code == "fell" || code == "left_terrain")
      fall(f.stamp(), e.text() ? e.text()->str() : code);
  }

  void robotState(const io::Frame& f, const fb::RobotState& s);
};

void RecordEvaluator::Impl::robotState(const io::Frame& f, const fb::RobotState& s) {
  const double t = f.stamp();
  const int legs = s.feet() ? static_cast<int>(s.feet()->size()) : 0;
  if (model && legs != model->numLegs())
    throw std::invalid_argument("RobotState seq " + std::to_string(f.seq()) + " has " +
                                std::to_string(legs) + " feet, the robot model " +
                                std::to_string(model->numLegs()) + " legs");
  const fb::Pose* pose = s.base_pose();
  const Position3 base = pose ? vec(&pose->position()) : Position3::Zero();
  Quaternion w_q_b = Quaternion::Identity();
  if (pose)
    w_q_b = Quaternion(pose->orientation().w(), pose->orientation().x(), pose->orientation().y(),
                       pose->orientation().z());
  if (w_q_b.norm() > 0) w_q_b.normalize();
  const Matrix3 w_R_b = w_q_b.toRotationMatrix();

  TickSample ts;
  ts.stamp = t;
  ts.seq = f.seq();
  ts.base = base;
  // w_R_b = Rz(yaw) Ry(pitch) Rx(roll) (Eq. 4.24).
  ts.yaw = std::atan2(w_R_b(1, 0), w_R_b(0, 0));
  ts.pitch = std::asin(std::clamp(-w_R_b(2, 0), -1.0, 1.0));
  ts.roll = std::atan2(w_R_b(2, 1), w_R_b(2, 2));
  const Vector3 w_v = s.base_twist() ? vec(&s.base_twist()->linear()) : Vector3::Zero();
  const Vector3 w_omega = s.base_twist() ? vec(&s.base_twist()->angular()) : Vector3::Zero();
  // The heading frame: yaw only (VelocityCommand's frame).
  ts.v_heading = Eigen::AngleAxisd(-ts.yaw, Vector3::UnitZ()) * w_v;
  ts.omega_z = w_omega.z();

  if (!any_state) {
    any_state = true;
    first_xy = base.head<2>();
    first_stamp = t;
  }
  last_xy = base.head<2>();
  last_stamp = t;
  ++r.ticks;

  // Velocity tracking (the command's frame is the heading frame).
  ts.cmd_v_x = ts.cmd_v_y = ts.cmd_omega_z = kNaN;
  if (has_command) {
    ts.cmd_v_x = cmd_vx;
    ts.cmd_v_y = cmd_vy;
    ts.cmd_omega_z = cmd_wz;
    if (t - cmd_stamp >= options.settle_time - 1e-9) {
      ts.in_vel_rms = true;
      const double ex = ts.v_heading.x() - cmd_vx, ey = ts.v_heading.y() - cmd_vy;
      vel_sq += ex * ex + ey * ey;
      const double ew = ts.omega_z - cmd_wz;
      yaw_sq += ew * ew;
      ++vel_n;
    }
  }

  // Kinematics: hip-to-foot distances (Eq. 4.22) and the centre of mass.
  ts.hip_foot.assign(legs, kNaN);
  ts.com.setConstant(kNaN);
  if (model) {
    const int nj = model->numJoints();
    const int given = s.joint_position() ? static_cast<int>(s.joint_position()->size()) : 0;
    if (given != nj)
      throw std::invalid_argument("RobotState seq " + std::to_string(f.seq()) + " has " +
                                  std::to_string(given) + " joint positions, the robot model " +
                                  std::to_string(nj) + " joints");
    q.head<3>() = base;
    q(3) = w_q_b.w();
    q(4) = w_q_b.x();
    q(5) = w_q_b.y();
    q(6) = w_q_b.z();
    for (int j = 0; j < nj; ++j) q(robot::kNqBase + j) = s.joint_position()->Get(j);
    robot::computeForwardKinematics(*model, *kin, q);
    ts.com = robot::getCenterOfMassWorld(*model, *kin);
    for (int leg = 0; leg < legs; ++leg)
      ts.hip_foot[leg] = (robot::getHipPositionWorld(*model, *kin, leg) -
                          robot::getFootPositionWorld(*model, *kin, leg))
                             .norm();
  }

  // Contacts: slip, ground estimate, hip-foot limits, centre of pressure.
  ts.contact.assign(legs, false);
  ts.slip.assign(legs, kNaN);
  if (static_cast<int>(prev_contact.size()) != legs) {
    prev_contact.assign(legs, false);
    prev_foot.assign(legs, Position::Zero());
  }
  const double dt = t - prev_stamp;
  std::vector<Position> contact_xy;
  double ground_sum = 0.0, fz_sum = 0.0;
  Position cop_sum = Position::Zero();
  for (int leg = 0; leg < legs; ++leg) {
    const fb::FootState* foot = s.feet()->Get(leg);
    const Position3 p = vec(foot->position());
    const bool contact = foot->contact();
    ts.contact[leg] = contact;
    if (contact) {
      contact_xy.push_back(p.head<2>());
      ground_sum += p.z() - (model ? model->leg(leg).foot_radius : 0.0);
      const double fz = vec(foot->force()).z();
      if (fz > 0.0) {
        fz_sum += fz;
        cop_sum += fz * p.head<2>();
      }
      if (prev_contact[leg] && dt > 0.0) {
        ts.slip[leg] = (p.head<2>() - prev_foot[leg]).norm() / dt;
        r.slip_max = std::max(r.slip_max.value_or(0.0), ts.slip[leg]);
      }
      if (model) {
        const double d = ts.hip_foot[leg];
        r.hip_foot_min = std::min(r.hip_foot_min.value_or(d), d);
        r.hip_foot_max = std::max(r.hip_foot_max.value_or(d), d);
        if (d < model->legExtensionMin() || d > model->legExtensionMax()) ++r.hip_foot_violations;
      }
    }
    prev_contact[leg] = contact;
    prev_foot[leg] = p.head<2>();
  }
  prev_stamp = t;
  if (!contact_xy.empty()) ground = ground_sum / static_cast<double>(contact_xy.size());

  // Falls: the base too low above the feet in contact or too tilted (the criteria of
  // simulate's fall check, with the feet standing in for the terrain under the base).
  ts.height = ground ? base.z() - *ground : kNaN;
  const double tilt = std::acos(std::clamp(w_R_b(2, 2), -1.0, 1.0));
  if (ground && ts.height < fallMinHeight())
    fall(t, "base " + std::to_string(ts.height) + " m above the feet in contact (limit " +
                std::to_string(fallMinHeight()) + " m)");
  if (tilt > fallMaxTilt())
    fall(t, "base tilted " + std::to_string(tilt) + " rad (limit " + std::to_string(fallMaxTilt()) +
                " rad)");

  // Measured centre of pressure against the feet in contact.
  ts.cop.setConstant(kNaN);
  ts.cop_margin = kNaN;
  if (fz_sum > 0.0) {
    ts.cop = cop_sum / fz_sum;
    if (const auto m = supportMargin(ts.cop, contact_xy)) {
      ts.cop_margin = *m;
      r.cop_margin_min = std::min(r.cop_margin_min.value_or(*m), *m);
    }
  }

  // Planned ZMP against the ContactSchedule's support polygon now (Eq. 4.19-4.21 on a
  // horizontal plane at the polygon's height, point mass: L-dot neglected).
  ts.zmp.setConstant(kNaN);
  ts.zmp_margin = kNaN;
  Vector3 p, a;
  if (has_plan && plan.evaluate(t, p, a)) {
    const Polygon* poly = polygonAt(schedule_support, t);
    if (poly == nullptr) poly = polygonAt(plan_support, t);
    const double fz = a.z() + kGravity;
    if (poly != nullptr && !poly->xy.empty() && fz > 1e-6) {
      ts.zmp = p.head<2>() - (p.z() - poly->z) / fz * a.head<2>();
      if (const auto m = supportMargin(ts.zmp, poly->xy)) {
        ts.zmp_margin = *m;
        r.zmp_margin_min = std::min(r.zmp_margin_min.value_or(*m), *m);
      }
    }
  }

  if (options.keep_series) series.push_back(std::move(ts));
}

RecordEvaluator::RecordEvaluator(ReportOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
}

RecordEvaluator::~RecordEvaluator() = default;

void RecordEvaluator::setRobot(const robot::RobotModel& model) {
  impl_->setModel(model);
  impl_->model_fixed = true;
}

void RecordEvaluator::add(const io::Frame& f) {
  Impl& m = *impl_;
  // compute_time is only written with --timing (absent reads as 0; a timed frame never took
  // exactly 0 s).
  // simulate's "run_time" Event carries the run's wall-clock time, not a stage's compute.
  const fb::Event* run_time = f.payload<fb::Event>();
  if (run_time != nullptr && f.source() == "simulate" && run_time->code() != nullptr &&
      run_time->code()->string_view() == "run_time") {
    if (f.root().compute_time() > 0.0) m.run_wall_time = f.root().compute_time();
  } else if (f.root().compute_time() > 0.0) {
    m.timing.add(f.source(), f.seq(), f.root().compute_time());
  }
  switch (f.type()) {
    case fb::Payload::RobotModel:
      if (!m.model_fixed) {
        const fb::RobotModel& rm = *f.payload<fb::RobotModel>();
        m.setModel(robot::loadRobotModel(rm.urdf() ? rm.urdf()->string_view() : "",
                                         rm.config() ? rm.config()->string_view() : ""));
      }
      break;
    case fb::Payload::RobotState:
      m.robotState(f, *f.payload<fb::RobotState>());
      break;
    case fb::Payload::VelocityCommand: {
      const fb::VelocityCommand& c = *f.payload<fb::VelocityCommand>();
      m.has_command = true;
      m.cmd_stamp = f.stamp();
      m.cmd_vx = c.v_x();
      m.cmd_vy = c.v_y();
      m.cmd_wz = c.omega_z();
      break;
    }
    case fb::Payload::ContactSchedule:
      m.schedule_support = polygons(f.payload<fb::ContactSchedule>()->support());
      break;
    case fb::Payload::MotionPlan: {
      const fb::MotionPlan& p = *f.payload<fb::MotionPlan>();
      m.plan_support = polygons(p.support());
      m.has_plan = false;
      m.plan.segments.clear();
      const fb::PiecewisePolynomial* tr = p.trajectory();
      if (tr == nullptr || tr->segments() == nullptr) break;
      m.plan.dimensions = tr->dimensions();
      m.plan.degree = tr->degree();
      const std::size_t n = static_cast<std::size_t>(tr->dimensions()) * (tr->degree() + 1);
      for (const fb::PolynomialSegment* s : *tr->segments()) {
        const std::size_t given = s->coefficients() ? s->coefficients()->size() : 0;
        if (given != n)
          throw std::invalid_argument(
              "MotionPlan seq " + std::to_string(f.seq()) + ": a segment has " +
              std::to_string(given) +
              " coefficients, dimensions * (degree + 1) = " + std::to_string(n));
        m.plan.segments.push_back(
            {s->start(), s->duration(),
             std::vector<double>(s->coefficients()->begin(), s->coefficients()->end())});
      }
      m.has_plan = true;
      break;
    }
    case fb::Payload::Event:
      m.event(f, *f.payload<fb::Event>());
      break;
    default:
      break;
  }
}

Report RecordEvaluator::finish() const {
  const Impl& m = *impl_;
  Report r = m.r;
  const ScenarioInfo* sc = m.scenario();
  if (sc != nullptr && !sc->name.empty()) r.scenario = sc->name;
  r.sim_time = m.last_stamp - m.first_stamp;
  r.distance = (m.last_xy - m.first_xy).norm();
  if (m.vel_n > 0) {
    r.vel_rms = std::sqrt(m.vel_sq / static_cast<double>(m.vel_n));
    r.yaw_rate_rms = std::sqrt(m.yaw_sq / static_cast<double>(m.vel_n));
  }
  if (m.model) {
    r.d_min = m.model->legExtensionMin();
    r.d_max = m.model->legExtensionMax();
  }
  // Success: simulate's verdict when the record has it, else the scenario's goal and end.
  auto has = [&](const char* code) { return r.events.count(code) > 0; };
  if (r.fell) {
    r.success = false;
  } else if (has("goal_reached") || has("completed")) {
    r.success = true;
  } else if (has("goal_missed")) {
    r.success = false;
  } else if (sc != nullptr) {
    // A record without a single RobotState (the loop broke at once) reached nothing.
    bool ok = m.any_state && (!sc->goal || sc->goal->contains(m.last_xy.x(), m.last_xy.y()));
    if (sc->duration) ok = ok && m.last_stamp >= *sc->duration - kEndTolerance;
    r.success = ok;
  }
  if (!m.timing.empty()) {
    r.stage_ms = m.timing.summary();
    const double total = m.timing.total();
    if (total > 0.0) r.compute_rtf = r.sim_time / total;
  }
  if (m.run_wall_time) r.rtf = r.sim_time / *m.run_wall_time;
  return r;
}

const std::vector<TickSample>& RecordEvaluator::series() const {
  return impl_->series;
}

std::vector<std::string> RecordEvaluator::legNames() const {
  std::vector<std::string> names;
  if (impl_->model) {
    for (int i = 0; i < impl_->model->numLegs(); ++i) names.push_back(impl_->model->leg(i).name);
  } else {
    for (std::size_t i = 0; i < impl_->prev_contact.size(); ++i)
      names.push_back("leg" + std::to_string(i));
  }
  return names;
}

}  // namespace stride::report
