#pragma once
// wbc-step --stats: tick counts by status, the QP sizes per priority of the last tick and the
// control time per tick (wall and CPU: median, 99th percentile, max), printed at the end of
// input.
#include <cstdint>
#include <string>
#include <vector>

#include "common/stopwatch.hpp"
#include "stride/wbc/whole_body_controller.hpp"

namespace stride::wbcstep {

struct RunStats {
  std::uint64_t ticks = 0;
  std::uint64_t status[4] = {0, 0, 0, 0};  // by WbcStatus
  std::uint64_t planned = 0;               // ticks with a MotionPlan reference
  std::vector<double> wall_us, cpu_us;
  std::vector<int> qp_variables, qp_inequalities;  // per HO level, of the last tick

  // One tick; the times and QP sizes only when they are printed (timed).
  void add(const wbc::WbcOutput& r, bool with_plan, const tool::Stopwatch::Elapsed& time,
           const wbc::WholeBodyController& controller, bool timed);
  // The summary lines on stderr, each "<tool>: ...".
  void print(const std::string& tool_name, const wbc::WholeBodyController* controller) const;
};

}  // namespace stride::wbcstep
