// Checks the simulated depth camera: noise-free points lie on the analytic terrain; noisy
// points deviate from the true hit by the noise model's sigmas (along and across the ray);
// no point where nothing is hit; the optical frame convention (z forward, x right, y down);
// the same seed and frame give the same cloud; and with boxes in view the fast path returns
// exactly the cloud Bullet's rayTest alone gives (the reference), noise included. The exact
// ray-shape intersections (box, sphere, cylinder) are the first point inside the shape found by
// marching along random rays; a camera inside a shape sees past it: its cloud is the one Bullet
// gives from where each ray leaves the shape.
#include "stride/sim/depth_sensor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bullet_test_world.hpp"
#include "stride/sim/heightfield.hpp"
#include "stride/sim/heightfield_ray_caster.hpp"
#include "stride/sim/terrain.hpp"

namespace stride::sim {
namespace {

// The optical frame of a camera at p looking along `forward` (world), image x to the right.
Isometry3 cameraPose(const Vector3& p, const Vector3& forward) {
  const Vector3 z = forward.normalized();
  const Vector3 x = z.cross(Vector3::UnitZ()).normalized();  // right of the view direction
  const Vector3 y = z.cross(x);                              // down in the image
  Isometry3 T = Isometry3::Identity();
  T.linear() << x, y, z;
  T.translation() = p;
  return T;
}

Heightfield stepField(double resolution = 0.02) {
  Terrain t;
  t.add(Step{Axis{Position(1.0, 0.0), 0.0}, 0.14}).add(Rough{0.01, 0.3, 9});
  return Heightfield::sample(
      t, Heightfield::covering(Position(1.5, 0.0), Position(5.0, 4.0), resolution));
}

TEST(DepthSensor, NoiseFreePointsLieOnTheTerrain) {
  const Heightfield hf = stepField();
  const HeightfieldRayCaster caster(hf);
  DepthSensorConfig c;
  c.add_noise = false;
  DepthSensor sensor(c);
  const Isometry3 w_T_s = cameraPose(Vector3(0.3, 0.0, 0.6), Vector3(1.0, 0.0, -0.8));
  std::vector<float> points;
  const DepthCaptureStats stats = sensor.capture(w_T_s, caster, {}, nullptr, 1, 0, points);
  ASSERT_EQ(points.size(), 3u * stats.points);
  EXPECT_GT(stats.points, stats.rays * 3 / 4);  // the top rows reach beyond max_range
  for (int i = 0; i < stats.points; ++i) {
    const Vector3 p_s(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
    EXPECT_GT(p_s.z(), 0.0);  // in front of the camera
    const Vector3 p_w = w_T_s * p_s;
    EXPECT_NEAR(p_w.z(), hf.heightAt(p_w.head<2>()), 1e-5) << i;  // float32 points
    EXPECT_GE(p_s.norm(), c.min_range - 1e-5);
    EXPECT_LE(p_s.norm(), c.max_range + 1e-5);
  }
}

TEST(DepthSensor, OpticalFrameZForwardXRightYDown) {
  // Looking straight down from 1 m over flat ground, the camera's x axis along -y of W (right of
  // a camera looking down with its top towards +x) and y along -x: a point to the robot's left
  // (+y of W) shows at negative image x, a point ahead (+x of W) at negative image y.
  Terrain t;
  t.add(Step{Axis{Position(0.0, 0.0), 0.0}, 0.1});  // raised ahead (x >= 0)
  const Heightfield hf =
      Heightfield::sample(t, Heightfield::covering(Position::Zero(), Position(4, 4), 0.02));
  const HeightfieldRayCaster caster(hf);
  DepthSensorConfig c;
  c.add_noise = false;
  c.width = 16;
  c.height = 12;
  DepthSensor sensor(c);
  Isometry3 w_T_s = Isometry3::Identity();
  w_T_s.linear() << 0, -1, 0,  //
      -1, 0, 0,                //
      0, 0, -1;
  w_T_s.translation() = Vector3(0.0, 0.0, 1.0);
  std::vector<float> points;
  sensor.capture(w_T_s, caster, {}, nullptr, 1, 0, points);
  ASSERT_EQ(points.size(), 3u * 16 * 12);
  for (std::size_t i = 0; i < points.size() / 3; ++i) {
    const double y_img = points[3 * i + 1], z = points[3 * i + 2];
    // Ahead (image y < 0) the ground is 0.1 higher, so it is closer.
    EXPECT_NEAR(z, y_img < 0 ? 0.9 : 1.0, 1e-6) << i;
  }
  // Pixel 0 is the top-left: it looks left (-x_img) and ahead (-y_img).
  EXPECT_LT(sensor.rayDirection(0).x(), 0.0);
  EXPECT_LT(sensor.rayDirection(0).y(), 0.0);
}

TEST(DepthSensor, NoPointWhereNothingIsHit) {
  const Heightfield hf = stepField();
  const HeightfieldRayCaster caster(hf);
  DepthSensor sensor(DepthSensorConfig{});
  std::vector<float> points;
  // Looking up: no point at all.
  auto stats = sensor.capture(cameraPose(Vector3(0, 0, 0.5), Vector3(1, 0, 1)), caster, {}, nullptr,
                              1, 0, points);
  EXPECT_EQ(stats.points, 0);
  EXPECT_TRUE(points.empty());
  // Looking at the horizon: the sky half gives nothing, and the far ground is out of range.
  stats = sensor.capture(cameraPose(Vector3(0, 0, 0.5), Vector3(1, 0, 0)), caster, {}, nullptr, 1,
                         0, points);
  EXPECT_GT(stats.points, 0);
  EXPECT_LT(stats.points, stats.rays / 2);
}

TEST(DepthSensor, NoiseFollowsTheModel) {
  Terrain t;
  t.add(Flat{0.0});
  const Heightfield hf =
      Heightfield::sample(t, Heightfield::covering(Position::Zero(), Position(8, 8), 0.05));
  const HeightfieldRayCaster caster(hf);
  DepthSensorConfig c;
  c.max_range = 10.0;
  DepthSensor noisy(c);
  c.add_noise = false;
  DepthSensor exact(c);
  const Isometry3 w_T_s = cameraPose(Vector3(0, 0, 0.8), Vector3(1, 0, -1.2));
  std::vector<float> p_noisy, p_exact;
  noisy.capture(w_T_s, caster, {}, nullptr, 123, 4, p_noisy);
  exact.capture(w_T_s, caster, {}, nullptr, 123, 4, p_exact);
  ASSERT_EQ(p_noisy.size(), p_exact.size());
  ASSERT_EQ(p_exact.size(), 3u * noisy.pixelCount());  // every ray hits the plane
  const DepthNoise model;
  double sum_n = 0, sum_nn = 0, sum_ll = 0;
  int n = 0, outliers = 0;
  for (int i = 0; i < noisy.pixelCount(); ++i) {
    const Vector3 e(p_exact[3 * i], p_exact[3 * i + 1], p_exact[3 * i + 2]);
    const Vector3 m(p_noisy[3 * i], p_noisy[3 * i + 1], p_noisy[3 * i + 2]);
    const double d = e.norm();
    const Vector3 ray = e / d;
    const double along = (m - e).dot(ray) / model.sigmaNormal(d);
    const double across = ((m - e) - (m - e).dot(ray) * ray).norm() / model.sigmaLateral(d);
    sum_n += along;
    sum_nn += along * along;
    sum_ll += across * across;  // chi-square with 2 degrees of freedom per ray
    if (std::abs(along) > 5.0) ++outliers;
    ++n;
  }
  EXPECT_NEAR(sum_n / n, 0.0, 0.03);         // 19200 draws: standard error 0.007
  EXPECT_NEAR(sum_nn / n, 1.0, 0.04);        // standard error ~0.01
  EXPECT_NEAR(sum_ll / n / 2.0, 1.0, 0.04);  // two lateral directions
  EXPECT_EQ(outliers, 0);
}

TEST(DepthSensor, SameSeedAndFrameSameCloud) {
  const Heightfield hf = stepField();
  const HeightfieldRayCaster caster(hf);
  DepthSensor sensor(DepthSensorConfig{});
  const Isometry3 w_T_s = cameraPose(Vector3(0.3, 0.0, 0.6), Vector3(1.0, 0.0, -0.8));
  std::vector<float> a, b, other_frame, other_seed;
  sensor.capture(w_T_s, caster, {}, nullptr, 5, 10, a);
  sensor.capture(w_T_s, caster, {}, nullptr, 5, 10, b);
  sensor.capture(w_T_s, caster, {}, nullptr, 5, 11, other_frame);
  sensor.capture(w_T_s, caster, {}, nullptr, 6, 10, other_seed);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, other_frame);
  EXPECT_NE(a, other_seed);
}

// Records which rays the sensor hands to Bullet.
class RecordingQuery : public RayQuery {
 public:
  explicit RecordingQuery(const RayQuery& inner) : inner_(inner) {}
  bool cast(const Vector3& origin, const Vector3& direction, double max_distance,
            double& distance) const override {
    directions.push_back(direction);
    return inner_.cast(origin, direction, max_distance, distance);
  }
  mutable std::vector<Vector3> directions;

