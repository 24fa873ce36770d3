// The map-fuse binary run as a child process on streams made here: a robot walking towards a
// 15 cm step seen by a down-looking sensor with the wire's noise model; the fused map is checked
// against the analytic heights (errors within twice the reported σ), the map rate against the
// stamps, pass-through against the input bytes, the PCD path against the heights of a PCD file
// written here by hand from the format's specification, malformed input against the
// one-line, exit-65 contract, and the robot self-filter against points placed (with lib/robot's
// kinematics) inside a leg's collision shape at a known state.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <regex>

#include "map_streams.hpp"
#include "stride/io/eigen_view.hpp"
#include "stride/io/frame_builder.hpp"
#include "stride/robot/configuration.hpp"
#include "stride/robot/kinematics.hpp"
#include "stride/robot/robot_files.hpp"
#include "stride/robot/urdf_loader.hpp"

namespace stride {
namespace {

using test::expectMalformed;
using test::ProcessResult;
using test::writeFile;

std::vector<io::Frame> mapsOf(const std::vector<io::Frame>& frames, std::string_view source) {
  std::vector<io::Frame> maps;
  for (const io::Frame& f : frames) {
    if (f.type() == fb::Payload::ElevationMap && f.source() == source) maps.push_back(f);
  }
  return maps;
}

// The small walk most tests use (2 mm noise at 0.9 m, ~0.3 s of tool time).
test::WalkSpec smallWalk() {
  test::WalkSpec w;
  w.spacing = 0.02;
  w.half_width = 0.4;
  return w;
}

void expectUsage(const ProcessResult& r, int status, const std::string& reason) {
  EXPECT_EQ(r.status, status) << r.err;
  const auto lines = r.errLines();
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind("map-fuse: ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(reason), std::string::npos) << lines[0];
}

TEST(MapFuse, ConvergesOnAStepWithinTwiceTheReportedSigma) {
  test::WalkSpec walk;  // 1.2 cm point spacing, 10 clouds
  const ProcessResult r = test::mapFuse({}, test::binaryStream(test::walkOverStep(walk)));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto maps = mapsOf(test::decode(r.out), "map-fuse");
  ASSERT_FALSE(maps.empty());
  const io::Frame& last = maps.back();
  const GridGeometry g = test::geometryOf(last);
  EXPECT_EQ(g.nx, 125);  // 2.5 m at 2 cm
  EXPECT_EQ(g.ny, 125);
  const auto h = test::layerOf(last, "elevation");
  const auto var = test::layerOf(last, "variance");
  const auto upper = test::layerOf(last, "upper_bound");
  const auto lower = test::layerOf(last, "lower_bound");
  const auto updated = test::layerOf(last, "last_update");
  ASSERT_EQ(h.size(), std::size_t(g.nx) * g.ny);
  int floor = 0, plateau = 0, within = 0, checked = 0;
  double worst = 0.0;
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      const std::size_t i = ix + std::size_t(g.nx) * iy;
      if (std::isnan(h[i])) continue;
      const Position c = g.centerOf(Index(ix, iy));
      // Cells whose 2 cm square straddles the edge hold either height (and so does a point
      // moved by range noise across it): checked apart, below.
      if (std::abs(c.x() - walk.world.step_x) < 2.0 * g.resolution) continue;
      const double truth = walk.world.height(c.x());
      (truth > 0 ? plateau : floor) += 1;
      const double sigma = std::sqrt(var[i]);
      const double err = h[i] - truth;
      within += std::abs(err) <= 2.0 * sigma;
      ++checked;
      worst = std::max(worst, std::abs(err));
      // Bounds are h ± 2σ (bound_sigma), and the cell was last updated by one of the clouds.
      EXPECT_NEAR(upper[i] - h[i], 2.0 * sigma, 1e-6);
      EXPECT_NEAR(h[i] - lower[i], 2.0 * sigma, 1e-6);
      EXPECT_TRUE(updated[i] >= 0.0f && updated[i] <= 0.9f) << updated[i];
    }
  }
  EXPECT_GT(floor, 1500);
  EXPECT_GT(plateau, 1500);
  // A Gaussian puts 95 % within 2σ; the reported σ is honest if close to that.
  EXPECT_GT(within, 0.9 * checked) << within << " of " << checked;
  EXPECT_LT(worst, 0.01);
  // At the edge itself a cell holds the floor or the plateau, nothing in between by more than
  // the noise: the top of a vertical surface replaces lower points of the same cloud.
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      const std::size_t i = ix + std::size_t(g.nx) * iy;
      const Position c = g.centerOf(Index(ix, iy));
      if (std::isnan(h[i]) || std::abs(c.x() - walk.world.step_x) >= 2.0 * g.resolution) continue;
      EXPECT_TRUE(std::abs(h[i]) < 0.01 || std::abs(h[i] - walk.world.step_height) < 0.01)
          << h[i] << " at x = " << c.x();
    }
  }
}

