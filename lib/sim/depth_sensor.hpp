#pragma once
// A simulated depth camera: one ray per pixel from the optical centre of the sensor frame S
// (formats/README.md: z along the optical axis, x right, y down in the image), the first hit
// within [min_range, max_range] perturbed by a RealSense-class noise model, no point where
// nothing is hit.
//
// Noise per ray, d the true range: sigma_normal = a + b (d - c)^2 along the ray and
// sigma_lateral = k d along each of two directions across it (defaults a = 0.000611,
// b = 0.003587, c = 0.3515, k = 0.01576, the RealSense-class camera; the PointCloud's
// SensorNoise carries the same four numbers). The Gaussian draws come from a counter-based
// hash of (seed, frame, pixel), so a cloud depends only on the scenario seed and the frame
// number, never on what else was drawn before.
//
// Speed without losing anything Bullet's rayTest would see: most rays are cast against the
// terrain heightfield with HeightfieldRayCaster. Rays that may meet another body (a robot link,
// a box) also go to a RayQuery, which the world answers with Bullet's rayTest over the bodies,
// and the nearer hit wins. "May meet" is decided conservatively: each body is given as an oriented
// box enclosing its collision shape; the part of the box in front of the camera, projected into the
// image, gives a pixel rectangle, and a ray in that rectangle whose segment up to its terrain hit
// crosses the box (grown by 1 cm: Bullet's convex ray tests report hits a few mm outside a
// shape) is handed to the RayQuery.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "stride/common/types.hpp"

namespace stride::sim {

class HeightfieldRayCaster;

struct DepthNoise {
  double a = 0.000611;  // m
  double b = 0.003587;  // 1/m
  double c = 0.3515;    // m
  double k = 0.01576;   // dimensionless (m of lateral sigma per m of range)

  double sigmaNormal(double d) const { return a + b * (d - c) * (d - c); }
  double sigmaLateral(double d) const { return k * d; }
};

struct DepthSensorConfig {
  std::string link;  // robot link the sensor is mounted on (empty: the caller places it)
  Isometry3 link_T_sensor = Isometry3::Identity();  // optical frame S in the link frame
  int width = 160;                                  // pixels
  int height = 120;                                 // pixels
  double horizontal_fov = 1.5184;  // rad (87 deg, a RealSense D435's depth field of view)
  double vertical_fov = 0.0;       // rad; 0: square pixels, from the horizontal one
  double rate = 20.0;              // Hz
  double min_range = 0.1;          // m
  double max_range = 3.0;          // m
  DepthNoise noise;
  bool add_noise = true;
};

// A box enclosing one body: its frame in W and its half extents (m) along that frame's axes.
struct OrientedBox {
  Isometry3 w_T_box = Isometry3::Identity();
  Vector3 half_extents = Vector3::Zero();
};

// One primitive of a body in W: a robot link's collision shape or a box of the scenario. The
// simulation's bodies are all of these three kinds (lib/sim/multibody_builder.hpp), so the
// sensor intersects them exactly itself rather than through Bullet's rayTest.
struct BodyShape {
  enum class Type { kBox, kSphere, kCylinder };
  Type type = Type::kBox;
  Isometry3 w_T_shape = Isometry3::Identity();
  // box: half edges; sphere: (r, r, r); cylinder: (r, r, half length), its axis along z.
  Vector3 half_extents = Vector3::Zero();
};

// Does p lie in the shape, or within `tolerance` (m) of it?
bool shapeContains(const BodyShape& shape, const Vector3& p, double tolerance = 0.0);
// Where the ray origin + t direction (unit) first enters the shape, t in [0, max_distance]:
// false when it misses. Exact (slabs for the box, quadrics for the sphere and the cylinder's
// side, planes for its caps). An origin inside the shape gives t = 0 (the sensor drops the
// shapes that hold the camera before it asks).
bool rayEntersShape(const BodyShape& shape, const Vector3& origin, const Vector3& direction,
                    double max_distance, double& t);

// The exact answer for one ray over the bodies (implemented with Bullet's rayTest). It may
// include the terrain or not: capture() keeps the nearer of its hit and the terrain caster's.
class RayQuery {
 public:
  virtual ~RayQuery() = default;
  // First hit distance of origin + t direction for t in [0, max_distance]; false on no hit.
  virtual bool cast(const Vector3& origin, const Vector3& direction, double max_distance,
                    double& distance) const = 0;
};

struct DepthCaptureStats {
  int rays = 0;       // rays cast
  int points = 0;     // points returned
  int fallbacks = 0;  // rays answered by the RayQuery
  int body_rays = 0;  // rays intersected with the body shapes (capture with shapes)
};

class DepthSensor {
 public:
  // Bullet's ray tests against convex shapes report hits up to a few mm outside the shape; the
  // bodies' boxes are grown by this much (m) so no such hit is lost.
  static constexpr double kBodySlack = 0.01;