 private:
  const RayQuery& inner_;
};

TEST(DepthSensor, BodiesInViewNeverLoseWhatBulletSees) {
  const Heightfield hf = stepField(0.03);
  const HeightfieldRayCaster caster(hf);
  test::BulletTestWorld world(hf);
  std::vector<OrientedBox> boxes;
  Isometry3 T = Isometry3::Identity();
  // A box in view on the ground, a tilted one hanging in the air, one straddling the camera's
  // image plane just below it (like the robot's base under its camera), one behind the camera.
  T.translation() = Vector3(1.4, 0.2, 0.3);
  boxes.push_back(world.addBox(T, Vector3(0.15, 0.1, 0.15)));
  T.linear() = Eigen::AngleAxisd(0.7, Vector3(1, 1, 0).normalized()).toRotationMatrix();
  T.translation() = Vector3(0.9, -0.3, 0.35);
  boxes.push_back(world.addBox(T, Vector3(0.05, 0.2, 0.03)));
  T.linear().setIdentity();
  T.translation() = Vector3(0.05, 0.0, 0.45);
  boxes.push_back(world.addBox(T, Vector3(0.3, 0.12, 0.08)));
  T.translation() = Vector3(-0.6, 0.0, 0.5);
  boxes.push_back(world.addBox(T, Vector3(0.1, 0.1, 0.1)));
  DepthSensorConfig c;
  c.add_noise = false;
  DepthSensor sensor(c);
  const Isometry3 w_T_s = cameraPose(Vector3(0.36, 0.0, 0.6), Vector3(1.0, 0.0, -0.7));
  const RecordingQuery recording(world);
  std::vector<float> points;
  const DepthCaptureStats stats = sensor.capture(w_T_s, caster, boxes, &recording, 3, 2, points);
  EXPECT_EQ(stats.fallbacks, static_cast<int>(recording.directions.size()));
  EXPECT_GT(stats.fallbacks, 0);               // the boxes were seen...
  EXPECT_LT(stats.fallbacks, stats.rays / 4);  // ...and only rays near them went to Bullet

  // Per pixel, against Bullet's rayTest over everything: where Bullet sees a body before the
  // terrain, the ray was handed to Bullet; every other ray's answer is Bullet's answer.
  // (Bullet's convex casts are not exact at a box's edges, where the same ray of two lengths
  // can hit or miss, so an answer from Bullet is only compared with the ray it was asked.)
  std::size_t next = 0;
  int emitted = 0, body_first = 0;
  for (int i = 0; i < sensor.pixelCount(); ++i) {
    const Vector3 d = w_T_s.linear() * sensor.rayDirection(i);
    const bool handed =
        next < recording.directions.size() && (recording.directions[next] - d).norm() < 1e-12;
    if (handed) ++next;
    RayHit terrain;
    double bullet = 0.0;
    const bool t_hit = caster.cast(w_T_s.translation(), d, c.max_range, terrain);
    const bool b_hit = world.cast(w_T_s.translation(), d, c.max_range, bullet);
    if (b_hit && (!t_hit || bullet < terrain.distance - 1e-6)) {
      ++body_first;
      EXPECT_TRUE(handed) << "pixel " << i << ": Bullet sees a body at " << bullet;
    } else if (!handed) {
      ASSERT_EQ(t_hit, b_hit) << "pixel " << i;
      if (t_hit) {
        EXPECT_NEAR(terrain.distance, bullet, 1e-6) << "pixel " << i;  // Bullet's edge tolerance
      }
    }
    if (!handed && t_hit && terrain.distance >= c.min_range) {
      // This pixel's point is the next one of the cloud.
      ASSERT_LT(3 * emitted + 2, static_cast<int>(points.size()));
      const Vector3 p(points[3 * emitted], points[3 * emitted + 1], points[3 * emitted + 2]);
      EXPECT_NEAR((p - terrain.distance * sensor.rayDirection(i)).norm(), 0.0, 1e-5);
    }
    if (handed) {
      double r;  // what the sensor was told, replayed: a point iff within range
      const bool hit_before =
          world.cast(w_T_s.translation(), d, t_hit ? terrain.distance + 1e-6 : c.max_range, r);
      const double range = hit_before ? r : (t_hit ? terrain.distance : -1.0);
      if (range >= c.min_range) ++emitted;
      continue;
    }
    if (t_hit && terrain.distance >= c.min_range) ++emitted;
  }
  EXPECT_EQ(next, recording.directions.size());
  EXPECT_EQ(emitted, stats.points);
  EXPECT_GT(body_first, 100);  // the boxes block a good part of the view
  // Without the boxes' outlines the fast path would see through them: the test can fail.
  std::vector<float> blind;
  sensor.capture(w_T_s, caster, {}, nullptr, 3, 2, blind);
  EXPECT_NE(blind, points);
}

// A heightfield far from everything: a Bullet world for shapes alone.
Heightfield farAwayField() {
  Terrain t;
  t.add(Flat{0.0});
  return Heightfield::sample(
      t, Heightfield::covering(Position(100.0, 100.0), Position(0.2, 0.2), 0.1));
}

Isometry3 randomPose(std::mt19937& rng, const Vector3& centre) {
  std::normal_distribution<double> n(0.0, 1.0);
  Isometry3 T = Isometry3::Identity();
  T.linear() = Quaternion(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
  T.translation() = centre;
  return T;
}

// Against an independent truth, marching along each ray in 0.5 mm steps with the point-in-shape
// test: a hit is the first point inside the shape, a miss has none.
TEST(DepthSensor, ShapeIntersectionsAreTheFirstPointInside) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  const Vector3 centre(0.0, 0.0, 2.0);
  constexpr double kStep = 5e-4, kLength = 1.2;
  for (const BodyShape::Type type :
       {BodyShape::Type::kBox, BodyShape::Type::kSphere, BodyShape::Type::kCylinder}) {
    SCOPED_TRACE(static_cast<int>(type));
    BodyShape shape;
    shape.type = type;
    shape.w_T_shape = randomPose(rng, centre);
    shape.half_extents = type == BodyShape::Type::kBox      ? Vector3(0.2, 0.1, 0.05)
                         : type == BodyShape::Type::kSphere ? Vector3(0.12, 0.12, 0.12)
                                                            : Vector3(0.08, 0.08, 0.15);
    int hits = 0, rays = 0;
    while (rays < 1000) {
      const Vector3 origin = centre + Vector3(u(rng), u(rng), u(rng));
      if (shapeContains(shape, origin, 1e-3)) continue;
      // Aimed at a point near the shape, so that about half the rays hit.
      const Vector3 d = (centre + 0.4 * Vector3(u(rng), u(rng), u(rng)) - origin).normalized();
      ++rays;
      double first = -1.0;  // the first marching point inside
      for (double s = 0.0; s <= kLength && first < 0.0; s += kStep)
        if (shapeContains(shape, origin + s * d)) first = s;
      double t = 0.0;
      const bool hit = rayEntersShape(shape, origin, d, kLength, t);
      if (first >= 0.0) {
        ASSERT_TRUE(hit) << "ray " << rays << " enters at " << first;
        EXPECT_LE(t, first + 1e-9);
        EXPECT_GT(t, first - kStep - 1e-9);
        ++hits;
      } else if (hit) {
        // Only a ray grazing the shape, inside it for less than a step, may hit unseen.
        EXPECT_TRUE(shapeContains(shape, origin + t * d, 1e-9));
      }
    }
    EXPECT_GT(hits, 300);
  }
}

TEST(DepthSensor, CameraInsideAShapeSeesPastIt) {
  const Heightfield hf = stepField(0.03);
  const HeightfieldRayCaster caster(hf);
  // The housing the camera sits in (like a robot's base box), and a box, a sphere and a
  // cylinder in view (like the robot's legs and an obstacle).
  BodyShape housing;
  housing.w_T_shape.translation() = Vector3(0.2, 0.0, 0.6);
  housing.half_extents = Vector3(0.25, 0.12, 0.1);
  std::vector<BodyShape> others(3);
  others[0].w_T_shape.translation() = Vector3(1.4, 0.2, 0.3);
  others[0].half_extents = Vector3(0.15, 0.1, 0.15);
  others[1].type = BodyShape::Type::kSphere;
  others[1].w_T_shape.translation() = Vector3(0.7, -0.25, 0.35);
  others[1].half_extents.setConstant(0.06);
  others[2].type = BodyShape::Type::kCylinder;
  others[2].w_T_shape = Isometry3(Eigen::AngleAxisd(0.4, Vector3::UnitX()));
  others[2].w_T_shape.translation() = Vector3(0.6, 0.2, 0.45);
  others[2].half_extents = Vector3(0.05, 0.05, 0.12);
  std::vector<BodyShape> all = others;
  all.push_back(housing);

  test::BulletTestWorld scene(hf);  // terrain and the shapes in view, not the housing
  for (const BodyShape& b : others) scene.addShape(b);
  const Heightfield far = farAwayField();
  test::BulletTestWorld alone(far);  // the housing alone
  alone.addShape(housing);

  DepthSensorConfig c;
  c.add_noise = false;
  DepthSensor sensor(c);
  const Isometry3 w_T_s = cameraPose(Vector3(0.36, 0.0, 0.6), Vector3(1.0, 0.0, -0.7));
  ASSERT_TRUE(shapeContains(housing, w_T_s.translation()));
  std::vector<float> points;
  const DepthCaptureStats stats = sensor.capture(w_T_s, caster, all, 3, 2, points);
  EXPECT_EQ(stats.fallbacks, 0);
  EXPECT_GT(stats.body_rays, 0);

  // The reference per pixel: where the ray leaves the housing (Bullet, casting back from
  // outside it), then Bullet's rayTest over the terrain and the shapes in view from there.
  constexpr double kBack = 1.0;  // farther than the housing's diagonal
  int emitted = 0, agree = 0, differ = 0, body_first = 0;
  for (int i = 0; i < sensor.pixelCount(); ++i) {
    const Vector3 o = w_T_s.translation();
    const Vector3 d = w_T_s.linear() * sensor.rayDirection(i);
    double back = 0.0;
    ASSERT_TRUE(alone.cast(o + kBack * d, -d, kBack, back)) << "pixel " << i;
    const double exit = kBack - back;
    ASSERT_GT(exit, 0.0);  // every ray starts inside the housing: it alone would hide all
    double rest = 0.0;
    const bool hit = scene.cast(o + exit * d, d, c.max_range - exit, rest);
    const double range = exit + rest;
    RayHit terrain;
    if (hit && !(caster.cast(o, d, c.max_range, terrain) && terrain.distance < range - 1e-3))
      ++body_first;
    const bool reference = hit && range >= c.min_range;
    // The sensor's point of this pixel, if it has one: the next in the cloud along this ray.
    bool mine = false;
    double mine_range = 0.0;
    if (3 * emitted + 2 < static_cast<int>(points.size())) {
      const Vector3 p(points[3 * emitted], points[3 * emitted + 1], points[3 * emitted + 2]);
      mine = p.normalized().dot(sensor.rayDirection(i)) > 1.0 - 1e-9;
      mine_range = p.norm();
    }
    if (mine) ++emitted;
    if (mine == reference && (!mine || std::abs(mine_range - range) < 5e-3)) {
      ++agree;
    } else {
      ++differ;  // Bullet's edge tolerance at a shape's outline
    }
  }
  EXPECT_EQ(emitted, stats.points);
  EXPECT_GT(stats.points, sensor.pixelCount() / 2);
  EXPECT_GT(body_first, 200);  // the shapes in view hide part of the terrain
  EXPECT_LT(differ, sensor.pixelCount() / 200);
}

}  // namespace
}  // namespace stride::sim
