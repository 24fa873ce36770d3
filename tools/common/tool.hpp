#pragma once
// The shared skeleton of every stride tool (stride_tool): one option table from which --help
// and --version come, the flags every tool has, the exit codes of formats/README.md, one-line
// diagnostics "<tool>: <message>" on stderr, and the frame loop of the tick protocol:
//
//   * read frames from the FILEs given (or stdin), keep the latest frame of every consumed
//     payload type, and pass on every frame (consumed ones too, unless the tool says it
//     replaces them; never the --drop types);
//   * when a RobotState arrives (it ends tick k), call the tick handler; the frames it emits
//     are stamped with the state's stamp and seq, source = the tool's name (compute_time only
//     with --timing) and written BEFORE the RobotState is forwarded; then flush, so the next
//     process has the whole tick;
//   * output is also flushed before any read that may block, so pipes never deadlock.
//
// A filter's main.cpp:
//
//   int main(int argc, char** argv) {
//     stride::tool::Tool t("map-score", "Adds the foothold score layers to the map.");
//     double radius = 0.05;
//     t.options().add("--radius", radius, "normal estimation radius", "m");
//     t.consume<stride::fb::ElevationMap>(stride::tool::Forward::No);  // replaced below
//     t.onTick([&](const stride::tool::Tick& tick, stride::tool::Emitter& out) {
//       if (!tick.isNew<stride::fb::ElevationMap>()) return;
//       const auto* map = tick.latest<stride::fb::ElevationMap>();
//       out.emit(stride::fb::CreateElevationMap(out.fbb(), ...));
//     });
//     return t.run(argc, argv);
//   }
#include <array>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/option_table.hpp"
#include "stride/formats/frame_generated.h"
#include "stride/io/frame.hpp"
#include "stride/io/frame_builder.hpp"
#include "stride/io/reader.hpp"
#include "stride/io/schema.hpp"
#include "stride/io/writer.hpp"

namespace stride::tool {

// Exit status (formats/README.md, "Exit status"; sysexits.h values). 74 is added for output that
// can't be written (a full disk, a closed stdout). A reader that stops early (`frames cat --json
// run.strd | head`, EPIPE) is normal in a pipeline: the tool then exits quietly with 141, the
// status a shell shows for `cat` killed by SIGPIPE, so `set -o pipefail` treats every tool alike
// and a cut-off run (simulate) never looks like a completed one (0).
enum ExitCode : int {
  kExitOk = 0,            // end of input
  kExitUsage = 64,        // bad flags or arguments
  kExitDataError = 65,    // malformed input: names frame index, byte offset and reason
  kExitNoInput = 66,      // a file that can't be opened or read
  kExitSoftware = 70,     // internal error (a bug)
  kExitIoError = 74,      // output can't be written
  kExitBrokenPipe = 141,  // the reader of stdout went away (128 + SIGPIPE); nothing printed
};

// An error with its exit status; the message becomes the one stderr line.
class ToolError : public std::runtime_error {
 public:
  ToolError(int exit_code, const std::string& message)
      : std::runtime_error(message), exit_code_(exit_code) {}
  int exitCode() const { return exit_code_; }

 private:
  int exit_code_;
};

// Thrown by a tool's own validation (onStart, option checks): exit 64.
class UsageError : public ToolError {
 public:
  explicit UsageError(const std::string& message) : ToolError(kExitUsage, message) {}
};

// Malformed input in a frame that passed the reader's checks but not the stage's: ToolError(65)
// with "frame N at byte B: why", the form every reader error has.
[[noreturn]] void malformed(const io::Frame& frame, const std::string& why);

inline constexpr std::size_t kPayloadSlots = static_cast<std::size_t>(fb::Payload::MAX) + 1;

// The flags every tool has.
struct CommonFlags {
  bool json = false;              // --json: write JSON Lines instead of binary
  std::vector<std::string> drop;  // --drop TYPE[,TYPE]: never write these types
  bool timing = false;            // --timing: write compute_time into emitted frames
  std::size_t max_frame_size = io::kDefaultMaxFrameSize;  // --max-frame-size BYTES
  std::array<bool, kPayloadSlots> dropped{};              // --drop resolved to payload types
  bool isDropped(fb::Payload t) const { return dropped[static_cast<std::size_t>(t)]; }
};

// Prints "<tool>: <message>" as one line on stderr (newlines in message become spaces).
void diagnostic(std::string_view tool, std::string_view message);

// Frames the handlers emit, stamped and written in order.
class Emitter {
 public:
  // The builder to create the payload in; valid until emit().
  flatbuffers::FlatBufferBuilder& fbb() { return builder_.fbb(); }
  // Wraps the payload in a frame (stamp, seq of the current tick, source = tool name,
  // compute_time with --timing) and writes it unless its type is dropped.
  template <class T>
  void emit(flatbuffers::Offset<T> payload) {
    emit(fb::PayloadTraits<T>::enum_value, payload.Union());
  }
  void emit(fb::Payload type, flatbuffers::Offset<void> payload);
  // An Event frame: a solver that fails is not an error, the stage says so here and goes on.
  void event(fb::EventLevel level, std::string_view code, std::string_view text);
  // Writes an already built frame as it is (no restamping).
  void forward(const io::Frame& frame);