// The ANYmal-class robot standing at its nominal stance with its feet 10 cm above a floor at
// z = 0, seen from straight above its LF shank; the cloud is the floor on a 1 cm grid followed
// by points inside the LF shank's box.
struct ShankScene {
  std::string urdf_path, config_path;
  robot::RobotDescription description;
  Isometry3 w_T_b = Isometry3::Identity();
  std::vector<double> q_j;
  Eigen::Matrix3Xf p_s;
  Isometry3 w_T_s;
  std::vector<Vector3> shank_points_w;
};

ShankScene shankScene() {
  ShankScene sc;
  const std::string dir = std::string(STRIDE_SOURCE_DIR) + "/examples/robots/";
  sc.urdf_path = dir + "anymal_class.urdf";
  sc.config_path = dir + "anymal_class.yaml";
  sc.description = robot::readRobotDescription(sc.urdf_path, sc.config_path);
  const robot::RobotModel model =
      robot::loadRobotModel(sc.description.urdf_text, sc.description.config_text);
  robot::KinematicsWorkspace kin(model);
  VectorX q = robot::nominalConfiguration(model);
  robot::computeForwardKinematics(model, kin, q);
  double lowest = 1e9;
  for (int l = 0; l < model.numLegs(); ++l) {
    lowest =
        std::min(lowest, robot::getFootPositionWorld(model, kin, l).z() - model.leg(l).foot_radius);
  }
  // nominalConfiguration puts the lowest foot on z = 0; lift the base by 10 cm more.
  sc.w_T_b.translation() = q.head<3>() + Vector3(0.0, 0.0, 0.10 - lowest);
  robot::setBasePose(sc.w_T_b.translation(), Quaternion::Identity(), q);
  robot::computeForwardKinematics(model, kin, q);
  for (int j = 0; j < model.numJoints(); ++j) sc.q_j.push_back(q(robot::kNqBase + j));
  const robot::Leg& lf = model.leg(0);
  const robot::CollisionShape& shank = model.collisionShapes(lf.foot_body)[0];
  EXPECT_EQ(shank.type, robot::ShapeType::kBox);
  const Isometry3 w_T_shank = robot::getBodyPose(kin, shank.body) * shank.b_T_shape;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.45, 0.45);
  for (int k = 0; k < 400; ++k) {
    const Vector3 p(u(rng) * shank.size.x(), u(rng) * shank.size.y(), u(rng) * shank.size.z());
    sc.shank_points_w.push_back(w_T_shank * p);
  }
  const Vector3 c = w_T_shank.translation();
  sc.w_T_s = test::downLookingSensor(Vector3(c.x(), c.y(), 1.5));
  std::vector<Vector3> p_w;
  for (double x = -0.3; x <= 0.3; x += 0.01) {
    for (double y = -0.3; y <= 0.3; y += 0.01) p_w.push_back(Vector3(c.x() + x, c.y() + y, 0.0));
  }
  p_w.insert(p_w.end(), sc.shank_points_w.begin(), sc.shank_points_w.end());
  sc.p_s.resize(3, static_cast<Eigen::Index>(p_w.size()));
  const Isometry3 s_T_w = sc.w_T_s.inverse();
  for (std::size_t k = 0; k < p_w.size(); ++k) sc.p_s.col(k) = (s_T_w * p_w[k]).cast<float>();
  return sc;
}

