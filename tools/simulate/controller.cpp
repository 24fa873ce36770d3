#include "controller.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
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
  if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("cannot make pipes: ") + std::strerror(errno));
  to_child_ = in[1];
  from_child_ = out[0];
  int stage_in = in[0];
  for (std::size_t i = 0; i < stages_.size(); ++i) {
    int next[2] = {-1, -1};
    const bool last = i + 1 == stages_.size();
    if (!last && ::pipe2(next, O_CLOEXEC) != 0)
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
      terminate();
      wait();
      throw ControllerStartError("cannot start '" + stages_[i].command + "': " + std::strerror(rc));
    }
    if (pgid_ < 0) pgid_ = stages_[i].pid;
  }
}

Controller::~Controller() {
  closeInput();
  terminate();
  wait();
  closeFd(from_child_);
}

void Controller::closeInput() {
  closeFd(to_child_);
}

void Controller::terminate() {
  bool running = false;
  for (const Stage& s : stages_) running = running || (s.pid > 0 && !s.exited);
  if (pgid_ > 0 && running) ::kill(-pgid_, SIGTERM);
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

int Controller::wait() {
  for (Stage& s : stages_) reap(s, true);
  return stages_.empty() ? 0 : stages_.back().status;
}

std::string Controller::culprit(double seconds) {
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
