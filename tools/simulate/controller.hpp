#pragma once
// The controller pipeline as child processes. `CMD` is split at its top-level `|` (outside
// quotes) and each stage runs as its own process (plain words directly, anything with shell
// syntax as `sh -c STAGE`), wired stage to stage by pipes, the
// first stage's stdin and the last one's stdout connected to simulate (their stderr is
// simulate's), all in one process group so that simulate can stop the whole pipeline. Running
// the stages itself, not as one `sh -c CMD`, is what lets simulate say which stage died when
// the loop breaks (issue 9: "a message naming the stage"), and which one stopped answering when
// the loop stalls (stopped, or busy outside its pipes: found from /proc).
//
// The pipes are made 1 MiB deep where the system allows it (F_SETPIPE_SZ), so a tick's frames,
// a map included, pass a stage in one write and one read instead of sixteen 64 KiB rounds.
// simulate's own end of the first pipe is non-blocking: its writes wait in poll(2), with a limit.
#include <stdexcept>
#include <string>
#include <vector>

namespace stride::simulate {

// CMD's stages: split at each `|` outside single or double quotes that is not part of `||`,
// trimmed; an empty stage is an error (std::invalid_argument).
std::vector<std::string> pipelineStages(const std::string& command);

// A stage's program can't be started (not found, not executable).
struct ControllerStartError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Controller {
 public:
  // Starts the stages; throws ControllerStartError when a program can't be started,
  // std::invalid_argument for an empty stage, std::runtime_error when pipes can't be made.
  explicit Controller(const std::string& command);
  ~Controller();  // stops the pipeline if it is still running
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  int input() const { return to_child_; }     // write frames here (the first stage's stdin)
  int output() const { return from_child_; }  // read frames here (the last stage's stdout)
  // Closes the first stage's stdin: the pipeline sees the end of its input and finishes.
  void closeInput();
  // Waits up to `seconds` for every stage to exit, then stops the rest (terminate, then
  // SIGKILL); the last stage's exit status (128 + signal when killed), as a shell pipeline's.
  int wait(double seconds);
  // SIGTERM to the pipeline's process group, and SIGCONT so that a stopped stage gets it too.
  void terminate();
  // After the loop stalled: the stage that stopped answering, e.g. "stage 4 (com-plan) is
  // stopped (state T)": the first one stopped, else the first one neither waiting for its
  // input nor for its output to drain (busy, or blocked elsewhere). Empty when every stage
  // waits on a pipe (or /proc does not tell).
  std::string stalled() const;
  // After the pipeline broke: waits up to `seconds` for the stages to exit and names the one
  // that broke it (killed by a signal, else failed with a status other than 0 or 74 — 74 is a
  // tool whose reader went away), e.g. "stage 4 (com-plan) was killed by signal 11
  // (Segmentation fault)"; empty when no stage can be blamed.
  std::string culprit(double seconds);

 private:
  struct Stage {
    std::string command;
    int pid = -1;
    bool exited = false;
    int status = 0;  // exit status, 128 + signal
    bool signalled = false;
  };
  void reap(Stage& s, bool block);
  void waitAll(double seconds);

  std::vector<Stage> stages_;
  int pgid_ = -1;
  int to_child_ = -1;
  int from_child_ = -1;
};

}  // namespace stride::simulate
