#include "stride/foothold/foothold_generator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "stride/foothold/edge_correction.hpp"
#include "stride/foothold/lip_foothold.hpp"

namespace stride::foothold {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Safety half-planes per leg: one (the side of its edge).
constexpr int kHalfPlanesPerLeg = 1;
// The stance shift of reach_over_stance is cut to this share of the polygon's width along it.
constexpr double kMaxStanceShareOfReach = 0.8;

// Fills params.leg_reach_polygons (one per leg) from the common polygon when not given.
const std::vector<std::vector<Position>>& checkedReach(FootholdParams& params, int legs) {
  if (params.reach_polygon.empty()) params.reach_polygon = octagonReachPolygon(0.2);
  if (params.leg_reach_polygons.empty()) {
    params.leg_reach_polygons.assign(std::max(legs, 0), params.reach_polygon);
  }
  if (static_cast<int>(params.leg_reach_polygons.size()) != legs) {
    throw std::invalid_argument("FootholdGenerator: leg_reach_polygons needs one entry per leg");
  }
  return params.leg_reach_polygons;
}

void checkParams(const FootholdParams& p, int legs) {
  auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  auto non_negative = [](double v) { return v >= 0.0 && std::isfinite(v); };
  if (legs <= 0) throw std::invalid_argument("FootholdGenerator: leg count must be > 0");
  if (!non_negative(p.feedforward_scale) || !non_negative(p.feedback_gain) ||
      !non_negative(p.edge_weight) || !positive(p.edge_sigma) ||
      !non_negative(p.critical_distance) || !non_negative(p.safety_margin) ||
      !non_negative(p.step_over_search) || !non_negative(p.min_edge_width)) {
    throw std::invalid_argument(
        "FootholdGenerator: gains, edge weight, distances must be >= 0 and edge_sigma > 0");
  }
  if (!p.default_offset.empty() && static_cast<int>(p.default_offset.size()) != legs) {
    throw std::invalid_argument("FootholdGenerator: default_offset needs one entry per leg");
  }
}

}  // namespace

Vector3 commandedDisplacement(const Vector3& v_w, double omega, double t) {
  // The integral of Rz(omega s) v over [0, t]: a straight line without a yaw rate.
  if (std::abs(omega * t) < 1e-9) return t * Vector3(v_w.x(), v_w.y(), 0.0);
  const double s = std::sin(omega * t), c = std::cos(omega * t);
  return Vector3(s * v_w.x() - (1.0 - c) * v_w.y(), (1.0 - c) * v_w.x() + s * v_w.y(), 0.0) / omega;
}

std::vector<Position> octagonReachPolygon(double inner_radius) {
  if (!(inner_radius > 0.0)) throw std::invalid_argument("octagonReachPolygon: radius must be > 0");
  constexpr int kSides = 8;
  const double circumradius = inner_radius / std::cos(std::numbers::pi / kSides);
  std::vector<Position> polygon;
  for (int k = 0; k < kSides; ++k) {
    const double angle = std::numbers::pi / kSides + 2.0 * std::numbers::pi * k / kSides;
    polygon.emplace_back(circumradius * std::cos(angle), circumradius * std::sin(angle));
  }
  return polygon;
}

void FootholdInput::resize(int legs) {
  p_w_hip = Matrix3X::Zero(3, legs);
  p_w_foot = Matrix3X::Zero(3, legs);
  contact = Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(legs, true);
  stance_duration = VectorX::Zero(legs);
  touchdown_time = VectorX::Zero(legs);
}

FootholdGenerator::FootholdGenerator(int legs, const FootholdParams& params)
    : legs_(legs),
      params_((checkParams(params, legs), params)),
      qp_(legs, checkedReach(params_, legs), params.weights, kHalfPlanesPerLeg * legs) {
  result_.legs.resize(legs);
  last_stance_ = Matrix3X::Zero(3, legs);
  p_b_hip_ = Matrix3X::Zero(3, legs);
  previous_ = Matrix3X::Zero(3, legs);
  corrected_p_ = Eigen::Matrix2Xd::Zero(2, legs);
  swing_side_ = Eigen::ArrayXi::Constant(legs, -1);
  swing_edge_ = Eigen::Matrix2Xd::Zero(2, legs);
  result_.solve.variables = qp_.variableCount();
}

double FootholdGenerator::heightAt(const Position& xy_w, const TerrainMap* map, int leg) const {
  // Without terrain, the thesis' baseline: footholds on the virtual plane (3.1).
  if (!params_.use_terrain || map == nullptr) return plane_.heightAt(xy_w);
  const double z = map->elevationAt(xy_w);
  if (std::isfinite(z)) return z;
  const Vector3& own = last_stance_.col(leg);
  const double along_plane = own.z() + plane_.heightAt(xy_w) - plane_.heightAt(own.head<2>());
  return std::min(own.z(), along_plane);
}

