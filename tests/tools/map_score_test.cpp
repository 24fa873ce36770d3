// The map-score binary run as a child process: on a map written here from an analytic step the
// output carries every layer (the incoming ones cut to the sub-map, the ten map-score adds),
// flat cells score 1 − u/u_crit exactly (Eq. 2.1 with the bounds' uncertainty as the only term)
// and step-edge cells score below the threshold; behind map-fuse on a walking robot it replaces
// every map; --png writes pictures OpenCV's own PNG decoder reads back with the thesis' colours;
// and malformed input exits 65 with one line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>

#include <opencv2/imgcodecs.hpp>

#include "map_streams.hpp"
#include "stride/map/map_layers.hpp"
#include "stride/map/map_render.hpp"

namespace stride {
namespace {

using test::expectMalformed;
using test::ProcessResult;
using test::writeFile;

// A 2 m × 1.2 m map at 2 cm of a floor with a step of 15 cm at x = 1 m (cell column 50),
// variance 1e-6 m² and bounds ±2 mm; two unknown cells inside the floor (a hole to fill).
constexpr double kStepX = 1.0, kStepHeight = 0.15, kHalfBand = 0.002;
GridGeometry stepGeometry() {
  GridGeometry g;
  g.resolution = 0.02;
  g.nx = 100;
  g.ny = 60;
  g.origin = Position(0.0, 0.0);
  return g;
}

io::Frame stepMap(double stamp = 0.5, std::uint64_t seq = 50) {
  const GridGeometry g = stepGeometry();
  const std::size_t n = std::size_t(g.nx) * g.ny;
  std::vector<float> h(n), var(n, 1e-6f), up(n), lo(n), last(n, 0.25f), extra(n);
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      const std::size_t i = ix + std::size_t(g.nx) * iy;
      const double x = g.centerOf(Index(ix, iy)).x();
      h[i] = static_cast<float>(x >= kStepX ? kStepHeight : 0.0);
      up[i] = h[i] + static_cast<float>(kHalfBand);
      lo[i] = h[i] - static_cast<float>(kHalfBand);
      extra[i] = static_cast<float>(i);
    }
  }
  for (std::size_t i : {std::size_t(20 + 100 * 30), std::size_t(21 + 100 * 30)}) {
    h[i] = var[i] = up[i] = lo[i] = last[i] = std::numeric_limits<float>::quiet_NaN();
  }
  // Deliberately not sorted: the output must be.
  return test::elevationMapFrame(stamp, seq, g,
                                 {{"variance", var},
                                  {"elevation", h},
                                  {"upper_bound", up},
                                  {"lower_bound", lo},
                                  {"last_update", last},
                                  {"my_layer", extra}});
}

std::vector<io::Frame> mapsOf(const std::vector<io::Frame>& frames) {
  std::vector<io::Frame> maps;
  for (const io::Frame& f : frames) {
    if (f.type() == fb::Payload::ElevationMap) maps.push_back(f);
  }
  return maps;
}

