// Order statistics of small samples worked out by hand.
#include "stride/common/sample_statistics.hpp"

#include <gtest/gtest.h>

namespace stride {
namespace {

TEST(SampleStatistics, MedianQuantileAndMaximumOfHandSamples) {
  EXPECT_EQ(median({}), 0.0);
  EXPECT_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);  // the mean of the two middle values
  // Nearest rank: v[round(q (n - 1))] of the sorted sample.
  const std::vector<double> v = {5.0, 1.0, 4.0, 2.0, 3.0, 6.0};
  EXPECT_EQ(nearestRankQuantile(v, 0.0), 1.0);
  EXPECT_EQ(nearestRankQuantile(v, 0.5), 4.0);  // round(2.5) = 3: the upper middle value
  EXPECT_EQ(nearestRankQuantile(v, 0.99), 6.0);
  EXPECT_EQ(nearestRankQuantile(v, 1.0), 6.0);
  EXPECT_EQ(nearestRankQuantile({}, 0.5), 0.0);
  EXPECT_EQ(maximum(v), 6.0);
  EXPECT_EQ(maximum({}), 0.0);
}

}  // namespace
}  // namespace stride