// The highest elevation over the cells the shank points fall in.
double highestUnderShank(const io::Frame& map, const ShankScene& sc) {
  const GridGeometry g = test::geometryOf(map);
  const auto h = test::layerOf(map, "elevation");
  double highest = -1e9;
  for (const Vector3& p : sc.shank_points_w) {
    Index i;
    if (!g.indexOf(p.head<2>(), i)) continue;
    const float v = h[i.x() + std::size_t(g.nx) * i.y()];
    if (!std::isnan(v)) highest = std::max(highest, double(v));
  }

  return highest;
}

TEST(MapFuse, SelfFilterKeepsTheLegOutOfTheMap) {
  const ShankScene sc = shankScene();
  const map::SensorNoiseModel noise;
  auto stream = [&](const std::vector<double>& q_j, bool with_model) {
    std::vector<io::Frame> frames;
    if (with_model) {
      frames.push_back(
          test::robotModelFrame(0.0, 0, sc.description.urdf_text, sc.description.config_text));
    }
    frames.push_back(test::robotStateFrame(0.0, 0, sc.w_T_b, q_j));
    frames.push_back(test::pointCloudFrame(0.1, 1, sc.p_s, sc.w_T_s, noise));
    frames.push_back(test::robotStateFrame(0.1, 1, sc.w_T_b, q_j));
    return test::binaryStream(frames);
  };
  auto highest = [&](const std::vector<std::string>& args, const std::string& input) {
    const ProcessResult r = test::mapFuse(args, input);
    EXPECT_EQ(r.status, 0) << r.err;
    const auto maps = mapsOf(test::decode(r.out), "map-fuse");
    EXPECT_EQ(maps.size(), 1u);
    return maps.empty() ? 1e9 : highestUnderShank(maps.back(), sc);
  };
  const std::vector<std::string> robot_flags = {"--robot",      sc.urdf_path, "--robot-config",
                                                sc.config_path, "--rate",     "0"};
  // The leg where the state puts it: its points are removed, the cells hold the floor.
  EXPECT_NEAR(highest(robot_flags, stream(sc.q_j, false)), 0.0, 0.01);
  // The same from the stream's RobotModel frame instead of --robot.
  EXPECT_NEAR(highest({"--rate", "0"}, stream(sc.q_j, true)), 0.0, 0.01);
  // Without the filter the leg is an obstacle: the highest point of each cell replaced the floor.
  std::vector<std::string> off = robot_flags;
  off.push_back("--no-self-filter");
  EXPECT_GT(highest(off, stream(sc.q_j, false)), 0.15);
  // A state with the LF leg swung forward: the points are no longer on the leg and stay.
  std::vector<double> swung = sc.q_j;
  swung[1] -= 0.8;  // LF_HFE
  EXPECT_GT(highest(robot_flags, stream(swung, false)), 0.15);
  // No robot at all (clouds and poses only): no self-filter, no error.
  EXPECT_GT(highest({"--rate", "0"}, stream(sc.q_j, false)), 0.15);
  // A padding of 0.5 m in the config removes the floor under the shank too: no cell left there.
  test::ScratchDir dir;
  writeFile(dir.file("pad.yaml"), "self_filter:\n  padding: 0.5\n");
  std::vector<std::string> padded = robot_flags;
  padded.insert(padded.end(), {"--config", dir.file("pad.yaml")});
  EXPECT_EQ(highest(padded, stream(sc.q_j, false)), -1e9);
}

TEST(MapFuse, SelfFilterNeedsTheJointPositions) {
  const ShankScene sc = shankScene();
  std::vector<io::Frame> frames;
  frames.push_back(test::robotStateFrame(0.0, 0, sc.w_T_b, {0.1, 0.2}));
  const ProcessResult r = test::mapFuse({"--robot", sc.urdf_path, "--robot-config", sc.config_path},
                                        test::binaryStream(frames));
  expectMalformed("map-fuse", r, "RobotState has 2 joint positions, the robot 12 joints");
  // --no-self-filter needs none.
  EXPECT_EQ(test::mapFuse({"--robot", sc.urdf_path, "--no-self-filter"}, test::binaryStream(frames))
                .status,
            0);
  // A RobotModel frame whose URDF is broken: malformed input for the self-filter, not read
  // without it.
  const std::vector<io::Frame> bad = {test::robotModelFrame(0.0, 0, "<robot name='x'>", ""),
                                      test::robotStateFrame(0.0, 0, sc.w_T_b, sc.q_j)};
  expectUsage(test::mapFuse({}, test::binaryStream(bad)), 65, "RobotModel frame");
  EXPECT_EQ(test::mapFuse({"--no-self-filter"}, test::binaryStream(bad)).status, 0);
}

