// Torso control (4.1) against closed forms: a plane through points on a known plane, least
// squares against the normal equations, the adapted plane at alpha = 0 and 1, the pitch sign of
// R = Rz Ry Rx on a ramp, and the first-order filter's step response 1 - exp(-t / T).
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "stride/motion/torso_control.hpp"

namespace stride::motion {
namespace {

TEST(FitPlane, RecoversAPlaneThroughItsPoints) {
  const double a = 0.2, b = -0.1, d = 0.3;
  std::vector<Vector3> pts;
  for (auto [x, y] : {std::pair{0.3, 0.2}, {0.3, -0.2}, {-0.3, 0.2}, {-0.3, -0.2}}) {
    pts.emplace_back(x, y, a * x + b * y + d);
  }
  const TerrainPlane p = fitPlane(pts);
  EXPECT_NEAR(p.a, a, 1e-12);
  EXPECT_NEAR(p.b, b, 1e-12);
  EXPECT_NEAR(p.d, d, 1e-12);
}

TEST(FitPlane, IsTheLeastSquaresSolutionOfEq42) {
  // pi = (F^T F)^-1 F^T psi for four points off any plane.
  std::vector<Vector3> pts = {
      {0.31, 0.2, 0.14}, {0.29, -0.21, 0.0}, {-0.3, 0.19, 0.02}, {-0.32, -0.2, -0.01}};
  Eigen::Matrix<double, 4, 3> F;
  Eigen::Vector4d psi;
  for (int i = 0; i < 4; ++i) {
    F.row(i) << pts[i].x(), pts[i].y(), 1.0;
    psi(i) = pts[i].z();
  }
  const Vector3 pi = (F.transpose() * F).ldlt().solve(F.transpose() * psi);
  const TerrainPlane p = fitPlane(pts);
  EXPECT_NEAR(p.a, pi(0), 1e-12);
  EXPECT_NEAR(p.b, pi(1), 1e-12);
  EXPECT_NEAR(p.d, pi(2), 1e-12);
}

TEST(AdaptedPlane, BlendsStanceAndTargetHeights) {
  // alpha = 1 on the front legs lifts the plane to the target step height at the front.
  std::vector<AdaptedPlaneLeg> legs = {{{0.3, 0.2, 0.0}, 0.14, 1.0},
                                       {{0.3, -0.2, 0.0}, 0.14, 1.0},
                                       {{-0.3, 0.2, 0.0}, 0.0, 0.0},
                                       {{-0.3, -0.2, 0.0}, 0.0, 0.0}};
  const TerrainPlane p1 = adaptedPlane(legs);
  EXPECT_NEAR(p1.height(0.3, 0.0), 0.14, 1e-12);
  EXPECT_NEAR(p1.height(-0.3, 0.0), 0.0, 1e-12);
  for (auto& l : legs) l.alpha = 0.0;
  EXPECT_NEAR(adaptedPlane(legs).a, 0.0, 1e-12);
}

TEST(TorsoControl, PitchesNoseUpOnAClimbAndScalesByLambda) {
  // Climbing along the heading, Ry(theta) must lift the x axis: theta = -atan(slope).
  const TerrainPlane ramp{0.2, 0.0, 0.0};
  TorsoControlConfig c;
  c.pitch_scale = 0.5;
  TorsoControl torso(c);
  const Vector3 o = torso.orientation(ramp, 0.0);
  EXPECT_NEAR(o(1), -0.5 * std::atan(0.2), 1e-12);
  EXPECT_DOUBLE_EQ(o(2), 0.0);
  // Facing backwards the same ramp descends.
  EXPECT_NEAR(torso.orientation(ramp, M_PI)(1), 0.5 * std::atan(0.2), 1e-12);
}

TEST(TorsoControl, ExtensionExcessIsTheHipsExtraHeightAboveTheInclineAgainstLevelGround) {
  // A 20° incline up +x. The hip's height above the plane, by direct geometry, minus its
  // height with a level torso on flat ground (CoM at the same height over the plane).
  const double s = std::tan(20.0 * M_PI / 180.0);
  const TerrainPlane plane{s, 0.0, 0.0};
  const auto direct = [&](double yaw, double pitch, const Vector3& r) {
    const Vector3 hip =
        Eigen::AngleAxisd(yaw, Vector3::UnitZ()) * (Eigen::AngleAxisd(pitch, Vector3::UnitY()) * r);
    const double com_z = 0.5;  // over the plane at the origin
    return (com_z + hip.z() - plane.height(hip.x(), hip.y())) - (com_z + r.z());
  };
  const Vector3 hind(-0.3, 0.2, -0.05), front(0.3, -0.2, -0.05);
  for (double lambda : {0.0, 0.5, 1.0}) {
    for (double yaw : {0.0, 0.4}) {
      const double pitch = lambda * planePitchAlongHeading(plane, yaw);
      for (const Vector3& r : {hind, front}) {
        EXPECT_NEAR(extensionExcess(plane, yaw, pitch, r), direct(yaw, pitch, r), 1e-12);
      }
    }
  }
  // Level torso: the hind hip stands s·0.3 higher above the incline; the front one as much lower.
  EXPECT_NEAR(extensionExcess(plane, 0.0, 0.0, hind), s * 0.3, 1e-12);
  EXPECT_NEAR(extensionExcess(plane, 0.0, 0.0, front), -s * 0.3, 1e-12);
  // The plane's full pitch along the fall line: every hip as on flat ground, to first order in
  // the hip's height offset (exactly for r.z = 0).
  const double full = planePitchAlongHeading(plane, 0.0);
  EXPECT_NEAR(extensionExcess(plane, 0.0, full, Vector3(-0.3, 0.2, 0.0)), 0.0, 1e-12);
  EXPECT_NEAR(extensionExcess(plane, 0.0, full, Vector3(0.3, 0.2, 0.0)), 0.0, 1e-12);
}

TEST(TorsoControl, FilterFollowsAFirstOrderStepResponse) {
  TorsoControlConfig c;
  c.filter_time_constant = 0.2;
  TorsoControl torso(c);
  torso.update(TerrainPlane{0.0, 0.0, 0.0}, 0.0);
  const TerrainPlane target{0.1, 0.0, 0.2};
  const double dt = 0.01;
  for (int i = 0; i < 30; ++i) torso.update(target, dt);
  const double expected = 1.0 - std::exp(-0.3 / 0.2);
  EXPECT_NEAR(torso.plane().d, 0.2 * expected, 1e-12);
  EXPECT_NEAR(torso.plane().a, 0.1 * expected, 1e-12);
}

}  // namespace
}  // namespace stride::motion
