#pragma once
// Foothold generation (thesis chapter 3), one call per control tick: the virtual plane frame
// (3.1), LIP footholds (Eq. 3.1-3.3), terrain edge search and correction (3.3.1-3.3.3,
// Eq. 3.4-3.6), heights from the map, and the foothold QP (3.3.4, Eq. 3.7-3.9). Every
// intermediate is kept, as formats/frame.fbs LegFoothold carries them. With terrain off (or no
// map) it is the perception-less baseline: LIP footholds through the same QP, heights from the
// plane.
//
// Choices beyond the thesis' text (see lib/foothold/README.md):
// - the edge search and the correction work in W (x, y), where the map lives; the QP in P;
// - r_hat of Eq. 3.5-3.6 points from the foot's last stance position towards r_Des (the search
//   line), a direction that stays defined when the QP has converged onto r_Des;
// - the search runs a safety margin past r_Des; Eq. 3.6 applies when r_Des lies past the edge
//   and the foot is within d_crit (or the near side is out of reach), provided the far side is
//   within reach; it places the foot w beyond the far end of the unsafe run (or leaves r_Des
//   alone if that is further);
// - the QP gets one safety half-plane per leg with an edge: the optimized foothold stays at
//   least the safety margin on the side of the edge the corrected foothold is on (the side is
//   dropped when the reach polygon cannot get there). Should the QP still be infeasible, it is
//   solved without them and says so;
// - a foot in the air keeps the side of an edge it chose first in the swing (step over or
//   not) while that side is in reach.
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "stride/common/types.hpp"
#include "stride/foothold/foothold_qp.hpp"
#include "stride/foothold/terrain_edge.hpp"
#include "stride/foothold/terrain_map.hpp"
#include "stride/foothold/virtual_plane.hpp"
#include "stride/qp/qp_status.hpp"

namespace stride::foothold {

struct FootholdParams {
  double feedforward_scale = 0.5;  // w_FF = scale x stance duration (Eq. 3.1; "half the stance")
  // w_FB (Eq. 3.2), dimensionless. 0.25, not 1: in the closed loop com-plan's path regularizer
  // follows the footholds, so a capture-point step towards a velocity error also pulls the
  // planned CoM that way; at 1 the trot's lateral sway grew into a 0.2-0.4 m/s sideways drift
  // (flat-trot vel_rms 0.35 m/s, a fall), at 0.25 it stays ~0.07 m/s.
  double feedback_gain = 0.25;
  // r_Def under the hip where the commanded motion takes it by the touch-down (true), or
  // under the hip now (false, the footholds then lag the command by the time to touch-down).
  bool predict_hip = true;
  double edge_weight = 0.10;        // w (m): largest pull-back (Eq. 3.4), step-over distance (3.6)
  double edge_sigma = 0.05;         // sigma (m) of the Gaussian (Eq. 3.4)
  double critical_distance = 0.20;  // d_crit (m): foot this close to the edge steps over (3.6)
  double safety_margin = 0.05;      // m kept from unsafe cells by the QP's safety half-planes
  double step_over_search = 0.40;   // m beyond the edge searched for the end of the unsafe run
  bool unknown_is_unsafe = false;   // NaN score cells count as unsafe
  // NaN score cells after a known one on the edge search's line count as unsafe (an edge's
  // shadow: a gap or a drop the sensor could not see into)
  bool unknown_after_known_is_unsafe = true;
  double min_edge_width = 0.03;  // m: shorter unsafe runs on the search line are noise, not edges
  bool use_terrain = true;       // false: the perception-less baseline (--no-terrain)
  FootholdQpWeights weights;     // W_Corr, W_Prev (Eq. 3.8-3.9)
  // Reach polygon (P, m) around each default foothold r_Def (the projected hip plus the
  // default offset), counter-clockwise; empty: an octagon with inner radius 0.2 m
  // (octagonReachPolygon(0.2)).
  std::vector<Position> reach_polygon;
  // Per leg, a reach polygon as above (the robot's, lib/robot's RobotParameters); empty: every
  // leg uses reach_polygon. All of them need the same number of vertices.
  std::vector<std::vector<Position>> leg_reach_polygons;
  // The foothold stays inside the reach polygon at both ends of the stance that follows it:
  // the polygon around r_Def and the same polygon moved by the commanded displacement over
  // the stance duration (the hip's travel while the foot stands).
  bool reach_over_stance = true;
  // Per leg, offset (P, m) of the default foothold from the projected hip; empty: none.
  std::vector<Position> default_offset;
};

// Where a base moving at v_w (W, its z ignored) turning at omega (rad/s about z) gets in t
// seconds: the integral of Rz(omega s) v_w over [0, t], z = 0.
Vector3 commandedDisplacement(const Vector3& v_w, double omega, double t);

// A regular octagon (counter-clockwise) whose edges are `inner_radius` from its centre.
std::vector<Position> octagonReachPolygon(double inner_radius);

// Per-tick inputs, all in W. The caller sizes them once (resize(legs)) and refills them.
struct FootholdInput {
  double time = 0.0;                                  // s, the tick (hip prediction, r_Def)
  Vector3 p_w_base = Vector3::Zero();                 // base position (m)
  Quaternion w_q_b = Quaternion::Identity();          // base orientation
  Vector3 v_w_base = Vector3::Zero();                 // measured base linear velocity (m/s)
  Eigen::Vector3d command = Eigen::Vector3d::Zero();  // desired v_x, v_y (m/s, heading frame
                                                      // = base yaw), omega_z (rad/s)
  Matrix3X p_w_hip;                                   // 3 x legs, hip positions (m)
  Matrix3X p_w_foot;                                  // 3 x legs, foot positions (m)
  Eigen::Array<bool, Eigen::Dynamic, 1> contact;      // legs: foot in stance now
  VectorX stance_duration;  // legs: stance after the next touch-down (s), sets w_FF
  VectorX touchdown_time;   // legs: time of the next touch-down (s), reported as is