  double stamp() const { return stamp_; }
  std::uint64_t seq() const { return seq_; }

 private:
  friend class FrameLoop;
  Emitter(std::string_view tool, io::Writer& out, const CommonFlags& flags)
      : tool_(tool), out_(out), flags_(flags) {}
  void begin(const io::Frame& trigger);

  std::string_view tool_;
  io::Writer& out_;
  const CommonFlags& flags_;
  io::FrameBuilder builder_;
  io::Frame scratch_;
  double stamp_ = 0.0;
  std::uint64_t seq_ = 0;
  std::chrono::steady_clock::time_point start_;
};

// What a tick handler sees: the RobotState that ends tick k and the latest frame of every
// consumed type.
class Tick {
 public:
  const io::Frame& state() const { return state_; }
  const fb::RobotState& robotState() const { return *state_.payload<fb::RobotState>(); }
  double stamp() const { return state_.stamp(); }
  std::uint64_t seq() const { return state_.seq(); }
  // Number of ticks before this one in the stream (0 for the first RobotState).
  std::uint64_t index() const { return index_; }

  // The latest frame of a consumed type, or nullptr if none has arrived yet.
  const io::Frame* latestFrame(fb::Payload type) const;
  template <class T>
  const T* latest() const {
    const io::Frame* f = latestFrame(fb::PayloadTraits<T>::enum_value);
    return f == nullptr ? nullptr : f->payload<T>();
  }
  // True when a frame of the type arrived during this tick (after the previous RobotState).
  bool isNew(fb::Payload type) const;
  template <class T>
  bool isNew() const {
    return isNew(fb::PayloadTraits<T>::enum_value);
  }

 private:
  friend class FrameLoop;
  Tick(const io::Frame& state, std::uint64_t index, const std::vector<io::Frame>& latest,
       const std::array<std::uint64_t, kPayloadSlots>& arrived)
      : state_(state), index_(index), latest_(latest), arrived_(arrived) {}
  const io::Frame& state_;
  std::uint64_t index_;
  const std::vector<io::Frame>& latest_;
  const std::array<std::uint64_t, kPayloadSlots>& arrived_;
};

enum class Forward { Yes, No };

using FrameHandler = std::function<void(const io::Frame&, Emitter&)>;
using TickHandler = std::function<void(const Tick&, Emitter&)>;
using EndHandler = std::function<void(Emitter&)>;

// What the frame loop does with a stream.
struct LoopSpec {
  std::array<bool, kPayloadSlots> consumed{};
  std::array<bool, kPayloadSlots> forward_consumed{};
  FrameHandler on_frame;  // every consumed frame, as it arrives (after it became latest)
  TickHandler on_tick;    // every RobotState, before it is forwarded
  EndHandler on_end;      // at the end of input
  // Frames for which this returns false are not passed on (frames select).
  std::function<bool(const io::Frame&)> keep;
};

// The inputs of a run: FILEs in order (or stdin), each read with its own Reader (so each
// file's encoding is detected on its own). Every file is opened before the first read.
class Inputs {
 public:
  Inputs(const std::vector<std::string>& files, io::ReaderOptions options);
  ~Inputs();
  // The next frame of the inputs; false after the last. Malformed input throws ToolError(65)
  // naming the file (unless stdin), the frame index, byte offset and reason.
  bool next(io::Frame& frame);
  // "-" for stdin.
  const std::string& currentName() const;