  explicit DepthSensor(const DepthSensorConfig& config);

  const DepthSensorConfig& config() const { return config_; }
  // Unit ray direction of pixel (u, v) in S; pixel index u + width * v.
  const Vector3& rayDirection(int pixel) const { return rays_[pixel].direction; }
  int pixelCount() const { return config_.width * config_.height; }

  // One cloud taken from sensor pose w_T_s: points x, y, z in S appended to points_s (cleared
  // first), in pixel order. bodies and exact may be empty/null when the terrain is alone.
  // frame numbers the cloud for the noise; seed is the scenario's.
  DepthCaptureStats capture(const Isometry3& w_T_s, const HeightfieldRayCaster& terrain,
                            std::span<const OrientedBox> bodies, const RayQuery* exact,
                            std::uint64_t seed, std::uint64_t frame, std::vector<float>& points_s);

  // The same with the bodies given as their primitive shapes, intersected exactly here: rays
  // near a shape (found by projecting its enclosing box into the image, as above) are cut at
  // their first entry into one. Shapes that hold the camera (within kHousingTolerance) are
  // ignored: a ray that starts inside a convex shape leaves it and never meets it again, and a
  // camera does not see its own housing. No ray goes to Bullet.
  DepthCaptureStats capture(const Isometry3& w_T_s, const HeightfieldRayCaster& terrain,
                            std::span<const BodyShape> shapes, std::uint64_t seed,
                            std::uint64_t frame, std::vector<float>& points_s);
  // How close to a shape's surface (m) the camera counts as inside it: a mount on a face.
  static constexpr double kHousingTolerance = 1e-3;

  // The cloud `exact` alone gives (every ray through it; with a query that includes the
  // terrain, Bullet's own answer), for tests and benchmarks.
  DepthCaptureStats captureExact(const Isometry3& w_T_s, const RayQuery& exact, std::uint64_t seed,
                                 std::uint64_t frame, std::vector<float>& points_s) const;

 private:
  struct Ray {
    Vector3 direction;  // unit, S
    Vector3 lateral_x;  // unit, across the ray, S
    Vector3 lateral_y;  // unit, across the ray and lateral_x, S
    double u_n;         // normalized image coordinates x / z, y / z
    double v_n;
  };
  // Appends the (noisy) point of a hit at range d of pixel i, if d is within range.
  bool emit(int pixel, double d, std::uint64_t seed, std::uint64_t frame,
            std::vector<float>& points_s) const;
  // Marks in mask_ the pixels whose rays may meet one of the boxes.
  void markCandidates(const Isometry3& w_T_s, std::span<const OrientedBox> bodies);

  DepthSensorConfig config_;
  double fx_ = 1.0, fy_ = 1.0, cx_ = 0.0, cy_ = 0.0;  // pinhole intrinsics, pixels
  std::vector<Ray> rays_;
  std::vector<std::uint8_t> mask_;  // per pixel: 1 when the ray may meet a body
  std::vector<OrientedBox> grown_;  // the bodies' boxes grown by Bullet's ray-test tolerance
  std::vector<BodyShape> seen_;     // the shapes that do not hold the camera
};

// Standard normal draws n[0..3] for (seed, frame, pixel), from a counter-based hash and
// Box-Muller: the same numbers on every machine.
void gaussianDraws(std::uint64_t seed, std::uint64_t frame, std::uint64_t pixel, double n[4]);

// Does the segment origin + t direction, t in [0, length], cross the box?
bool segmentHitsBox(const OrientedBox& box, const Vector3& origin, const Vector3& direction,
                    double length);

}  // namespace stride::sim
