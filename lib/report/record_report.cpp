#include "stride/report/record_report.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>

#include "stride/common/euler_zyx.hpp"
#include "stride/common/polynomial.hpp"
#include "stride/io/eigen_view.hpp"
#include "stride/motion/euler_zyx.hpp"
#include "stride/motion/torso_control.hpp"
#include "stride/motion/zmp_constraint.hpp"
#include "stride/report/support_margin.hpp"
#include "stride/robot/composite_inertia.hpp"
#include "stride/robot/configuration.hpp"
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
  std::vector<Vector3> vertices;  // W (m)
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
    if (s->vertices() != nullptr)
      for (const fb::Vec3* vert : *s->vertices())
        p.vertices.emplace_back(vert->x(), vert->y(), vert->z());
    out.push_back(std::move(p));
  }
  return out;
}

// The MotionPlan's trajectory (CoM position, then yaw, pitch, roll when it has 6 dimensions),
// evaluated at a time.
struct Trajectory {
  struct Segment {
    double start = 0.0, duration = 0.0;
    std::vector<double> coefficients;
  };
  int dimensions = 0;
  int degree = 0;
  std::vector<Segment> segments;

  double start() const { return segments.empty() ? 0.0 : segments.front().start; }
  double end() const {
    return segments.empty() ? 0.0 : segments.back().start + segments.back().duration;
  }
  // Position, velocity and acceleration of the first min(6, dimensions) coordinates at t
  // (the others zero); false outside the plan or for fewer than 3 dimensions.
  bool evaluate(double t, motion::MotionState& s) const {
    if (dimensions < 3) return false;
    s = motion::MotionState{};
    for (const Segment& seg : segments) {
      if (t < seg.start || t > seg.start + seg.duration) continue;
      const double tau = t - seg.start;
      for (int d = 0; d < std::min(dimensions, 6); ++d) {
        double pos = 0.0, vel = 0.0, acc = 0.0;
        evaluatePolynomial(&seg.coefficients[d * (degree + 1)], degree, tau, pos, vel, acc);
        s.position(d) = pos;
        s.velocity(d) = vel;
        s.acceleration(d) = acc;
      }
      return true;
    }
    return false;
  }
};

// The signed margin of a point against a support polygon seen along the support plane's normal:
// both projected onto the plane, in an orthonormal basis of it (x of W projected first).
std::optional<double> marginInPlane(const Vector3& p, const std::vector<Vector3>& vertices,
                                    const motion::SupportPlane& plane) {
  const Vector3& n = plane.normal;
  Vector3 t1 = Vector3::UnitX() - n * n.x();
  if (t1.norm() < 1e-6) t1 = Vector3::UnitY() - n * n.y();
  t1.normalize();
  const Vector3 t2 = n.cross(t1);
  auto in_plane = [&](const Vector3& v) {
    const Vector3 r = v - plane.origin;
    return Position(r.dot(t1), r.dot(t2));
  };
  std::vector<Position> xy;
  xy.reserve(vertices.size());
  for (const Vector3& v : vertices) xy.push_back(in_plane(v));
  return supportMargin(in_plane(p), xy);
}

// The least-squares plane (Eq. 4.2) through points, its origin at the centroid of `at`.
motion::SupportPlane supportPlane(const std::vector<Vector3>& points,
                                  const std::vector<Vector3>& at) {
  motion::SupportPlane plane;
  if (points.size() >= 3) plane.normal = motion::fitPlane(points).normal();
  plane.origin.setZero();
  for (const Vector3& v : at) plane.origin += v;
  if (!at.empty()) plane.origin /= static_cast<double>(at.size());
  return plane;
}

// L-dot of the base's rotation with the composite inertia (Eq. 4.20 as com-plan models it):
// L_W = R I_B omega_B, so L-dot_W = R (I_B omega-dot_B + omega_B x I_B omega_B).
Vector3 angularMomentumRateOf(const Matrix3& w_R_b, const Matrix3& I_b, const Vector3& w_omega,
                              const Vector3& w_omega_dot) {
  const Vector3 omega_b = w_R_b.transpose() * w_omega;
  // d/dt (R^T omega_W) = R^T omega-dot_W - R^T (omega_W x omega_W) = R^T omega-dot_W.
  const Vector3 omega_dot_b = w_R_b.transpose() * w_omega_dot;
  return w_R_b * (I_b * omega_dot_b + omega_b.cross(I_b * omega_b));
}

