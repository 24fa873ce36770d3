#pragma once
// Runs a built binary as a child process with stdin from a string, capturing stdout, stderr
// and the exit status; optionally under an address-space limit (RLIMIT_AS) to prove that bad
// input allocates nothing big. Temporary files, not pipes, so no deadlock is possible.
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace stride::test {

struct ProcessResult {
  int status = -1;  // exit status, or 128 + signal
  std::string out;
  std::string err;
  // stderr split into lines (without the newlines).
  std::vector<std::string> errLines() const {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < err.size()) {
      const auto nl = err.find('\n', start);
      lines.push_back(err.substr(start, nl - start));
      if (nl == std::string::npos) break;
      start = nl + 1;
    }
    return lines;
  }
};

// Address-space limits are meaningless under AddressSanitizer (it reserves terabytes).
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kCanLimitMemory = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kCanLimitMemory = false;
#else
inline constexpr bool kCanLimitMemory = true;
#endif
#else
inline constexpr bool kCanLimitMemory = true;
#endif

inline std::string readAll(int fd) {
  std::string s;
  ::lseek(fd, 0, SEEK_SET);
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n <= 0) break;
    s.append(buf, static_cast<std::size_t>(n));
  }
  return s;
}

inline ProcessResult runProcess(const std::vector<std::string>& argv, const std::string& input = {},
                                std::size_t address_space_limit = 0) {
  const int in = ::memfd_create("stdin", 0), out = ::memfd_create("stdout", 0),
            err = ::memfd_create("stderr", 0);
  if (in < 0 || out < 0 || err < 0) throw std::runtime_error("memfd_create");
  if (!input.empty() &&
      ::write(in, input.data(), input.size()) != static_cast<ssize_t>(input.size())) {
    throw std::runtime_error("write stdin");
  }
  ::lseek(in, 0, SEEK_SET);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(in, 0);
    ::dup2(out, 1);
    ::dup2(err, 2);
    if (address_space_limit > 0 && kCanLimitMemory) {
      rlimit r{address_space_limit, address_space_limit};
      ::setrlimit(RLIMIT_AS, &r);
    }
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ProcessResult r;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = readAll(out);
  r.err = readAll(err);
  ::close(in);
  ::close(out);
  ::close(err);
  return r;
}

// A scratch directory of its own under the temporary folder, removed with everything in it at
// the end of the test.
class ScratchDir {
 public:
  ScratchDir() {
    std::string name = (std::filesystem::temp_directory_path() / "stride-test-XXXXXX").string();
    if (::mkdtemp(name.data()) == nullptr) throw std::runtime_error("mkdtemp " + name);
    path_ = name;
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

}  // namespace stride::test