void expectOneLine(const ProcessResult& r, int status, const std::string& reason) {
  EXPECT_EQ(r.status, status) << r.err;
  const auto lines = r.errLines();
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind("map-score: ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(reason), std::string::npos) << lines[0];
}

TEST(MapScore, ReplacesTheMapWithEveryLayerAndScoresTheStep) {
  const io::Frame in_map = stepMap();
  const io::Frame state = test::robotStateFrame(0.5, 50, Vector3(0.9, 0.6, 0.5));
  const ProcessResult r = test::mapScore({}, test::binaryStream({in_map, state}));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto out = test::decode(r.out);
  ASSERT_EQ(out.size(), 2u);
  const io::Frame& m = out[0];
  ASSERT_EQ(m.type(), fb::Payload::ElevationMap);
  EXPECT_EQ(m.source(), "map-score");
  EXPECT_EQ(m.stamp(), 0.5);
  EXPECT_EQ(m.seq(), 50u);
  EXPECT_EQ(test::bytesOf(out[1]), test::bytesOf(state));
  // Every layer, sorted by name (the schema's key).
  std::vector<std::string> names;
  for (const fb::MapLayer* l : *m.payload<fb::ElevationMap>()->layers())
    names.push_back(l->name()->str());
  const std::vector<std::string> expected = {"curvature",   "elevation",   "elevation_inpainted",
                                             "last_update", "lower_bound", "my_layer",
                                             "normal_x",    "normal_y",    "normal_z",
                                             "roughness",   "score",       "score_binary",
                                             "slope",       "uncertainty", "upper_bound",
                                             "variance"};
  EXPECT_EQ(names, expected);
  // No sub-map configured: the whole map, the incoming layers unchanged.
  const GridGeometry g = test::geometryOf(m);
  EXPECT_EQ(g.nx, 100);
  EXPECT_EQ(g.ny, 60);
  for (const char* name :
       {"elevation", "variance", "upper_bound", "lower_bound", "last_update", "my_layer"}) {
    const auto a = test::layerOf(m, name), b = test::layerOf(in_map, name);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_TRUE(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i]))) << name << i;
    }
  }
  const auto filled = test::layerOf(m, "elevation_inpainted");
  const auto score = test::layerOf(m, "score");
  const auto binary = test::layerOf(m, "score_binary");
  const auto slope = test::layerOf(m, "slope");
  const auto nz = test::layerOf(m, "normal_z");
  const auto unc = test::layerOf(m, "uncertainty");
  // The hole in the floor is filled to the floor's height.
  EXPECT_NEAR(filled[20 + 100 * 30], 0.0, 1e-3);
  EXPECT_NEAR(filled[21 + 100 * 30], 0.0, 1e-3);
  // Flat cells farther from the step (and the border) than the 5 cm disc reaches: slope 0,
  // n_z = 1, and the score of Eq. 2.1 with only the uncertainty term, 1 − 0.5 (2 · 2 mm) / 0.1 m.
  const double flat_score = 1.0 - 0.5 * 2.0 * kHalfBand / 0.1;
  int flat = 0, edge = 0;
  for (int iy = 3; iy < g.ny - 3; ++iy) {
    for (int ix = 3; ix < g.nx - 3; ++ix) {
      const std::size_t i = ix + std::size_t(g.nx) * iy;
      const double x = g.centerOf(Index(ix, iy)).x();
      if (std::abs(x - kStepX) > 0.08 && std::abs(ix - 20.5) > 4) {
        ++flat;
        EXPECT_NEAR(slope[i], 0.0, 1e-5);
        EXPECT_NEAR(nz[i], 1.0, 1e-6);
        EXPECT_NEAR(unc[i], 2.0 * kHalfBand, 1e-6);
        EXPECT_NEAR(score[i], flat_score, 1e-5);
        EXPECT_EQ(binary[i], 1.0f);
      }
      if (std::abs(x - kStepX) < 0.02) {  // the cell columns on either side of the edge
        ++edge;
        EXPECT_LT(score[i], 0.5) << "x = " << x;
        EXPECT_EQ(binary[i], 0.0f);
      }
    }
  }
  EXPECT_GT(flat, 3000);
  EXPECT_EQ(edge, 2 * (g.ny - 6));
}

TEST(MapScore, ConfigSetsTheSubMapAndTheScore) {
  test::ScratchDir dir;
  const std::string config = dir.file("score.yaml");
  // A 0.6 m × 0.4 m sub-map around the robot at (0.5, 0.3): cells (10..39, 5..24) of the map.
  // Threshold above the flat score: every cell is unsafe.
  writeFile(config,
            "submap_length_x: 0.6\nsubmap_length_y: 0.4\nnormal_radius: 0.06\n"
            "inpaint: {method: telea, radius: 0.04}\nscore:\n  threshold: 0.99\n");
  const ProcessResult r = test::mapScore(
      {"--config", config},
      test::binaryStream({stepMap(), test::robotStateFrame(0.5, 50, Vector3(0.51, 0.31, 0.5))}));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto maps = mapsOf(test::decode(r.out));
  ASSERT_EQ(maps.size(), 1u);
  const GridGeometry g = test::geometryOf(maps[0]);
  EXPECT_EQ(g.nx, 30);
  EXPECT_EQ(g.ny, 20);
  EXPECT_NEAR(g.origin.x(), 10 * 0.02, 1e-12);
  EXPECT_NEAR(g.origin.y(), 5 * 0.02, 1e-12);
  const auto extra = test::layerOf(maps[0], "my_layer");
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      EXPECT_EQ(extra[ix + g.nx * iy], static_cast<float>((ix + 10) + 100 * (iy + 5)));
    }
  }
  for (float b : test::layerOf(maps[0], "score_binary")) {
    if (!std::isnan(b)) {
      EXPECT_EQ(b, 0.0f);
    }
  }
}

