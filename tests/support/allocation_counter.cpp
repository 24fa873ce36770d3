// Interposes the C allocation functions for the test executable (see allocation_counter.hpp).
// Written here because no Debian package offers a per-scope allocation counter for a test
// (heaptrack and valgrind's massif profile whole runs from outside the process).
#include "allocation_counter.hpp"

#include <execinfo.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || \
    __has_feature(thread_sanitizer)
#define STRIDE_SANITIZER_OWNS_MALLOC 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define STRIDE_SANITIZER_OWNS_MALLOC 1
#endif

namespace {
std::atomic<bool> g_counting{false};
std::atomic<bool> g_trace{false};
std::atomic<long> g_allocations{0};

[[maybe_unused]] void noteAllocation() {
  if (!g_counting.load(std::memory_order_relaxed)) return;
  ++g_allocations;
  if (g_trace.load(std::memory_order_relaxed)) {
    // backtrace() itself must not be counted (its unwinder was loaded before counting began).
    g_counting = false;
    void* frames[16];
    const int n = ::backtrace(frames, 16);
    ::backtrace_symbols_fd(frames, n, STDERR_FILENO);
    [[maybe_unused]] const auto written = ::write(STDERR_FILENO, "--\n", 3);
    g_counting = true;
  }
}
}  // namespace

#ifndef STRIDE_SANITIZER_OWNS_MALLOC
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

void* malloc(std::size_t size) {
  noteAllocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  noteAllocation();
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  noteAllocation();
  return __libc_realloc(pointer, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  noteAllocation();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  noteAllocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  noteAllocation();
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
}
#endif

namespace stride::test {

bool allocationCountingAvailable() {
#ifdef STRIDE_SANITIZER_OWNS_MALLOC
  return false;
#else
  return true;
#endif
}

CountAllocations::CountAllocations() {
  const bool trace = std::getenv("STRIDE_TRACE_MALLOC") != nullptr;
  if (trace) {
    void* warm[2];
    ::backtrace(warm, 2);  // loads libgcc's unwinder now, not inside the hook
  }
  g_trace = trace;
  g_allocations = 0;
  g_counting = true;
}

CountAllocations::~CountAllocations() {
  stop();
}

long CountAllocations::stop() {
  if (running_) {
    g_counting = false;
    count_ = g_allocations.load();
    running_ = false;
  }
  return count_;
}

}  // namespace stride::test
