#pragma once
// Per-stage compute time of a run recorded with --timing, from Frame.compute_time.
//
// Every tool on tools/common times a tick from the arrival of its trigger (the RobotState)
// to each frame it emits, so a stage's time for tick k is the LARGEST compute_time among its
// frames with seq k. simulate times separate pieces of work (the physics of the last advance
// on RobotState, the ray casting on PointCloud), so its frames of one tick ADD. A tick a stage
// wrote no timed frame for does not count for that stage.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

namespace stride::report {

struct StageTime {
  double median_ms = 0.0;  // median over the stage's ticks, ms (mean of the two middle ones)
  double max_ms = 0.0;     // largest tick, ms
  double total_s = 0.0;    // sum over the stage's ticks, s
  std::uint64_t ticks = 0;
};

class StageTiming {
 public:
  // One frame's compute_time (s) from source with the frame's seq.
  void add(std::string_view source, std::uint64_t seq, double compute_time);
  bool empty() const { return ticks_.empty(); }
  // Per source, sorted by name.
  std::map<std::string, StageTime> summary() const;
  // Sum over stages and ticks (s): the loop's compute time without the pipes between stages.
  double total() const;

 private:
  std::map<std::string, std::map<std::uint64_t, double>, std::less<>> ticks_;
};

}  // namespace stride::report