TEST(MapScore, BehindMapFuseEveryMapIsScoredOnceAndTheRunIsDeterministic) {
  test::WalkSpec walk;
  walk.spacing = 0.015;
  const std::string fused_stream = [&] {
    const ProcessResult fused = test::mapFuse({}, test::binaryStream(test::walkOverStep(walk)));
    EXPECT_EQ(fused.status, 0) << fused.err;
    return fused.out;
  }();
  const auto fused = test::decode(fused_stream);
  const ProcessResult r = test::mapScore({}, fused_stream);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(test::mapScore({}, fused_stream).out, r.out);
  const auto out = test::decode(r.out);
  // The same frames in the same order, each map replaced by its scored version.
  ASSERT_EQ(out.size(), fused.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (fused[i].type() == fb::Payload::ElevationMap) {
      EXPECT_EQ(out[i].type(), fb::Payload::ElevationMap);
      EXPECT_EQ(out[i].source(), "map-score");
      EXPECT_EQ(out[i].stamp(), fused[i].stamp());
    } else {
      EXPECT_EQ(test::bytesOf(out[i]), test::bytesOf(fused[i])) << i;
    }
  }
  // The last map: cells at the step's edge are unsafe, flat cells away from it safe.
  const io::Frame& m = mapsOf(out).back();
  const GridGeometry g = test::geometryOf(m);
  const auto score = test::layerOf(m, "score");
  const auto h = test::layerOf(m, "elevation");
  int edge = 0, edge_low = 0, flat = 0, flat_safe = 0;
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      const std::size_t i = ix + std::size_t(g.nx) * iy;
      if (std::isnan(score[i]) || std::isnan(h[i])) continue;
      const double x = g.centerOf(Index(ix, iy)).x();
      if (std::abs(x - walk.world.step_x) < 0.02) {
        ++edge;
        edge_low += score[i] < 0.5;
      } else if (std::abs(x - walk.world.step_x) > 0.1) {
        ++flat;
        flat_safe += score[i] >= 0.5;
      }
    }
  }
  EXPECT_GT(edge, 40);
  EXPECT_EQ(edge_low, edge);
  EXPECT_GT(flat, 1000);
  EXPECT_GT(flat_safe, 0.95 * flat) << flat_safe << " of " << flat;
}

TEST(MapScore, PngPicturesDecodeWithTheThesisColours) {
  test::ScratchDir dir;
  const std::string input = test::binaryStream(
      {stepMap(0.5, 50), test::robotStateFrame(0.5, 50, Vector3(1, 0.6, 0.5)), stepMap(0.55, 55),
       test::robotStateFrame(0.55, 55, Vector3(1, 0.6, 0.5))});
  const std::string one = dir.file("step.png");
  const ProcessResult r =
      test::mapScore({"--png", one, "--layer", "elevation,score_binary"}, input);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(mapsOf(test::decode(r.out)).size(), 2u);  // the stream is written as always
  const cv::Mat image = cv::imread(one, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  // Two tiles side by side, each a map of ≥ 360 px along its longer side (100 cells: 4 px
  // a cell), with room for a title, a colour bar and a scale bar.
  EXPECT_GE(image.cols, 2 * 400);
  EXPECT_GT(image.rows, 60 * 4);
  // score_binary in Fig. 2.3's colours: safe red on the flat, unsafe pink at the edge.
  int safe = 0, unsafe = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b bgr = image.at<cv::Vec3b>(y, x);
      const std::array<std::uint8_t, 3> rgb = {bgr[2], bgr[1], bgr[0]};
      safe += rgb == map::kSafeRgb;
      unsafe += rgb == map::kUnsafeRgb;
    }
  }
  EXPECT_GT(safe, 10 * unsafe);
  EXPECT_GT(unsafe, 1000);

  // %03d: one picture per scored map.
  const ProcessResult each =
      test::mapScore({"--png", dir.file("map-%03d.png"), "--layer", "score"}, input);
  ASSERT_EQ(each.status, 0) << each.err;
  for (const char* name : {"map-000.png", "map-001.png"}) {
    EXPECT_FALSE(cv::imread(dir.file(name), cv::IMREAD_COLOR).empty()) << name;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("map-002.png")));

  expectOneLine(test::mapScore({"--png", dir.file("x.png"), "--layer", "nope"}, input), 64,
                "--layer nope: the map has no such layer");
  expectOneLine(test::mapScore({"--png", dir.file("%d-%d.png")}), 64, "at most one %d");
  expectOneLine(test::mapScore({"--layer", "score"}), 64, "go with --png");
  expectOneLine(test::mapScore({"--png", dir.file("none.png")}, ""), 0, "not written");
  expectOneLine(test::mapScore({"--png", dir.file("no/such/dir.png")}, input), 74, "cannot write");
}