TEST(MapFuse, WritesMapsAtTheSetRateChosenFromTheStamps) {
  // 100 ticks over 1 s, a cloud every 0.1 s from t = 0: at 20 Hz the maps are due at
  // k · 0.05 s, each written just before the RobotState of its tick.
  const std::string input = test::binaryStream(test::walkOverStep(smallWalk()));
  struct Case {
    std::vector<std::string> args;
    std::vector<double> stamps;
  };
  std::vector<Case> cases;
  Case c20{{}, {}};
  for (int k = 0; k < 20; ++k) c20.stamps.push_back(k * 0.05);
  cases.push_back(c20);
  // 7 Hz: the first tick at or after each k/7 s (ticks are 0.01 s apart).
  Case c7{{"--rate", "7"}, {}};
  for (int k = 0; k < 7; ++k) c7.stamps.push_back(std::ceil(k / 7.0 * 100.0 - 1e-9) / 100.0);
  cases.push_back(c7);
  // 0: after every tick that fused a cloud.
  Case c0{{"--rate", "0"}, {}};
  for (int k = 0; k < 10; ++k) c0.stamps.push_back(k * 0.1);
  cases.push_back(c0);
  for (const Case& c : cases) {
    const ProcessResult r = test::mapFuse(c.args, input);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto out = test::decode(r.out);
    std::vector<double> stamps;
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (out[i].type() != fb::Payload::ElevationMap) continue;
      stamps.push_back(out[i].stamp());
      ASSERT_LT(i + 1, out.size());
      EXPECT_EQ(out[i + 1].type(), fb::Payload::RobotState);
      EXPECT_EQ(out[i + 1].stamp(), out[i].stamp());
      EXPECT_EQ(out[i + 1].seq(), out[i].seq());
    }
    ASSERT_EQ(stamps.size(), c.stamps.size()) << (c.args.empty() ? "20 Hz" : c.args[1]);
    for (std::size_t k = 0; k < stamps.size(); ++k) EXPECT_NEAR(stamps[k], c.stamps[k], 1e-9);
  }
}

TEST(MapFuse, PassesEveryOtherFrameOnByteIdenticalAndIsDeterministic) {
  const auto in = test::walkOverStep(smallWalk());
  const std::string input = test::binaryStream(in);
  const ProcessResult r = test::mapFuse({}, input);
  ASSERT_EQ(r.status, 0) << r.err;
  std::vector<io::Frame> passed;
  for (const io::Frame& f : test::decode(r.out)) {
    if (f.source() != "map-fuse") passed.push_back(f);
  }
  ASSERT_EQ(passed.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ(test::bytesOf(passed[i]), test::bytesOf(in[i])) << "frame " << i;
  }
  // Same input, same bytes; --drop PointCloud leaves the rest as it was.
  EXPECT_EQ(test::mapFuse({}, input).out, r.out);
  const ProcessResult dropped = test::mapFuse({"--drop", "PointCloud"}, input);
  ASSERT_EQ(dropped.status, 0) << dropped.err;
  std::string expected;
  for (const io::Frame& f : test::decode(r.out)) {
    if (f.type() != fb::Payload::PointCloud) expected += test::bytesOf(f);
  }
  EXPECT_EQ(dropped.out, expected);
  // JSON in, JSON out: the same maps (float32 numbers round-trip through the text).
  const ProcessResult json = test::mapFuse({"--json"}, test::jsonStream(in));
  ASSERT_EQ(json.status, 0) << json.err;
  const auto a = mapsOf(test::decode(r.out), "map-fuse");
  const auto b = mapsOf(test::decode(json.out), "map-fuse");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto ha = test::layerOf(a[i], "elevation"), hb = test::layerOf(b[i], "elevation");
    ASSERT_EQ(ha.size(), hb.size());
    EXPECT_EQ(std::memcmp(ha.data(), hb.data(), ha.size() * sizeof(float)), 0) << "map " << i;
  }
}

