#pragma once
// footholds --stats: what the run did (ticks, QP solves and their outcome, gait switches) and,
// with --timing, the planner's time per tick for terrain-aware and LIP-only (baseline) ticks:
// the thesis' Table 6.1.
#include <cstdint>
#include <string>
#include <vector>

#include "stride/foothold/foothold_generator.hpp"

namespace stride::footholds {

class RunStats {
 public:
  RunStats() {
    terrain_us_.reserve(1 << 16);
    baseline_us_.reserve(1 << 16);
  }
  // One tick's solve; seconds < 0 when not timed.
  void add(const foothold::FootholdResult& result, double seconds);
  void gaitSwitch() { ++gait_switches_; }
  // The summary, one line per item, each prefixed by "footholds: ".
  std::vector<std::string> lines(bool timed) const;

 private:
  std::uint64_t ticks_ = 0, terrain_ticks_ = 0, failed_ = 0, kept_previous_ = 0,
                safety_dropped_ = 0, step_over_ = 0, gait_switches_ = 0;
  std::vector<double> terrain_us_, baseline_us_;
};

}  // namespace stride::footholds
