// Checks the Bullet world against closed forms: a dropped box falls as z0 - g t^2 / 2 and lands
// at t = sqrt(2 (z0 - h) / g); boxes on a slope slide with a = g (sin a - mu cos a) (within the
// friction pyramid's sqrt(2)) where a friction region makes the ground slippery and stay where
// it makes it grippy; contact forces balance weight; the depth sensor's body boxes and Bullet
// ray query see the boxes (not the terrain, nor a box the ray starts in); two identical worlds step
// to bit-identical states.
#include "stride/sim/world.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "stride/sim/heightfield.hpp"
#include "stride/sim/terrain.hpp"

namespace stride::sim {
namespace {

constexpr double kDt = 1.0 / 1200.0;

struct Flat {
  Terrain terrain;
  Heightfield hf;
  Flat()
      : hf(Heightfield::sample(terrain,
                               Heightfield::covering(Position::Zero(), Position(4, 4), 0.05))) {}
};

TEST(World, DroppedBoxLandsAtTheAnalyticTime) {
  Flat ground;
  WorldSettings settings;
  settings.time_step = kDt;
  World world(ground.hf, ground.terrain, settings);
  const double h = 0.1, z0 = 1.0;
  Isometry3 T = Isometry3::Identity();
  T.translation() = Vector3(0.3, -0.2, z0);
  const int box = world.addBox(T, Vector3(h, h, h), 2.0);
  const double t_land = std::sqrt(2.0 * (z0 - h) / kGravity);
  double landed = -1.0;
  for (int n = 1; n <= 2400; ++n) {
    world.step();
    const double t = world.time();
    const ContactResult c = world.contactOn(world.boxObject(box));
    if (landed < 0.0 && c.force.z() > 0.0) landed = t;
    if (landed < 0.0) {
      // Semi-implicit Euler: z_n = z0 - g dt^2 n (n + 1) / 2, within g t dt of the exact fall.
      EXPECT_NEAR(world.boxPose(box).translation().z(), z0 - 0.5 * kGravity * t * t,
                  kGravity * t * kDt + 1e-9)
          << t;
    }
  }
  ASSERT_GT(landed, 0.0);
  EXPECT_NEAR(landed, t_land, 2.0 * kDt);
  // Bullet builds a box's manifold one point per step, so the first touch is on one corner and
  // the box tips before it settles; after 2 s it rests on the ground: supported by its weight,
  // at its half height, still.
  const ContactResult c = world.contactOn(world.boxObject(box));
  EXPECT_TRUE(c.contact);
  EXPECT_NEAR(c.force.z(), 2.0 * kGravity, 1e-3 * 2.0 * kGravity);
  EXPECT_NEAR((c.normal - Vector3::UnitZ()).norm(), 0.0, 1e-5);
  EXPECT_NEAR(world.boxPose(box).translation().z(), h, 2e-3);
  EXPECT_LT(world.boxLinearVelocity(box).norm(), 1e-3);
}

TEST(World, FrictionRegionsMakeBoxesSlideOrStay) {
  const double angle = 15.0 * M_PI / 180.0;
  const double mu_low = 0.1, mu_high = 0.8;
  Terrain terrain;
  terrain.add(Slope{Axis{}, angle});
  terrain.setFriction(mu_high);
  terrain.addFriction(Region{-kUnbounded, 0.0, -kUnbounded, kUnbounded}, mu_low);
  const Heightfield hf =
      Heightfield::sample(terrain, Heightfield::covering(Position::Zero(), Position(6, 3), 0.05));
  WorldSettings settings;
  settings.time_step = kDt;
  World world(hf, terrain, settings);
  // Two boxes resting on the incline (rotated by -angle about y so their bottom lies on it),
  // one on the slippery half (x < 0), one on the grippy half.
  const double h = 0.05;
  const Vector3 n(-std::sin(angle), 0.0, std::cos(angle));
  auto place = [&](double x) {
    Isometry3 T = Isometry3::Identity();
    T.linear() = Eigen::AngleAxisd(-angle, Vector3::UnitY()).toRotationMatrix();
    T.translation() = Vector3(x, 0.0, x * std::tan(angle)) + (h + 1e-4) * n;
    return world.addBox(T, Vector3(h, h, h), 1.0);
  };
  const int slippery = place(-1.0), grippy = place(1.0);
  const Vector3 p_slip0 = world.boxPose(slippery).translation();
  const Vector3 p_grip0 = world.boxPose(grippy).translation();
  const double duration = 0.6;
  for (int i = 0; i < static_cast<int>(duration / kDt); ++i) world.step();
  const Vector3 down_slope(-std::cos(angle), 0.0, -std::sin(angle));
  const double s_slip = (world.boxPose(slippery).translation() - p_slip0).dot(down_slope);
  const double s_grip = (world.boxPose(grippy).translation() - p_grip0).norm();
  // Coulomb: a = g (sin - mu cos); Bullet's friction pyramid bounds each of two tangent
  // directions by mu N, so the resistance is between mu N and sqrt(2) mu N.
  const double a_max = kGravity * (std::sin(angle) - mu_low * std::cos(angle));
  const double a_min = kGravity * (std::sin(angle) - std::sqrt(2.0) * mu_low * std::cos(angle));
  EXPECT_GT(s_slip, 0.5 * a_min * duration * duration * 0.9);
  EXPECT_LT(s_slip, 0.5 * a_max * duration * duration * 1.05);
  EXPECT_LT(s_grip, 2e-3);  // tan 15 deg = 0.27 < 0.8: it stays
  // The grippy box's contact force carries its weight: normal and friction together.
  const ContactResult c = world.contactOn(world.boxObject(grippy));
  EXPECT_NEAR((c.force - Vector3(0, 0, kGravity)).norm(), 0.0, 0.02 * kGravity);
  EXPECT_NEAR((c.normal - n).norm(), 0.0, 1e-5);
}

TEST(World, BodyBoxesAndRayQuerySeeTheBoxes) {
  Flat ground;
  World world(ground.hf, ground.terrain, WorldSettings{});
  Isometry3 T = Isometry3::Identity();
  T.translation() = Vector3(1.0, 0.0, 0.5);
  world.addBox(T, Vector3(0.1, 0.2, 0.3), 0.0);
  std::vector<OrientedBox> boxes;
  world.bodyBoxes(Vector3(0, 0, 0.5), boxes);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_NEAR((boxes[0].w_T_box.translation() - Vector3(1.0, 0.0, 0.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((boxes[0].half_extents - Vector3(0.1, 0.2, 0.3)).norm(), 0.0, 1e-9);
  double d;
  ASSERT_TRUE(world.rayQuery().cast(Vector3(0, 0, 0.5), Vector3::UnitX(), 3.0, d));
  EXPECT_NEAR(d, 0.9, 1e-3);
  // The terrain is not the query's (the sensor's own caster handles it).
  EXPECT_FALSE(world.rayQuery().cast(Vector3(0, 0, 0.5), -Vector3::UnitZ(), 3.0, d));
  // From inside the box (its own housing) the box is skipped, on both sides.
  world.bodyBoxes(Vector3(1.0, 0.0, 0.5), boxes);
  EXPECT_TRUE(boxes.empty());
  EXPECT_FALSE(world.rayQuery().cast(Vector3(1.0, 0.0, 0.5), Vector3::UnitX(), 3.0, d));
  // A second box further along is still seen from inside the first.
  T.translation() = Vector3(2.0, 0.0, 0.5);
  world.addBox(T, Vector3(0.1, 0.1, 0.1), 0.0);
  ASSERT_TRUE(world.rayQuery().cast(Vector3(1.0, 0.0, 0.5), Vector3::UnitX(), 3.0, d));
  EXPECT_NEAR(d, 0.9, 1e-3);
}

TEST(World, BodyShapesAreTheBoxesAsGiven) {
  Flat ground;
  World world(ground.hf, ground.terrain, WorldSettings{});
  Isometry3 T(Eigen::AngleAxisd(0.3, Vector3::UnitZ()));
  T.translation() = Vector3(1.0, 0.5, 0.4);
  world.addBox(T, Vector3(0.1, 0.2, 0.3), 0.0);
  std::vector<BodyShape> shapes;
  world.bodyShapes(shapes);
  ASSERT_EQ(shapes.size(), 1u);
  EXPECT_EQ(shapes[0].type, BodyShape::Type::kBox);
  EXPECT_NEAR((shapes[0].w_T_shape.matrix() - T.matrix()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((shapes[0].half_extents - Vector3(0.1, 0.2, 0.3)).norm(), 0.0, 1e-12);
}

TEST(World, IdenticalWorldsStepIdentically) {
  Terrain terrain;
  terrain.add(Rough{0.05, 0.3, 2});
  const Heightfield hf =
      Heightfield::sample(terrain, Heightfield::covering(Position::Zero(), Position(3, 3), 0.03));
  auto run = [&]() {
    World world(hf, terrain, WorldSettings{});
    for (int i = 0; i < 5; ++i) {
      Isometry3 T(Eigen::AngleAxisd(0.3 * i, Vector3(1, 2, 3).normalized()));
      T.translation() = Vector3(-0.8 + 0.4 * i, 0.1 * i, 0.4 + 0.1 * i);
      world.addBox(T, Vector3(0.05, 0.08, 0.04), 0.5 + i);
    }
    for (int i = 0; i < 600; ++i) world.step();
    std::vector<double> state;
    for (int i = 0; i < 5; ++i) {
      const Isometry3 T = world.boxPose(i);
      state.insert(state.end(), T.data(), T.data() + 16);
    }
    return state;
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace stride::sim
