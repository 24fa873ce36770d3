// The thesis' Tables 6.2 and 6.3 as one command: for each gait, the horizon tau, the numbers of
// QP (linear), SQP (nonlinear ZMP) and kinematic inequality constraints, and the com-plan solve
// time (median and max over a run of warm-started ticks) for the DoFs {x, y, z} and
// {x, y, z, psi, theta, phi} times the kinematic constraints {none, translational, full}.
//
//   motion_table [ticks] [solver: sqp|slsqp]      (defaults: 25 ticks at 50 Hz, sqp)
//
// Each tick plans 20 ms after the previous one with the measured state on the previous plan (the
// robot tracked it), the way com-plan runs in the loop; times are the thread's CPU time in
// MotionPlanner::plan (problem build + solve), then the same solves' wall-clock times (on a
// shared machine wall clock also measures the load).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "gait_fixtures.hpp"
#include "stride/motion/motion_planner.hpp"

using namespace stride;
using namespace stride::motion;

namespace {

struct Cell {
  double median_ms = 0.0;  // CPU
  double max_ms = 0.0;
  double wall_median_ms = 0.0;
  double wall_max_ms = 0.0;
  double mean_iterations = 0.0;
  int failures = 0;
  SolveInfo last;
};

Cell run(const test::GaitSpec& gait, DofSelection dofs, KinematicConstraints kin, int ticks,
         SolverKind solver) {
  MotionConfig config = test::configFor(gait);
  config.dofs = dofs;
  config.kinematics = kin;
  config.solver = solver;
  MotionPlanner planner(test::quadruped().model, config);
  std::vector<double> times, wall;
  Cell cell;
  PiecewiseQuintic previous;
  for (int k = 0; k < ticks; ++k) {
    test::Scenario s = test::makeScenario(gait, test::flat(), 0.02 * k);
    if (!previous.empty()) {
      const MotionState m = previous.evaluate(s.input.time);
      s.input.zeta = m.position;
      s.input.zeta_dot = m.velocity;
    }
    timespec a{}, b{}, wa{}, wb{};
    clock_gettime(CLOCK_MONOTONIC, &wa);
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &a);
    const MotionResult& r = planner.plan(s.input);
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &b);
    clock_gettime(CLOCK_MONOTONIC, &wb);
    const double ms = (b.tv_sec - a.tv_sec) * 1e3 + (b.tv_nsec - a.tv_nsec) * 1e-6;
    const double wall_ms = (wb.tv_sec - wa.tv_sec) * 1e3 + (wb.tv_nsec - wa.tv_nsec) * 1e-6;
    previous = r.trajectory;
    if (k > 0) {  // the first tick is a cold start
      times.push_back(ms);
      wall.push_back(wall_ms);
    }
    if (r.solve.status != SolveStatus::kOptimal) ++cell.failures;
    cell.mean_iterations += r.solve.iterations;
    cell.last = r.solve;
  }
  cell.mean_iterations /= ticks;
  std::sort(times.begin(), times.end());
  std::sort(wall.begin(), wall.end());
  if (!times.empty()) {
    cell.median_ms = times[times.size() / 2];
    cell.max_ms = times.back();
    cell.wall_median_ms = wall[wall.size() / 2];
    cell.wall_max_ms = wall.back();
  }
  return cell;
}

const char* kinName(KinematicConstraints k) {
  return k == KinematicConstraints::kNone            ? "none"
         : k == KinematicConstraints::kTranslational ? "transl"
                                                     : "full";
}

}  // namespace

int main(int argc, char** argv) {
  const int ticks = argc > 1 ? std::max(2, std::atoi(argv[1])) : 25;
  const SolverKind solver =
      argc > 2 && std::string(argv[2]) == "slsqp" ? SolverKind::kSlsqp : SolverKind::kSqp;
  const KinematicConstraints kins[] = {KinematicConstraints::kNone,
                                       KinematicConstraints::kTranslational,
                                       KinematicConstraints::kFull};
  std::printf(
      "solver %s, %d ticks at 50 Hz per cell, CPU time in ms (median / max, warm ticks)\n\n",
      solver == SolverKind::kSqp ? "sqp" : "slsqp", ticks);
  std::printf("Table 6.3: horizon and constraint counts (6 DoF, full kinematic constraints)\n");
  std::printf("%-22s %8s %6s %6s %6s %6s %5s\n", "gait", "tau [s]", "vars", "QP", "SQP", "kin",
              "eq");
  std::vector<std::vector<Cell>> cells;
  for (const test::GaitSpec& gait : test::allGaits()) {
    std::vector<Cell> row;
    for (DofSelection dofs : {DofSelection::kTranslation, DofSelection::kFull}) {
      for (KinematicConstraints kin : kins) row.push_back(run(gait, dofs, kin, ticks, solver));
    }
    const SolveInfo& info = row.back().last;
    std::printf("%-22s %8.2f %6u %6u %6u %6u %5u\n", gait.name.c_str(),
                gait.horizon_cycles * gait.cycle, info.variables, info.linear_inequalities,
                info.zmp_inequalities, info.kinematic_inequalities, info.equalities);
    cells.push_back(row);
  }
  std::printf("\nTable 6.2: solve time [ms] median / max, (mean SQP iterations), failures\n");
  std::printf("%-22s", "gait");
  for (const char* d : {"xyz", "6dof"}) {
    for (KinematicConstraints kin : kins) {
      std::printf(" %20s", (std::string(d) + "/" + kinName(kin)).c_str());
    }
  }
  std::printf("\n");
  int g = 0;
  for (const test::GaitSpec& gait : test::allGaits()) {
    std::printf("%-22s", gait.name.c_str());
    for (const Cell& c : cells[g]) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.2f/%.2f (%.1f)%s", c.median_ms, c.max_ms, c.mean_iterations,
                    c.failures > 0 ? "!" : "");
      std::printf(" %20s", buf);
    }
    std::printf("\n");
    ++g;
  }
  std::printf("\nThe same solves, wall-clock time [ms] median / max (the machine's load shows)\n");
  std::printf("%-22s", "gait");
  for (const char* d : {"xyz", "6dof"}) {
    for (KinematicConstraints kin : kins) {
      std::printf(" %20s", (std::string(d) + "/" + kinName(kin)).c_str());
    }
  }
  std::printf("\n");
  g = 0;
  for (const test::GaitSpec& gait : test::allGaits()) {
    std::printf("%-22s", gait.name.c_str());
    for (const Cell& c : cells[g]) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.2f/%.2f", c.wall_median_ms, c.wall_max_ms);
      std::printf(" %20s", buf);
    }
    std::printf("\n");
    ++g;
  }
  std::printf("\n'!' marks a cell where some tick did not end kOptimal.\n");
  return 0;
}
