#include "common/tool.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <iostream>

#include "stride/common/config_error.hpp"
#include "stride/io/error.hpp"

namespace stride::tool {

void malformed(const io::Frame& frame, const std::string& why) {
  throw ToolError(kExitDataError, "frame " + std::to_string(frame.index()) + " at byte " +
                                      std::to_string(frame.offset()) + ": " + why);
}

void diagnostic(std::string_view tool, std::string_view message) {
  std::string line;
  line.reserve(tool.size() + message.size() + 3);
  line += tool;
  line += ": ";
  for (char c : message) line += (c == '\n' || c == '\r') ? ' ' : c;
  while (line.size() > tool.size() + 2 && line.back() == ' ') line.pop_back();
  line += '\n';
  // One write(2): lines of concurrent tools in a pipeline do not interleave.
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t w = ::write(2, line.data() + done, line.size() - done);
    if (w <= 0) break;
    done += static_cast<std::size_t>(w);
  }
}

Context::Context(std::string_view tool, const CommonFlags& flags,
                 const std::vector<std::string>& files, bool json_output)
    : tool_(tool),
      flags_(flags),
      out_(1, json_output ? io::Encoding::Json : io::Encoding::Binary),
      inputs_(files, [this] {
        io::ReaderOptions o;
        o.max_frame_size = flags_.max_frame_size;
        o.before_read = [this] { out_.flush(); };
        return o;
      }()) {}

void Context::forEachFrame(const std::function<void(const io::Frame&)>& fn) {
  io::Frame frame;
  while (inputs_.next(frame)) fn(frame);
}

void Context::runLoop(const LoopSpec& spec) {
  FrameLoop(tool_, flags_, out_).run(inputs_, spec);
}

Command::Command(CLI::App* app, bool inputs) : app_(app), options_(*app), inputs_(inputs) {
  app_->fallthrough();  // common flags work after a subcommand name too
  app_->footer(
      "Common options (--json, --drop, --timing, --max-frame-size): see the tool's --help.");
  if (inputs_) {
    app_->add_option("FILE", files_, "Input streams, read in order (default: stdin; - is stdin)");
  }
}

Command& Command::noInputs() {
  if (inputs_) app_->remove_option(app_->get_option("FILE"));
  inputs_ = false;
  return *this;
}

Command& Command::subcommand(const std::string& name, const std::string& summary) {
  children_.push_back(
      std::unique_ptr<Command>(new Command(app_->add_subcommand(name, summary), false)));
  app_->require_subcommand(1);
  return *children_.back();
}

std::string Command::tsv(const std::string& prefix) const {
  const std::string name = prefix + " " + app_->get_name();
  std::string s = options_.tsv(name);
  for (const auto& c : children_) s += c->tsv(name);
  return s;
}

namespace {

std::string versionText(const std::string& name) {
  return name + " (stride) " STRIDE_VERSION ", stream format " + std::to_string(io::kFormatVersion);
}

}  // namespace

Tool::Tool(std::string name, std::string summary)
    : name_(std::move(name)), app_(std::move(summary), name_), options_(app_) {
  app_.set_version_flag("--version", versionText(name_), "Print the version and exit");
  app_.footer(
      "Exit status: 0 end of input, 64 usage error, 65 malformed input, 66 unreadable file, "
      "70 internal error, 74 output error (disk full, stdout closed), 141 the reader of the "
      "output went away (quietly).");
  options_.flag("--json", flags_.json, "Write JSON Lines instead of size-prefixed binary");
  options_
      .add("--drop", flags_.drop,
           "Do not write frames of these payload types (repeatable, or a "
           "comma-separated list)")
      ->delimiter(',')
      ->allow_extra_args(false)  // one value (or comma list) per --drop; FILEs follow
      ->type_name("TYPE");
  options_.flag("--timing", flags_.timing,
                "Write the wall-clock compute time into the frames this tool makes");
  options_
      .add("--max-frame-size", flags_.max_frame_size,
           "Largest accepted input frame (binary frame or JSON line); suffixes k, M, G (x 1024)",
           "bytes")
      ->transform(CLI::AsSizeValue(false).description(""))
      ->check(CLI::Range(std::size_t{16}, io::kMaxFrameSizeCeiling).description(""))
      ->type_name("BYTES");
  // Handled in a callback, before CLI11 checks required options and subcommands.
  app_.add_flag_callback(
          "--print-option-table",
          [this] {
            print_option_table_ = true;
            throw CLI::Success();
          },
          "Print the option table as tab-separated lines (for the man pages)")
      ->group("");
}

Tool::~Tool() = default;

