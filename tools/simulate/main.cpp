// simulate: the Bullet closed-loop simulator. It reads a scenario, writes RobotModel, the
// scenario Event and the Terrain and then, tick by tick, the tick's frames (Event, PointCloud
// when the sensor fires, VelocityCommand when the command changes) ending with RobotState
// seq = k, and advances only when it has read JointCommand seq = k (the tick protocol,
// formats/README.md). Three ways to close the loop:
//
//   --controller 'CMD'   spawns sh -c CMD, writes to its stdin, reads its stdout
//   (default)            writes to stdout, reads JointCommands from stdin or FILE (a fifo)
//   --hold               a built-in joint PD holds the initial stance; nothing is read
//
// Exit status: 0 when the scenario is completed, 1 when the robot fell or missed the goal,
// 64 bad flags or scenario, 65 a controller that breaks the protocol (closes, stalls, answers
// another seq, sends a malformed frame) or a malformed robot file, 66 an unreadable file,
// 70 internal error, 74 output that can't be written, 141 (quietly) the reader of stdout went
// away.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

#include "common/tool.hpp"
#include "controller.hpp"
#include "frame_source.hpp"
#include "sim_frames.hpp"
#include "stride/io/error.hpp"
#include "stride/sim/scenario.hpp"
#include "stride/sim/simulation.hpp"

namespace stride::simulate {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::chrono::duration<double> kStartupTimeout{60.0};
// How long a broken pipeline's stages get to exit before simulate names the one that broke it.
constexpr double kBlameWait = 0.5;

struct Options {
  std::string scenario;
  std::string robot;
  std::string robot_config;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration;
  std::string controller;
  std::string record;
  bool hold = false;
  double timeout = 30.0;
  int record_compression = 3;  // zstd level of the --record file; 0: uncompressed
};

// The end of a run, carried out of Tool's onStart as its exit status and one summary line
// (tools/common has no hook yet for a tool that is a source rather than a filter).
class RunEnded : public tool::ToolError {
 public:
  using ToolError::ToolError;
};

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw std::runtime_error("read error");
  return s.str();
}

std::string readOrExit66(const std::string& flag, const std::string& path) {
  try {
    return readFile(path);
  } catch (const std::exception& e) {
    throw tool::ToolError(tool::kExitNoInput, flag + ": cannot read " + path + ": " + e.what());
  }
}

sim::Scenario loadScenario(const Options& o) {
  const bool robot_flag = !o.robot.empty();
  sim::Scenario s;
  try {
    if (o.scenario.empty()) {
      s = sim::parseScenario("", "(no scenario)", "", readFile, false);
    } else {
      const std::string text = readOrExit66("--scenario", o.scenario);
      const std::string dir = std::filesystem::path(o.scenario).parent_path().string();
      s = sim::parseScenario(text, o.scenario, dir, readFile, !robot_flag);
    }
  } catch (const sim::ScenarioError& e) {
    throw tool::ToolError(e.exitCode(), o.scenario + ": " + e.what());
  }
  if (robot_flag) {
    s.robot.urdf_path = o.robot;
    s.robot.urdf_text = readOrExit66("--robot", o.robot);
    s.robot.config_path = o.robot_config;
    s.robot.config_text =
        o.robot_config.empty() ? std::string() : readOrExit66("--robot-config", o.robot_config);
  }
  if (o.seed) s.seed = *o.seed;
  if (o.duration) s.duration = *o.duration;
  return s;
}

class Progress {
 public:
  explicit Progress(double total) : total_(total), enabled_(::isatty(2) == 1) {}
  void update(double t, double wall) {
    if (!enabled_) return;
    const auto now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(200) && t < total_) return;
    last_ = now;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * std::min(1.0, t / total_));
    std::string bar(filled, '=');
    bar.resize(kWidth, ' ');
    char line[160];
    std::snprintf(line, sizeof line, "\rsimulate [%s] %7.2f/%.2f s  %5.1fx real time", bar.c_str(),
                  t, total_, wall > 0 ? t / wall : 0.0);
    [[maybe_unused]] const ssize_t w = ::write(2, line, std::strlen(line));
  }
  void clear() {
    if (!enabled_) return;
    const char* erase = "\r\033[K";
    [[maybe_unused]] const ssize_t w = ::write(2, erase, std::strlen(erase));
  }

 private:
  double total_;
  bool enabled_;
  Clock::time_point last_{};
};

