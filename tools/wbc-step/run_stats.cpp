#include "wbc-step/run_stats.hpp"

#include <cstdio>

#include "common/tool.hpp"
#include "stride/common/sample_statistics.hpp"

namespace stride::wbcstep {

void RunStats::add(const wbc::WbcOutput& r, bool with_plan, const tool::Stopwatch::Elapsed& time,
                   const wbc::WholeBodyController& controller, bool timed) {
  ++ticks;
  ++status[static_cast<int>(r.status)];
  if (with_plan) ++planned;
  if (!timed) return;
  wall_us.push_back(1e6 * time.wall);
  cpu_us.push_back(1e6 * time.cpu);
  const wbc::HierarchicalOptimization& ho = controller.optimization();
  qp_variables.assign(static_cast<std::size_t>(controller.levels()), 0);
  qp_inequalities.assign(static_cast<std::size_t>(controller.levels()), 0);
  for (int l = 0; l < controller.levels(); ++l) {
    qp_variables[static_cast<std::size_t>(l)] = ho.report(l).qp_variables;
    qp_inequalities[static_cast<std::size_t>(l)] = ho.report(l).qp_inequalities;
  }
}

void RunStats::print(const std::string& tool_name,
                     const wbc::WholeBodyController* controller) const {
  char line[512];
  std::snprintf(
      line, sizeof line,
      "%llu ticks (%llu with a MotionPlan): %llu ok, %llu relaxed, %llu degraded, "
      "%llu safe",
      static_cast<unsigned long long>(ticks), static_cast<unsigned long long>(planned),
      static_cast<unsigned long long>(status[0]), static_cast<unsigned long long>(status[1]),
      static_cast<unsigned long long>(status[2]), static_cast<unsigned long long>(status[3]));
  tool::diagnostic(tool_name, line);
  if (ticks == 0) return;
  std::string sizes = "last tick QP sizes (variables / inequalities):";
  for (std::size_t l = 0; l < qp_variables.size(); ++l) {
    sizes += " priority " +
             std::to_string(l == 0 ? 1 : controller->levelPriority(static_cast<int>(l))) + " " +
             std::to_string(qp_variables[l]) + "/" + std::to_string(qp_inequalities[l]);
  }
  tool::diagnostic(tool_name, sizes);
  std::snprintf(line, sizeof line,
                "control time per tick: wall median %.1f p99 %.1f max %.1f us, CPU median %.1f "
                "p99 %.1f max %.1f us",
                nearestRankQuantile(wall_us, 0.5), nearestRankQuantile(wall_us, 0.99),
                nearestRankQuantile(wall_us, 1.0), nearestRankQuantile(cpu_us, 0.5),
                nearestRankQuantile(cpu_us, 0.99), nearestRankQuantile(cpu_us, 1.0));
  tool::diagnostic(tool_name, line);
}

}  // namespace stride::wbcstep
