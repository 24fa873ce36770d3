// PCL's part of map-fuse: PCD files written by PCL itself (binary, ASCII, compressed; with a
// viewpoint, extra fields and NaN points) read back through readPcdFile; the range, world-box,
// voxel-grid and radius-outlier filters against brute-force expectations computed here; and the
// whole PCD path (file → filter → fusion) against the plane the file was made from.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <unistd.h>
#include <Eigen/Geometry>

#include "stride/map/cloud_filter.hpp"
#include "stride/map/elevation_fusion.hpp"
#include "stride/map/pcd_file.hpp"

namespace stride::map {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / ("stride_map_test_" + std::to_string(::getpid()))) {
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

Isometry3 somePose() {
  Isometry3 T = Isometry3::Identity();
  T.linear() = (Eigen::AngleAxisd(0.4, Vector3::UnitZ()) * Eigen::AngleAxisd(2.3, Vector3::UnitX()))
                   .toRotationMatrix();
  T.translation() = Vector3(0.3, -0.1, 0.6);
  return T;
}

TEST(PcdFile, ReadsWhatPclWrites) {
  TempDir dir;
  pcl::PointCloud<pcl::PointXYZI> cloud;  // an extra field the reader must ignore
  cloud.width = 7;
  cloud.height = 3;  // organized
  cloud.is_dense = false;
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  for (int i = 0; i < 21; ++i) {
    pcl::PointXYZI p;
    p.x = u(rng);
    p.y = u(rng);
    p.z = u(rng);
    p.intensity = static_cast<float>(i);
    if (i % 5 == 3) p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();  // no return
    cloud.push_back(p);
  }
  cloud.width = 7;
  cloud.height = 3;
  const Isometry3 pose = somePose();
  cloud.sensor_origin_ << pose.translation().cast<float>(), 0.0f;
  cloud.sensor_orientation_ = Eigen::Quaternionf(pose.linear().cast<float>());

  const std::string ascii = dir.file("a.pcd"), binary = dir.file("b.pcd"),
                    packed = dir.file("c.pcd");
  ASSERT_EQ(pcl::io::savePCDFileASCII(ascii, cloud), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinary(binary, cloud), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(packed, cloud), 0);
  for (const std::string& path : {ascii, binary, packed}) {
    const PcdCloud read = readPcdFile(path);
    ASSERT_EQ(read.points.cols(), 21 - 4) << path;  // the four NaN points are dropped
    Eigen::Index k = 0;
    for (const auto& p : cloud) {
      if (!std::isfinite(p.x)) continue;
      const double tol = path == ascii ? 1e-6 : 0.0;  // ASCII prints 8 digits
      EXPECT_NEAR(read.points(0, k), p.x, tol);
      EXPECT_NEAR(read.points(1, k), p.y, tol);
      EXPECT_NEAR(read.points(2, k), p.z, tol);
      ++k;
    }
    EXPECT_TRUE(read.viewpoint.translation().isApprox(pose.translation(), 1e-6));
    EXPECT_TRUE(read.viewpoint.linear().isApprox(pose.linear(), 1e-6));
  }
  EXPECT_THROW(readPcdFile(dir.file("missing.pcd")), std::runtime_error);
  pcl::PointCloud<pcl::Intensity> no_xyz;
  no_xyz.push_back(pcl::Intensity());
  ASSERT_EQ(pcl::io::savePCDFileASCII(dir.file("i.pcd"), no_xyz), 0);
  EXPECT_THROW(readPcdFile(dir.file("i.pcd")), std::runtime_error);
}

TEST(PcdFile, AHeaderClaimingMorePointsThanTheFileHoldsIsRefusedBeforeReading) {
  // ~200 bytes claiming a billion points: PCL would allocate 12 GB before reading
  // the data (in every encoding). A header whose points fit is still read.
  TempDir dir;
  for (const std::string data : {"ascii", "binary", "binary_compressed"}) {
    const std::string path = dir.file("huge-" + data + ".pcd");
    std::ofstream(path) << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                           "COUNT 1 1 1\nWIDTH 1000000000\nHEIGHT 1\n"
                           "VIEWPOINT 0 0 1 1 0 0 0\nPOINTS 1000000000\nDATA "
                        << data << "\n0.1 0.2 0.3\n";
    try {
      readPcdFile(path);
      FAIL() << data << ": no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("claims 1000000000 points"), std::string::npos)
          << e.what();
    }
  }
  const std::string ok = dir.file("one.pcd");
  std::ofstream(ok) << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                       "COUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\n"
                       "DATA ascii\n0.1 0.2 0.3\n";
  const PcdCloud one = readPcdFile(ok);
  ASSERT_EQ(one.points.cols(), 1);
  EXPECT_FLOAT_EQ(one.points(2, 0), 0.3f);
}

TEST(PcdFile, SizeAndCountOutsideTheFormatAreRefusedBeforePclReads) {
  // The fuzzer's finds (tests/fuzz/corpus/pcd/crash-*): PCL took COUNT -1 as unsigned and its
  // binary reader ran off the file (SEGV); COUNT 0 ran out of memory; SIZE 3 is no type.
  TempDir dir;
  const std::string points(36, '\0');  // three points of three float32 zeros
  for (const std::string& bad :
       {std::string("SIZE 4 4 4\nCOUNT 1 1 -1"), std::string("SIZE 4 4 4\nCOUNT 0 1 1"),
        std::string("SIZE 3 4 4\nCOUNT 1 1 1")}) {
    const std::string path = dir.file("bad.pcd");
    std::ofstream(path) << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\n"
                        << bad << "\nTYPE F F F\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA binary\n"
                        << points;
    try {
      readPcdFile(path);
      FAIL() << bad << ": no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(
          std::string(e.what()).find(bad.find("SIZE 3") == 0 ? "SIZE values" : "COUNT values"),
          std::string::npos)
          << e.what();
    }
  }
}

