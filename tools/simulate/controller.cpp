#include "controller.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace stride::simulate {
namespace {

void closeFd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\n");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\n") - first + 1);
}

// The program a stage runs, for messages: the first word, without its directory.
std::string programOf(const std::string& stage) {
  std::string word = stage.substr(0, stage.find_first_of(" \t"));
  const auto slash = word.rfind('/');
  return slash == std::string::npos ? word : word.substr(slash + 1);
}

// A stage of plain words (no quotes, variables, redirections, globs, lists) runs directly, so its
// process is the tool itself and a crash reaches simulate unreported by a shell; anything else
// runs as sh -c STAGE.
std::vector<std::string> plainWords(const std::string& stage) {
  if (stage.find_first_of("'\"\\$`;&<>()*?[]{}~#=\n") != std::string::npos) return {};
  std::vector<std::string> words;
  std::size_t i = 0;
  while ((i = stage.find_first_not_of(" \t", i)) != std::string::npos) {
    const std::size_t end = stage.find_first_of(" \t", i);
    words.push_back(stage.substr(i, end - i));
    i = end;
  }
  return words;
}

// Deep pipes: a 938 kB map passes in one write(2). Best effort: the system may refuse
// (fs.pipe-max-size, the user's pipe-user-pages-soft), and 64 KiB pipes work, only slower.
constexpr int kPipeSize = 1 << 20;
// How long stages get to exit after SIGTERM before SIGKILL.
constexpr double kStopWait = 2.0;

bool makePipe(int fds[2]) {
  if (::pipe2(fds, O_CLOEXEC) != 0) return false;
  ::fcntl(fds[1], F_SETPIPE_SZ, kPipeSize);
  return true;
}

// What a process is doing, from /proc: its state letter and, when it sleeps in a system call,
// the call's number and first argument (/proc/PID/syscall, readable for our own children).
struct ProcessActivity {
  char state = '?';
  long syscall = -1;  // -1: running or unknown
  long fd = -1;
};

ProcessActivity activityOf(int pid) {
  ProcessActivity a;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return a;
  const auto paren = line.rfind(')');  // the command name may hold spaces and parentheses
  if (paren == std::string::npos || paren + 2 >= line.size()) return a;
  a.state = line[paren + 2];
  std::ifstream sc("/proc/" + std::to_string(pid) + "/syscall");
  std::string number, arg0;
  if (sc >> number >> arg0 && number != "running") {
    a.syscall = std::strtol(number.c_str(), nullptr, 10);
    a.fd = std::strtol(arg0.c_str(), nullptr, 16);
  }
  return a;
}

std::vector<int> childrenOf(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
  std::vector<int> pids;
  int p;
  while (in >> p) pids.push_back(p);
  return pids;
}

// x86-64 and generic numbers of the calls a stage waits in on its pipes (read/write and their
// vector forms, on stdin/stdout), and wait4 (a shell waiting for the stage's program).
bool waitsOnItsPipes(const ProcessActivity& a) {
#if defined(__x86_64__)
  const bool reading = a.syscall == 0 || a.syscall == 19;  // read, readv
  const bool writing = a.syscall == 1 || a.syscall == 20;  // write, writev
#elif defined(__aarch64__)
  const bool reading = a.syscall == 63 || a.syscall == 65;  // read, readv
  const bool writing = a.syscall == 64 || a.syscall == 66;  // write, writev
#else
  const bool reading = false, writing = false;
#endif
  return (reading && a.fd == 0) || (writing && a.fd == 1);
}

bool isWait4(const ProcessActivity& a) {
#if defined(__x86_64__)
  return a.syscall == 61;
#elif defined(__aarch64__)
  return a.syscall == 260;
#else
  return false;
#endif
}

// Why the process tree at pid does not answer, or empty when it waits on its pipes.
// With stopped_only, only a stopped process counts.
std::string notAnswering(int pid, bool stopped_only, int depth = 0) {
  const ProcessActivity a = activityOf(pid);
  if (a.state == 'T' || a.state == 't') return std::string("is stopped (state ") + a.state + ")";
  if (a.state == '?' || a.state == 'Z' || a.state == 'X') return {};  // gone: culprit() names it
  if (isWait4(a) && depth < 4) {  // sh -c STAGE: look at what it runs
    for (int child : childrenOf(pid)) {
      std::string why = notAnswering(child, stopped_only, depth + 1);
      if (!why.empty()) return why;
    }
    return {};
  }
  if (stopped_only || waitsOnItsPipes(a)) return {};
  if (a.syscall < 0) return a.state == 'R' ? "is busy (running, not reading or writing)" : "";
  return "is blocked in system call " + std::to_string(a.syscall) +
         ", not reading its input or writing its output";
}

}  // namespace

std::vector<std::string> pipelineStages(const std::string& command) {
  std::vector<std::string> stages;
  std::string current;
  char quote = 0;
  for (std::size_t i = 0; i < command.size(); ++i) {
    const char c = command[i];
    if (quote != 0) {
      if (c == quote) quote = 0;
      if (c == '\\' && quote == '"' && i + 1 < command.size()) current += command[i++];
      current += c;
      continue;
    }
    if (c == '\\' && i + 1 < command.size()) {
      current += c;
      current += command[++i];
      continue;
    }
    if (c == '\'' || c == '"') quote = c;
    if (c == '|') {
      if (i + 1 < command.size() && command[i + 1] == '|') {  // `||` belongs to one stage
        current += "||";
        ++i;
        continue;
      }
      stages.push_back(trim(current));
      current.clear();
      continue;
    }
    current += c;
  }
  stages.push_back(trim(current));
  for (std::size_t i = 0; i < stages.size(); ++i) {
    if (stages[i].empty())
      throw std::invalid_argument("stage " + std::to_string(i + 1) + " of '" + command +
                                  "' is empty");
  }
  return stages;
}

