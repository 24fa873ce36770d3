#pragma once
// Order statistics of a sample of times or counts, as the tools' --stats lines and frames report
// give them. Each takes a copy and sorts it; an empty sample gives 0.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace stride {

// The median: the middle value, the mean of the two middle values for an even count.
inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The q-quantile by nearest rank, v[round(q (n - 1))] of the sorted sample: q = 1 is the
// maximum, q = 0.5 the upper of the two middle values for an even count.
inline double nearestRankQuantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

inline double maximum(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

}  // namespace stride