Vector3 FootholdGenerator::normalAt(const Position& xy_w, const TerrainMap* map) const {
  Vector3 n;
  if (params_.use_terrain && map != nullptr && map->normalAt(xy_w, n)) return n;
  return plane_.normal();
}

Vector3 FootholdGenerator::lift(const Vector3& plane_point, const TerrainMap* map, int leg) const {
  // Footholds are optimized in the plane; their height comes from the map (3.1).
  const Position xy = plane_point.head<2>();
  return Vector3(xy.x(), xy.y(), heightAt(xy, map, leg));
}

const FootholdResult& FootholdGenerator::compute(const FootholdInput& input,
                                                 const TerrainMap* map) {
  if (input.p_w_hip.cols() != legs_ || input.p_w_foot.cols() != legs_ ||
      input.contact.size() != legs_ || input.stance_duration.size() != legs_ ||
      input.touchdown_time.size() != legs_) {
    throw std::invalid_argument("FootholdGenerator::compute: inputs must have " +
                                std::to_string(legs_) + " legs");
  }
  const bool terrain = params_.use_terrain && map != nullptr;
  const bool edges = terrain && map->hasScore();
  result_.terrain = terrain;

  // Last stance positions: the plane is fitted through them (3.1), edges are searched from them.
  for (int i = 0; i < legs_; ++i) {
    if (!has_stance_ || input.contact(i)) last_stance_.col(i) = input.p_w_foot.col(i);
    if (input.contact(i)) swing_side_(i) = -1;  // the next swing chooses its side afresh
  }
  has_stance_ = true;

  // Virtual plane frame, x along the heading of the stance footprint.
  const Matrix3 w_R_b = input.w_q_b.normalized().toRotationMatrix();
  const double base_yaw = std::atan2(w_R_b(1, 0), w_R_b(0, 0));
  for (int i = 0; i < legs_; ++i) {
    p_b_hip_.col(i).noalias() = w_R_b.transpose() * (input.p_w_hip.col(i) - input.p_w_base);
  }
  plane_.fit(last_stance_, footprintHeading(p_b_hip_, last_stance_, base_yaw));
  result_.plane_position = plane_.origin();
  result_.plane_orientation = plane_.w_q_p();

  // Desired velocity: given in the heading frame (yaw of B), expressed in P like the measured one.
  const double c = std::cos(base_yaw), s = std::sin(base_yaw);
  const Vector3 v_w_desired(c * input.command.x() - s * input.command.y(),
                            s * input.command.x() + c * input.command.y(), 0.0);
  const Eigen::Vector2d v_p_desired = plane_.directionToPlane(v_w_desired);
  const Eigen::Vector2d v_p = plane_.directionToPlane(input.v_w_base);
  const double omega_desired = input.command.z();
  // x, y of W as an affine function of P coordinates: xy_w = O_xy + R2 xi.
  const Eigen::Matrix2d R2 = plane_.w_R_p().topLeftCorner<2, 2>();
  const Position origin_xy = plane_.origin().head<2>();

  EdgeSearchSettings search;
  search.extension = params_.safety_margin;
  search.exit_search = params_.step_over_search;
  search.unknown_is_unsafe = params_.unknown_is_unsafe;
  search.unknown_after_known_is_unsafe = params_.unknown_after_known_is_unsafe;
  search.min_run_length = params_.min_edge_width;

  qp_.clearHalfPlanes();
  for (int i = 0; i < legs_; ++i) {
    LegFoothold& leg = result_.legs[i];
    leg.touchdown_time = input.touchdown_time(i);
    // The hip and the base where the commanded twist takes them by the touch-down: the foothold
    // is for then, and footholds of the hip now lag the command by the time to touch-down
    // (v t_lead, a whole stride for a stance leg), which every later stage (support polygons,
    // com-plan's path regularizer) would follow.
    const double lead =
        params_.predict_hip ? std::max(0.0, input.touchdown_time(i) - input.time) : 0.0;
    const Vector3 base_shift = commandedDisplacement(v_w_desired, omega_desired, lead);
    const Matrix3 turn = Eigen::AngleAxisd(omega_desired * lead, Vector3::UnitZ()).matrix();
    const Vector3 hip =
        input.p_w_base + base_shift + turn * (input.p_w_hip.col(i) - input.p_w_base);
    // Default foothold: the hip projected onto P along gravity, plus a constant offset.
    const Position hip_p = plane_.toPlane(plane_.projectVertically(hip.head<2>()));
    const Position r_def = hip_p + (params_.default_offset.empty() ? Position::Zero().eval()
                                                                   : params_.default_offset[i]);
    const Position r_bee = r_def - plane_.toPlane(input.p_w_base + base_shift);
    // The foothold must stay in reach while the commanded motion carries the hip on during the
    // stance after the touch-down (Eq. 3.7's polygon, intersected with its own translate).
    Position stance_shift = Position::Zero();
    if (params_.reach_over_stance) {
      stance_shift = plane_.directionToPlane(
          commandedDisplacement(v_w_desired, omega_desired, input.stance_duration(i)));
      // A shift as long as the polygon is wide along it would leave no foothold in reach at
      // both ends (a command faster than the leg can follow): keep at least a fifth of it.
      const double length = stance_shift.norm();
      if (length > 0.0) {
        const Position dir = stance_shift / length;
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const Position& v : params_.leg_reach_polygons[i]) {
          lo = std::min(lo, dir.dot(v));
          hi = std::max(hi, dir.dot(v));
        }
        stance_shift *= std::min(1.0, kMaxStanceShareOfReach * (hi - lo) / length);
      }
    }
    const double w_ff = params_.feedforward_scale * input.stance_duration(i);
    // Eq. 3.1
    const Position r_ff = feedForwardFoothold(r_def, r_bee, v_p_desired, omega_desired, w_ff);
    // Eq. 3.2, h_i the hip height above the terrain estimate along gravity.
    const double hip_height = hip.z() - plane_.heightAt(hip.head<2>());
    const Eigen::Vector2d r_fb =
        feedbackOffset(v_p, v_p_desired, hip_height, params_.feedback_gain);
    // Eq. 3.3
    const Position r_des = r_ff + r_fb;

    leg.nominal = lift(plane_.toWorld(r_def), map, i);
    leg.feedforward = plane_.toWorld(r_ff);
    leg.lip = lift(plane_.toWorld(r_des), map, i);
    leg.edge.setConstant(kNaN);
    leg.step_over = false;
    leg.safety_constrained = false;

    Position r_corr = r_des;
    if (edges) {
      const Position start = last_stance_.col(i).head<2>();
      const Position target = plane_.toWorld(r_des).head<2>();
      const TerrainEdge edge = searchTerrainEdge(*map, start, target, search);  // 3.3.1
      if (edge.found) {
        leg.edge << edge.edge, heightAt(edge.edge, map, i);
        const Eigen::Vector2d& r_hat = edge.direction;
        // How far past a side's boundary the reach polygon can put the foot: its farthest
        // vertex along the side's normal.
        auto reach = [&](const Eigen::Vector2d& n, const Position& p_edge) {
          double best = -std::numeric_limits<double>::infinity();
          for (const Position& vertex : params_.leg_reach_polygons[i]) {
            best = std::max(best, n.dot(origin_xy + R2 * (r_def + vertex) - p_edge));
          }
          // The QP's polygon is the intersection with the translate by the stance shift: its
          // reach along n is at most the smaller of the two.
          return std::min(best, best + n.dot(R2 * stance_shift));
        };
        const double near_reach = reach(edge.edge_normal, edge.edge);
        const double far_reach = edge.exit_found ? reach(edge.exit_normal, edge.exit)
                                                 : -std::numeric_limits<double>::infinity();
        // A side is chosen when the foot can land on it by the safety margin; a foot in the air
        // keeps the side it chose while it can still land on it at all (margin 0): on the 15 cm
        // gap a map 0.1 s before touch-down put the far edge 2 cm farther, the far side fell
        // short of the margin, and the foot turned back from 1.78 m to the near side at 1.53 m
        // it could no longer reach, into the gap.
        const bool near_ok = near_reach >= params_.safety_margin;
        const bool far_ok = far_reach >= params_.safety_margin;
        const bool near_landable = near_reach >= 0.0;
        const bool far_landable = far_reach >= 0.0;
        const bool past_edge = edge.target_distance > edge.edge_distance;
        // Eq. 3.6 when the foot is within d_crit and r_Des lies past the edge, as long as the
        // far side is in reach (else the foot waits before the edge for another step); also
        // when r_Des lies past the edge and only the far side is in reach.
        bool step_over =
            past_edge && far_ok && (edge.edge_distance <= params_.critical_distance || !near_ok);
        // Eq. 3.4-3.5, and the side of the unsafe run the foothold is kept on.
        const Position pulled_back =
            avoidEdge(target, edge.edge, r_hat, params_.edge_sigma, params_.edge_weight);
        bool far_side = step_over ||
                        (far_ok && (pulled_back - start).dot(r_hat) >= edge.exit_distance) ||
                        !near_ok;
        // A foot in the air lands on the side of the edge it chose first in this swing, while
        // that side stays in reach. The choice rests on r_Des, which moves with the velocity
        // error (Eq. 3.2): on stairs it flipped between two treads every few ticks, and a switch
        // late in the swing left the foot on the edge or against the riser.
        if (!input.contact(i)) {
          const bool same_edge =
              swing_side_(i) >= 0 && (edge.edge - swing_edge_.col(i)).norm() <= params_.edge_weight;
          if (!same_edge) {
            swing_side_(i) = far_side ? 1 : 0;
            swing_edge_.col(i) = edge.edge;
          } else if (swing_side_(i) == 1 && !far_side && far_landable) {
            step_over = far_side = true;
          } else if (swing_side_(i) == 0 && far_side && near_landable) {
            step_over = far_side = false;
          }
        }
        Position corr_w;
        if (step_over) {
          // Eq. 3.6, from the far end of the unsafe run; a target already more than w beyond
          // it is left where it is (the step-over only ever moves a foothold forward).
          corr_w = stepOverEdge(
              edge.exit, r_hat,
              std::max(params_.edge_weight, edge.target_distance - edge.exit_distance));
        } else {
          corr_w = pulled_back;
        }
        leg.step_over = step_over;
        // Safety half-plane n . (xy_w - p_edge) >= margin, as a row over xi (P):
        // (-R2^T n) . xi <= n . (O_xy - p_edge) - margin. Left out when that side is out of
        // reach (the QP would be infeasible); the leg then reports safety_constrained = false.
        // A side kept in the air without the full margin gets the margin it can have.
        if (far_side ? far_landable : near_landable) {
          const Eigen::Vector2d& n = far_side ? edge.exit_normal : edge.edge_normal;
          const Position& p_edge = far_side ? edge.exit : edge.edge;
          const double margin = std::min(params_.safety_margin, far_side ? far_reach : near_reach);
          qp_.addHalfPlane(i, -R2.transpose() * n, n.dot(origin_xy - p_edge) - margin);
          leg.safety_constrained = true;
        }
        r_corr = plane_.toPlane(plane_.projectVertically(corr_w));
      }
    }
    corrected_p_.col(i) = r_corr;
    leg.corrected = lift(plane_.toWorld(r_corr), map, i);
    const Position r_prev = has_previous_ ? plane_.toPlane(previous_.col(i)) : r_corr;
    // The reach polygon around r_Def (the nominal stance under the hip): around the bare hip,
    // the nominal stance offset alone used most of it, leaving little room for Eq. 3.1-3.2.
    qp_.setLeg(i, r_def, r_corr, r_prev, stance_shift);
  }

  // Eq. 3.7
  FootholdSolve& solve = result_.solve;
  solve.safety_dropped = false;
  solve.kept_previous = false;
  solve.status = qp_.solve(true);
  if (solve.status == qp::QpStatus::kInfeasible && qp_.halfPlaneCount() > 0) {
    solve.status = qp_.solve(false);
    solve.safety_dropped = true;
    for (LegFoothold& leg : result_.legs) leg.safety_constrained = false;
  }
  solve.iterations = qp_.iterations();
  solve.variables = qp_.variableCount();
  solve.equalities = 0;
  solve.inequalities = qp_.inequalityCount();
  // The frame needs finite numbers; a failed solve's iterate may not give them.
  solve.cost = std::isfinite(qp_.cost()) ? qp_.cost() : 0.0;
  solve.max_violation = std::isfinite(qp_.maxViolation()) ? qp_.maxViolation() : 0.0;
  if (solve.status == qp::QpStatus::kOptimal) {
    for (int i = 0; i < legs_; ++i) {
      previous_.col(i) = plane_.toWorld(qp_.solution(i));
      result_.legs[i].optimized = lift(previous_.col(i), map, i);
    }
    has_previous_ = true;
  } else {
    // A failing solver is not an error: keep the previous solution, or the
    // corrected footholds before there is one.
    solve.kept_previous = true;
    for (int i = 0; i < legs_; ++i) {
      const Vector3 point =
          has_previous_ ? previous_.col(i).eval() : plane_.toWorld(corrected_p_.col(i));
      result_.legs[i].optimized = lift(point, map, i);
    }
  }
  for (LegFoothold& leg : result_.legs) leg.normal = normalAt(leg.optimized.head<2>(), map);
  return result_;
}

}  // namespace stride::foothold
