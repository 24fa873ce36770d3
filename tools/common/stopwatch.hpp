#pragma once
// Wall and CPU time of one piece of a tool's work (--stats): the CPU time is the calling
// thread's (CLOCK_THREAD_CPUTIME_ID), so on a machine shared with other processes the stage's
// own work is told apart from its waiting.
#include <time.h>

#include <chrono>

namespace stride::tool {

inline double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Starts when made; elapsed() gives the seconds since then.
class Stopwatch {
 public:
  struct Elapsed {
    double wall = 0.0, cpu = 0.0;  // s
  };
  Stopwatch() : wall_start_(std::chrono::steady_clock::now()), cpu_start_(threadCpuSeconds()) {}
  Elapsed elapsed() const {
    const double cpu = threadCpuSeconds() - cpu_start_;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
    return {wall, cpu};
  }

 private:
  std::chrono::steady_clock::time_point wall_start_;
  double cpu_start_;
};

}  // namespace stride::tool