Tool& Tool::consume(fb::Payload type, Forward forward) {
  spec_.consumed[static_cast<std::size_t>(type)] = true;
  spec_.forward_consumed[static_cast<std::size_t>(type)] = forward == Forward::Yes;
  return *this;
}

Tool& Tool::onFrame(FrameHandler handler) {
  spec_.on_frame = std::move(handler);
  return *this;
}

Tool& Tool::onTick(TickHandler handler) {
  spec_.on_tick = std::move(handler);
  return *this;
}

Tool& Tool::onEnd(EndHandler handler) {
  spec_.on_end = std::move(handler);
  return *this;
}

Tool& Tool::onStart(std::function<void()> check) {
  on_start_ = std::move(check);
  return *this;
}

Command& Tool::command(const std::string& name, const std::string& summary) {
  commands_.push_back(
      std::unique_ptr<Command>(new Command(app_.add_subcommand(name, summary), true)));
  app_.require_subcommand(1);
  return *commands_.back();
}

namespace {

// A descriptor 0-2 that the caller closed (`>&-`) would be handed out again by the tool's first
// open(), and whatever the tool writes to stdout would land in that file (simulate --record
// wrote every frame twice). /dev/null is parked there instead, opened in the direction that
// makes every read or write on it fail with EBADF: a closed stdout stays an output error (74).
// Returns whether stdout was closed.
bool reserveStandardDescriptors() {
  bool stdout_closed = false;
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    if (fd == 1) stdout_closed = true;
    const int got = ::open("/dev/null", (fd == 0 ? O_WRONLY : O_RDONLY) | O_CLOEXEC);
    if (got >= 0 && got != fd) {
      ::dup2(got, fd);
      ::close(got);
    }
  }
  return stdout_closed;
}

}  // namespace

int Tool::run(int argc, char** argv) {
  stdout_closed_ = reserveStandardDescriptors();
  // A closed downstream pipe shows up as EPIPE (a quiet exit 141), not as a kill by SIGPIPE:
  // simulate must tell a dead controller stage (its own pipe) from a reader of its stdout.
  std::signal(SIGPIPE, SIG_IGN);
  if (commands_.empty()) {
    app_.add_option("FILE", files_, "Input streams, read in order (default: stdin; - is stdin)");
  }
  try {
    app_.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app_.exit(e, std::cout, std::cerr);
  } catch (const CLI::CallForAllHelp& e) {
    return app_.exit(e, std::cout, std::cerr);
  } catch (const CLI::CallForVersion& e) {
    return app_.exit(e, std::cout, std::cerr);
  } catch (const CLI::Success&) {
    if (print_option_table_) {
      std::string table = options_.tsv(name_);
      for (const auto& c : commands_) table += c->tsv(name_);
      std::cout << table;
    }
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    diagnostic(name_, std::string(e.what()) + " (see " + name_ + " --help)");
    return kExitUsage;
  }
  try {
    return execute();
  } catch (const ToolError& e) {
    diagnostic(name_, e.what());
    return e.exitCode();
  } catch (const ConfigError& e) {
    diagnostic(name_, e.what());
    return kExitUsage;
  } catch (const io::FormatError& e) {
    diagnostic(name_, e.what());
    return kExitDataError;
  } catch (const io::InputError& e) {
    diagnostic(name_, e.what());
    return kExitNoInput;
  } catch (const io::OutputError& e) {
    if (e.brokenPipe()) return kExitBrokenPipe;  // the reader had enough: no message
    diagnostic(name_, std::string("cannot write output: ") + e.what());
    return kExitIoError;
  } catch (const std::exception& e) {
    diagnostic(name_, std::string("internal error: ") + e.what());
    return kExitSoftware;
  } catch (...) {
    diagnostic(name_, "internal error: unknown exception");
    return kExitSoftware;
  }
}

int Tool::execute() {
  for (const std::string& name : flags_.drop) {
    const auto type = io::payloadFromName(name);
    if (!type || *type == fb::Payload::NONE) {
      throw UsageError("--drop: unknown payload type \"" + name +
                       "\" (known: " + io::payloadNameList() + ")");
    }
    flags_.dropped[static_cast<std::size_t>(*type)] = true;
  }
  if (on_start_) on_start_();
  const Command* selected = nullptr;
  for (const auto& c : commands_) {
    if (c->app_->parsed()) selected = c.get();
  }
  // A command without inputs (frames make) never reads its Inputs (stdin stays untouched).
  const std::vector<std::string>& files = selected != nullptr ? selected->files_ : files_;
  Context ctx(name_, flags_, files, flags_.json);
  if (selected != nullptr) {
    selected->body_(ctx);
  } else {
    ctx.runLoop(spec_);
  }
  ctx.out().flush();
  return kExitOk;
}

}  // namespace stride::tool
