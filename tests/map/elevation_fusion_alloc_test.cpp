// Fusing a cloud, exporting the layers and self-filtering a cloud allocate nothing once the map
// and the filter exist: malloc itself is
// interposed (forwarding to glibc's __libc_malloc) and counted while fuse/exportLayer run, which
// catches operator new, std containers and Eigen's heap in every library of the process.
#include <atomic>
#include <cstdlib>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "stride/map/elevation_fusion.hpp"
#include "stride/map/robot_self_filter.hpp"

extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* __libc_calloc(std::size_t n, std::size_t size);
extern "C" void* __libc_realloc(void* p, std::size_t size);

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

extern "C" void* malloc(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t n, std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
  return __libc_realloc(p, size);
}

namespace stride::map {
namespace {

TEST(ElevationFusionAllocation, FuseAndExportAllocateNothing) {
  // The counter sees allocations inside libstride: building a map allocates its layers.
  g_allocations = 0;
  g_counting = true;
  { const ElevationMap probe(MapConfig{}); }
  g_counting = false;
  ASSERT_GE(g_allocations.load(), 4);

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

  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < 5; ++k) {
    map.moveTo(Position(0.01 * k, 0.0));
    fusion.fuse(map, cloud, w_T_s, SensorNoiseModel{}, &pose_cov, 0.05 * k);
    for (FusedLayer l : {FusedLayer::kElevation, FusedLayer::kVariance, FusedLayer::kUpperBound,
                         FusedLayer::kLowerBound, FusedLayer::kLastUpdate}) {
      fusion.exportLayer(map, l, 0.05 * k, out.data());
    }
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
}

TEST(RobotSelfFilterAllocation, FilterAllocatesNothingAfterReserve) {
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

  g_allocations = 0;
  g_counting = true;
  Eigen::Index kept = 0;
  for (int k = 0; k < 5; ++k) {
    kept += filter.filter(cloud.leftCols(20000 - k), Isometry3::Identity(), w_T_body).cols();
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_GT(kept, 0);
  EXPECT_GT(filter.lastRemoved(), 0);
}

}  // namespace
}  // namespace stride::map
