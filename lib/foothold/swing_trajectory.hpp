#pragma once
// Swing-foot trajectories (thesis Fig. 1.1: "spline trajectories from current stance foot
// position to desired footholds"): a piecewise quintic from the lift-off point to the target
// foothold. The foot leaves the ground along the terrain normal at lift-off, rises to an apex
// above the higher of the two footholds, and arrives along the terrain normal at the target.
// Where the map shows obstacles between the two (a step), the apex is raised until the whole
// transfer clears the elevation layer by the configured clearance.
//
// Knots (times as fractions of the swing duration T, f = normal_fraction):
//   K0 t = 0        lift-off p0, at rest
//   K1 t = f T      p0 + h n0, moving along n0 at h / (f T)           (lift along the normal)
//   K2 t = T / 2    midway in x, y; z = max(p0.z, p1.z) + apex; horizontal velocity
//   K3 t = (1-f) T  p1 + h n1, moving along -n1 at h / (f T)          (approach along the normal)
//   K4 t = T        touch-down p1, at rest
// Each of the four segments is the quintic Hermite interpolant of position, velocity and
// acceleration (zero at every knot), so the trajectory is C2; K0-K1 and K3-K4 stay exactly on
// the normal lines because both their end states are. h = max(normal_offset, clearance), so the
// foot is at least the clearance above its footholds when the transfer K1-K3 begins and ends.
#include <array>

#include <Eigen/Core>

#include "stride/common/grid_view.hpp"
#include "stride/common/types.hpp"

namespace stride::foothold {

inline constexpr int kSwingSegments = 4;
inline constexpr int kQuinticCoefficients = 6;  // a5 .. a0

// One row per coordinate (x, y, z in W), highest power first; row-major so data() is the
// coefficient layout of formats/frame.fbs PolynomialSegment (coefficients[d * 6 + j]).
using SwingCoefficients = Eigen::Matrix<double, k3D, kQuinticCoefficients, Eigen::RowMajor>;

struct SwingSegment {
  double start = 0.0;     // s, simulation time
  double duration = 0.0;  // s, > 0
  SwingCoefficients coefficients = SwingCoefficients::Zero();
};

struct SwingParams {
  double apex_height = 0.10;    // m, apex above the higher of lift-off and touch-down (>= h)
  double clearance = 0.05;      // m, least height of the foot above the map during the transfer
  double normal_offset = 0.05;  // m, lift and approach distance along the normals (h, >= clearance)
  double normal_fraction = 0.2;   // share of the swing time spent on the lift and on the approach
  double max_apex_height = 0.40;  // m, the apex is never raised beyond this
  int max_samples = 512;          // clearance samples along the transfer
};

struct SwingTrajectory {
  int leg = 0;
  Vector3 liftoff = Vector3::Zero();            // W, m: the foot centre at lift-off
  Vector3 touchdown = Vector3::Zero();          // W, m: the foot centre at touch-down
  Vector3 liftoff_normal = Vector3::UnitZ();    // unit, W
  Vector3 touchdown_normal = Vector3::UnitZ();  // unit, W
  double apex_height = 0.0;  // m above max(liftoff.z, touchdown.z), after raising for clearance
  double start = 0.0;        // s, lift-off time
  double duration = 0.0;     // s
  std::array<SwingSegment, kSwingSegments> segments{};
  // Smallest height of the transfer (K1-K3) above the map's highest cell under it (m; the
  // foot's lowest point, its centre minus its radius); NaN without a map. clearance_met: min_clearance >= params.clearance (also true without a map).
  double min_clearance = 0.0;
  bool clearance_met = true;

  // Foot position, velocity and acceleration at simulation time t (clamped to the swing).
  Vector3 position(double t) const { return evaluate(t, 0); }
  Vector3 velocity(double t) const { return evaluate(t, 1); }
  Vector3 acceleration(double t) const { return evaluate(t, 2); }
  double end() const { return start + duration; }
  // The transfer K1-K3, where the clearance holds (s).
  double transferStart() const { return segments[1].start; }
  double transferEnd() const { return segments[3].start; }

  Vector3 evaluate(double t, int derivative) const;
};

// The quintic [a5 .. a0] that goes from (p0, v0, a0) to (p1, v1, a1) in local time [0, duration].
Eigen::Matrix<double, kQuinticCoefficients, 1> quinticHermite(double p0, double v0, double a0,
                                                              double p1, double v1, double a1,
                                                              double duration);
// Value (derivative 0), velocity (1) or acceleration (2) of [a5 .. a0] at local time t.
double evaluateQuintic(const Eigen::Ref<const Eigen::Matrix<double, 1, kQuinticCoefficients>>& c,
                       double t, int derivative);

class SwingPlanner {
 public:
  // Throws std::invalid_argument on parameters out of range.
  explicit SwingPlanner(const SwingParams& params = {});
  const SwingParams& params() const { return params_; }

  // Plans the swing of `leg` from the ground point p_w_liftoff at t_liftoff to the ground point
  // p_w_touchdown at t_touchdown (> t_liftoff). The normals are unit vectors out of the ground
  // in W. The trajectory is the foot's centre, foot_radius along each normal off its ground
  // point (what the whole-body controller tracks, and what the robot state measures: a
  // spherical foot touches the ground at its centre minus the radius along the normal), and the
  // clearance holds for the sphere's lowest point. `elevation` (may be null: no clearance
  // check) is the map's elevation layer. Writes `out`; allocates nothing.
  void plan(int leg, double t_liftoff, const Vector3& p_w_liftoff, const Vector3& n_w_liftoff,
            double t_touchdown, const Vector3& p_w_touchdown, const Vector3& n_w_touchdown,
            const LayerView* elevation, SwingTrajectory& out, double foot_radius = 0.0) const;

 private:
  // Fills the four segments of `out` for the given apex height (all other inputs in `out`).
  void buildSegments(SwingTrajectory& out, double apex_height) const;
  // Highest finite elevation of the cells the chord from a to b (x, y) passes through;
  // -inf when none is known.
  static double highestCellAlong(const LayerView& elevation, const Position& a, const Position& b);

  SwingParams params_;
};

}  // namespace stride::foothold
