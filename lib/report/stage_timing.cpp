#include "stride/report/stage_timing.hpp"

#include <algorithm>
#include <vector>

#include "stride/common/sample_statistics.hpp"

namespace stride::report {

void StageTiming::add(std::string_view source, std::uint64_t seq, double compute_time) {
  auto it = ticks_.find(source);
  if (it == ticks_.end())
    it = ticks_.emplace(std::string(source), std::map<std::uint64_t, double>{}).first;
  auto [slot, inserted] = it->second.emplace(seq, compute_time);
  if (inserted) return;
  if (source == "simulate") {
    slot->second += compute_time;
  } else {
    slot->second = std::max(slot->second, compute_time);
  }
}

std::map<std::string, StageTime> StageTiming::summary() const {
  std::map<std::string, StageTime> out;
  for (const auto& [source, per_tick] : ticks_) {
    std::vector<double> t;
    t.reserve(per_tick.size());
    for (const auto& [seq, s] : per_tick) t.push_back(s);
    std::sort(t.begin(), t.end());
    StageTime st;
    st.ticks = t.size();
    st.median_ms = 1e3 * median(t);
    st.max_ms = 1e3 * t.back();
    for (double s : t) st.total_s += s;
    out.emplace(source, st);
  }
  return out;
}

double StageTiming::total() const {
  double sum = 0.0;
  for (const auto& [source, per_tick] : ticks_)
    for (const auto& [seq, s] : per_tick) sum += s;
  return sum;
}

}  // namespace stride::report