Controller::Controller(const std::string& command) {
  for (const std::string& s : pipelineStages(command)) stages_.push_back({s});
  int in[2], out[2];  // in: simulate -> first stage; out: last stage -> simulate
  if (!makePipe(in) || !makePipe(out))
    throw std::runtime_error(std::string("cannot make pipes: ") + std::strerror(errno));
  // simulate's writes must never block past its --timeout: they wait in poll(2) (io::Writer).
  ::fcntl(in[1], F_SETFL, ::fcntl(in[1], F_GETFL) | O_NONBLOCK);
  to_child_ = in[1];
  from_child_ = out[0];
  int stage_in = in[0];
  for (std::size_t i = 0; i < stages_.size(); ++i) {
    int next[2] = {-1, -1};
    const bool last = i + 1 == stages_.size();
    if (!last && !makePipe(next))
      throw std::runtime_error(std::string("cannot make pipes: ") + std::strerror(errno));
    const int stage_out = last ? out[1] : next[1];
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, stage_in, 0);
    posix_spawn_file_actions_adddup2(&actions, stage_out, 1);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    posix_spawnattr_setpgroup(&attr, pgid_ > 0 ? pgid_ : 0);  // one group, the first's
    sigset_t defaults;
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGPIPE);  // simulate ignores SIGPIPE; the stages must not inherit it
    posix_spawnattr_setsigdefault(&attr, &defaults);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
    std::vector<std::string> words = plainWords(stages_[i].command);
    if (words.empty()) words = {"sh", "-c", stages_[i].command};
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    const int rc = posix_spawnp(&stages_[i].pid, argv[0], &actions, &attr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    ::close(stage_in);
    ::close(stage_out);
    stage_in = next[0];
    if (rc != 0) {
      stages_[i].pid = -1;
      if (stage_in >= 0) ::close(stage_in);
      // No destructor runs for a half-made Controller: stop the stages already started.
      closeInput();
      closeFd(from_child_);
      wait(0.0);
      throw ControllerStartError("cannot start '" + stages_[i].command + "': " + std::strerror(rc));
    }
    if (pgid_ < 0) pgid_ = stages_[i].pid;
  }
}

Controller::~Controller() {
  closeInput();
  terminate();
  wait(kStopWait);
  closeFd(from_child_);
}

void Controller::closeInput() {
  closeFd(to_child_);
}

void Controller::terminate() {
  bool running = false;
  for (const Stage& s : stages_) running = running || (s.pid > 0 && !s.exited);
  if (pgid_ > 0 && running) {
    ::kill(-pgid_, SIGTERM);
    ::kill(-pgid_, SIGCONT);  // a stopped process acts on SIGTERM only once continued
  }
}

void Controller::reap(Stage& s, bool block) {
  if (s.pid <= 0 || s.exited) return;
  int status = 0;
  pid_t r;
  while ((r = ::waitpid(s.pid, &status, block ? 0 : WNOHANG)) < 0 && errno == EINTR) {
  }
  if (r != s.pid) return;
  s.exited = true;
  s.signalled = WIFSIGNALED(status);
  s.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

void Controller::waitAll(double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (true) {
    bool all = true;
    for (Stage& s : stages_) {
      reap(s, false);
      all = all && (s.pid <= 0 || s.exited);
    }
    if (all || std::chrono::steady_clock::now() >= deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

int Controller::wait(double seconds) {
  waitAll(seconds);
  bool running = false;
  for (const Stage& s : stages_) running = running || (s.pid > 0 && !s.exited);
  if (running) {
    terminate();
    waitAll(kStopWait);
    if (pgid_ > 0) ::kill(-pgid_, SIGKILL);  // a stage that ignores SIGTERM
  }
  for (Stage& s : stages_) reap(s, true);
  return stages_.empty() ? 0 : stages_.back().status;
}

std::string Controller::stalled() const {
  for (const bool stopped_only : {true, false}) {
    for (std::size_t i = 0; i < stages_.size(); ++i) {
      const Stage& s = stages_[i];
      if (s.pid <= 0 || s.exited) continue;
      const std::string why = notAnswering(s.pid, stopped_only);
      if (!why.empty())
        return "stage " + std::to_string(i + 1) + " (" + programOf(s.command) + ") " + why;
    }
  }
  return {};
}

std::string Controller::culprit(double seconds) {
  waitAll(seconds);
  // A stage run by sh -c shows a signal as the shell's status 128 + N.
  const Stage* blamed = nullptr;
  for (const Stage& s : stages_) {
    if (s.exited && (s.signalled || s.status > 128)) {
      blamed = &s;
      break;
    }
  }
  for (const Stage& s : stages_) {
    if (blamed == nullptr && s.exited && s.status != 0 && s.status != 74) blamed = &s;
  }
  if (blamed == nullptr) return {};
  const std::string name = "stage " + std::to_string(blamed - stages_.data() + 1) + " (" +
                           programOf(blamed->command) + ")";
  if (blamed->status > 128) {
    const int sig = blamed->status - 128;
    return name + " was killed by signal " + std::to_string(sig) + " (" + ::strsignal(sig) + ")";
  }
  return name + " exited with status " + std::to_string(blamed->status);
}

}  // namespace stride::simulate
