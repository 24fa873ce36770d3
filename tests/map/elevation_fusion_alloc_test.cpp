// Fusing a cloud, exporting the layers and self-filtering a cloud allocate nothing once the map
// and the filter exist: every heap allocation of the process is counted while fuse/exportLayer
// and the filter run (tests/support/allocation_counter.hpp).
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "stride/map/elevation_fusion.hpp"
#include "stride/map/robot_self_filter.hpp"

namespace stride::map {
namespace {

using stride::test::allocationCountingAvailable;
using stride::test::CountAllocations;

TEST(ElevationFusionAllocation, FuseAndExportAllocateNothing) {
  if (!allocationCountingAvailable()) GTEST_SKIP() << "a sanitizer interposes malloc";
  // The counter sees allocations inside libstride: building a map allocates its layers.
  {
    CountAllocations count;
    { const ElevationMap probe(MapConfig{}); }
    ASSERT_GE(count.stop(), 4);
  }

  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Eigen::Matrix3Xf cloud(3, 20000);
  for (Eigen::Index i = 0; i < cloud.cols(); ++i)
    cloud.col(i) << u(rng), u(rng), 1.5f + 0.01f * u(rng);
  Isometry3 w_T_s = Isometry3::Identity();
  w_T_s.linear() = Eigen::AngleAxisd(M_PI, Vector3::UnitX()).toRotationMatrix();
  w_T_s.translation() = Vector3(0.0, 0.0, 1.6);
  const Matrix6 pose_cov = 1e-6 * Matrix6::Identity();
  ElevationMap map(MapConfig{});
  const ElevationFusion fusion;
  Layer out(map.nx(), map.ny());

  CountAllocations count;
  for (int k = 0; k < 5; ++k) {
    map.moveTo(Position(0.01 * k, 0.0));
    fusion.fuse(map, cloud, w_T_s, SensorNoiseModel{}, &pose_cov, 0.05 * k);
    for (FusedLayer l : {FusedLayer::kElevation, FusedLayer::kVariance, FusedLayer::kUpperBound,
                         FusedLayer::kLowerBound, FusedLayer::kLastUpdate}) {
      fusion.exportLayer(map, l, 0.05 * k, out.data());
    }
  }
  EXPECT_EQ(count.stop(), 0);
}

TEST(RobotSelfFilterAllocation, FilterAllocatesNothingAfterReserve) {
  if (!allocationCountingAvailable()) GTEST_SKIP() << "a sanitizer interposes malloc";
  std::vector<robot::CollisionShape> shapes(17);
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    shapes[i].type = static_cast<robot::ShapeType>(i % 3);
    shapes[i].body = static_cast<int>(i % 5);
    shapes[i].size = Vector3(0.1, 0.1, 0.3);
    shapes[i].b_T_shape.translation() = Vector3(0.02 * static_cast<double>(i), 0.0, 0.0);
  }
  RobotSelfFilter filter(shapes);
  filter.reserve(20000);
  const std::vector<Isometry3> w_T_body(5, Isometry3::Identity());
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(-0.5f, 0.5f);
  Eigen::Matrix3Xf cloud(3, 20000);
  for (Eigen::Index i = 0; i < cloud.cols(); ++i) cloud.col(i) << u(rng), u(rng), u(rng);

  CountAllocations count;
  Eigen::Index kept = 0;
  for (int k = 0; k < 5; ++k) {
    kept += filter.filter(cloud.leftCols(20000 - k), Isometry3::Identity(), w_T_body).cols();
  }
  EXPECT_EQ(count.stop(), 0);
  EXPECT_GT(kept, 0);
  EXPECT_GT(filter.lastRemoved(), 0);
}

}  // namespace
}  // namespace stride::map
