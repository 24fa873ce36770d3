#include "footholds/frame_conversion.hpp"

#include <cmath>
#include <cstdint>

#include "common/robot_state_check.hpp"
#include "common/tool.hpp"
#include "stride/map/elevation_map.hpp"
#include "stride/robot/configuration.hpp"
#include "stride/robot/kinematics.hpp"

namespace stride::footholds {

namespace {

using tool::malformed;

fb::Vec3 vec3(const Vector3& v) {
  return fb::Vec3(v.x(), v.y(), v.z());
}

}  // namespace

void fillPlannerInput(const io::Frame& frame, const robot::RobotModel& model,
                      foothold::PlannerInput& in) {
  tool::checkRobotState(frame, model, {.base_pose = true, .joint_positions = false, .feet = true});
  const fb::RobotState& state = *frame.payload<fb::RobotState>();
  const int legs = model.numLegs();
  const fb::Vec3& p = state.base_pose()->position();
  const fb::Quat& q = state.base_pose()->orientation();
  Quaternion w_q_b(q.w(), q.x(), q.y(), q.z());
  w_q_b.normalize();
  in.time = frame.stamp();
  in.p_w_base = Vector3(p.x(), p.y(), p.z());
  in.w_q_b = w_q_b;
  in.v_w_base = state.base_twist() != nullptr
                    ? Vector3(state.base_twist()->linear().x(), state.base_twist()->linear().y(),
                              state.base_twist()->linear().z())
                    : Vector3::Zero();
  const Matrix3 w_R_b = w_q_b.toRotationMatrix();
  if (in.foot_contact.size() != legs) in.foot_contact.resize(legs);
  if (in.foot_radius.size() != legs) in.foot_radius = Eigen::VectorXd::Zero(legs);
  for (int leg = 0; leg < legs; ++leg) {
    in.p_w_hip.col(leg) = in.p_w_base + w_R_b * model.leg(leg).b_p_hip;
    const fb::FootState* foot = state.feet()->Get(leg);
    const fb::Vec3* fp = foot->position();
    if (fp == nullptr)
      malformed(frame, "RobotState foot " + std::to_string(leg) + " without position");
    // The state measures the foot's centre; the planner works on ground points (the map's):
    // the centre minus the radius along the contact normal (vertical in the air).
    Vector3 normal = Vector3::UnitZ();
    if (const fb::Vec3* n = foot->normal(); foot->contact() && n != nullptr) {
      const Vector3 measured(n->x(), n->y(), n->z());
      const double norm = measured.norm();
      if (std::isfinite(norm) && norm > 0.5 && measured.z() > 0.0) normal = measured / norm;
    }
    const double radius = model.leg(leg).foot_radius;
    in.foot_radius(leg) = radius;
    in.p_w_foot.col(leg) = Vector3(fp->x(), fp->y(), fp->z()) - radius * normal;
    in.foot_contact(leg) = foot->contact();
  }
}

std::vector<Position> nominalStanceOffsets(const robot::RobotModel& model) {
  robot::KinematicsWorkspace kin(model);
  robot::computeForwardKinematics(model, kin, robot::nominalConfiguration(model));
  std::vector<Position> offsets(model.numLegs());
  for (int leg = 0; leg < model.numLegs(); ++leg) {
    offsets[leg] = (robot::getFootPositionBase(model, kin, leg) - model.leg(leg).b_p_hip).head<2>();
  }
  return offsets;
}

MapLayers viewMap(const io::Frame& frame, foothold::TerrainMap& map) {
  const fb::ElevationMap& m = *frame.payload<fb::ElevationMap>();
  if (!(m.resolution() > 0.0)) malformed(frame, "ElevationMap resolution must be > 0");
  // The grid walks of the edge search cost distance / resolution steps.
  if (m.resolution() < map::kMinResolution || m.resolution() > map::kMaxResolution) {
    malformed(frame,
              "payload.resolution must be between 0.001 and 1 m (map::kMinResolution, "
              "kMaxResolution), got " +
                  std::to_string(m.resolution()));
  }
  if (m.nx() == 0 || m.ny() == 0) malformed(frame, "ElevationMap without cells");
  const std::uint64_t cells = std::uint64_t{m.nx()} * m.ny();
  if (cells > (std::uint64_t{1} << 24)) {
    malformed(frame, "ElevationMap of " + std::to_string(cells) + " cells (more than 16777216)");
  }
  map = foothold::TerrainMap{};
  map.geometry.resolution = m.resolution();
  map.geometry.nx = static_cast<int>(m.nx());
  map.geometry.ny = static_cast<int>(m.ny());
  map.geometry.origin =
      m.origin() != nullptr ? Position(m.origin()->x(), m.origin()->y()) : Position::Zero();
  const auto layer = [&](const char* name) -> const float* {
    if (m.layers() == nullptr) return nullptr;
    const fb::MapLayer* l = m.layers()->LookupByKey(name);
    if (l == nullptr) return nullptr;
    const std::uint64_t size = l->data() == nullptr ? 0 : l->data()->size();
    if (size != cells) {
      malformed(frame, std::string("ElevationMap layer ") + name + " has " + std::to_string(size) +
                           " values, nx * ny = " + std::to_string(cells));
    }
    return l->data()->data();
  };
  map.elevation = layer("elevation");
  map.score_binary = layer("score_binary");
  map.normal_x = layer("normal_x");
  map.normal_y = layer("normal_y");
  map.normal_z = layer("normal_z");
  MapLayers have;
  have.elevation = map.hasElevation();
  have.score_binary = map.hasScore();
  have.normals = map.hasNormals();
  if (!have.normals) map.normal_x = map.normal_y = map.normal_z = nullptr;
  return have;
}

fb::SolveStatus solveStatus(const foothold::FootholdSolve& solve) {
  switch (solve.status) {
    case qp::QpStatus::kOptimal:
      return fb::SolveStatus::Optimal;
    case qp::QpStatus::kMaxIterations:
      return fb::SolveStatus::MaxIterations;
    case qp::QpStatus::kInfeasible:
      return fb::SolveStatus::Infeasible;
    case qp::QpStatus::kNotConvex:
    case qp::QpStatus::kNumericalFailure:
      return fb::SolveStatus::Failed;
  }
  return fb::SolveStatus::Failed;
}

flatbuffers::Offset<fb::ContactSchedule> PayloadWriter::schedule(
    flatbuffers::FlatBufferBuilder& fbb, const foothold::FootholdPlanner& planner) {
  const gait::ContactSchedule& s = planner.schedule();
  leg_schedules_.clear();
  for (const gait::LegSchedule& leg : s.legs) {
    intervals_.clear();
    for (const gait::Interval& i : leg.contacts) intervals_.emplace_back(i.start, i.end);
    const auto contacts = fbb.CreateVectorOfStructs(intervals_);
    leg_schedules_.push_back(fb::CreateLegSchedule(fbb, leg.contact, leg.phase, contacts));
  }
  const auto legs = fbb.CreateVector(leg_schedules_);
  polygons_.clear();
  const gait::SupportPolygons& support = planner.support();
  for (int k = 0; k < support.count(); ++k) {
    const gait::SupportPolygon& poly = support.polygons()[k];
    legs_.clear();
    for (int leg : poly.legs) legs_.push_back(static_cast<std::uint8_t>(leg));
    vertices_.clear();
    for (int v = 0; v < poly.vertex_count; ++v) vertices_.push_back(vec3(poly.vertices.col(v)));
    const auto poly_legs = fbb.CreateVector(legs_);
    const auto poly_vertices = fbb.CreateVectorOfStructs(vertices_);
    const fb::Interval interval(poly.interval.start, poly.interval.end);
    polygons_.push_back(fb::CreateSupportPolygon(fbb, &interval, poly_legs, poly_vertices));
  }
  const auto polygons = fbb.CreateVector(polygons_);
  const auto gait = fbb.CreateString(s.gait.data(), s.gait.size());
  return fb::CreateContactSchedule(fbb, gait, s.cycle_time, s.phase, s.horizon, legs, polygons);
}

flatbuffers::Offset<fb::Footholds> PayloadWriter::footholds(flatbuffers::FlatBufferBuilder& fbb,
                                                            const foothold::FootholdResult& r) {
  leg_footholds_.clear();
  for (const foothold::LegFoothold& leg : r.legs) {
    const fb::Vec3 nominal = vec3(leg.nominal), lip = vec3(leg.lip), edge = vec3(leg.edge),
                   corrected = vec3(leg.corrected), optimized = vec3(leg.optimized);
    leg_footholds_.push_back(fb::CreateLegFoothold(fbb, leg.touchdown_time, &nominal, &lip, &edge,
                                                   &corrected, &optimized, leg.step_over));
  }
  const auto legs = fbb.CreateVector(leg_footholds_);
  const foothold::FootholdSolve& s = r.solve;
  const auto solver = fbb.CreateString("goldfarb-idnani");
  const auto solve = fb::CreateSolveInfo(
      fbb, solveStatus(s), static_cast<std::uint32_t>(s.iterations), s.cost, s.max_violation,
      static_cast<std::uint32_t>(s.variables), static_cast<std::uint32_t>(s.equalities),
      static_cast<std::uint32_t>(s.inequalities), solver);
  const Quaternion& q = r.plane_orientation;
  const fb::Pose plane(vec3(r.plane_position), fb::Quat(q.w(), q.x(), q.y(), q.z()));
  return fb::CreateFootholds(fbb, &plane, legs, solve, r.terrain);
}

flatbuffers::Offset<fb::SwingTrajectories> PayloadWriter::swings(
    flatbuffers::FlatBufferBuilder& fbb, const foothold::FootholdPlanner& planner) {
  trajectories_.clear();
  for (int k = 0; k < planner.swingCount(); ++k) {
    const foothold::SwingTrajectory& s = planner.swing(k);
    segments_.clear();
    for (const foothold::SwingSegment& seg : s.segments) {
      // Row-major: data() is x's six coefficients, then y's, then z's (PolynomialSegment).
      const auto c = fbb.CreateVector(seg.coefficients.data(), seg.coefficients.size());
      segments_.push_back(fb::CreatePolynomialSegment(fbb, seg.start, seg.duration, c));
    }
    const auto segs = fbb.CreateVector(segments_);
    const auto trajectory = fb::CreatePiecewisePolynomial(
        fbb, k3D, static_cast<std::uint8_t>(foothold::kQuinticCoefficients - 1), segs);
    const fb::Vec3 liftoff = vec3(s.liftoff), touchdown = vec3(s.touchdown),
                   normal = vec3(s.touchdown_normal);
    trajectories_.push_back(fb::CreateSwingTrajectory(fbb, static_cast<std::uint8_t>(s.leg),
                                                      &liftoff, &touchdown, &normal, s.apex_height,
                                                      trajectory));
  }
  const auto legs = fbb.CreateVector(trajectories_);
  return fb::CreateSwingTrajectories(fbb, legs);
}

}  // namespace stride::footholds