TEST(MapFuse, FlagsAndConfigSetTheMapAndTheFusion) {
  test::ScratchDir dir;
  const std::string config = dir.file("fuse.yaml");
  // κ = 3 and a world box that ends before the step: no cell beyond x = 0.45.
  writeFile(config,
            "fusion:\n  bound_sigma: 3\n"
            "filter:\n  crop_box: true\n  box_min: [-10, -10, -1]\n  box_max: [0.45, 10, 1]\n");
  const ProcessResult r = test::mapFuse(
      {"--config", config, "--length-x", "2", "--length-y", "1", "--resolution", "0.05"},
      test::binaryStream(test::walkOverStep(smallWalk())));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto maps = mapsOf(test::decode(r.out), "map-fuse");
  ASSERT_FALSE(maps.empty());
  const GridGeometry g = test::geometryOf(maps.back());
  EXPECT_EQ(g.nx, 40);
  EXPECT_EQ(g.ny, 20);
  EXPECT_DOUBLE_EQ(g.resolution, 0.05);
  const auto h = test::layerOf(maps.back(), "elevation");
  const auto var = test::layerOf(maps.back(), "variance");
  const auto upper = test::layerOf(maps.back(), "upper_bound");
  int known = 0;
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      const std::size_t i = ix + std::size_t(g.nx) * iy;
      if (std::isnan(h[i])) continue;
      ++known;
      EXPECT_LT(g.centerOf(Index(ix, iy)).x(), 0.45 + g.resolution);
      EXPECT_NEAR(upper[i] - h[i], 3.0 * std::sqrt(var[i]), 1e-6);
    }
  }
  EXPECT_GT(known, 50);
}

TEST(MapFuse, RefusesBadFlagsAndConfigsWithOneLine) {
  test::ScratchDir dir;
  const auto config = [&](const std::string& text) {
    const std::string path = dir.file("c" + std::to_string(text.size()) + ".yaml");
    writeFile(path, text);
    return path;
  };
  expectUsage(test::mapFuse({"--resolution", "0"}), 64, "--resolution must be > 0");
  expectUsage(test::mapFuse({"--length-x", "1000", "--resolution", "0.01"}), 64, "cells");
  expectUsage(test::mapFuse({"--rate", "-1"}), 64, "--rate");
  expectUsage(test::mapFuse({"--sensor-pose", "0,0,1,1,0,0,0"}), 64, "go with --pcd");
  expectUsage(test::mapFuse({"--config", config("fusion:\n  bound_sigmaa: 3\n")}), 64,
              "fusion.bound_sigmaa: unknown key");
  expectUsage(test::mapFuse({"--config", config("filter:\n  voxel_size: fine\n")}), 64,
              "filter.voxel_size: expected a number, got 'fine'");
  expectUsage(test::mapFuse({"--config", config("filter:\n  box_min: [1, 2]\n")}), 64,
              "filter.box_min: expected [x, y, z]");
  expectUsage(test::mapFuse({"--config", config("fusion: [1, 2\n")}), 64, "invalid YAML");
  expectUsage(test::mapFuse({"--config", config("fusion:\n  max_variance: 1.0e-9\n")}), 64,
              "max_variance");
  expectUsage(test::mapFuse({"--config", dir.file("missing.yaml")}), 66, "cannot read config");
}

// A PCD file (format v0.7) written from its specification: x y z of `size` bytes, a VIEWPOINT.
std::string pcdHeader(std::size_t points, const Isometry3& viewpoint, const std::string& data,
                      int size = 4) {
  const Quaternion q(viewpoint.linear());
  const Vector3 t = viewpoint.translation();
  std::ostringstream s;
  s.precision(17);
  s << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE " << size << ' '
    << size << ' ' << size << "\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " << points
    << "\nHEIGHT 1\nVIEWPOINT " << t.x() << ' ' << t.y() << ' ' << t.z() << ' ' << q.w() << ' '
    << q.x() << ' ' << q.y() << ' ' << q.z() << "\nPOINTS " << points << "\nDATA " << data << "\n";
  return s.str();
}