TEST(CloudFilter, RangeAndWorldBoxKeepExactlyThePointsInside) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  Eigen::Matrix3Xf p(3, 2000);
  for (Eigen::Index i = 0; i < p.cols(); ++i) p.col(i) << u(rng), u(rng), u(rng);
  p(0, 7) = std::numeric_limits<float>::quiet_NaN();
  const Isometry3 w_T_s = somePose();
  CloudFilterConfig c;
  c.min_range = 0.5;
  c.max_range = 2.5;
  c.crop_box = true;
  c.box_min = Vector3(-1.0, -1.5, -0.5);
  c.box_max = Vector3(1.5, 1.0, 1.0);
  CloudFilter filter(c);
  const Eigen::Matrix3Xf& kept = filter.filter(p, w_T_s);
  // Brute force, in the same order (both filters keep the input order).
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < p.cols(); ++i) {
    if (!p.col(i).allFinite()) continue;
    const double r = p.col(i).cast<double>().norm();
    const Vector3 q = w_T_s * p.col(i).cast<double>();
    const bool in = r >= 0.5 && r <= 2.5 && (q.array() >= c.box_min.array()).all() &&
                    (q.array() <= c.box_max.array()).all();
    if (!in) continue;
    ASSERT_LT(k, kept.cols());
    EXPECT_EQ(kept.col(k), p.col(i));
    ++k;
  }
  EXPECT_EQ(k, kept.cols());
  EXPECT_GT(k, 50);
}

TEST(CloudFilter, VoxelGridGivesTheCentroidOfEachVoxel) {
  // Four points in each of 5 × 4 × 3 voxels of 0.1 m (offsets inside the voxel): one centroid
  // per voxel, at the mean of its four points.
  const double leaf = 0.1;
  const double off[4][3] = {
      {0.01, 0.02, 0.03}, {0.09, 0.05, 0.01}, {0.04, 0.08, 0.07}, {0.06, 0.01, 0.09}};
  Eigen::Matrix3Xf p(3, 5 * 4 * 3 * 4);
  Eigen::Index n = 0;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 4; ++j) {
      for (int k = 0; k < 3; ++k) {
        for (const auto& o : off) {
          p.col(n++) << static_cast<float>(1.0 + i * leaf + o[0]),
              static_cast<float>(j * leaf + o[1]), static_cast<float>(-0.2 + k * leaf + o[2]);
        }
      }
    }
  }
  CloudFilterConfig c;
  c.voxel_size = leaf;
  CloudFilter filter(c);
  const Eigen::Matrix3Xf& kept = filter.filter(p, Isometry3::Identity());
  ASSERT_EQ(kept.cols(), 5 * 4 * 3);
  const Eigen::Vector3d mean_off = (Eigen::Vector3d(off[0][0], off[0][1], off[0][2]) +
                                    Eigen::Vector3d(off[1][0], off[1][1], off[1][2]) +
                                    Eigen::Vector3d(off[2][0], off[2][1], off[2][2]) +
                                    Eigen::Vector3d(off[3][0], off[3][1], off[3][2])) /
                                   4.0;
  for (Eigen::Index v = 0; v < kept.cols(); ++v) {
    const Eigen::Vector3d q = kept.col(v).cast<double>();
    const Eigen::Vector3d local = q - Eigen::Vector3d(1.0, 0.0, -0.2);
    const Eigen::Vector3d cell = (local / leaf).array().floor().matrix();
    EXPECT_LT((local - cell * leaf - mean_off).norm(), 1e-5) << q.transpose();
  }
}