TEST(MapScore, RefusesBadConfigsWithOneLine) {
  test::ScratchDir dir;
  int n = 0;
  const auto config = [&](const std::string& text) {
    const std::string path = dir.file("c" + std::to_string(n++) + ".yaml");
    writeFile(path, text);
    return path;
  };
  expectOneLine(test::mapScore({"--config", config("score:\n  treshold: 0.4\n")}), 64,
                "score.treshold: unknown key");
  expectOneLine(test::mapScore({"--config", config("inpaint:\n  method: magic\n")}), 64,
                "inpaint.method: expected navier_stokes or telea");
  expectOneLine(test::mapScore({"--config", config("score:\n  threshold: 2\n")}), 64, "threshold");
  expectOneLine(test::mapScore({"--config", config("normal_radius: 0\n")}), 64, "normal_radius");
  expectOneLine(test::mapScore({"--config", config("- a list\n")}), 64, "mapping");
  expectOneLine(test::mapScore({"--config", dir.file("missing.yaml")}), 66, "cannot read config");
}

std::string mapJson(const std::string& payload) {
  return "{\"stamp\":0.5,\"seq\":50,\"payload_type\":\"ElevationMap\",\"payload\":{" + payload +
         "}}\n";
}

TEST(MapScoreBadInput, EveryMalformedInputExitsWithOneLine) {
  const std::string good = test::binaryStream({stepMap()});
  expectMalformed("map-score", test::mapScore({}, good + good.substr(0, good.size() / 2)),
                  "truncated");
  std::mt19937 rng(11);
  for (int trial = 0; trial < 3; ++trial) {
    std::string noise(100 + rng() % 400, '\0');
    for (char& c : noise) c = static_cast<char>(rng());
    noise[0] = 'r';
    const ProcessResult r = test::mapScore({}, good + noise);
    expectMalformed("map-score", r, "frame 1 at byte " + std::to_string(good.size()));
  }
  expectMalformed("map-score",
                  test::mapScore({},
                                 "{\"payload_type\":\"PointCloud\",\"payload\":{\"points\":"
                                 "[0,0,1,0,NaN,1]}}\n"),
                  "NaN at payload.points[4]");
  const std::string layer6 = "\"layers\":[{\"name\":\"elevation\",\"data\":[0,0,0,0,0,0]}]";
  expectMalformed("map-score",
                  test::mapScore({}, mapJson("\"resolution\":0.02,\"nx\":3,\"ny\":3," + layer6)),
                  "nx * ny = 9");
  expectMalformed(
      "map-score",
      test::mapScore({}, mapJson("\"resolution\":0.02,\"nx\":4000000000,\"ny\":4000000000")),
      "more than map-score's limit");
  expectMalformed("map-score",
                  test::mapScore({}, mapJson("\"resolution\":0.02,\"nx\":8192,\"ny\":4096")),
                  "33554432 cells");
  expectMalformed("map-score",
                  test::mapScore({}, mapJson("\"resolution\":0,\"nx\":3,\"ny\":2," + layer6)),
                  "payload.resolution must be > 0 (got 0)");
  expectMalformed("map-score",
                  test::mapScore({}, mapJson("\"resolution\":-0.02,\"nx\":3,\"ny\":2," + layer6)),
                  "payload.resolution must be > 0 (got -0.02)");
  expectMalformed("map-score",
                  test::mapScore({}, mapJson("\"resolution\":0.2,\"nx\":3,\"ny\":2," + layer6)),
                  "coarser than the normal radius");
  expectMalformed("map-score", test::mapScore({}, mapJson("\"resolution\":0.02,\"nx\":0,\"ny\":2")),
                  "without cells");
  expectMalformed("map-score",
                  test::mapScore({}, mapJson("\"resolution\":0.02,\"nx\":3,\"ny\":2,\"layers\":"
                                             "[{\"name\":\"variance\",\"data\":[0,0,0,0,0,0]}]")),
                  "without an elevation layer");
  expectMalformed("map-score",
                  test::mapScore({}, mapJson("\"resolution\":0.02,\"nx\":3,\"ny\":2,\"layers\":"
                                             "[{\"name\":\"elevation\",\"data\":[0,0,0,0,0,0]},"
                                             "{\"name\":\"elevation\",\"data\":[1,1,1,1,1,1]}]")),
                  "payload.layers[1] \"elevation\" is not after \"elevation\"");
}

}  // namespace
}  // namespace stride