// The robot's mass and composite inertia about its centre of mass in the base frame at the
// nominal stance: the model com-plan's optimization uses (tools/com-plan robotGeometry), so
// the report's ZMP is the planner's.
void compositeInertia(const robot::RobotModel& model, double& mass, Matrix3& I_b) {
  robot::KinematicsWorkspace kin(model);
  robot::computeForwardKinematics(model, kin, robot::nominalConfiguration(model));
  const robot::CompositeInertia c = robot::computeCompositeInertia(model, kin);
  mass = c.mass;
  I_b = c.I_b;
}

Vector3 vec(const fb::Vec3* v) {
  return v == nullptr ? Vector3::Zero() : io::toEigen(*v);
}

}  // namespace

struct RecordEvaluator::Impl {
  ReportOptions options;
  std::optional<robot::RobotModel> model;
  bool model_fixed = false;
  std::unique_ptr<robot::KinematicsWorkspace> kin;
  VectorX q, u;

  std::optional<ScenarioInfo> scenario_event;

  bool has_command = false;
  double cmd_stamp = 0.0, cmd_vx = 0.0, cmd_vy = 0.0, cmd_wz = 0.0;

  double mass = 0.0;
  Matrix3 I_b = Matrix3::Identity();  // composite inertia about the CoM, base frame

  // The ticks around the one whose executed ZMP is evaluated next (central differences).
  struct ExecutedTick {
    double t = 0.0;
    std::size_t series_index = 0;
    Vector3 com = Vector3::Zero();
    Vector3 w_omega = Vector3::Zero();
    Matrix3 w_R_b = Matrix3::Identity();
    std::vector<Vector3> contacts;  // ground points of the feet in contact, W
    motion::SupportPlane plane;
  };
  std::deque<ExecutedTick> window;
  int half_window = 0;  // ticks either side; from the first two stamps
  std::vector<std::optional<Vector3>> last_ground_point;  // per leg, its latest contact point

  std::vector<bool> prev_contact, prev_loaded;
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
    u = VectorX::Zero(model->nv());
    compositeInertia(*model, mass, I_b);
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

  // One RobotState, in the steps below.
  void robotState(const io::Frame& f, const fb::RobotState& s);
  struct BaseState {
    Position3 base = Position3::Zero();
    Quaternion w_q_b = Quaternion::Identity();
    Matrix3 w_R_b = Matrix3::Identity();
    Vector3 w_v = Vector3::Zero(), w_omega = Vector3::Zero();
  };
  struct Contacts {
    std::vector<Position> xy;             // feet in contact
    std::vector<Vector3> points;          // ground points of the loaded feet
    double fz_sum = 0.0;                  // their vertical force, N
    Position cop_sum = Position::Zero();  // force-weighted positions
  };
  TickSample baseSample(const io::Frame& f, const fb::RobotState& s, BaseState& b) const;
  void trackVelocity(double t, TickSample& ts);
  void kinematics(const io::Frame& f, const fb::RobotState& s, const BaseState& b, int legs,
                  TickSample& ts);
  void bodyVelocities(const io::Frame& f, const fb::RobotState& s, const BaseState& b);
  Contacts contacts(const io::Frame& f, const fb::RobotState& s, const BaseState& b, int legs,
                    TickSample& ts);
  void checkFall(double t, const BaseState& b, TickSample& ts);
  void centreOfPressure(const Contacts& c, TickSample& ts);
  void queueExecutedZmp(double t, const BaseState& b, const Contacts& c, TickSample& ts);
  void executedZmp(const ExecutedTick& before, const ExecutedTick& tick, const ExecutedTick& after);
  // The first sample time in [from, until] at which the plan's ZMP or normal force violates
  // its support (ReportOptions), if any.
  std::optional<double> planViolation(const Trajectory& plan, const std::vector<Polygon>& support,
                                      double from, double until) const;
  void addPlan(Trajectory plan, std::vector<Polygon> support, double stamp);

  // The latest plan, checked over the time it was in force when the next one (or the record's
  // end) arrives.
  Trajectory last_plan;
  std::vector<Polygon> last_support;
  bool has_last_plan = false;
};

