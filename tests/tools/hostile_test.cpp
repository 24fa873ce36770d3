// Hostile input and hostile outputs, for every tool at once:
//
//   * the malformed-input table tests/malformed-inputs.md (tool x kind of input -> exit status
//     and the first words of the message) is regenerated here and must match the committed
//     file: every malformed input gets 64 or 65 and one line, never 70, never a hang (each run
//     is killed after kRunTimeout). STRIDE_UPDATE_MALFORMED_TABLE=1 rewrites the file;
//   * a reader that stops early (EPIPE) makes every tool exit quietly with 141; a full disk
//     (/dev/full) and a closed stdout stay 74 with one line;
//   * simulate --record with stdout closed writes each frame once (fd 1 is not reused).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "run_process.hpp"
#include "stride/formats/frame_generated.h"
#include "stride/io/frame.hpp"

namespace stride {
namespace {

constexpr std::chrono::seconds kRunTimeout{60};
constexpr int kHang = -1;
// Standing on flat ground, no sensor, no goal: a run of any length ends with 0.
const char* kStandScenario = STRIDE_SOURCE_DIR "/tests/tools/data/stand-push.yaml";

enum class Stdout { Capture, ReaderGone, DiskFull, Closed };

struct ToolRun {
  int status = kHang;  // exit status, 128 + signal, or kHang when killed after kRunTimeout
  std::string err;
};

// Runs argv with `input` on stdin and stdout as asked; kills it after kRunTimeout.
ToolRun runTool(const std::vector<std::string>& argv, const std::string& input, Stdout out) {
  const int in = ::memfd_create("stdin", 0), err = ::memfd_create("stderr", 0),
            cap = ::memfd_create("stdout", 0);
  if (::write(in, input.data(), input.size()) != static_cast<ssize_t>(input.size()))
    throw std::runtime_error("write stdin");
  ::lseek(in, 0, SEEK_SET);
  int pipe_fds[2] = {-1, -1};
  if (out == Stdout::ReaderGone) {
    if (::pipe(pipe_fds) != 0) throw std::runtime_error("pipe");
    ::close(pipe_fds[0]);  // the reader is gone before the first write
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(in, 0);
    ::dup2(err, 2);
    switch (out) {
      case Stdout::Capture:
        ::dup2(cap, 1);
        break;
      case Stdout::ReaderGone:
        ::dup2(pipe_fds[1], 1);
        break;
      case Stdout::DiskFull: {
        const int full = ::open("/dev/full", O_WRONLY);
        ::dup2(full, 1);
        break;
      }
      case Stdout::Closed:
        ::close(1);
        break;
    }
    // SIGPIPE as a shell leaves it (default): the tools must handle it themselves.
    ::signal(SIGPIPE, SIG_DFL);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  if (pipe_fds[1] >= 0) ::close(pipe_fds[1]);
  ToolRun r;
  const auto deadline = std::chrono::steady_clock::now() + kRunTimeout;
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) {
      r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      break;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      r.status = kHang;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  r.err = test::readAll(err);
  ::close(in);
  ::close(err);
  ::close(cap);
  return r;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream s(text);
  for (std::string l; std::getline(s, l);) v.push_back(l);
  return v;
}

std::string readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void writeFile(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// --- the tools and their valid streams ------------------------------------------------------

struct ToolUnderTest {
  std::string name;
  std::string binary;
  std::vector<std::string> args;  // before the input (simulate reads a FILE: appended)
  std::string consumed;           // the payload type its consumer reads
  bool input_is_file = false;     // simulate: the JointCommand stream is a FILE, not stdin
};

std::vector<ToolUnderTest> tools() {
  return {
      {"map-fuse", MAP_FUSE_BINARY, {}, "PointCloud"},
      {"map-score", MAP_SCORE_BINARY, {}, "ElevationMap"},
      {"footholds", FOOTHOLDS_BINARY, {}, "ElevationMap"},
      {"com-plan", COM_PLAN_BINARY, {}, "ContactSchedule"},
      {"wbc-step", WBC_STEP_BINARY, {}, "MotionPlan"},
      {"simulate",
       SIMULATE_BINARY,
       {"--scenario", kStandScenario, "--duration", "0.0075"},
       "JointCommand",
       true},
      {"frames", FRAMES_BINARY, {"cat"}, "RobotState"},
  };
}

std::size_t indexOfType(const std::vector<std::string>& json_lines, const std::string& type) {
  for (std::size_t i = 0; i < json_lines.size(); ++i) {
    if (json_lines[i].find("\"payload_type\":\"" + type + "\"") != std::string::npos) return i;
  }
  throw std::runtime_error("no " + type + " frame in the valid stream");
}

// The JSON lines of a valid stream for the tool: every payload once (examples/streams), or for
// simulate the JointCommands of its first three ticks (the default robot has 12 joints).
std::vector<std::string> validLines(const ToolUnderTest& t) {
  if (t.name != "simulate") {
    // Its RobotModel is a stub: the example robot's instead, so every consumer starts.
    const std::string examples = STRIDE_SOURCE_DIR "/examples/robots/";
    const test::ProcessResult model = test::runProcess(
        {FRAMES_BINARY, "--json", "make", "RobotModel", "--robot", examples + "anymal_class.urdf",
         "--robot-config", examples + "anymal_class.yaml"});
    if (model.status != 0) throw std::runtime_error("frames make RobotModel: " + model.err);
    std::vector<std::string> v =
        lines(readFile(STRIDE_SOURCE_DIR "/examples/streams/one-of-each.jsonl"));
    v.at(0) = lines(model.out).at(0);
    // Its Footholds frame has two legs, not the robot's four (com-plan refuses it).
    v.erase(v.begin() + static_cast<std::ptrdiff_t>(indexOfType(v, "Footholds")));
    // A second tick after every other frame, so each consumer runs on what it consumes.
    const std::string state = v.at(indexOfType(v, "RobotState"));
    const std::string stamp = "\"stamp\":1.2025,\"seq\":481";
    v.push_back(state.substr(0, state.find(stamp)) + "\"stamp\":1.205,\"seq\":482" +
                state.substr(state.find(stamp) + stamp.size()));
    return v;
  }
  std::vector<std::string> v;
  for (int k = 0; k < 3; ++k) {
    std::string torque;
    for (int j = 0; j < 12; ++j) torque += j == 0 ? "0.0" : ",0.0";
    v.push_back("{\"stamp\":" + std::to_string(k * 0.0025) + ",\"seq\":" + std::to_string(k) +
                ",\"source\":\"test\",\"payload_type\":\"JointCommand\",\"payload\":{\"torque\":[" +
                torque + "]}}");
  }
  return v;
}

std::string joinLines(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& l : v) s += l + "\n";
  return s;
}

// The binary form of a JSON stream (frames cat), and the byte offsets of its frames.
std::string toBinary(const std::string& json) {
  const test::ProcessResult r = test::runProcess({FRAMES_BINARY, "cat"}, json);
  if (r.status != 0) throw std::runtime_error("frames cat: " + r.err);
  return r.out;
}

std::vector<std::size_t> frameOffsets(const std::string& binary) {
  std::vector<std::size_t> offsets;
  for (std::size_t at = 0; at + 4 <= binary.size();) {
    offsets.push_back(at);
    std::uint32_t n;
    std::memcpy(&n, binary.data() + at, 4);
    at += 4 + n;
  }
  return offsets;
}

// A frame whose union says `type` but whose table is an Event's (built by hand: FrameBuilder
// would refuse it).
std::string wrongPayloadFrame(const std::string& type) {
  flatbuffers::FlatBufferBuilder fbb;
  const auto event = fb::CreateEventDirect(fbb, fb::EventLevel::Warning, "wrong_type",
                                           "an Event table behind another payload type");
  fb::Payload tag = fb::Payload::NONE;
  for (int i = 1; i <= static_cast<int>(fb::Payload::MAX); ++i) {
    if (type == fb::EnumNamePayload(static_cast<fb::Payload>(i))) tag = static_cast<fb::Payload>(i);
  }
  const auto source = fbb.CreateString("test");
  fb::FrameBuilder fr(fbb);
  fr.add_stamp(1.2);
  fr.add_source(source);
  fr.add_payload_type(tag);
  fr.add_payload(event.Union());
  fbb.FinishSizePrefixed(fr.Finish(), fb::FrameIdentifier());
  return {reinterpret_cast<const char*>(fbb.GetBufferPointer()), fbb.GetSize()};
}

std::string nanFilled(const std::string& line) {
  // Every decimal number inside the payload becomes NaN (map layers may hold NaN: "unknown").
  const std::size_t at = line.find("\"payload\":");
  static const std::regex decimal(R"(-?[0-9]+\.[0-9]+([eE][-+]?[0-9]+)?)");
  return line.substr(0, at) + std::regex_replace(line.substr(at), decimal, "NaN");
}

// Every kind of hostile input for the tool, by name, in table order.
std::vector<std::pair<std::string, std::string>> hostileInputs(const ToolUnderTest& t) {
  const std::vector<std::string> json = validLines(t);
  const std::string valid_json = joinLines(json);
  const std::string binary = toBinary(valid_json);
  const std::vector<std::size_t> offsets = frameOffsets(binary);
  const std::size_t target = indexOfType(json, t.consumed);
  const std::size_t begin = offsets.at(target);
  const std::size_t end = target + 1 < offsets.size() ? offsets[target + 1] : binary.size();
  auto withLineAt1 = [&](const std::string& bad) {
    std::vector<std::string> v = json;
    v.insert(v.begin() + 1, bad);
    return joinLines(v);
  };
  std::vector<std::pair<std::string, std::string>> k;
  k.emplace_back("valid (binary)", binary);
  {
    std::mt19937 rng(17);
    std::string bytes(4096, '\0');
    for (char& c : bytes) c = static_cast<char>(rng());
    bytes[0] = '\x01';
    k.emplace_back("random bytes", bytes);
  }
  k.emplace_back("truncated", binary.substr(0, begin + (end - begin) / 2));
  {
    std::string s = binary.substr(0, end);
    const std::uint32_t huge = 0x7fffffffu;
    std::memcpy(s.data() + begin, &huge, 4);
    k.emplace_back("oversized length prefix", s);
  }
  {
    std::vector<std::string> v = json;
    v[target] = nanFilled(v[target]);
    k.emplace_back("NaN-filled " + t.consumed, joinLines(v));
  }
  k.emplace_back("wrong payload type",
                 binary.substr(0, begin) + wrongPayloadFrame(t.consumed) + binary.substr(end));
  {
    std::string s = binary;
    std::mt19937 rng(5);
    for (int i = 0; i < 8; ++i) {
      const std::size_t byte = begin + 4 + rng() % (end - begin - 4);
      s[byte] = static_cast<char>(s[byte] ^ (1 << (rng() % 8)));
    }
    k.emplace_back("bit flips", s);
  }
  k.emplace_back("JSON: include \"FILE\";", withLineAt1("include \"/dev/stdin\";"));
  k.emplace_back("JSON: namespace x;", withLineAt1("namespace x;"));
  k.emplace_back("JSON: unquoted keys",
                 withLineAt1("{payload_type: \"Event\", payload: {code: \"b\"}}"));
  k.emplace_back("JSON: single quotes",
                 withLineAt1("{\"payload_type\":\"Event\",\"payload\":{\"code\":'b'}}"));
  k.emplace_back("JSON: trailing comma",
                 withLineAt1("{\"payload_type\":\"Event\",\"payload\":{\"code\":\"b\",}}"));
  k.emplace_back("JSON: comment",
                 withLineAt1("{\"payload_type\":\"Event\",\"payload\":{\"code\":\"b\"}} // hi"));
  k.emplace_back("JSON led by a BOM", "\xef\xbb\xbf" + valid_json);
  k.emplace_back("JSON led by blank lines, spaces", "\n  \n " + valid_json);
  return k;
}

// "simulate: /tmp/stride-test-xx/in: frame 1 ..." -> "FILE: frame 1 ...", first 14 words.
std::string firstWords(const std::string& line, const std::string& tool, const std::string& file) {
  std::string s = line.rfind(tool + ": ", 0) == 0 ? line.substr(tool.size() + 2) : line;
  if (!file.empty()) {
    for (std::size_t at; (at = s.find(file)) != std::string::npos;)
      s.replace(at, file.size(), "FILE");
  }
  std::istringstream words(s);
  std::string out, w;
  for (int i = 0; i < 14 && words >> w; ++i) out += (i ? " " : "") + w;
  for (char& c : out) {
    if (c == '|') c = '/';
  }
  return out;
}

const char* kTablePath = STRIDE_SOURCE_DIR "/tests/malformed-inputs.md";

std::string tableHeader() {
  return "# Malformed input: what every tool answers\n"
         "\n"
         "Generated by `tests/tools/hostile_test.cpp` (test `Hostile.MalformedInputTable`),\n"
         "which fails when the tools' answers differ from this file;\n"
         "`STRIDE_UPDATE_MALFORMED_TABLE=1 ctest -R Hostile` rewrites it. Inputs are built\n"
         "from `examples/streams/one-of-each.jsonl` with the example robot's RobotModel\n"
         "(simulate: three JointCommands, read as its FILE); the JSON leniencies are a second\n"
         "line after a valid first one. Exit 64 is the command line and its config files, 65\n"
         "data; every non-zero answer is one line on stderr; none may be 70 or hang (each run\n"
         "is killed after 60 s).\n"
         "\n"
         "| tool | input | exit | message (first words, after `tool: `) |\n"
         "|---|---|---|---|\n";
}

TEST(Hostile, MalformedInputTable) {
  std::string table = tableHeader();
  for (const ToolUnderTest& t : tools()) {
    for (const auto& [kind, bytes] : hostileInputs(t)) {
      test::ScratchDir dir;
      std::vector<std::string> argv{t.binary};
      argv.insert(argv.end(), t.args.begin(), t.args.end());
      std::string file;
      ToolRun r;
      if (t.input_is_file) {
        file = dir.file("in");
        writeFile(file, bytes);
        argv.push_back(file);
        r = runTool(argv, "", Stdout::Capture);
      } else {
        r = runTool(argv, bytes, Stdout::Capture);
      }
      const std::vector<std::string> err = lines(r.err);
      SCOPED_TRACE(t.name + " on " + kind + ": " + r.err);
      EXPECT_NE(r.status, kHang) << "hangs";
      EXPECT_NE(r.status, 70);
      EXPECT_TRUE(r.status == 0 || r.status == 64 || r.status == 65) << r.status;
      if (r.status != 0) {
        EXPECT_EQ(err.size(), 1u);
      }
      const bool must_pass =
          kind.rfind("valid", 0) == 0 || kind.find(" led by ") != std::string::npos;
      const bool may_pass = must_pass || kind == "bit flips";
      if (must_pass) {
        EXPECT_EQ(r.status, 0);
      }
      if (!may_pass) {
        EXPECT_NE(r.status, 0);
      }
      table += "| " + t.name + " | " + kind + " | " +
               (r.status == kHang ? std::string("hang") : std::to_string(r.status)) + " | " +
               // A run that succeeds may print a summary with wall-clock times: left out.
               (err.empty() || r.status == 0 ? std::string() : firstWords(err[0], t.name, file)) +
               " |\n";
    }
  }
  if (std::getenv("STRIDE_UPDATE_MALFORMED_TABLE") != nullptr) {
    writeFile(kTablePath, table);
    return;
  }
  const std::string committed = readFile(kTablePath);
  if (committed != table) {
    const auto want = lines(committed), got = lines(table);
    for (std::size_t i = 0; i < std::max(want.size(), got.size()); ++i) {
      const std::string w = i < want.size() ? want[i] : "", g = i < got.size() ? got[i] : "";
      EXPECT_EQ(w, g) << "tests/malformed-inputs.md line " << i + 1;
    }
  }
}

// --- output errors ----------------------------------------------------------------------------

// What makes each tool write: a valid stream on stdin (simulate: --hold, no input).
std::pair<std::vector<std::string>, std::string> writingRun(const ToolUnderTest& t) {
  std::vector<std::string> argv{t.binary};
  if (t.name == "simulate") {
    argv.insert(argv.end(), {"--scenario", kStandScenario, "--hold", "--duration", "0.05"});
    return {argv, ""};
  }
  argv.insert(argv.end(), t.args.begin(), t.args.end());
  return {argv, toBinary(joinLines(validLines(t)))};
}

TEST(Hostile, EveryToolExitsQuietlyWhenItsReaderStops) {
  // `frames cat --json run.strd | head`: EPIPE is a normal end, status 141, nothing on stderr.
  for (const ToolUnderTest& t : tools()) {
    const auto [argv, input] = writingRun(t);
    const ToolRun r = runTool(argv, input, Stdout::ReaderGone);
    EXPECT_EQ(r.status, 141) << t.name << ": " << r.err;
    EXPECT_EQ(r.err, "") << t.name;
  }
}

TEST(Hostile, EveryToolReportsAFullDiskAndAClosedStdout) {
  for (const ToolUnderTest& t : tools()) {
    const auto [argv, input] = writingRun(t);
    ToolRun r = runTool(argv, input, Stdout::DiskFull);
    EXPECT_EQ(r.status, 74) << t.name << ": " << r.err;
    EXPECT_EQ(r.err, t.name + ": cannot write output: write failed: No space left on device\n");
    r = runTool(argv, input, Stdout::Closed);
    EXPECT_EQ(r.status, 74) << t.name << ": " << r.err;
    EXPECT_EQ(r.err, t.name + ": cannot write output: write failed: Bad file descriptor\n");
  }
}

TEST(Hostile, SimulateRecordsEachFrameOnceWithStdoutClosed) {
  // With stdout closed, open() would hand --record descriptor 1, and every frame went to it
  // twice (once as stdout, once as the record). The record must equal a run's with stdout open.
  test::ScratchDir dir;
  const std::string closed = dir.file("closed.strd"), open = dir.file("open.strd");
  const std::vector<std::string> base{SIMULATE_BINARY, "--scenario", kStandScenario, "--hold",
                                      "--duration",    "0.05",       "--record"};
  auto argv = base;
  argv.push_back(closed);
  ToolRun r = runTool(argv, "", Stdout::Closed);
  ASSERT_EQ(r.status, 0) << r.err;
  argv = base;
  argv.push_back(open);
  r = runTool(argv, "", Stdout::Capture);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string a = readFile(closed), b = readFile(open);
  EXPECT_FALSE(b.empty());
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << "records differ";
}

// --- bounds and NaN where a value enters ----------------------------------------------------

// Exit `status` and one stderr line containing `what`.
void expectRefused(const ToolRun& r, int status, const std::string& what) {
  EXPECT_EQ(r.status, status) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
}

// Every payload once, with the example robot (the valid stream of the filters).
std::string oneOfEach() {
  return joinLines(validLines(tools().front()));
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  if (at == std::string::npos) throw std::runtime_error("not in the stream: " + from);
  return s.replace(at, from.size(), to);
}

TEST(HostileBounds, SimulateRefusesANaNOrAbsurdDuration) {
  // `--duration nan` ran until killed; 1e300 likewise. The command line and the scenario are 64.
  for (const char* d : {"nan", "1e300", "3601"}) {
    expectRefused(runTool({SIMULATE_BINARY, "--hold", "--duration", d}, "", Stdout::Capture), 64,
                  "--duration must be > 0 and <= 3600 s");
  }
  test::ScratchDir dir;
  writeFile(dir.file("long.yaml"), "duration: 1e300\n");
  expectRefused(runTool({SIMULATE_BINARY, "--hold", "--scenario", dir.file("long.yaml")}, "",
                        Stdout::Capture),
                64, "duration: must be <= 3600 s, got 1e300");
}

TEST(HostileBounds, NaNInARobotConfigIsMalformedData) {
  test::ScratchDir dir;
  const std::string examples = STRIDE_SOURCE_DIR "/examples/robots/";
  const std::string config = replaced(readFile(examples + "anymal_class.yaml"),
                                      "LF: [0.0, 0.7, -0.9]", "LF: [.nan, 0.7, -0.9]");
  writeFile(dir.file("nan.yaml"), config);
  expectRefused(runTool({FRAMES_BINARY, "make", "RobotModel", "--robot",
                         examples + "anymal_class.urdf", "--robot-config", dir.file("nan.yaml")},
                        "", Stdout::Capture),
                65, "nominal_stance.LF' must list finite numbers (rad), got .nan");
  // The same config inside a stream's RobotModel (made by hand: frames make refuses it): 65
  // from footholds, which exited 70 on it.
  const test::ProcessResult good = test::runProcess(
      {FRAMES_BINARY, "--json", "make", "RobotModel", "--robot", examples + "anymal_class.urdf",
       "--robot-config", examples + "anymal_class.yaml"});
  ASSERT_EQ(good.status, 0) << good.err;
  const std::string bad_model = replaced(good.out, "LF: [0.0, 0.7, -0.9]", "LF: [.nan, 0.7, -0.9]");
  std::vector<std::string> rest = lines(oneOfEach());
  rest.erase(rest.begin());  // its own RobotModel
  for (const char* tool : {FOOTHOLDS_BINARY, COM_PLAN_BINARY, WBC_STEP_BINARY}) {
    expectRefused(runTool({tool}, bad_model + joinLines(rest), Stdout::Capture), 65,
                  "nominal_stance.LF' must list finite numbers");
  }
}

TEST(HostileBounds, MapResolutionIsBoundedWhereItEnters) {
  // 64 on map-fuse's command line; 65 in an ElevationMap frame (map-score's normals and
  // footholds' grid walks grow with 1/resolution).
  expectRefused(
      runTool({MAP_FUSE_BINARY, "--resolution", "1e-9", "--length-x", "1e-9", "--length-y", "1e-9"},
              "", Stdout::Capture),
      64, "--resolution must be between 0.001 and 1 m (got 1e-09)");
  expectRefused(runTool({MAP_FUSE_BINARY, "--resolution", "2"}, "", Stdout::Capture), 64,
                "--resolution must be between 0.001 and 1 m (got 2)");
  // The ElevationMap's resolution (the stream's Terrain frame has one too).
  std::string fine = oneOfEach();
  const std::size_t map_at = fine.find("\"payload_type\":\"ElevationMap\"");
  ASSERT_NE(map_at, std::string::npos);
  fine = fine.substr(0, map_at) +
         replaced(fine.substr(map_at), "\"resolution\":0.02", "\"resolution\":1e-9");
  expectRefused(runTool({MAP_SCORE_BINARY}, fine, Stdout::Capture), 65,
                "payload.resolution must be between 0.001 and 1 m (got 1e-09)");
  expectRefused(runTool({FOOTHOLDS_BINARY}, fine, Stdout::Capture), 65,
                "payload.resolution must be between 0.001 and 1 m");
}

TEST(HostileBounds, ComPlanRefusesASupportPhaseBeyondTheHorizonBound) {
  // One 20 s support phase cost 2.3 s and 352 MB per plan.
  const std::string long_phase =
      replaced(oneOfEach(), "\"end\":1.8},\"legs\":[1,2]", "\"end\":21.4},\"legs\":[1,2]");
  expectRefused(runTool({COM_PLAN_BINARY}, long_phase, Stdout::Capture), 65,
                "ContactSchedule support phases span 20.2");
}

TEST(HostileBounds, ComPlanRatesFitATickCount) {
  // round(tick-rate / rate) overflowed its integer for absurd rates.
  expectRefused(runTool({COM_PLAN_BINARY, "--tick-rate", "1e300"}, "", Stdout::Capture), 64,
                "--tick-rate must be <= 100000 Hz");
  expectRefused(runTool({COM_PLAN_BINARY, "--rate", "1e-300"}, "", Stdout::Capture), 64,
                "--rate must be 0 (every tick) or >= 0.01 Hz");
}

TEST(HostileBounds, ComPlanSampleGridsHaveAFloor) {
  // A 1e-9 s sample interval would make a plan of billions of rows; the grids have a floor, and
  // the line band cannot be negative.
  test::ScratchDir dir;
  writeFile(dir.file("zmp.yaml"), "horizon:\n  zmp_sample_interval: 1e-9\n");
  expectRefused(runTool({COM_PLAN_BINARY, "--config", dir.file("zmp.yaml")}, "", Stdout::Capture),
                64, "horizon.zmp_sample_interval: must be >= 0.005 s");
  writeFile(dir.file("cost.yaml"), "horizon:\n  sample_interval: 1e-9\n");
  expectRefused(runTool({COM_PLAN_BINARY, "--config", dir.file("cost.yaml")}, "", Stdout::Capture),
                64, "horizon.sample_interval: must be >= 0.010 s");
  writeFile(dir.file("band.yaml"), "constraints:\n  zmp_line_band: -1\n");
  expectRefused(runTool({COM_PLAN_BINARY, "--config", dir.file("band.yaml")}, "", Stdout::Capture),
                64, "constraints.zmp_line_band: must be >= 0");
}

TEST(HostileBounds, NaNInAToolConfigIsAUsageError) {
  test::ScratchDir dir;
  writeFile(dir.file("nan.yaml"), "fusion:\n  min_variance: .nan\n");
  expectRefused(runTool({MAP_FUSE_BINARY, "--config", dir.file("nan.yaml")}, "", Stdout::Capture),
                64, "fusion.min_variance: expected a finite number, got '.nan'");
  writeFile(dir.file("horizon.yaml"), "horizon: 20\n");
  expectRefused(
      runTool({FOOTHOLDS_BINARY, "--config", dir.file("horizon.yaml")}, "", Stdout::Capture), 64,
      "horizon: must be > 0 and <= 4 s");
}

}  // namespace
}  // namespace stride
