// Counts the heap allocations of the whole process while a CountAllocations is alive.
//
// The object library `stride_test_allocation_counter` (tests/support/CMakeLists.txt) defines
// malloc, calloc, realloc and the aligned variants in the test executable; they forward to
// glibc's own entry points. An executable's definitions interpose the shared libraries' ones, so
// every allocation of the process is seen: libstride's Eigen matrices and std containers,
// libstdc++'s operator new, any third-party library. That tests the library as it ships
// (RelWithDebInfo, NDEBUG), which Eigen's EIGEN_RUNTIME_NO_MALLOC guard cannot: it sees only
// Eigen's own allocations, and only in code recompiled with it and with assertions on.
//
// Under AddressSanitizer, which interposes malloc itself, nothing is defined and
// allocationCountingAvailable() is false: tests skip.
#pragma once

#include <utility>

namespace stride::test {

// False when a sanitizer owns malloc; counts then stay 0.
bool allocationCountingAvailable();

// Counts from construction until stop() or destruction. One at a time (they do not nest).
// With STRIDE_TRACE_MALLOC set in the environment, each counted allocation also prints a
// backtrace to stderr, to find where it happens.
class CountAllocations {
 public:
  CountAllocations();
  ~CountAllocations();
  CountAllocations(const CountAllocations&) = delete;
  CountAllocations& operator=(const CountAllocations&) = delete;

  // Stops counting and returns the count; later calls return the same count.
  long stop();

 private:
  bool running_ = true;
  long count_ = 0;
};

// The allocations made while f() runs.
template <class F>
long allocationsDuring(F&& f) {
  CountAllocations count;
  std::forward<F>(f)();
  return count.stop();
}

}  // namespace stride::test