  void resize(int legs);
};

// One leg's result: formats/frame.fbs LegFoothold 1:1 (first seven fields), then extras.
struct LegFoothold {
  double touchdown_time = 0.0;
  Vector3 nominal = Vector3::Zero();  // r_Def: default foothold under the hip at touch-down
  Vector3 lip = Vector3::Zero();      // r_Des = r_FF + r_FB (Eq. 3.3)
  Vector3 edge = Vector3::Constant(std::numeric_limits<double>::quiet_NaN());  // 3.3.1, NaN: none
  Vector3 corrected = Vector3::Zero();  // r_Corr (Eq. 3.4-3.6)
  Vector3 optimized = Vector3::Zero();  // QP solution (Eq. 3.7-3.9)
  bool step_over = false;               // Eq. 3.6 applied
  // Extras (not in the frame):
  Vector3 feedforward = Vector3::Zero();  // r_FF (Eq. 3.1) on the plane, W
  Vector3 normal = Vector3::UnitZ();      // terrain normal at `optimized` (map, else plane)
  bool safety_constrained = false;        // a safety half-plane was part of the final solve
};

// The solve, as formats/frame.fbs SolveInfo (solver "goldfarb-idnani").
struct FootholdSolve {
  qp::QpStatus status = qp::QpStatus::kNumericalFailure;
  int iterations = 0;
  double cost = 0.0;
  double max_violation = 0.0;
  int variables = 0;
  int equalities = 0;
  int inequalities = 0;
  bool safety_dropped = false;  // the safety half-planes made the QP infeasible and were dropped
  bool kept_previous = false;   // the QP failed; `optimized` is the previous solution
};

struct FootholdResult {
  Vector3 plane_position = Vector3::Zero();               // P's origin in W
  Quaternion plane_orientation = Quaternion::Identity();  // W_R_P
  std::vector<LegFoothold> legs;
  FootholdSolve solve;
  bool terrain = false;  // terrain knowledge was used (false: baseline, or no map)
};

class FootholdGenerator {
 public:
  // Throws std::invalid_argument on parameters out of range or a bad reach polygon.
  FootholdGenerator(int legs, const FootholdParams& params);

  int legCount() const { return legs_; }
  const FootholdParams& params() const { return params_; }

  // One tick. `map` may be null (baseline). Allocates nothing; returns the result it keeps.
  // Throws std::invalid_argument when input sizes do not match the leg count.
  const FootholdResult& compute(const FootholdInput& input, const TerrainMap* map);
  const FootholdResult& result() const { return result_; }

  // Where each foot last stood (W): the current position of stance feet, the lift-off position
  // of swinging ones. Valid after the first compute().
  const Matrix3X& lastStance() const { return last_stance_; }
  const VirtualPlane& plane() const { return plane_; }
  // Terrain normal (unit, W) at x, y: the map's normal layer where known, else the plane's.
  Vector3 normalAt(const Position& xy_w, const TerrainMap* map) const;
  // Height (W z) of a foothold of `leg` at x, y: the plane's without terrain (the baseline),
  // else the map's elevation. On a cell the sensor never saw (e.g. behind the start pose, where
  // the hind feet step first) the lower of two guesses: the plane's slope carried from the leg's
  // own last stance position, and that position's height. The plane alone is badly off where the
  // feet stand on two levels (front feet on a step: 7 cm above the floor at the hind feet); and
  // guessing low errs safely: a foot that lands early is caught by the stance logic, one that
  // lands late leaves the trunk on fewer legs than planned.
  double heightAt(const Position& xy_w, const TerrainMap* map, int leg) const;
  // Forgets the previous solution (Eq. 3.9 then tracks the corrected foothold only).
  void reset() {
    has_previous_ = false;
    has_stance_ = false;
    swing_side_.setConstant(-1);
  }

 private:
  Vector3 lift(const Vector3& plane_point, const TerrainMap* map, int leg) const;

  int legs_;
  FootholdParams params_;
  FootholdQp qp_;
  VirtualPlane plane_;
  FootholdResult result_;
  Matrix3X last_stance_;
  Matrix3X p_b_hip_;   // hips in the base frame, the nominal footprint for the heading
  Matrix3X previous_;  // previous optimized footholds (W, on the plane of their tick)
  Eigen::Matrix2Xd corrected_p_;
  // Per leg in the air: the side of the edge its foothold keeps (-1 none yet, 0 near, 1 far,
  // i.e. stepped over) and that edge's point (W x, y), so the swing does not switch sides.
  Eigen::ArrayXi swing_side_;
  Eigen::Matrix2Xd swing_edge_;
  bool has_stance_ = false;
  bool has_previous_ = false;
};

}  // namespace stride::foothold