std::string shortest(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

void run(tool::Tool& t, const Options& o) {
  const tool::CommonFlags& flags = t.flags();
  if (o.hold && !o.controller.empty())
    throw tool::UsageError("--hold and --controller exclude each other");
  if (!(o.timeout > 0.0)) throw tool::UsageError("--timeout must be > 0");
  if (o.duration && !(*o.duration > 0.0 && *o.duration <= sim::kMaxDuration)) {
    throw tool::UsageError(
        "--duration must be > 0 and <= " + std::to_string(static_cast<int>(sim::kMaxDuration)) +
        " s, got " + shortest(*o.duration));
  }
  if (!o.robot_config.empty() && o.robot.empty())
    throw tool::UsageError("--robot-config needs --robot");
  std::vector<std::string> files;
  if (const CLI::Option* opt = t.cli().get_option_no_throw("FILE"); opt && opt->count() > 0)
    files = opt->as<std::vector<std::string>>();
  const bool pipe_mode = !o.hold && o.controller.empty();
  if (files.size() > 1) throw tool::UsageError("one FILE at most (the controller's stream)");
  if (!files.empty() && !pipe_mode)
    throw tool::UsageError("FILE is the controller's stream; not with --hold or --controller");
  if (pipe_mode && files.empty() && ::isatty(0) == 1)
    throw tool::UsageError(
        "no controller: give --controller 'CMD', --hold, or connect stdin to the pipeline's "
        "output (mkfifo, see simulate(1))");

  sim::Scenario scenario = loadScenario(o);
  std::unique_ptr<sim::Simulation> sim_ptr;
  try {
    sim_ptr = std::make_unique<sim::Simulation>(scenario);
  } catch (const sim::ScenarioError& e) {
    throw tool::ToolError(
        e.exitCode(),
        (o.scenario.empty() ? std::string("scenario") : o.scenario) + ": " + e.what());
  }
  sim::Simulation& sim = *sim_ptr;
  if (!sim.sensorMountWarning().empty())
    tool::diagnostic(t.name(), "warning: " + sim.sensorMountWarning());

  // Outputs: the pipeline (controller or stdout), stdout as a record, the --record file.
  const io::Encoding encoding = flags.json ? io::Encoding::Json : io::Encoding::Binary;
  std::unique_ptr<Controller> controller;
  std::unique_ptr<io::Writer> to_pipeline;  // frames the controller reads
  std::unique_ptr<io::Writer> to_stdout;    // the record on stdout (not in pipe mode)
  std::unique_ptr<io::Writer> to_record;
  int record_fd = -1;
  if (!o.record.empty()) {
    record_fd = ::open(o.record.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (record_fd < 0)
      throw tool::ToolError(tool::kExitIoError,
                            "--record: cannot create " + o.record + ": " + std::strerror(errno));
    to_record = std::make_unique<io::Writer>(record_fd, encoding);
    if (o.record_compression > 0) {
      to_record->compress(o.record_compression);
      to_record->storeDeltas();  // maps and clouds as delta frames: formats/README.md
    }
  }
  std::unique_ptr<FrameSource> from_pipeline;
  int input_fd = -1;
  if (pipe_mode) {
    // A pipe on stdout (the mkfifo form's first stage) is made non-blocking, so that a stalled
    // pipeline ends the run after --timeout; a file or terminal stays as it is.
    struct stat st {};
    const bool out_is_pipe = ::fstat(1, &st) == 0 && S_ISFIFO(st.st_mode);
    if (out_is_pipe) ::fcntl(1, F_SETFL, ::fcntl(1, F_GETFL) | O_NONBLOCK);
    to_pipeline = std::make_unique<io::Writer>(1, encoding);
    input_fd = 0;
    if (!files.empty() && files[0] != "-") {
      input_fd = ::open(files[0].c_str(), O_RDONLY | O_CLOEXEC);
      if (input_fd < 0)
        throw tool::ToolError(tool::kExitNoInput,
                              "cannot open " + files[0] + ": " + std::strerror(errno));
    }
  } else {
    // With --record, a closed stdout (`>&-`) asks for the record alone; without, it is an
    // output error (74) like any other.
    if ((::isatty(1) != 1 || flags.json) && !(t.stdoutClosed() && !o.record.empty()))
      to_stdout = std::make_unique<io::Writer>(1, encoding);
    if (!o.controller.empty()) {
      try {
        controller = std::make_unique<Controller>(o.controller);
      } catch (const std::invalid_argument& e) {
        throw tool::UsageError(std::string("--controller: ") + e.what());
      } catch (const ControllerStartError& e) {
        throw tool::ToolError(tool::kExitNoInput, std::string("--controller: ") + e.what());
      } catch (const std::exception& e) {
        throw tool::ToolError(tool::kExitSoftware, std::string("--controller: ") + e.what());
      }
      to_pipeline = std::make_unique<io::Writer>(controller->input(), io::Encoding::Binary);
      input_fd = controller->output();
    }
  }
  if (input_fd >= 0) from_pipeline = std::make_unique<FrameSource>(input_fd, flags.max_frame_size);

  auto keep = [&](const io::Frame& f) { return !flags.isDropped(f.type()); };
  // A broken pipeline is blamed on the stage that broke it (a crash, a failing tool), found by
  // waiting up to kBlameWait for its stages to exit.
  auto blame = [&](std::string message) {
    if (controller) {
      const std::string culprit = controller->culprit(kBlameWait);
      if (!culprit.empty()) message += ": " + culprit;
    }
    return message;
  };
  const auto timeout = std::chrono::duration<double>(o.timeout);
  // The first tick waits at least kStartupTimeout, reading and writing: the pipeline's
  // processes are starting and building their models.
  auto waitLimit = [&] { return sim.tick() == 0 ? std::max(timeout, kStartupTimeout) : timeout; };
  // A pipeline that stopped answering: named when simulate runs its stages.
  auto stalled = [&](std::string message) {
    if (controller) {
      const std::string who = controller->stalled();
      if (!who.empty()) message += ": " + who;
    } else {
      message +=
          " (a stage stopped answering; simulate cannot know which when the pipeline is not "
          "its --controller)";
    }
    return message;
  };
  auto writeError = [&](const io::OutputError& e) {
    if (e.timedOut()) {
      std::string message =
          stalled("the controller took none of tick " + std::to_string(sim.tick()) +
                  "'s frames within " + fixed(waitLimit().count(), 1) + " s (--timeout)");
      if (controller) controller->terminate();
      return tool::ToolError(tool::kExitDataError, std::move(message));
    }
    return tool::ToolError(tool::kExitDataError, blame("the controller closed its input at tick " +
                                                       std::to_string(sim.tick())));
  };
  // A frame simulate made: to the pipeline (all of them, a controller needs every frame), and
  // to stdout and the record unless dropped.
  auto sent = [&](const io::Frame& f) {
    if (to_pipeline) {
      if (!pipe_mode || keep(f)) {
        try {
          to_pipeline->write(f);
        } catch (const io::OutputError& e) {
          if (pipe_mode && !e.timedOut()) throw;
          throw writeError(e);
        }
      }
    }
    if (!keep(f)) return;
    if (to_stdout) to_stdout->write(f);
    if (to_record) to_record->write(f);
  };
  // A frame from the controller: recorded unless it is a copy of one of simulate's own frames
  // that the pipeline passed through.
  auto received = [&](const io::Frame& f) {
    if (f.source() == kSource || !keep(f)) return;
    if (to_stdout) to_stdout->write(f);
    if (to_record) to_record->write(f);
  };
  auto flushAll = [&] {
    if (to_pipeline) {
      try {
        to_pipeline->flush();
      } catch (const io::OutputError& e) {
        if (pipe_mode && !e.timedOut()) throw;
        throw writeError(e);
      }
    }
    if (to_stdout) to_stdout->flush();
    if (to_record) to_record->flush();
  };
  auto protocolError = [&](const std::string& message) {
    if (controller) controller->terminate();
    return tool::ToolError(tool::kExitDataError, message);
  };

  io::FrameBuilder builder;
  std::vector<float> points;
  Isometry3 w_T_s;
  const auto start = Clock::now();
  Progress progress(scenario.duration);
  double physics_time = 0.0;  // wall seconds of the last advance, for --timing
  std::vector<sim::SimEvent> pending;
  sent(robotModelFrame(builder, sim));
  sent(scenarioEventFrame(builder, sim));
  sent(terrainFrame(builder, sim));
  io::Frame frame;
  while (true) {
    if (to_pipeline) to_pipeline->setWaitLimit(waitLimit());
    for (const sim::SimEvent& e : pending) sent(eventFrame(builder, sim, e));
    if (sim.sensorDue()) {
      const auto t0 = Clock::now();
      sim.capture(points, w_T_s);
      const double took = std::chrono::duration<double>(Clock::now() - t0).count();
      sent(pointCloudFrame(builder, sim, points, w_T_s,
                           flags.timing ? std::optional<double>(took) : std::nullopt));
    }
    if (const sim::VelocityCommandEntry* c = sim.commandChange())
      sent(velocityCommandFrame(builder, sim, *c));
    sent(robotStateFrame(builder, sim,
                         flags.timing ? std::optional<double>(physics_time) : std::nullopt));
    flushAll();
    progress.update(sim.time(), std::chrono::duration<double>(Clock::now() - start).count());
    if (sim.finished()) break;

    if (o.hold) {
      sim.setHold();
    } else {
      const std::uint64_t k = sim.tick();
      while (true) {
        const auto wait = waitLimit();
        const FrameSource::Status status = from_pipeline->next(frame, wait);
        if (status == FrameSource::Status::kTimeout)
          throw protocolError(stalled("the controller sent no JointCommand for tick " +
                                      std::to_string(k) + " within " + fixed(wait.count(), 1) +
                                      " s (--timeout)"));
        if (status == FrameSource::Status::kEnd)
          throw protocolError(blame("the controller's output ended at tick " + std::to_string(k) +
                                    ", before its JointCommand"));
        received(frame);
        const fb::JointCommand* cmd = frame.payload<fb::JointCommand>();
        if (cmd == nullptr) continue;
        if (frame.seq() != k)
          throw protocolError("JointCommand with seq " + std::to_string(frame.seq()) +
                              " while waiting for tick " + std::to_string(k) +
                              " (the tick protocol: formats/README.md)");
        auto span = [](const flatbuffers::Vector<double>* v) {
          return v == nullptr ? std::span<const double>()
                              : std::span<const double>(v->data(), v->size());
        };
        try {
          sim.setCommand(span(cmd->torque()), span(cmd->position()), span(cmd->velocity()),
                         span(cmd->kp()), span(cmd->kd()));
        } catch (const std::invalid_argument& e) {
          throw protocolError("JointCommand for tick " + std::to_string(k) + ": " + e.what());
        }
        break;
      }
    }
    const auto t0 = Clock::now();
    sim.advance();
    physics_time = std::chrono::duration<double>(Clock::now() - t0).count();
    pending = sim.events();
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  progress.clear();

  // The end: the pipeline sees the end of its input, finishes its last tick and closes; what
  // it writes until then is recorded too.
  if (controller) controller->closeInput();
  if (pipe_mode) {
    to_pipeline->flush();
    to_pipeline.reset();
    ::close(1);
  }
  if (from_pipeline) {
    const auto deadline = Clock::now() + timeout;
    try {
      while (from_pipeline->next(frame, deadline - Clock::now()) == FrameSource::Status::kFrame)
        received(frame);
    } catch (const io::FormatError&) {
      // A pipeline cut off mid-frame at its end: the run itself is complete.
    }
  }
  if (controller) {
    const int status = controller->wait(timeout.count());
    if (status != 0)
      tool::diagnostic(t.name(),
                       "warning: the controller exited with status " + std::to_string(status));
  }
  if (flags.timing) {
    const io::Frame run_time = runTimeEventFrame(builder, sim, wall);
    if (keep(run_time)) {
      if (to_stdout) to_stdout->write(run_time);
      if (to_record) to_record->write(run_time);
    }
  }
  if (to_stdout) to_stdout->flush();
  if (to_record) {
    to_record->finish();
    to_record.reset();
    ::close(record_fd);
  }

  const char* verdict = sim.outcome() == sim::Outcome::kCompleted ? "completed"
                        : sim.outcome() == sim::Outcome::kFell    ? "fell"
                                                                  : "missed the goal";
  std::string summary = std::string(verdict) + ": " + fixed(sim.time(), 3) + " s simulated in " +
                        fixed(wall, 2) + " s (" + fixed(wall > 0 ? sim.time() / wall : 0.0, 1) +
                        "x real time), " + std::to_string(sim.tick() + 1) + " ticks, " +
                        std::to_string(sim.cloudsTaken()) + " point clouds";
  if (!sim.events().empty()) summary += "; " + sim.events().back().text;
  throw RunEnded(sim.outcome() == sim::Outcome::kCompleted ? tool::kExitOk : 1, summary);
}

}  // namespace
}  // namespace stride::simulate

int main(int argc, char** argv) {
  using stride::simulate::Options;
  stride::tool::Tool t("simulate",
                       "Bullet closed-loop simulator: terrains, a depth camera, scenarios and the "
                       "lockstep tick protocol.");
  Options o;
  auto& opts = t.options();
  opts.add("--scenario", o.scenario, "Scenario YAML (every key: simulate(1))");
  opts.add("--robot", o.robot, "Robot URDF; overrides the scenario's robot");
  opts.add("--robot-config", o.robot_config, "Robot config YAML for --robot");
  opts.add("--seed", o.seed,
           "Seed of the sensor noise and of everything random; overrides the "
           "scenario's");
  opts.add("--duration", o.duration,
           "Simulated time, at most 3600 s (sim::kMaxDuration); overrides the scenario's", "s")
      ->check(CLI::PositiveNumber);
  opts.add("--controller", o.controller,
           "Controller pipeline, run as sh -c CMD with its stdin and stdout wired to simulate");
  opts.add("--record", o.record, "Write every frame sent and received to this file");
  opts.add("--record-compression", o.record_compression,
           "zstd level of the --record file (1 fastest .. 19 smallest); 0 writes it uncompressed")
      ->check(CLI::Range(0, 19));
  opts.flag("--hold", o.hold, "Hold the initial stance with a built-in joint PD; no controller");
  opts.add("--timeout", o.timeout,
           "Longest wait for the controller's JointCommand of a tick before giving up (the first "
           "tick waits at least 60 s)",
           "s")
      ->check(CLI::PositiveNumber);
  t.onStart([&] { stride::simulate::run(t, o); });
  return t.run(argc, argv);
}
