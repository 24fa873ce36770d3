#pragma once
// What the libFuzzer targets of tests/fuzz share: the input as a file a tool can open, a tool
// run in-process on a command line, and the check that its exit status is one a tool may give
// for the input (never 70, an internal error, nor anything a sanitizer reports).
//
// The targets run under `-close_fd_mask=1` (tests/fuzz/run-fuzz.sh): the tools' output goes
// to /dev/null; their one-line diagnostics, libFuzzer's and the sanitizers' reports reach stderr.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace stride::fuzz {

// A file in memory (memfd) that holds one input at a time; its path opens it from the start.
class InputFile {
 public:
  explicit InputFile(const char* name) : fd_(::memfd_create(name, 0)) {
    if (fd_ < 0) std::abort();
    path_ = "/proc/self/fd/" + std::to_string(fd_);
  }
  // Replaces the content; returns the path.
  const std::string& write(const std::uint8_t* data, std::size_t size) {
    if (::ftruncate(fd_, 0) != 0) std::abort();
    if (size > 0 && ::pwrite(fd_, data, size, 0) != static_cast<ssize_t>(size)) std::abort();
    return path_;
  }
  const std::string& write(std::string_view text) {
    return write(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  }
  const std::string& path() const { return path_; }

 private:
  int fd_;
  std::string path_;
};

using ToolMain = int (*)(int argc, char** argv);

// Runs a tool's main function on a command line (args[0] is the tool's name).
inline int runTool(ToolMain tool_main, const std::vector<std::string>& args) {
  std::vector<std::string> copies(args);
  std::vector<char*> argv;
  for (std::string& a : copies) argv.push_back(a.data());
  argv.push_back(nullptr);
  return tool_main(static_cast<int>(copies.size()), argv.data());
}

// Aborts (a crash libFuzzer keeps, with its input) unless status is one of `allowed`.
inline void requireStatus(const char* what, int status, std::initializer_list<int> allowed) {
  for (int a : allowed) {
    if (status == a) return;
  }
  std::fprintf(stderr, "%s: exit status %d on this input, which is not a documented answer\n", what,
               status);
  std::abort();
}

}  // namespace stride::fuzz
