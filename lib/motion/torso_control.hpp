#pragma once
// Torso control (thesis 4.1): the least-squares plane through the stance feet (Eq. 4.1-4.2), the
// adapted plane that blends stance and target foothold heights by the swing phase, a pitch-only
// torso orientation with yaw along the heading, a first-order low-pass filter on the plane and
// the pitch scale lambda (4.1.2). It gives the path regularizer's height and orientation and,
// alone, the `com-plan --mode torso` baseline.
#include <vector>

#include "stride/common/types.hpp"

namespace stride::motion {

// z = a x + b y + d (Eq. 4.1 with c = 1, sign folded into a, b).
struct TerrainPlane {
  double a = 0.0;
  double b = 0.0;
  double d = 0.0;

  double height(double x, double y) const { return a * x + b * y + d; }
  Vector3 normal() const { return Vector3(-a, -b, 1.0).normalized(); }
};

// Eq. 4.2: pi-hat = F^+ psi, rows [x_i y_i 1], right-hand side z_i. With fewer than three
// non-collinear points the slope across the points is the minimum-norm one (zero), the offset
// fits their mean; no points gives the plane z = 0.
TerrainPlane fitPlane(const std::vector<Vector3>& points);
// The same for points[0 .. n); allocation-free for n <= kMaxPlanePoints (per-tick path).
inline constexpr int kMaxPlanePoints = 16;
TerrainPlane fitPlane(const Vector3* points, int n);

// One leg's input to the adapted plane: its most recent stance position, the height of its
// target foothold and its swing phase alpha in [0, 1] (0 in stance or at lift-off).
struct AdaptedPlaneLeg {
  Vector3 p_stance = Vector3::Zero();
  double z_foothold = 0.0;
  double alpha = 0.0;
};

// The adapted plane: psi'_i = (1 - alpha_i) z_st,i + alpha_i z_fh,i, pi-hat' = F^+ psi'.
TerrainPlane adaptedPlane(const std::vector<AdaptedPlaneLeg>& legs);
TerrainPlane adaptedPlane(const AdaptedPlaneLeg* legs, int n);  // no heap for n <= 16

// Pitch of the plane along the heading psi_h (R = Rz Ry Rx: a positive pitch points the nose
// down, so climbing along the heading gives a negative pitch).
double planePitchAlongHeading(const TerrainPlane& plane, double heading);

struct TorsoControlConfig {
  double filter_time_constant = 0.2;  // s, first-order low-pass on (a, b, d); 0 = no filter
  // lambda (4.1.2): the thesis takes it in [0, 1/2]; 1 (the plane's full pitch) held the torso
  // at the stairs' 0.38 rad and left the hind legs at their limit (stairs seed 1 fell; at 0.5 it
  // climbs, and the 14 cm step's vel_rms drops from 0.102-0.131 to 0.099-0.118 m/s). Values up to 1
  // are accepted.
  double pitch_scale = 0.5;
  double nominal_height = 0.45;  // m, CoM height above the plane
  // With lambda < 1 the hips at the plane's low end stand farther above it than on flat ground
  // (on a 30° flight of stairs at lambda = 1/2, a hind hip 0.3 m behind the CoM by 9 cm). When
  // set, the torso is lowered until no hip stands higher above the plane than it does on flat
  // ground at the nominal height (extensionExcess below); the other legs bend more. Without it
  // the hind legs stood at their reach limit on 11 cm stairs and 15° inclines and the robot
  // stalled or fell (terrain suite, seeds 1-2: 0/4 and 0/2 clean; with it 4/4 and 2/2); at
  // lambda = 1 instead, the 11 cm stairs up fell 2/2 and a 20 cm step-up-down 1/2.
  bool limit_leg_extension = true;
};

// How much higher above the plane a hip at r_b_com_hip (base frame, from the CoM) stands with
// the torso at (yaw, pitch, 0) than with a level torso, both at one CoM height over the plane:
// (R r).z − r.z − (a (R r).x + b (R r).y), R = Rz(yaw) Ry(pitch). Zero for every hip when the
// torso takes the plane's full pitch along a heading up the fall line.
double extensionExcess(const TerrainPlane& plane, double yaw, double pitch,
                       const Vector3& r_b_com_hip);

// The filtered torso plane and the orientation it commands. update() once per planning tick.
class TorsoControl {
 public:
  explicit TorsoControl(const TorsoControlConfig& config = {});

  // First-order low-pass (4.1.2): y += (1 - exp(-dt / T)) (raw - y); the first call sets y.
  const TerrainPlane& update(const TerrainPlane& raw, double dt);
  // The filter response to raw over dt from state `from`, without changing the state.
  TerrainPlane propagate(const TerrainPlane& from, const TerrainPlane& raw, double dt) const;

  const TerrainPlane& plane() const { return filtered_; }
  bool initialized() const { return initialized_; }
  void reset() { initialized_ = false; }
  void setPlane(const TerrainPlane& plane) {
    filtered_ = plane;
    initialized_ = true;
  }
  const TorsoControlConfig& config() const { return config_; }

  // Torso orientation Pi_torso = (psi_h, lambda * theta_plane, 0) as (yaw, pitch, roll).
  Vector3 orientation(const TerrainPlane& plane, double heading) const;
  // Torso height: nominal height above the plane at (x, y).
  double height(const TerrainPlane& plane, double x, double y) const;

 private:
  TorsoControlConfig config_;
  TerrainPlane filtered_;
  bool initialized_ = false;
};

}  // namespace stride::motion
