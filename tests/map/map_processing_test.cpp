// map-score end to end on analytic maps: a 15 cm step's edge cells score below the threshold
// while flat cells score exactly 1 (Eq. 2.1, Eq. 2.2), the score is the closed form of Eq. 2.1 on
// hand-set measures, the uncertainty is upper − lower bound, and the sub-map is the map's own
// cells around the robot (compared through the wire-convention LayerView).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "map_test_constants.hpp"
#include "stride/map/map_processing.hpp"

namespace stride::map {
namespace {

using testing::kNaN;

GridGeometry grid(int nx, int ny, double res = 0.02) {
  GridGeometry g;
  g.resolution = res;
  g.nx = nx;
  g.ny = ny;
  g.origin = Position(-0.5, 0.3);
  return g;
}

TEST(FootholdScore, IsTheClosedFormOfEquations21And22) {
  const ScoreConfig c;  // defaults: weights 0.5, critical 0.7 rad, 20/m, 0.025 m, 0.1 m
  // Each measure at a tenth of its critical value: s = 1 − 4 · 0.5 · 0.1.
  EXPECT_NEAR(footholdScore(c, 0.07, 2.0, 0.0025, 0.01), 0.8, 1e-6);
  EXPECT_EQ(binaryScore(c, footholdScore(c, 0.07, 2.0, 0.0025, 0.01)), 1.0f);
  // Any one measure at its critical value alone puts the cell exactly at the threshold (the
  // defaults' convention: w = 1 − s_thresh); a little more makes it unsafe.
  EXPECT_NEAR(footholdScore(c, 0.7, 0.0, 0.0, 0.0), c.threshold, 1e-6);
  EXPECT_NEAR(footholdScore(c, 0.0, 20.0, 0.0, 0.0), c.threshold, 1e-6);
  EXPECT_NEAR(footholdScore(c, 0.0, 0.0, 0.025, 0.0), c.threshold, 1e-6);
  EXPECT_NEAR(footholdScore(c, 0.0, 0.0, 0.0, 0.1), c.threshold, 1e-6);
  EXPECT_EQ(binaryScore(c, footholdScore(c, 0.72, 0.0, 0.0, 0.0)), 0.0f);
  // A 20° incline (0.35 rad) with a little of each other measure stays safe.
  EXPECT_EQ(binaryScore(c, footholdScore(c, 0.35, 2.0, 0.003, 0.01)), 1.0f);
  // Past the critical sum: clamped to 0.
  EXPECT_EQ(footholdScore(c, 0.7, 20.0, 0.025, 0.1), 0.0f);
  EXPECT_EQ(binaryScore(c, 0.0f), 0.0f);
  // Exactly at the threshold counts as safe (ŝ = 1 if s ≥ s_thresh).
  EXPECT_EQ(binaryScore(c, 0.5f), 1.0f);
  EXPECT_EQ(binaryScore(c, 0.49999f), 0.0f);
  // Weights scale the terms.
  ScoreConfig w = c;
  w.slope_weight = 0.25;
  w.uncertainty_weight = 0.0;
  EXPECT_NEAR(footholdScore(w, 0.28, 0.0, 0.0, 1.0), 1.0 - 0.25 * 0.28 / 0.7, 1e-6);
  // A NaN uncertainty (no bounds) counts as unknown_uncertainty; a NaN measure makes s NaN.
  EXPECT_NEAR(footholdScore(c, 0.0, 0.0, 0.0, std::nan("")), 1.0 - 0.5 * 0.05 / 0.1, 1e-6);
  EXPECT_TRUE(std::isnan(footholdScore(c, std::nan(""), 0.0, 0.0, 0.0)));
  EXPECT_TRUE(std::isnan(binaryScore(c, kNaN)));
  ScoreConfig bad = c;
  bad.roughness_critical = 0.0;
  EXPECT_THROW(validate(bad), std::invalid_argument);
  bad = c;
  bad.threshold = 1.5;
  EXPECT_THROW(validate(bad), std::invalid_argument);
}

TEST(MapProcessing, StepEdgeCellsScoreBelowThresholdWhileFlatCellsScoreOne) {
  // A 15 cm step along x = x0 + 50 cells; the 5 cm disc reaches 2 cells across the edge.
  const GridGeometry g = grid(100, 60);
  Layer h(100, 60);
  for (int iy = 0; iy < 60; ++iy) {
    for (int ix = 0; ix < 100; ++ix) h(ix, iy) = ix < 50 ? 0.0f : 0.15f;
  }
  const Layer bounds_equal = h;  // zero uncertainty
  for (bool with_bounds : {false, true}) {
    MapProcessor processor;
    MapInput in{g, h.data(), with_bounds ? bounds_equal.data() : nullptr,
                with_bounds ? bounds_equal.data() : nullptr};
    const ProcessedLayers& out = processor.compute(in, Position(0.5, 0.9));
    ASSERT_EQ(out.geometry.nx, 100);
    const double thresh = processor.config().score.threshold;
    for (int iy = 0; iy < 60; ++iy) {
      for (int ix = 0; ix < 100; ++ix) {
        const float s = out.score(ix, iy), b = out.score_binary(ix, iy);
        if (ix <= 47 || ix >= 52) {  // the disc lies on one level
          EXPECT_EQ(s, 1.0f) << ix;
          EXPECT_EQ(b, 1.0f);
          EXPECT_LT(out.surface.slope(ix, iy), 1e-9);
        } else if (ix == 49 || ix == 50) {  // the cells at the edge
          EXPECT_LT(s, thresh) << ix;
          EXPECT_EQ(b, 0.0f);
        }
      }
    }
    std::printf(
        "step score by column 47…52: %.3f %.3f %.3f %.3f %.3f %.3f (slope %.2f rad at "
        "the edge)\n",
        out.score(47, 30), out.score(48, 30), out.score(49, 30), out.score(50, 30),
        out.score(51, 30), out.score(52, 30), out.surface.slope(49, 30));
    EXPECT_EQ(out.inpainted_cells, 0);
  }
}

TEST(MapProcessing, UncertaintyIsTheBoundsSpreadAndUnknownBoundsArePenalized) {
  const GridGeometry g = grid(40, 30);
  Layer h = Layer::Constant(40, 30, 0.2f), up = h, lo = h;
  up.array() += 0.01f;
  lo.array() -= 0.03f;
  h(20, 15) = kNaN;  // a hole: filled by inpainting, its bounds unknown
  up(20, 15) = lo(20, 15) = kNaN;
  MapProcessor processor;
  const ProcessedLayers& out =
      processor.compute(MapInput{g, h.data(), up.data(), lo.data()}, Position(0, 0));
  const ScoreConfig& c = processor.config().score;
  EXPECT_NEAR(out.uncertainty(5, 5), 0.04, 1e-6);
  EXPECT_NEAR(out.score(5, 5), 1.0 - c.uncertainty_weight * 0.04 / c.uncertainty_critical, 1e-6);
  EXPECT_EQ(out.inpainted_cells, 1);
  EXPECT_NEAR(out.elevation_inpainted(20, 15), 0.2, 1e-6);
  EXPECT_TRUE(std::isnan(out.uncertainty(20, 15)));
  EXPECT_NEAR(out.score(20, 15),
              1.0 - c.uncertainty_weight * c.unknown_uncertainty / c.uncertainty_critical, 1e-6);
}

TEST(MapProcessing, SubmapHoldsTheMapsCellsAroundTheRobot) {
  const GridGeometry g = grid(125, 125);
  Layer h(125, 125);
  for (int i = 0; i < h.size(); ++i) h(i) = static_cast<float>(i);  // every cell distinct
  ProcessingConfig config;
  config.submap_length_x = 1.0;
  config.submap_length_y = 0.6;
  MapProcessor processor(config);
  const LayerView source(g, h.data());
  // Inside, and near a corner (the window shifts to stay in the map).
  for (const Position& robot : {Position(0.71, 1.52), Position(-0.49, 2.75)}) {
    const ProcessedLayers& out = processor.compute(MapInput{g, h.data()}, robot);
    const GridGeometry& s = out.geometry;
    EXPECT_EQ(s.nx, 50);
    EXPECT_EQ(s.ny, 30);
    EXPECT_GE(s.origin.x(), g.origin.x() - 1e-12);
    EXPECT_LE(s.origin.y() + s.ny * s.resolution, g.origin.y() + g.ny * g.resolution + 1e-12);
    const LayerView sub(s, out.elevation_inpainted.data());
    for (int iy = 0; iy < s.ny; ++iy) {
      for (int ix = 0; ix < s.nx; ++ix) {
        const Position c = s.centerOf(Index(ix, iy));
        ASSERT_EQ(sub.at(Index(ix, iy)), source.atPosition(c));
      }
    }
    Index r(-1, -1);
    if (robot.x() > 0) {  // away from the border the robot's cell is the centre one
      ASSERT_TRUE(s.indexOf(robot, r));
      EXPECT_EQ(r.x(), s.nx / 2);
      EXPECT_EQ(r.y(), s.ny / 2);
    }
  }
  // Every wire name resolves to a layer of the sub-map's size.
  const ProcessedLayers& out = processor.compute(MapInput{g, h.data()}, Position(0, 1));
  for (std::string_view name : kProcessedLayerNames) {
    const Layer* l = out.find(name);
    ASSERT_NE(l, nullptr) << name;
    EXPECT_EQ(l->rows(), 50);
    EXPECT_EQ(l->cols(), 30);
  }
  EXPECT_EQ(out.find("elevation"), nullptr);
}

TEST(MapProcessing, RejectsInvalidInput) {
  ProcessingConfig config;
  config.normal_radius = 0.0;
  EXPECT_THROW(MapProcessor{config}, std::invalid_argument);
  MapProcessor processor;
  EXPECT_THROW(processor.compute(MapInput{grid(10, 10), nullptr}, Position(0, 0)),
               std::invalid_argument);
  const Layer h = Layer::Zero(10, 10);
  EXPECT_THROW(processor.compute(MapInput{grid(10, 10, 0.1), h.data()}, Position(0, 0)),
               std::invalid_argument);  // 5 cm disc below a 10 cm cell
}

}  // namespace
}  // namespace stride::map