void RecordEvaluator::Impl::executedZmp(const ExecutedTick& a, const ExecutedTick& c,
                                        const ExecutedTick& b) {
  const double dt1 = c.t - a.t, dt2 = b.t - c.t;
  if (dt1 <= 0.0 || dt2 <= 0.0 || c.contacts.empty()) return;
  if (c.t - first_stamp < options.startup_time) return;  // the landing of simulate's drop
  motion::MotionState state;
  state.position.head<3>() = c.com;
  state.acceleration.head<3>() =
      2.0 * ((b.com - c.com) / dt2 - (c.com - a.com) / dt1) / (dt1 + dt2);
  // No normal force (flight, free fall): no ZMP.
  if (c.plane.normal.dot(state.acceleration.head<3>() + kGravity * Vector3::UnitZ()) <= 1e-6)
    return;
  const Vector3 L_dot =
      angularMomentumRateOf(c.w_R_b, I_b, c.w_omega, (b.w_omega - a.w_omega) / (dt1 + dt2));
  const Vector3 zmp = motion::zmpPosition(c.plane, state, L_dot, mass);
  const auto m = marginInPlane(zmp, c.contacts, c.plane);
  if (!m) return;
  r.zmp_margin_min = std::min(r.zmp_margin_min.value_or(*m), *m);
  if (options.keep_series) {
    series[c.series_index].zmp = zmp.head<2>();
    series[c.series_index].zmp_margin = *m;
  }
}

std::optional<double> RecordEvaluator::Impl::planViolation(const Trajectory& plan,
                                                           const std::vector<Polygon>& support,
                                                           double from, double until) const {
  if (plan.segments.empty() || support.empty()) return std::nullopt;
  // Each polygon's plane: the least-squares plane through its vertices and its neighbours' (in
  // a trot the two diagonals, all four feet: the planner's plane of Eq. 4.2 through the latest
  // stance positions of all legs), e_z with fewer than 3 points.
  std::vector<motion::SupportPlane> planes(support.size());
  for (std::size_t i = 0; i < support.size(); ++i) {
    std::vector<Vector3> points = support[i].vertices;
    if (i > 0)
      points.insert(points.end(), support[i - 1].vertices.begin(), support[i - 1].vertices.end());
    if (i + 1 < support.size())
      points.insert(points.end(), support[i + 1].vertices.begin(), support[i + 1].vertices.end());
    planes[i] = supportPlane(points, support[i].vertices);
  }
  const double step = std::max(options.plan_sample_interval, 1e-4);
  const double start = std::max(plan.start(), from), end = std::min(plan.end(), until);
  const int n = static_cast<int>(std::floor((end - start) / step + 1e-9));
  for (int k = 0; k <= n; ++k) {
    const double t = start + k * step;
    motion::MotionState s;
    if (!plan.evaluate(t, s)) continue;
    std::size_t i = 0;
    while (i < support.size() && !(support[i].start <= t && t <= support[i].end)) ++i;
    if (i == support.size() || support[i].vertices.empty()) continue;  // flight: no ZMP
    const motion::SupportPlane& plane = planes[i];
    if (plane.normal.dot(s.acceleration.head<3>() + kGravity * Vector3::UnitZ()) <= 0.0) return t;
    Vector3 L_dot = Vector3::Zero();
    if (plan.dimensions >= 6 && model)
      L_dot = motion::angularMomentumRate(I_b, s.position.tail<3>(), s.velocity.tail<3>(),
                                          s.acceleration.tail<3>())
                  .value;
    const Vector3 zmp = motion::zmpPosition(plane, s, L_dot, mass > 0.0 ? mass : 1.0);
    const double limit =
        support[i].vertices.size() >= 3 ? options.zmp_tolerance : options.zmp_line_band;
    const auto m = marginInPlane(zmp, support[i].vertices, plane);
    if (m && *m < -limit) return t;
  }
  return std::nullopt;
}

void RecordEvaluator::Impl::addPlan(Trajectory plan, std::vector<Polygon> support, double stamp) {
  ++r.motion_plans;
  const double inf = std::numeric_limits<double>::infinity();
  if (const auto t = planViolation(plan, support, -inf, inf)) {
    ++r.zmp_violations;
    if (!r.zmp_violation_first) r.zmp_violation_first = *t;
  }
  if (has_last_plan && planViolation(last_plan, last_support, -inf, stamp))
    ++r.zmp_violations_tracked;
  last_plan = std::move(plan);
  last_support = std::move(support);
  has_last_plan = true;
}

