// The plan's time grid: the cost grid is the thesis' sampling, the ZMP grid an integer
// refinement of it (lib/motion/horizon.hpp).
#include "stride/motion/horizon.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace stride::motion {
namespace {

std::vector<Segment> segments(const std::vector<double>& durations) {
  std::vector<Segment> out;
  double t = 0.0;
  for (std::size_t k = 0; k < durations.size(); ++k) {
    out.push_back({t, durations[k], static_cast<int>(k), false});
    t += durations[k];
  }
  return out;
}

TEST(SampleHorizon, CostGridIsTheCoarseGridAndZmpGridRefinesIt) {
  // Segments of 20 ms (a phase's last sliver), 40 ms, 0.2 s and 0.13 s.
  const std::vector<double> durations = {0.02, 0.04, 0.2, 0.13};
  const double interval = 0.07, zmp_interval = 0.02;
  const std::vector<Sample> samples = sampleHorizon(segments(durations), interval, zmp_interval);
  std::map<int, std::vector<Sample>> by_segment;
  for (const Sample& s : samples) by_segment[s.segment].push_back(s);
  ASSERT_EQ(by_segment.size(), durations.size());
  for (const auto& [k, ss] : by_segment) {
    const double T = durations[k];
    const int coarse = std::max(3, static_cast<int>(std::ceil(T / interval - 1e-9)) + 1);
    int kinematic = 0, cost = 0;
    double share = 0.0;
    for (std::size_t j = 0; j < ss.size(); ++j) {
      EXPECT_TRUE(ss[j].constraint);
      kinematic += ss[j].kinematic ? 1 : 0;
      cost += ss[j].cost ? 1 : 0;
      share += ss[j].share;
      if (j > 0) {
        EXPECT_LE(ss[j].t_local - ss[j - 1].t_local, zmp_interval + 1e-12) << k;
      }
      if (ss[j].kinematic) {
        // A cost-grid instant: a multiple of the coarse spacing.
        const double r = ss[j].t_local / (T / (coarse - 1));
        EXPECT_NEAR(r, std::round(r), 1e-9);
      }
    }
    EXPECT_GE(static_cast<int>(ss.size()), kMinZmpSamplesPerSegment) << k;
    EXPECT_EQ(kinematic, coarse) << k;
    // Costs count each instant once: a junction belongs to the segment it starts.
    EXPECT_EQ(cost, k + 1 == static_cast<int>(durations.size()) ? coarse : coarse - 1) << k;
    // The refined rows share the weight of the coarse ones: their sum is the coarse count, up
    // to the one refined interval past the last coarse instant.
    EXPECT_NEAR(share, coarse, 1.0) << k;
    EXPECT_DOUBLE_EQ(ss.front().t_local, 0.0);
    EXPECT_DOUBLE_EQ(ss.back().t_local, T);
  }
}

TEST(SampleHorizon, FlightHasNoConstraintSamples) {
  std::vector<Segment> s = segments({0.2, 0.1, 0.2});
  s[1].flight = true;
  for (const Sample& x : sampleHorizon(s, 0.07, 0.02)) {
    // The stance ends touching the flight carry no rows (the force vanishes there).
    const bool touches_flight = x.segment == 1 ||
                                (x.segment == 0 && std::abs(x.t_local - 0.2) < 1e-12) ||
                                (x.segment == 2 && x.t_local == 0.0);
    EXPECT_EQ(x.constraint, !touches_flight) << x.segment << " " << x.t_local;
    EXPECT_TRUE(x.constraint || !x.kinematic);
  }
}

}  // namespace
}  // namespace stride::motion
