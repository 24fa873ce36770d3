#include "scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "stride/common/polynomial.hpp"
#include "stride/robot/urdf_loader.hpp"

namespace stride::viz {

RobotPoses::RobotPoses(const fb::RobotModel& m) {
  model_ = std::make_unique<robot::RobotModel>(robot::loadRobotModel(
      m.urdf() ? m.urdf()->string_view() : "", m.config() ? m.config()->string_view() : ""));
  kin_ = std::make_unique<robot::KinematicsWorkspace>(*model_);
  if (m.joints() != nullptr) {
    for (const auto* name : *m.joints()) wire_to_model_.push_back(model_->findJoint(name->str()));
  } else {
    for (int j = 0; j < model_->numJoints(); ++j) wire_to_model_.push_back(j);
  }
  q_ = VectorX::Zero(model_->nq());
  q_(3) = 1.0;
}

void RobotPoses::update(const fb::RobotState& s) {
  if (const fb::Pose* p = s.base_pose()) {
    q_.head<3>() << p->position().x(), p->position().y(), p->position().z();
    q_.segment<4>(3) << p->orientation().w(), p->orientation().x(), p->orientation().y(),
        p->orientation().z();
    if (q_.segment<4>(3).norm() < 1e-9) q_.segment<4>(3) << 1, 0, 0, 0;
  }
  if (const auto* joints = s.joint_position()) {
    for (flatbuffers::uoffset_t i = 0; i < joints->size() && i < wire_to_model_.size(); ++i) {
      if (wire_to_model_[i] >= 0) q_(robot::kNqBase + wire_to_model_[i]) = joints->Get(i);
    }
  }
  robot::computeForwardKinematics(*model_, *kin_, q_);
}

Isometry3 RobotPoses::body(int b) const {
  return robot::getBodyPose(*kin_, b);
}
Isometry3 RobotPoses::frame(int f) const {
  return robot::getFramePose(*model_, *kin_, f);
}
Isometry3 RobotPoses::bodyInParent(int b) const {
  const int parent = model_->body(b).parent;
  return parent < 0 ? body(b) : body(parent).inverse() * body(b);
}

bool evaluate(const fb::PiecewisePolynomial& p, double t, VectorX& value, VectorX* velocity,
              VectorX* acceleration) {
  const auto* segments = p.segments();
  if (segments == nullptr || segments->size() == 0) return false;
  const fb::PolynomialSegment* s = segments->Get(segments->size() - 1);
  for (const fb::PolynomialSegment* candidate : *segments) {
    if (t < candidate->start() + candidate->duration()) {
      s = candidate;
      break;
    }
  }
  const int dims = p.dimensions(), degree = p.degree();
  const double local = std::clamp(t - s->start(), 0.0, s->duration());
  value = VectorX::Zero(dims);
  if (velocity) *velocity = VectorX::Zero(dims);
  if (acceleration) *acceleration = VectorX::Zero(dims);
  const auto* c = s->coefficients();
  if (c == nullptr || c->size() < static_cast<flatbuffers::uoffset_t>(dims * (degree + 1)))
    return false;
  for (int d = 0; d < dims; ++d) {
    double v = 0.0, v1 = 0.0, v2 = 0.0;
    evaluatePolynomial(c->data() + d * (degree + 1), degree, local, v, v1, v2);
    value(d) = v;
    if (velocity) (*velocity)(d) = v1;
    if (acceleration) (*acceleration)(d) = v2;
  }
  return true;
}

namespace {

// The polynomial's time span.
bool span(const fb::PiecewisePolynomial& p, double& start, double& end) {
  const auto* segments = p.segments();
  if (segments == nullptr || segments->size() == 0) return false;
  start = segments->Get(0)->start();
  const auto* last = segments->Get(segments->size() - 1);
  end = last->start() + last->duration();
  return end >= start;
}

}  // namespace

std::vector<Vector3> samplePath(const fb::PiecewisePolynomial& p, double dt) {
  std::vector<Vector3> points;
  double start = 0.0, end = 0.0;
  if (p.dimensions() < 3 || !span(p, start, end) || dt <= 0.0) return points;
  VectorX v;
  const int n = static_cast<int>(std::ceil((end - start) / dt - 1e-9));
  for (int i = 0; i <= n; ++i) {
    if (evaluate(p, std::min(start + i * dt, end), v)) points.emplace_back(v(0), v(1), v(2));
  }
  return points;
}

const fb::SupportPolygon* supportAt(
    const flatbuffers::Vector<flatbuffers::Offset<fb::SupportPolygon>>* polygons, double t) {
  if (polygons == nullptr) return nullptr;
  for (const fb::SupportPolygon* s : *polygons) {
    const fb::Interval* i = s->interval();
    if (i != nullptr && t >= i->start() && t <= i->end()) return s;
  }
  return nullptr;
}

std::vector<Vector3> zmpPath(const fb::MotionPlan& plan, double dt) {
  std::vector<Vector3> points;
  double start = 0.0, end = 0.0;
  if (plan.trajectory() == nullptr || plan.trajectory()->dimensions() < 3 ||
      !span(*plan.trajectory(), start, end) || dt <= 0.0)
    return points;
  VectorX p, v, a;
  const int n = static_cast<int>(std::ceil((end - start) / dt - 1e-9));
  for (int i = 0; i <= n; ++i) {
    const double t = std::min(start + i * dt, end);
    const fb::SupportPolygon* s = supportAt(plan.support(), t);
    if (s == nullptr || s->vertices() == nullptr || s->vertices()->size() == 0) continue;
    if (!evaluate(*plan.trajectory(), t, p, &v, &a)) continue;
    double z0 = 0.0;
    for (const fb::Vec3* vertex : *s->vertices()) z0 += vertex->z();
    z0 /= s->vertices()->size();
    const double fz = a(2) + kGravity;
    if (fz <= 1e-6) continue;
    const double k = (p(2) - z0) / fz;
    points.emplace_back(p(0) - k * a(0), p(1) - k * a(1), z0);
  }
  return points;
}

void appendBase64(std::string& o, const void* bytes, std::size_t n) {
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* d = static_cast<const std::uint8_t*>(bytes);
  o.reserve(o.size() + (n + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < n; i += 3) {
    const std::uint32_t v = (std::uint32_t{d[i]} << 16) | (std::uint32_t{d[i + 1]} << 8) | d[i + 2];
    o += abc[v >> 18];
    o += abc[(v >> 12) & 63];
    o += abc[(v >> 6) & 63];
    o += abc[v & 63];
  }
  if (i < n) {
    const std::uint32_t v =
        (std::uint32_t{d[i]} << 16) | (i + 1 < n ? std::uint32_t{d[i + 1]} << 8 : 0u);
    o += abc[v >> 18];
    o += abc[(v >> 12) & 63];
    o += i + 1 < n ? abc[(v >> 6) & 63] : '=';
    o += '=';
  }
}

}  // namespace stride::viz
