// Hole filling with cv::inpaint: holes inside a tilted plane (round, long, at the border,
// scattered) are filled to the plane's height within 1 mm by both methods — the closed form is
// the plane itself — and known cells stay bit-identical. A characterization test shows why the
// residual scheme is needed: OpenCV 4.6's inpaint on raw float heights misses the plane by mm–cm.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <opencv2/core.hpp>
#include <opencv2/photo.hpp>

#include "map_test_constants.hpp"
#include "stride/map/elevation_inpainting.hpp"

namespace stride::map {
namespace {

using testing::kNaN;
using testing::kRes;

double plane(int ix, int iy) {
  return 0.4 + 0.25 * (ix + 0.5) * kRes - 0.15 * (iy + 0.5) * kRes;
}

// A 125 × 125 tilted plane with a round hole (r = 0.2 m), a long strip, a hole at the map's
// corner and 5 % scattered empty cells.
Layer planeWithHoles() {
  Layer h(125, 125);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int iy = 0; iy < 125; ++iy) {
    for (int ix = 0; ix < 125; ++ix) {
      h(ix, iy) = static_cast<float>(plane(ix, iy));
      const bool round = std::hypot(ix - 60, iy - 70) < 10;
      const bool strip = ix >= 20 && ix < 50 && iy >= 20 && iy < 26;
      const bool corner = ix < 12 && iy > 110;
      if (round || strip || corner || u(rng) < 0.05) h(ix, iy) = kNaN;
    }
  }
  return h;
}

TEST(ElevationInpainting, HolesInAPlaneAreFilledToThePlaneWithin1mm) {
  const Layer h = planeWithHoles();
  int holes = 0;
  for (int i = 0; i < h.size(); ++i) holes += std::isnan(h(i));
  for (InpaintMethod method : {InpaintMethod::kTelea, InpaintMethod::kNavierStokes}) {
    for (double radius : {0.02, 0.06, 0.1}) {
      InpaintConfig config;
      config.method = method;
      config.radius = radius;
      config.max_distance = 0.0;      // fill everything,
      config.fill_open_holes = true;  // also the holes at the map's border
      ElevationInpainter inpainter(config);
      Layer filled;
      EXPECT_EQ(inpainter.compute(h, kRes, filled), holes);
      double worst = 0.0;
      for (int iy = 0; iy < 125; ++iy) {
        for (int ix = 0; ix < 125; ++ix) {
          if (std::isnan(h(ix, iy))) {
            worst = std::max(worst, std::abs(filled(ix, iy) - plane(ix, iy)));
          } else {
            ASSERT_EQ(filled(ix, iy), h(ix, iy));  // known cells untouched
          }
        }
      }
      std::printf("%s r %.2f: largest error %.2e m over %d filled cells\n",
                  method == InpaintMethod::kTelea ? "Telea" : "NS", radius, worst, holes);
      EXPECT_LT(worst, 1e-3);
      EXPECT_LT(worst, 1e-5);  // in fact float precision
    }
  }
}

TEST(ElevationInpainting, RawOpenCvInpaintOfFloatMetresMissesThePlane) {
  // Characterizes OpenCV 4.6 (the reason for the residual scheme; if this starts failing, the
  // scheme may no longer be needed, but it stays correct).
  const Layer h = planeWithHoles();
  cv::Mat src(125, 125, CV_32F), mask(125, 125, CV_8U);
  for (int iy = 0; iy < 125; ++iy) {
    for (int ix = 0; ix < 125; ++ix) {
      const bool hole = std::isnan(h(ix, iy));
      src.at<float>(iy, ix) = hole ? 0.0f : h(ix, iy);
      mask.at<std::uint8_t>(iy, ix) = hole ? 255 : 0;
    }
  }
  for (int flag : {cv::INPAINT_TELEA, cv::INPAINT_NS}) {
    cv::Mat dst;
    cv::inpaint(src, mask, dst, 3, flag);
    double worst = 0.0;
    for (int iy = 0; iy < 125; ++iy) {
      for (int ix = 0; ix < 125; ++ix) {
        if (mask.at<std::uint8_t>(iy, ix)) {
          worst = std::max(worst, std::abs(dst.at<float>(iy, ix) - plane(ix, iy)));
        }
      }
    }
    std::printf("raw cv::inpaint %s: largest error %.3f m\n",
                flag == cv::INPAINT_TELEA ? "Telea" : "NS", worst);
    EXPECT_GT(worst, 1e-3);
  }
}

TEST(ElevationInpainting, OnCurvedGroundTheInpaintedResidualImprovesOnThePlane) {
  // A bump (curved everywhere) with a round hole: the fill must follow the curvature better
  // than the least-squares plane through the hole's surroundings (what the residual scheme adds
  // to it is cv::inpaint's work). Inpainting interpolates from the border and cannot invent
  // the cap inside: its error stays below the bump's sag over the hole, κ r²/2 with
  // κ = 0.1 m / (0.25 m)² at the top and r = 0.12 m, i.e. 1.15 cm.
  auto bump = [](int ix, int iy) {
    const double x = (ix + 0.5) * kRes - 0.6, y = (iy + 0.5) * kRes - 0.6;
    return 0.1 * std::exp(-(x * x + y * y) / (2 * 0.25 * 0.25)) + 0.1 * x;
  };
  Layer h(60, 60);
  for (int iy = 0; iy < 60; ++iy) {
    for (int ix = 0; ix < 60; ++ix) {
      h(ix, iy) = std::hypot(ix - 36, iy - 30) < 6 ? kNaN : static_cast<float>(bump(ix, iy));
    }
  }
  // The plane through the known cells within 6 cells of the hole (the inpainter's ring).
  Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (int iy = 0; iy < 60; ++iy) {
    for (int ix = 0; ix < 60; ++ix) {
      const double d = std::hypot(ix - 36, iy - 30);
      if (std::isnan(h(ix, iy)) || d > 6 + 6) continue;
      const Eigen::Vector3d a(1.0, ix, iy);
      N += a * a.transpose();
      rhs += a * bump(ix, iy);
    }
  }
  const Eigen::Vector3d c = N.ldlt().solve(rhs);
  for (InpaintMethod method : {InpaintMethod::kTelea, InpaintMethod::kNavierStokes}) {
    InpaintConfig config;
    config.method = method;
    ElevationInpainter inpainter(config);
    Layer filled;
    inpainter.compute(h, kRes, filled);
    double se_fill = 0, se_plane = 0, worst = 0;
    int n = 0;
    for (int iy = 0; iy < 60; ++iy) {
      for (int ix = 0; ix < 60; ++ix) {
        if (!std::isnan(h(ix, iy))) continue;
        const double e = filled(ix, iy) - bump(ix, iy);
        se_fill += e * e;
        se_plane += std::pow(c(0) + c(1) * ix + c(2) * iy - bump(ix, iy), 2);
        worst = std::max(worst, std::abs(e));
        ++n;
      }
    }
    std::printf("bump: rms error of the fill %.2e m, of the ring plane %.2e m, largest %.2e m\n",
                std::sqrt(se_fill / n), std::sqrt(se_plane / n), worst);
    EXPECT_LT(se_fill, 0.5 * se_plane);
    EXPECT_LT(worst, 0.5 * (0.1 / (0.25 * 0.25)) * 0.12 * 0.12);
  }
}

TEST(ElevationInpainting, CellsFarFromDataStayUnknown) {
  // Known cells only in the left 40 columns: with max_distance 0.2 m (10 cells) the next 10
  // columns are filled, the rest stays NaN.
  Layer h = Layer::Constant(80, 30, kNaN);
  for (int iy = 0; iy < 30; ++iy) {
    for (int ix = 0; ix < 40; ++ix) h(ix, iy) = static_cast<float>(plane(ix, iy));
  }
  InpaintConfig config;
  config.max_distance = 0.2;
  config.fill_open_holes = true;  // the unknown half reaches the border
  ElevationInpainter inpainter(config);
  Layer filled;
  EXPECT_EQ(inpainter.compute(h, kRes, filled), 10 * 30);
  for (int iy = 0; iy < 30; ++iy) {
    for (int ix = 40; ix < 80; ++ix) {
      EXPECT_EQ(std::isnan(filled(ix, iy)), ix >= 50) << ix;
      if (ix < 50) {
        EXPECT_NEAR(filled(ix, iy), plane(ix, iy), 1e-3);  // the plane continues
      }
    }
  }
}

TEST(ElevationInpainting, OnlyEnclosedHolesAreFilledByDefault) {
  // Data in a disc of radius 20 cells with two holes inside it and the unseen outside: the
  // holes are filled, the outside (it reaches the border) is not — also not a notch from the
  // outside into the disc.
  Layer h = Layer::Constant(60, 60, kNaN);
  for (int iy = 0; iy < 60; ++iy) {
    for (int ix = 0; ix < 60; ++ix) {
      if (std::hypot(ix - 30, iy - 30) < 20) h(ix, iy) = static_cast<float>(plane(ix, iy));
    }
  }
  for (int iy = 25; iy < 30; ++iy) {
    for (int ix = 25; ix < 30; ++ix) h(ix, iy) = kNaN;  // enclosed, 25 cells
  }
  h(40, 40) = kNaN;                                   // enclosed, 1 cell
  for (int ix = 45; ix < 60; ++ix) h(ix, 30) = kNaN;  // a notch open to the outside
  ElevationInpainter inpainter;
  Layer filled;
  EXPECT_EQ(inpainter.compute(h, kRes, filled), 26);
  EXPECT_NEAR(filled(27, 27), plane(27, 27), 1e-5);
  EXPECT_NEAR(filled(40, 40), plane(40, 40), 1e-5);
  EXPECT_TRUE(std::isnan(filled(46, 30)));
  EXPECT_TRUE(std::isnan(filled(5, 5)));
}

TEST(ElevationInpainting, HoleAtAStepStaysBetweenTheLevels) {
  // A hole across a 15 cm step: every filled height lies between the two levels.
  Layer h(60, 40);
  for (int iy = 0; iy < 40; ++iy) {
    for (int ix = 0; ix < 60; ++ix) {
      h(ix, iy) = ix < 30 ? 0.0f : 0.15f;
      if (std::hypot(ix - 30, iy - 20) < 8) h(ix, iy) = kNaN;
    }
  }
  ElevationInpainter inpainter;
  Layer filled;
  EXPECT_GT(inpainter.compute(h, kRes, filled), 150);
  for (int i = 0; i < h.size(); ++i) {
    EXPECT_GE(filled(i), -0.01f);
    EXPECT_LE(filled(i), 0.16f);
  }
}

TEST(ElevationInpainting, MapsWithoutHolesOrWithoutDataPassThrough) {
  ElevationInpainter inpainter;
  Layer filled;
  const Layer full = Layer::Constant(10, 10, 0.3f);
  EXPECT_EQ(inpainter.compute(full, kRes, filled), 0);
  EXPECT_EQ(filled, full);
  const Layer empty = Layer::Constant(10, 10, kNaN);
  EXPECT_EQ(inpainter.compute(empty, kRes, filled), 0);
  for (int i = 0; i < filled.size(); ++i) EXPECT_TRUE(std::isnan(filled(i)));
  EXPECT_THROW(ElevationInpainter(InpaintConfig{InpaintMethod::kTelea, 0.0, 0.3, false}),
               std::invalid_argument);
}

}  // namespace
}  // namespace stride::map