TEST(CloudFilter, RadiusOutlierRemovalDropsIsolatedPoints) {
  // A dense patch (2 cm spacing) and 30 points 0.3 m above it: only the patch survives.
  Eigen::Matrix3Xf p(3, 400 + 30);
  Eigen::Index n = 0;
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j) p.col(n++) << 0.02f * i, 0.02f * j, 1.0f;
  }
  for (int s = 0; s < 30; ++s) p.col(n++) << 0.013f * s, 0.2f, 0.7f;  // 1.3 cm apart, but a line
  CloudFilterConfig c;
  c.outlier_radius = 0.01;  // below the line's spacing: every line point is isolated
  c.outlier_min_neighbors = 2;
  CloudFilter filter(c);
  EXPECT_EQ(filter.filter(p, Isometry3::Identity()).cols(), 0);  // 2 cm patch spacing too
  c.outlier_radius = 0.025;  // patch points have ≥ 2 neighbours at 2 cm; line points 2 at 1.3 cm
  c.outlier_min_neighbors = 3;
  CloudFilter filter3(c);
  const Eigen::Matrix3Xf& kept = filter3.filter(p, Isometry3::Identity());
  EXPECT_EQ(kept.cols(), 400 - 4);  // the patch minus its corners (2 neighbours each)
  for (Eigen::Index i = 0; i < kept.cols(); ++i) EXPECT_FLOAT_EQ(kept(2, i), 1.0f);
}

TEST(CloudFilter, RejectsInconsistentSettings) {
  CloudFilterConfig c;
  c.min_range = 3.0;
  c.max_range = 2.0;
  EXPECT_THROW(CloudFilter{c}, std::invalid_argument);
  c = CloudFilterConfig{};
  c.crop_box = true;
  c.box_min = Vector3(1, 0, 0);
  c.box_max = Vector3(0, 1, 1);
  EXPECT_THROW(CloudFilter{c}, std::invalid_argument);
}

TEST(PcdFile, PcdToMapPathRecoversThePlaneTheFileWasMadeOf) {
  // A camera 0.8 m above a floor at z = 0.1 sees a grid of points; PCL writes them (in the
  // camera frame, with the camera pose as VIEWPOINT); the file is read, filtered and fused.
  TempDir dir;
  Isometry3 w_T_s = Isometry3::Identity();
  w_T_s.linear() = Eigen::AngleAxisd(M_PI, Vector3::UnitX()).toRotationMatrix();  // looking down
  w_T_s.translation() = Vector3(0.0, 0.0, 0.9);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int i = -40; i <= 40; ++i) {
    for (int j = -40; j <= 40; ++j) {
      const Vector3 p_w(0.011 * i + 0.003, 0.011 * j + 0.004, 0.1);
      const Vector3 p_s = w_T_s.inverse() * p_w;
      cloud.push_back(pcl::PointXYZ(static_cast<float>(p_s.x()), static_cast<float>(p_s.y()),
                                    static_cast<float>(p_s.z())));
    }
  }
  cloud.sensor_origin_ << w_T_s.translation().cast<float>(), 0.0f;
  cloud.sensor_orientation_ = Eigen::Quaternionf(w_T_s.linear().cast<float>());
  const std::string path = dir.file("floor.pcd");
  ASSERT_EQ(pcl::io::savePCDFileBinary(path, cloud), 0);

  const PcdCloud read = readPcdFile(path);
  CloudFilterConfig fc;
  fc.voxel_size = 0.02;
  CloudFilter filter(fc);
  const Eigen::Matrix3Xf& points = filter.filter(read.points, read.viewpoint);
  ElevationMap map(MapConfig{});
  const ElevationFusion fusion;
  const FuseStats st = fusion.fuse(map, points, read.viewpoint, SensorNoiseModel{}, nullptr, 0.0);
  EXPECT_GT(st.in_map, 1000);
  const GridGeometry g = map.geometry();
  Layer h(g.nx, g.ny);
  fusion.exportLayer(map, FusedLayer::kElevation, 0.0, h.data());
  int known = 0;
  for (int i = 0; i < h.size(); ++i) {
    if (std::isnan(h(i))) continue;
    ++known;
    EXPECT_NEAR(h(i), 0.1, 1e-5);
  }
  EXPECT_GT(known, 1500);
}

}  // namespace
}  // namespace stride::map