TEST(MapFuse, PcdFileBecomesACloudFrameAndItsMap) {
  // A camera 0.8 m above a floor at z = 0.1 sees a grid of points; written as ASCII and as
  // binary PCD (float32 and float64) in the camera frame with the camera pose as VIEWPOINT.
  test::ScratchDir dir;
  const Isometry3 w_T_s = test::downLookingSensor(Vector3(1.0, -0.5, 0.9));
  Eigen::Matrix3Xf p_s(3, 61 * 61);
  for (int j = 0; j < 61; ++j) {
    for (int i = 0; i < 61; ++i) {
      const Vector3 p_w(1.0 + 0.0137 * (i - 30), -0.5 + 0.0137 * (j - 30), 0.1);
      p_s.col(i + 61 * j) = (w_T_s.inverse() * p_w).cast<float>();
    }
  }
  std::ostringstream ascii;
  ascii.precision(9);
  for (int k = 0; k < p_s.cols(); ++k) {
    ascii << p_s(0, k) << ' ' << p_s(1, k) << ' ' << p_s(2, k) << '\n';
  }
  const std::string ascii_path = dir.file("floor_ascii.pcd"), binary_path = dir.file("floor.pcd"),
                    double_path = dir.file("floor_double.pcd");
  writeFile(ascii_path, pcdHeader(p_s.cols(), w_T_s, "ascii") + ascii.str());
  writeFile(binary_path,
            pcdHeader(p_s.cols(), w_T_s, "binary") +
                std::string(reinterpret_cast<const char*>(p_s.data()), p_s.size() * 4));

  const Eigen::Matrix3Xd p_s_double = p_s.cast<double>();
  writeFile(double_path, pcdHeader(p_s.cols(), w_T_s, "binary", 8) +
                             std::string(reinterpret_cast<const char*>(p_s_double.data()),
                                         p_s_double.size() * 8));

  for (const std::string& path : {ascii_path, binary_path, double_path}) {
    const ProcessResult r = test::mapFuse({"--pcd", path});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto out = test::decode(r.out);
    ASSERT_EQ(out.size(), 2u);
    ASSERT_EQ(out[0].type(), fb::Payload::PointCloud);
    const fb::PointCloud& cloud = *out[0].payload<fb::PointCloud>();
    const Eigen::Matrix3Xf points = io::pointsView(cloud);
    ASSERT_EQ(points.cols(), p_s.cols());
    EXPECT_LT((points - p_s).cwiseAbs().maxCoeff(), 1e-6f) << path;
    EXPECT_TRUE(io::toEigen(*cloud.sensor_pose()).isApprox(w_T_s, 1e-6));  // PCD: float32
    ASSERT_EQ(out[1].type(), fb::Payload::ElevationMap);
    // The map is centred on the cloud (no robot), at the floor's height in every known cell.
    const GridGeometry g = test::geometryOf(out[1]);
    const Position centre = g.origin + 0.5 * g.resolution * Position(g.nx, g.ny);
    EXPECT_LT((centre - Position(1.0, -0.5)).norm(), 0.03);
    const auto h = test::layerOf(out[1], "elevation");
    int known = 0;
    for (float v : h) {
      if (std::isnan(v)) continue;
      ++known;
      EXPECT_NEAR(v, 0.1, 1e-5);
    }
    EXPECT_GT(known, 1500);  // 0.82 m square at 2 cm: ~1680 cells
  }
  // --sensor-pose replaces the VIEWPOINT: 20 cm higher, the floor comes out 20 cm higher.
  const Vector3 t = w_T_s.translation() + Vector3(0, 0, 0.2);
  const ProcessResult up = test::mapFuse({"--pcd", binary_path, "--sensor-pose",
                                          std::to_string(t.x()) + "," + std::to_string(t.y()) +
                                              "," + std::to_string(t.z()) + ",0,1,0,0"});
  ASSERT_EQ(up.status, 0) << up.err;
  const auto h = test::layerOf(test::decode(up.out).at(1), "elevation");
  int known = 0;
  for (float v : h) {
    if (std::isnan(v)) continue;
    ++known;
    EXPECT_NEAR(v, 0.3, 1e-5);
  }
  EXPECT_GT(known, 1500);

  writeFile(dir.file("bad.pcd"), "VERSION 0.7\nFIELDS x y z\nthis is not a pcd file\n");
  expectUsage(test::mapFuse({"--pcd", dir.file("bad.pcd")}), 65, "bad.pcd");
  expectUsage(test::mapFuse({"--pcd", dir.file("missing.pcd")}), 66, "missing.pcd");
  expectUsage(test::mapFuse({"--pcd", binary_path, "-"}), 64, "give no FILE");
}