// The base's pose and velocity of a RobotState: position, ZYX angles, the velocity in the
// heading frame.
TickSample RecordEvaluator::Impl::baseSample(const io::Frame& f, const fb::RobotState& s,
                                             BaseState& b) const {
  const fb::Pose* pose = s.base_pose();
  b.base = pose ? vec(&pose->position()) : Position3::Zero();
  b.w_q_b = Quaternion::Identity();
  if (pose)
    b.w_q_b = Quaternion(pose->orientation().w(), pose->orientation().x(), pose->orientation().y(),
                         pose->orientation().z());
  if (b.w_q_b.norm() > 0) b.w_q_b.normalize();
  b.w_R_b = b.w_q_b.toRotationMatrix();

  TickSample ts;
  ts.stamp = f.stamp();
  ts.seq = f.seq();
  ts.base = b.base;
  // w_R_b = Rz(yaw) Ry(pitch) Rx(roll) (Eq. 4.24).
  const Vector3 euler = eulerZyx(b.w_R_b);
  ts.yaw = euler(0);
  ts.pitch = euler(1);
  ts.roll = euler(2);
  b.w_v = s.base_twist() ? vec(&s.base_twist()->linear()) : Vector3::Zero();
  b.w_omega = s.base_twist() ? vec(&s.base_twist()->angular()) : Vector3::Zero();
  // The heading frame: yaw only (VelocityCommand's frame).
  ts.v_heading = Eigen::AngleAxisd(-ts.yaw, Vector3::UnitZ()) * b.w_v;
  ts.omega_z = b.w_omega.z();
  return ts;
}

