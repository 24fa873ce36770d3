// Terrain edge estimation (3.3.1): the grid traversal visits exactly the cells a densely sampled
// segment touches (reference: dense sampling), and the search finds the first unsafe cell, the
// end of the unsafe run and the edge directions of an axis-aligned strip at their analytic
// positions; runs shorter than the minimum (noise speckles) are skipped.
#include "stride/foothold/terrain_edge.hpp"

#include <cmath>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "foothold_test_util.hpp"
#include "stride/foothold/grid_line.hpp"

namespace stride::foothold {
namespace {

TEST(GridLine, VisitsTheCellsADenseSamplingTouches) {
  GridGeometry grid;
  grid.resolution = 0.05;
  grid.nx = 40;
  grid.ny = 30;
  grid.origin = Position(-1.0, -0.5);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(-1.3, 1.3), y(-0.8, 1.3);
  for (int trial = 0; trial < 150; ++trial) {
    const Position a(x(rng), y(rng)), b(x(rng), y(rng));
    std::set<std::pair<int, int>> visited;
    double last_out = 0.0;
    traverseGridLine(grid, a, b, [&](const Index& c, double s_in, double s_out) {
      visited.insert({c.x(), c.y()});
      EXPECT_LE(s_in, s_out + 1e-12);
      EXPECT_GE(s_in, last_out - 1e-12);  // in order along the segment
      last_out = s_out;
      // The visited part of the segment lies in the cell.
      const Position mid = a + 0.5 * (s_in + s_out) * (b - a).normalized();
      Index check;
      if (s_out - s_in > 1e-9 && grid.indexOf(mid, check)) {
        EXPECT_EQ(check.x(), c.x());
        EXPECT_EQ(check.y(), c.y());
      }
      return true;
    });
    std::set<std::pair<int, int>> sampled;
    constexpr int kSamples = 6000;
    for (int j = 0; j <= kSamples; ++j) {
      Index c;
      if (grid.indexOf(a + (b - a) * (static_cast<double>(j) / kSamples), c)) {
        sampled.insert({c.x(), c.y()});
      }
    }
    // Dense samples may miss a corner the segment only grazes, never the other way round.
    for (const auto& c : sampled) EXPECT_TRUE(visited.count(c)) << "trial " << trial;
    EXPECT_LE(visited.size(), sampled.size() + 2) << "trial " << trial;
  }
}

class StripMap : public ::testing::Test {
 protected:
  // 2 cm cells over [0, 2) x [-0.5, 0.5); unsafe for x in [0.60, 0.70).
  StripMap() : map_(0.02, 100, 50, 0.0, -0.5) { map_.unsafeStripX(0.60, 0.70); }
  test::TestMap map_;
};

TEST_F(StripMap, FindsTheEdgeTheRunsEndAndTheirNormals) {
  EdgeSearchSettings settings;
  const TerrainEdge edge =
      searchTerrainEdge(map_.view(), Position(0.41, 0.05), Position(0.64, 0.05), settings);
  ASSERT_TRUE(edge.found);
  EXPECT_NEAR(edge.edge.x(), 0.60, 1e-12);
  EXPECT_NEAR(edge.edge.y(), 0.05, 1e-12);
  EXPECT_NEAR(edge.edge_distance, 0.60 - 0.41, 1e-12);
  EXPECT_NEAR(edge.target_distance, 0.64 - 0.41, 1e-12);
  ASSERT_TRUE(edge.exit_found);
  EXPECT_NEAR(edge.exit.x(), 0.70, 1e-12);
  EXPECT_TRUE(edge.edge_normal.isApprox(Eigen::Vector2d(-1.0, 0.0)));
  EXPECT_TRUE(edge.exit_normal.isApprox(Eigen::Vector2d(1.0, 0.0)));
}

TEST_F(StripMap, ObliqueApproachGetsTheStripsNormalFromTheMap) {
  // Along a 30 degree line the entry point is on the strip boundary x = 0.6, and the normal is
  // the strip's (-x), not the search direction.
  const Position start(0.3, -0.2);
  const Eigen::Vector2d dir(std::cos(0.5236), std::sin(0.5236));
  const TerrainEdge edge =
      searchTerrainEdge(map_.view(), start, start + 0.4 * dir, EdgeSearchSettings{});
  ASSERT_TRUE(edge.found);
  EXPECT_NEAR(edge.edge.x(), 0.60, 1e-12);
  EXPECT_NEAR(edge.edge_distance, 0.3 / dir.x(), 1e-12);
  EXPECT_TRUE(edge.edge_normal.isApprox(Eigen::Vector2d(-1.0, 0.0)));
}

TEST_F(StripMap, TargetsShortOfTheEdgeSeeItOnlyWithinTheExtension) {
  EdgeSearchSettings settings;
  settings.extension = 0.05;
  // Target 4 cm before the edge: found through the extension.
  EXPECT_TRUE(searchTerrainEdge(map_.view(), {0.3, 0.0}, {0.56, 0.0}, settings).found);
  // Target 6 cm before: nothing within target + 5 cm.
  EXPECT_FALSE(searchTerrainEdge(map_.view(), {0.3, 0.0}, {0.54, 0.0}, settings).found);
  // No direction to search along.
  EXPECT_FALSE(searchTerrainEdge(map_.view(), {0.65, 0.0}, {0.65, 0.0}, settings).found);
}

TEST_F(StripMap, WideUnsafeRegionHasNoExitWithinTheSearch) {
  EdgeSearchSettings settings;
  settings.exit_search = 0.05;  // shorter than the 10 cm strip
  const TerrainEdge edge = searchTerrainEdge(map_.view(), {0.4, 0.0}, {0.65, 0.0}, settings);
  EXPECT_TRUE(edge.found);
  EXPECT_FALSE(edge.exit_found);
}

TEST_F(StripMap, RunsShorterThanTheMinimumAreSkippedAsNoise) {
  // A one-cell speckle at [0.50, 0.52) before the strip [0.60, 0.70). Taken as the edge, its
  // end (0.52) would be stepped over by w = 0.1 to 0.62: into the strip.
  map_.unsafeStripX(0.50, 0.52);
  EdgeSearchSettings settings;
  const TerrainEdge speckle = searchTerrainEdge(map_.view(), {0.41, 0.0}, {0.55, 0.0}, settings);
  ASSERT_TRUE(speckle.exit_found);
  EXPECT_NEAR(speckle.edge.x(), 0.50, 1e-12);
  EXPECT_NEAR(speckle.exit.x(), 0.52, 1e-12);
  settings.min_run_length = 0.03;
  const TerrainEdge edge = searchTerrainEdge(map_.view(), {0.41, 0.0}, {0.55, 0.0}, settings);
  ASSERT_TRUE(edge.found);  // the strip, within the 5 cm extension beyond the target
  EXPECT_NEAR(edge.edge.x(), 0.60, 1e-12);
  EXPECT_NEAR(edge.edge_distance, 0.60 - 0.41, 1e-12);
  ASSERT_TRUE(edge.exit_found);
  EXPECT_NEAR(edge.exit.x(), 0.70, 1e-12);
  EXPECT_TRUE(edge.edge_normal.isApprox(Eigen::Vector2d(-1.0, 0.0)));
  // A speckle under the foot itself is skipped the same way; nothing else on a short line.
  EXPECT_FALSE(searchTerrainEdge(map_.view(), {0.51, 0.0}, {0.53, 0.0}, settings).found);
  // The strip itself (10 cm) is longer than the minimum.
  settings.min_run_length = 0.09;
  EXPECT_NEAR(searchTerrainEdge(map_.view(), {0.53, 0.0}, {0.64, 0.0}, settings).edge.x(), 0.60,
              1e-12);
}

TEST(TerrainEdge, UnknownCellsCountAsConfigured) {
  test::TestMap map(0.02, 100, 20, 0.0, -0.2);
  map.forEachCell([&](std::size_t i, const Position& c) {
    if (c.x() > 0.5 && c.x() < 0.54) map.score[i] = std::numeric_limits<float>::quiet_NaN();
  });
  EdgeSearchSettings settings;
  settings.unknown_after_known_is_unsafe = false;
  EXPECT_FALSE(searchTerrainEdge(map.view(), {0.3, 0.0}, {0.7, 0.0}, settings).found);
  settings.unknown_is_unsafe = true;
  const TerrainEdge edge = searchTerrainEdge(map.view(), {0.3, 0.0}, {0.7, 0.0}, settings);
  ASSERT_TRUE(edge.found);
  EXPECT_NEAR(edge.edge.x(), 0.50, 1e-12);
  EXPECT_NEAR(edge.exit.x(), 0.54, 1e-12);
}

// The default: a hole in terrain seen up to its edge (the shadow of a gap) is unsafe; unknown
// cells before the first known one (never seen, behind the start pose) are not.
TEST(TerrainEdge, UnknownAfterKnownIsAHole) {
  test::TestMap map(0.02, 100, 20, 0.0, -0.2);
  map.forEachCell([&](std::size_t i, const Position& c) {
    if (c.x() < 0.2 || (c.x() > 0.5 && c.x() < 0.6)) {
      map.score[i] = std::numeric_limits<float>::quiet_NaN();
    }
  });
  const EdgeSearchSettings settings;  // unknown_after_known_is_unsafe by default
  const TerrainEdge hole = searchTerrainEdge(map.view(), {0.3, 0.0}, {0.7, 0.0}, settings);
  ASSERT_TRUE(hole.found);
  EXPECT_NEAR(hole.edge.x(), 0.50, 1e-12);
  ASSERT_TRUE(hole.exit_found);
  EXPECT_NEAR(hole.exit.x(), 0.60, 1e-12);
  EXPECT_TRUE(hole.edge_normal.isApprox(Eigen::Vector2d(-1.0, 0.0)));
  // From the never-seen strip into seen ground: nothing unsafe on the way.
  EXPECT_FALSE(searchTerrainEdge(map.view(), {0.05, 0.0}, {0.4, 0.0}, settings).found);
  // Backwards from seen ground into the never-seen strip: a hole too (seen up to its edge).
  const TerrainEdge back = searchTerrainEdge(map.view(), {0.45, 0.0}, {0.15, 0.0}, settings);
  ASSERT_TRUE(back.found);
  EXPECT_NEAR(back.edge.x(), 0.20, 1e-12);
}

}  // namespace
}  // namespace stride::foothold