// A PointCloud line of JSON with the given points and orientation.
std::string cloudJson(const std::string& points, const std::string& orientation) {
  return "{\"stamp\":0.1,\"seq\":10,\"payload_type\":\"PointCloud\",\"payload\":{\"sensor_pose\":"
         "{\"position\":{\"x\":0,\"y\":0,\"z\":1},\"orientation\":" +
         orientation + "},\"points\":[" + points + "]}}\n";
}

TEST(MapFuseBadInput, EveryMalformedInputExitsWithOneLine) {
  const auto frames = test::walkOverStep(smallWalk());
  const std::string good = test::binaryStream({frames.begin(), frames.begin() + 6});
  expectMalformed("map-fuse", test::mapFuse({}, good + good.substr(0, good.size() / 3)),
                  "truncated");
  std::mt19937 rng(5);
  for (int trial = 0; trial < 3; ++trial) {
    std::string noise(100 + rng() % 400, '\0');
    for (char& c : noise) c = static_cast<char>(rng());
    noise[0] = 'r';  // binary, not '{'
    expectMalformed("map-fuse", test::mapFuse({}, good + noise));
  }
  const std::string unit = "{\"w\":0,\"x\":1,\"y\":0,\"z\":0}";
  expectMalformed("map-fuse", test::mapFuse({}, cloudJson("0,0,1,NaN,0,1", unit)),
                  "NaN at payload.points[3]");
  expectMalformed("map-fuse", test::mapFuse({}, cloudJson("0,0,1,0,0", unit)),
                  "not a multiple of 3");
  expectMalformed("map-fuse",
                  test::mapFuse({}, cloudJson("0,0,1", "{\"w\":0,\"x\":0,\"y\":0,\"z\":0}")),
                  "not a unit quaternion");
  std::string negative;  // diag(-1, ..., -1)
  for (int i = 0; i < 36; ++i) negative += std::string(i ? "," : "") + (i % 7 == 0 ? "-1" : "0");
  std::string line = cloudJson("0,0,1", unit);
  line.insert(line.find("\"points\""), "\"pose_covariance\":[" + negative + "],");
  expectMalformed("map-fuse", test::mapFuse({}, line),
                  "payload.pose_covariance is not a covariance");
  expectMalformed(
      "map-fuse",
      test::mapFuse({},
                    "{\"payload_type\":\"ElevationMap\",\"payload\":{\"resolution\":0.02,"
                    "\"nx\":3,\"ny\":2,\"layers\":[{\"name\":\"elevation\",\"data\":[0,0,0]}]}}"
                    "\n"),
      "nx * ny = 6");
  // Maps are not map-fuse's input: a map it cannot use is passed on as it is, or refused, but
  // never crashes the tool.
  for (const std::string& map :
       {std::string("{\"payload_type\":\"ElevationMap\",\"payload\":{\"resolution\":0.02,"
                    "\"nx\":4000000000,\"ny\":4000000000}}\n"),
        std::string("{\"payload_type\":\"ElevationMap\",\"payload\":{\"resolution\":0,\"nx\":1,"
                    "\"ny\":1,\"layers\":[{\"name\":\"elevation\",\"data\":[0]}]}}\n")}) {
    const ProcessResult r = test::mapFuse({}, map);
    EXPECT_TRUE(r.status == 0 || r.status == 65) << r.status << r.err;
    EXPECT_LE(r.errLines().size(), 1u);
  }
}

}  // namespace
}  // namespace stride
