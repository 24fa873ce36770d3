#include "footholds/run_stats.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>

#include "stride/common/sample_statistics.hpp"

namespace stride::footholds {

void RunStats::add(const foothold::FootholdResult& r, double seconds) {
  ++ticks_;
  if (r.terrain) ++terrain_ticks_;
  if (r.solve.status != qp::QpStatus::kOptimal) ++failed_;
  if (r.solve.kept_previous) ++kept_previous_;
  if (r.solve.safety_dropped) ++safety_dropped_;
  for (const foothold::LegFoothold& leg : r.legs) step_over_ += leg.step_over ? 1 : 0;
  if (seconds >= 0.0) (r.terrain ? terrain_us_ : baseline_us_).push_back(seconds * 1e6);
}

namespace {

std::string timeLine(const char* what, std::vector<double> us) {
  char line[256];
  if (us.empty()) {
    std::snprintf(line, sizeof line, "%s: no ticks", what);
    return line;
  }
  std::sort(us.begin(), us.end());
  const double mean = std::accumulate(us.begin(), us.end(), 0.0) / static_cast<double>(us.size());
  const std::size_t n = us.size();
  std::snprintf(line, sizeof line,
                "%s: %zu ticks, mean %.1f us, min %.1f us, median %.1f us, max %.1f us", what, n,
                mean, us.front(), stride::median(us), us.back());
  return line;
}

}  // namespace

std::vector<std::string> RunStats::lines(bool timed) const {
  std::vector<std::string> out;
  char line[320];
  std::snprintf(
      line, sizeof line,
      "%llu ticks (%llu terrain-aware, %llu LIP-only), %llu QP solves, %llu not optimal, "
      "%llu kept the previous solution, %llu dropped the safety constraints, "
      "%llu step-overs, %llu gait switches",
      static_cast<unsigned long long>(ticks_), static_cast<unsigned long long>(terrain_ticks_),
      static_cast<unsigned long long>(ticks_ - terrain_ticks_),
      static_cast<unsigned long long>(ticks_), static_cast<unsigned long long>(failed_),
      static_cast<unsigned long long>(kept_previous_),
      static_cast<unsigned long long>(safety_dropped_), static_cast<unsigned long long>(step_over_),
      static_cast<unsigned long long>(gait_switches_));
  out.emplace_back(line);
  if (timed) {
    out.push_back(timeLine("tick time terrain-aware", terrain_us_));
    out.push_back(timeLine("tick time LIP-only", baseline_us_));
  }
  return out;
}

}  // namespace stride::footholds