// Velocity tracking (the command's frame is the heading frame).
void RecordEvaluator::Impl::trackVelocity(double t, TickSample& ts) {
  ts.cmd_v_x = ts.cmd_v_y = ts.cmd_omega_z = kNaN;
  if (!has_command) return;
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

// Kinematics: hip-to-foot distances (Eq. 4.22) and the centre of mass, then the bodies'
// velocities for the slip.
void RecordEvaluator::Impl::kinematics(const io::Frame& f, const fb::RobotState& s,
                                       const BaseState& b, int legs, TickSample& ts) {
  ts.hip_foot.assign(legs, kNaN);
  ts.com.setConstant(kNaN);
  if (!model) return;
  const int nj = model->numJoints();
  const int given = s.joint_position() ? static_cast<int>(s.joint_position()->size()) : 0;
  if (given != nj)
    throw std::invalid_argument("RobotState seq " + std::to_string(f.seq()) + " has " +
                                std::to_string(given) + " joint positions, the robot model " +
                                std::to_string(nj) + " joints");
  q.head<3>() = b.base;
  q(3) = b.w_q_b.w();
  q(4) = b.w_q_b.x();
  q(5) = b.w_q_b.y();
  q(6) = b.w_q_b.z();
  for (int j = 0; j < nj; ++j) q(robot::kNqBase + j) = s.joint_position()->Get(j);
  robot::computeForwardKinematics(*model, *kin, q);
  ts.com = robot::getCenterOfMassWorld(*model, *kin);
  for (int leg = 0; leg < legs; ++leg)
    ts.hip_foot[leg] = (robot::getHipPositionWorld(*model, *kin, leg) -
                        robot::getFootPositionWorld(*model, *kin, leg))
                           .norm();
}

void RecordEvaluator::Impl::bodyVelocities(const io::Frame& f, const fb::RobotState& s,
                                           const BaseState& b) {
  if (!model) return;
  const int nj = model->numJoints();
  const int given = s.joint_velocity() ? static_cast<int>(s.joint_velocity()->size()) : 0;
  if (given != nj)
    throw std::invalid_argument("RobotState seq " + std::to_string(f.seq()) + " has " +
                                std::to_string(given) + " joint velocities, the robot model " +
                                std::to_string(nj) + " joints");
  u.head<3>() = b.w_R_b.transpose() * b.w_v;
  u.segment<3>(3) = b.w_R_b.transpose() * b.w_omega;
  for (int j = 0; j < nj; ++j) u(kDofBase + j) = s.joint_velocity()->Get(j);
  robot::updateBodyVelocities(*model, *kin, u);
}

// Contacts: slip, ground estimate, hip-foot limits, centre of pressure. Slip is the velocity
// of the foot sphere's point on the ground, c = p - r n (n the measured contact normal), along
// the ground: v_c = v_p + omega_foot x (c - p) from the kinematics of the tick's joint and
// base velocities, so a rolling sphere (v_c = 0) does not slip; only feet that push (n . f >
// 0) at both ticks count.
RecordEvaluator::Impl::Contacts RecordEvaluator::Impl::contacts(const io::Frame& f,
                                                                const fb::RobotState& s,
                                                                const BaseState& b, int legs,
                                                                TickSample& ts) {
  const double t = f.stamp();
  ts.contact.assign(legs, false);
  ts.slip.assign(legs, kNaN);
  if (static_cast<int>(prev_contact.size()) != legs) {
    prev_contact.assign(legs, false);
    prev_loaded.assign(legs, false);
    last_ground_point.assign(legs, std::nullopt);
  }
  std::vector<bool> loaded(legs, false);
  bodyVelocities(f, s, b);
  Contacts out;
  double ground_sum = 0.0;
  for (int leg = 0; leg < legs; ++leg) {
    const fb::FootState* foot = s.feet()->Get(leg);
    const Position3 p = vec(foot->position());
    const bool contact = foot->contact();
    ts.contact[leg] = contact;
    if (contact) {
      const double radius = model ? model->leg(leg).foot_radius : 0.0;
      Vector3 n = vec(foot->normal());
      n = n.norm() > 1e-9 ? Vector3(n.normalized()) : Vector3(Vector3::UnitZ());
      const Vector3 c = p - radius * n;
      out.xy.push_back(p.head<2>());
      // A contact flagged without a pushing normal force (simulate flags a foot within 1 mm of
      // the ground) neither supports the robot nor slips.
      loaded[leg] = n.dot(vec(foot->force())) > 0.0;
      if (loaded[leg]) {
        out.points.push_back(c);
        last_ground_point[leg] = c;
      }
      ground_sum += p.z() - radius;
      const double fz = vec(foot->force()).z();
      if (fz > 0.0) {
        out.fz_sum += fz;
        out.cop_sum += fz * p.head<2>();
      }
      if (model && loaded[leg] && prev_loaded[leg] && t - first_stamp >= options.startup_time) {
        const robot::Leg& l = model->leg(leg);
        const Vector3 omega = kin->w_R_b[l.foot_body] * kin->v[l.foot_body].head<3>();
        const Vector3 v_c = robot::getFootVelocityWorld(*model, *kin, leg) + omega.cross(c - p);
        ts.slip[leg] = (v_c - n * n.dot(v_c)).norm();
        if (!r.slip_max || ts.slip[leg] > *r.slip_max) {
          r.slip_max = ts.slip[leg];
          r.slip_max_time = t;
        }
      }
      if (model) {
        const double d = ts.hip_foot[leg];
        r.hip_foot_min = std::min(r.hip_foot_min.value_or(d), d);
        r.hip_foot_max = std::max(r.hip_foot_max.value_or(d), d);
        if (d < model->legExtensionMin() || d > model->legExtensionMax()) ++r.hip_foot_violations;
      }
    }
    prev_contact[leg] = contact;
  }
  prev_loaded = loaded;
  if (!out.xy.empty()) ground = ground_sum / static_cast<double>(out.xy.size());
  return out;
}

// Falls: the base too low above the feet in contact or too tilted (the criteria of
// simulate's fall check, with the feet standing in for the terrain under the base).
void RecordEvaluator::Impl::checkFall(double t, const BaseState& b, TickSample& ts) {
  ts.height = ground ? b.base.z() - *ground : kNaN;
  const double tilt = std::acos(std::clamp(b.w_R_b(2, 2), -1.0, 1.0));
  if (ground && ts.height < fallMinHeight())
    fall(t, "base " + std::to_string(ts.height) + " m above the feet in contact (limit " +
                std::to_string(fallMinHeight()) + " m)");
  if (tilt > fallMaxTilt())
    fall(t, "base tilted " + std::to_string(tilt) + " rad (limit " + std::to_string(fallMaxTilt()) +
                " rad)");
}

// Measured centre of pressure against the feet in contact.
void RecordEvaluator::Impl::centreOfPressure(const Contacts& c, TickSample& ts) {
  ts.cop.setConstant(kNaN);
  ts.cop_margin = kNaN;
  if (c.fz_sum > 0.0) {
    ts.cop = c.cop_sum / c.fz_sum;
    if (const auto m = supportMargin(ts.cop, c.xy)) {
      ts.cop_margin = *m;
      r.cop_margin_min = std::min(r.cop_margin_min.value_or(*m), *m);
    }
  }
}

// The executed motion's ZMP (Eq. 4.19, Eq. 4.20), evaluated half a difference window later: the
// support plane is the least-squares plane through every leg's latest contact point (Eq. 4.2)
// through the centroid of the feet in contact, their polygon the support.
void RecordEvaluator::Impl::queueExecutedZmp(double t, const BaseState& b, const Contacts& c,
                                             TickSample& ts) {
  ts.zmp.setConstant(kNaN);
  ts.zmp_margin = kNaN;
  if (!model) return;
  ExecutedTick e;
  e.t = t;
  e.series_index = series.size();
  e.com = ts.com;
  e.w_omega = b.w_omega;
  e.w_R_b = b.w_R_b;
  e.contacts = c.points;
  std::vector<Vector3> latest;
  for (const auto& g : last_ground_point)
    if (g) latest.push_back(*g);
  e.plane = supportPlane(latest, c.points);
  window.push_back(std::move(e));
  if (half_window == 0 && window.size() >= 2) {
    const double dt = window[1].t - window[0].t;
    half_window =
        dt > 0.0 ? std::max(1, static_cast<int>(std::lround(options.zmp_difference_time / dt))) : 1;
  }
}

void RecordEvaluator::Impl::robotState(const io::Frame& f, const fb::RobotState& s) {
  const double t = f.stamp();
  const int legs = s.feet() ? static_cast<int>(s.feet()->size()) : 0;
  if (model && legs != model->numLegs())
    throw std::invalid_argument("RobotState seq " + std::to_string(f.seq()) + " has " +
                                std::to_string(legs) + " feet, the robot model " +
                                std::to_string(model->numLegs()) + " legs");
  BaseState b;
  TickSample ts = baseSample(f, s, b);
  if (!any_state) {
    any_state = true;
    first_xy = b.base.head<2>();
    first_stamp = t;
  }
  last_xy = b.base.head<2>();
  last_stamp = t;
  ++r.ticks;

  trackVelocity(t, ts);
  kinematics(f, s, b, legs, ts);
  const Contacts c = contacts(f, s, b, legs, ts);
  checkFall(t, b, ts);
  centreOfPressure(c, ts);
  queueExecutedZmp(t, b, c, ts);
  if (options.keep_series) series.push_back(std::move(ts));
  while (half_window > 0 && static_cast<int>(window.size()) >= 2 * half_window + 1) {
    executedZmp(window[0], window[half_window], window[2 * half_window]);
    window.pop_front();
  }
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
    case fb::Payload::MotionPlan: {
      const fb::MotionPlan& p = *f.payload<fb::MotionPlan>();
      Trajectory plan;
      const fb::PiecewisePolynomial* tr = p.trajectory();
      if (tr != nullptr && tr->segments() != nullptr) {
        plan.dimensions = tr->dimensions();
        plan.degree = tr->degree();
        const std::size_t n = static_cast<std::size_t>(tr->dimensions()) * (tr->degree() + 1);
        for (const fb::PolynomialSegment* s : *tr->segments()) {
          const std::size_t given = s->coefficients() ? s->coefficients()->size() : 0;
          if (given != n)
            throw std::invalid_argument(
                "MotionPlan seq " + std::to_string(f.seq()) + ": a segment has " +
                std::to_string(given) +
                " coefficients, dimensions * (degree + 1) = " + std::to_string(n));
          plan.segments.push_back(
              {s->start(), s->duration(),
               std::vector<double>(s->coefficients()->begin(), s->coefficients()->end())});
        }
      }
      m.addPlan(std::move(plan), polygons(p.support()), f.stamp());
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
  // The last plan was in force until the record's end.
  if (m.has_last_plan &&
      m.planViolation(m.last_plan, m.last_support, -std::numeric_limits<double>::infinity(),
                      m.any_state ? m.last_stamp : std::numeric_limits<double>::infinity()))
    ++r.zmp_violations_tracked;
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