 private:
  struct Source;
  std::vector<std::unique_ptr<Source>> sources_;
  std::size_t current_ = 0;
  io::ReaderOptions options_;
};

// The tick-protocol loop over Inputs, writing to a Writer.
class FrameLoop {
 public:
  FrameLoop(std::string_view tool, const CommonFlags& flags, io::Writer& out)
      : tool_(tool), flags_(flags), out_(out) {}
  void run(Inputs& inputs, const LoopSpec& spec);

 private:
  std::string_view tool_;
  const CommonFlags& flags_;
  io::Writer& out_;
};

// What a subcommand's body (and the default loop) works with.
class Context {
 public:
  std::string_view toolName() const { return tool_; }
  const CommonFlags& flags() const { return flags_; }
  // stdout, binary or JSON Lines (--json).
  io::Writer& out() { return out_; }
  // The inputs; the output is flushed before every read that may block.
  Inputs& inputs() { return inputs_; }
  // Calls fn for every input frame in order.
  void forEachFrame(const std::function<void(const io::Frame&)>& fn);
  // Runs the tick-protocol loop (consume / forward / tick handler / flush).
  void runLoop(const LoopSpec& spec);
  void warn(std::string_view message) const { diagnostic(tool_, message); }

 private:
  friend class Tool;
  Context(std::string_view tool, const CommonFlags& flags, const std::vector<std::string>& files,
          bool json_output);
  std::string_view tool_;
  const CommonFlags& flags_;
  io::Writer out_;
  Inputs inputs_;
};

// A subcommand (frames cat, frames stats, ...): its own options, files and body.
class Command {
 public:
  OptionTable& options() { return options_; }
  CLI::App& cli() { return *app_; }
  // The body; runs after all options are parsed and checked.
  Command& run(std::function<void(Context&)> body) {
    body_ = std::move(body);
    return *this;
  }
  // For commands that read nothing (frames make): no FILE arguments.
  Command& noInputs();
  // A nested subcommand with its own option table (frames make VelocityCommand); the parent's
  // body checks which one was given with sub.given().
  Command& subcommand(const std::string& name, const std::string& summary);
  bool given() const { return app_->parsed(); }

 private:
  friend class Tool;
  Command(CLI::App* app, bool inputs);
  std::string tsv(const std::string& prefix) const;
  CLI::App* app_;
  OptionTable options_;
  std::vector<std::string> files_;
  bool inputs_ = true;
  std::function<void(Context&)> body_;
  std::vector<std::unique_ptr<Command>> children_;
};

class Tool {
 public:
  Tool(std::string name, std::string summary);
  ~Tool();

  const std::string& name() const { return name_; }
  OptionTable& options() { return options_; }
  CLI::App& cli() { return app_; }
  const CommonFlags& flags() const { return flags_; }
  // True when the tool was started with stdout closed (`>&-`); writing to it then fails (74).
  bool stdoutClosed() const { return stdout_closed_; }

  // Filter tools: keep the latest frame of these types for the tick handler. Forward::No for
  // a type the tool replaces with its own output (it is then not passed on).
  Tool& consume(fb::Payload type, Forward forward = Forward::Yes);
  template <class T>
  Tool& consume(Forward forward = Forward::Yes) {
    return consume(fb::PayloadTraits<T>::enum_value, forward);
  }
  Tool& onFrame(FrameHandler handler);
  Tool& onTick(TickHandler handler);
  Tool& onEnd(EndHandler handler);
  // Validation after parsing, before any I/O; throw UsageError to exit 64.
  Tool& onStart(std::function<void()> check);

  // Tools made of subcommands (frames): each has its own options and body.
  Command& command(const std::string& name, const std::string& summary);

  // Parses, validates, runs; returns the exit status for main() to return.
  int run(int argc, char** argv);

 private:
  int execute();
  std::string name_;
  CLI::App app_;
  OptionTable options_;
  CommonFlags flags_;
  LoopSpec spec_;
  std::vector<std::string> files_;
  std::function<void()> on_start_;
  std::vector<std::unique_ptr<Command>> commands_;
  bool print_option_table_ = false;
  bool stdout_closed_ = false;
};

}  // namespace stride::tool
