// The `frames` binary run as a child process on small fixture streams: every kind of bad input
// ends with exit 65 and exactly one stderr line naming frame index, byte offset and reason
// (under an address-space limit far below the frame-size limit, so any big allocation would
// crash instead); the subcommands' outputs are checked against the fixtures' known contents.
#include <gtest/gtest.h>

#include <poll.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <regex>

#include "../io/sample_frames.hpp"
#include "../io/stream_buffers.hpp"
#include "run_process.hpp"
#include "stride/io/frame_builder.hpp"
#include "stride/io/json_writer.hpp"

namespace stride {
namespace {

using test::ProcessResult;

// Address space for each run: libstride's own dependencies (OpenCV's imgcodecs pulls in GDAL
// and ~140 shared libraries) map about 200 MiB before main(), so the limit leaves about 300 MiB
// to the tool: far below what the hostile inputs below would make a careless reader allocate.
constexpr std::size_t kMemoryLimit = std::size_t{512} << 20;

ProcessResult frames(std::vector<std::string> args, const std::string& input = {}) {
  args.insert(args.begin(), FRAMES_BINARY);
  return test::runProcess(args, input, kMemoryLimit);
}

std::string binaryStream(const std::vector<io::Frame>& f) {
  return test::encode(f, io::Encoding::Binary);
}

std::string le32(std::uint32_t v) {
  std::string s(4, '\0');
  std::memcpy(s.data(), &v, 4);
  return s;
}

// The contract for malformed input: exit 65, one stderr line, frame index, offset and reason.
void expectMalformed(const ProcessResult& r, std::uint64_t index, std::uint64_t offset,
                     const std::string& reason) {
  EXPECT_EQ(r.status, 65) << r.err;
  const auto lines = r.errLines();
  ASSERT_EQ(lines.size(), 1u) << r.err;
  static const std::regex form("^frames: (.+: )?frame [0-9]+ at byte [0-9]+: .+$");
  EXPECT_TRUE(std::regex_match(lines[0], form)) << lines[0];
  EXPECT_NE(
      lines[0].find("frame " + std::to_string(index) + " at byte " + std::to_string(offset) + ": "),
      std::string::npos)
      << lines[0];
  EXPECT_NE(lines[0].find(reason), std::string::npos) << lines[0];
}

TEST(FramesBadInput, TruncatedFrame) {
  const std::string one = binaryStream({test::sampleFrames()[1]});
  expectMalformed(frames({"cat"}, one + one.substr(0, 16)), 1, one.size(),
                  "truncated frame: header says " + std::to_string(one.size() - 4) +
                      " bytes, stream ends after 12");
}

TEST(FramesBadInput, LengthPrefixOf4GiB) {
  expectMalformed(frames({"cat"}, le32(0xffffffffu) + "STRD"), 0, 0,
                  "frame size 4294967295 bytes exceeds the limit of 268435456 bytes");
}

TEST(FramesBadInput, LyingPrefixBelowTheLimitCostsOnlyWhatWasSent) {
  // 900 MiB announced (under a 1 GiB frame limit), 100 kB sent, 512 MiB of address space:
  // allocating the announced size up front would crash with exit 70 (bad_alloc) instead of
  // reporting the truncation.
  expectMalformed(
      frames({"--max-frame-size", "1G", "cat"}, le32(900u << 20) + std::string(100000, 'x')), 0, 0,
      "header says 943718400 bytes, stream ends after 100000");
}

TEST(FramesBadInput, WrongIdentifier) {
  std::string s = binaryStream({test::sampleFrames()[4]});
  std::memcpy(s.data() + 8, "ABCD", 4);
  expectMalformed(frames({"cat"}, s), 0, 0, "wrong file identifier \"ABCD\" (expected \"STRD\")");
}

TEST(FramesBadInput, RandomBytes) {
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 5; ++trial) {
    std::string s(64 + rng() % 512, '\0');
    for (char& c : s) c = static_cast<char>(rng());
    s[0] = 'r';  // not '{': read as binary
    const ProcessResult r = frames({"cat"}, s);
    EXPECT_EQ(r.status, 65) << r.err;
    ASSERT_EQ(r.errLines().size(), 1u) << r.err;
    EXPECT_EQ(r.errLines()[0].rfind("frames: frame 0 at byte 0: ", 0), 0u) << r.err;
  }
}

TEST(FramesBadInput, InvalidJson) {
  const std::string good = io::toJson(test::sampleFrames()[4].root()) + "\n";
  expectMalformed(frames({"cat"}, good + "{\"stamp\": 1, \"payload_type\": \n"), 1, good.size(),
                  "invalid JSON at column");
}

TEST(FramesBadInput, JsonOfAnUnknownPayloadType) {
  expectMalformed(frames({"cat"}, "{\"stamp\":1,\"payload_type\":\"Teleport\",\"payload\":{}}\n"),
                  0, 0, "unknown payload_type \"Teleport\"");
}

TEST(FramesBadInput, NaNInAForbiddenField) {
  const std::string line =
      "{\"stamp\":0.5,\"seq\":2,\"payload_type\":\"RobotState\",\"payload\":{\"joint_position\":"
      "[0.1,NaN,0.3]}}\n";
  expectMalformed(frames({"cat", "--json"}, line), 0, 0,
                  "NaN at payload.joint_position[1], a field that must be finite");
}

TEST(FramesBadInput, MapLayersOutOfNameOrder) {
  // The fuzzer's find: layers not sorted by their key name (the schema keys them).
  const std::string path =
      std::string(STRIDE_SOURCE_DIR) + "/tests/fuzz/corpus/reader/bad_layer_order.strd";
  const ProcessResult r = frames({"cat", "--json", path});
  expectMalformed(r, 0, 0, "payload.layers[1] \"variance\" is not after \"zlevation\"");
  EXPECT_EQ(r.out, "");
}

TEST(FramesBadInput, NamesTheFileItCameFrom) {
  const std::string path = ::testing::TempDir() + "frames_bad_input.strd";
  {
    FILE* f = std::fopen(path.c_str(), "wb");
    std::fputs("{\"stamp\":1}\n", f);
    std::fclose(f);
  }
  const ProcessResult r = frames({"stats", path});
  EXPECT_EQ(r.status, 65);
  EXPECT_EQ(r.err,
            "frames: " + path + ": frame 0 at byte 0: frame has no payload (payload_type NONE)\n");
}

TEST(FramesExitStatus, MissingFileUsageAndBrokenPipe) {
  ProcessResult r = frames({"cat", "/nonexistent/run.strd"});
  EXPECT_EQ(r.status, 66);
  EXPECT_EQ(r.err, "frames: cannot open /nonexistent/run.strd: No such file or directory\n");
  r = frames({"cat", "--no-such-flag"});
  EXPECT_EQ(r.status, 64);
  EXPECT_EQ(r.errLines().size(), 1u) << r.err;
  r = frames({"select"});  // --type is required
  EXPECT_EQ(r.status, 64);
  r = frames({"cat", "--drop", "Teleport"});
  EXPECT_EQ(r.status, 64);
  EXPECT_NE(r.err.find("--drop: unknown payload type \"Teleport\""), std::string::npos);

  // Downstream gone: stdout is a pipe whose read end is closed.
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ::close(fds[0]);
  test::MemoryFd in(binaryStream(test::sampleFrames()));
  test::MemoryFd err;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(in.fd(), 0);
    ::dup2(fds[1], 1);
    ::dup2(err.fd(), 2);
    ::execl(FRAMES_BINARY, FRAMES_BINARY, "cat", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  // A reader that stops early is a normal end: quietly, with 141 (what a shell shows for cat).
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 141);
  EXPECT_EQ(err.contents(), "");
}

TEST(FramesCat, ConvertsBothWaysAndPassesThroughBytes) {
  const std::string binary = binaryStream(test::sampleFrames());
  const ProcessResult json = frames({"cat", "--json"}, binary);
  ASSERT_EQ(json.status, 0) << json.err;
  EXPECT_EQ(json.out, test::encode(test::sampleFrames(), io::Encoding::Json));
  const ProcessResult back = frames({"cat"}, json.out);
  ASSERT_EQ(back.status, 0) << back.err;
  EXPECT_EQ(frames({"cat", "--json"}, back.out).out, json.out);  // JSON -> binary -> JSON
  EXPECT_EQ(frames({"cat", "--binary"}, binary).out, binary);    // pass-through, same bytes
  EXPECT_EQ(frames({"cat", "--json"}, json.out).out, json.out);
  EXPECT_EQ(frames({"cat", "--json", "--binary"}).status, 64);
}

// A record's delta frames (formats/README.md "Delta frames"): `frames cat` gives the plain
// stream of the frames written, byte for byte, and `--json` the same JSON; a corrupt delta is
// malformed input naming its frame.
TEST(FramesCat, RestoresARecordsDeltaFrames) {
  std::vector<io::Frame> f = test::sampleFrames();
  for (std::uint32_t k = 0; k < 3; ++k) {
    fb::FrameT map = test::elevationMapObject(40, 30, 4);
    map.seq = 100 + k;
    map.payload.AsElevationMap()->origin = std::make_unique<fb::Vec2>(-1.0 + 0.02 * k, -0.5);
    map.payload.AsElevationMap()->layers[0]->data[7 * k] += 0.5f;
    f.push_back(test::pack(map));
  }
  auto record = [&](int level) {
    test::MemoryFd out;
    {
      io::Writer w(out.fd(), io::Encoding::Binary);
      if (level > 0) w.compress(level);
      w.storeDeltas();
      for (const io::Frame& frame : f) w.write(frame);
      w.finish();
    }
    return out.contents();
  };
  const std::string plain = binaryStream(f);
  const ProcessResult cat = frames({"cat"}, record(3));
  ASSERT_EQ(cat.status, 0) << cat.err;
  EXPECT_EQ(cat.out, plain);
  EXPECT_EQ(frames({"cat", "--json"}, record(3)).out, test::encode(f, io::Encoding::Json));
  // The last map's first layer, one bit: the stored (uncompressed) record's last frame.
  std::string stored = record(0);
  const std::size_t stored_last = stored.size() - f.back().bytes().size() - 16;
  const auto* data = f.back().payload<fb::ElevationMap>()->layers()->Get(0)->data();
  const std::size_t at =
      reinterpret_cast<const std::uint8_t*>(data->Data()) - f.back().bytes().data();
  stored[stored_last + at + 3] ^= 0x10;
  expectMalformed(frames({"cat"}, stored), f.size() - 1, stored_last,
                  "delta frame: the restored map's CRC-32");
}

TEST(FramesCat, ConcatenatesFilesAndStdinInOrderAndDrops) {
  const auto f = test::sampleFrames();
  const std::string a = ::testing::TempDir() + "frames_cat_a.strd";
  const std::string b = ::testing::TempDir() + "frames_cat_b.jsonl";
  {
    FILE* fa = std::fopen(a.c_str(), "wb");
    const std::string sa = binaryStream({f[0], f[1]});
    std::fwrite(sa.data(), 1, sa.size(), fa);
    std::fclose(fa);
    FILE* fb = std::fopen(b.c_str(), "wb");
    const std::string sb = test::encode({f[2]}, io::Encoding::Json);
    std::fwrite(sb.data(), 1, sb.size(), fb);
    std::fclose(fb);
  }
  const ProcessResult r = frames({"cat", a, "-", b}, binaryStream({f[3]}));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, binaryStream({f[0], f[1], f[3], f[2]}));
  const ProcessResult dropped = frames({"cat", "--drop", "RobotModel,PointCloud", a, b});
  EXPECT_EQ(dropped.out, binaryStream({f[1]}));
  EXPECT_EQ(frames({"--drop", "RobotModel", "cat", "--drop", "RobotState", a}).out, "");
}

// A small recorded loop: RobotState every tick 0..9 except 5, ElevationMap every 4th tick.
std::string tickStream() {
  std::vector<io::Frame> frames;
  for (std::uint64_t k = 0; k < 10; ++k) {
    if (k % 4 == 0) {
      fb::FrameT m = test::elevationMapObject(2, 2, 1);
      m.seq = k;
      m.stamp = 0.0025 * static_cast<double>(k);
      frames.push_back(test::pack(m));
    }
    if (k != 5) frames.push_back(test::pack(test::robotStateObject(k)));
  }
  return binaryStream(frames);
}

TEST(FramesSelect, KeepsTypesWithinTheStampWindow) {
  const ProcessResult r =
      frames({"select", "--type", "ElevationMap", "--since", "0.005"}, tickStream());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto got = test::decode(r.out);
  ASSERT_EQ(got.size(), 2u);  // ticks 4 and 8
  EXPECT_EQ(got[0].seq(), 4u);
  EXPECT_EQ(got[1].seq(), 8u);
  const auto states = test::decode(
      frames({"select", "--type", "RobotState,ElevationMap", "--until", "0.0075"}, tickStream())
          .out);
  ASSERT_EQ(states.size(), 5u);  // map 0, states 0..3
  EXPECT_EQ(frames({"select", "--type", "Teleport"}).status, 64);
}

TEST(FramesStats, CountsBytesRatesAndGaps) {
  const std::string stream = tickStream();
  const ProcessResult r = frames({"stats", "--json"}, stream);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = [&] {
    std::vector<std::string> v;
    std::size_t s = 0;
    while (s < r.out.size()) {
      const auto nl = r.out.find('\n', s);
      v.push_back(r.out.substr(s, nl - s));
      s = nl + 1;
    }
    return v;
  }();
  ASSERT_EQ(lines.size(), 3u) << r.out;
  // 9 states over 0 .. 0.0225 s: 8 intervals; seq step 1 with one gap (4 -> 6).
  EXPECT_NE(lines[0].find("\"type\":\"RobotState\",\"frames\":9,"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("\"seq_first\":0,\"seq_last\":9,\"seq_step\":1,\"gaps\":1"),
            std::string::npos)
      << lines[0];
  EXPECT_NE(lines[0].find("\"rate_hz\":" + std::to_string(8 / 0.0225).substr(0, 5)),
            std::string::npos)
      << lines[0];
  EXPECT_NE(lines[1].find("\"type\":\"ElevationMap\",\"frames\":3,"), std::string::npos)
      << lines[1];
  EXPECT_NE(lines[1].find("\"seq_step\":4,\"gaps\":0"), std::string::npos) << lines[1];
  EXPECT_NE(
      lines[2].find("\"type\":\"all\",\"frames\":12,\"bytes\":" + std::to_string(stream.size())),
      std::string::npos)
      << lines[2];
  const ProcessResult table = frames({"stats"}, stream);
  EXPECT_EQ(table.status, 0);
  EXPECT_EQ(table.out.rfind("type ", 0), 0u);
}

TEST(FramesCsv, HeaderAndShortestNumbers) {
  const ProcessResult r = frames(
      {"csv", "--type", "RobotState", "--fields",
       "base_pose.position.x,joint_position[11],feet[0].contact", "--fields", "joint_velocity[1]"},
      tickStream());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto first = r.out.substr(0, r.out.find('\n'));
  EXPECT_EQ(first,
            "stamp,seq,base_pose.position.x,joint_position[11],feet[0].contact,joint_velocity[1]");
  // Row of tick 3: stamp 0.0075, x 0.1, q11 = 0.1 * 11 - 0.6, contact of leg 0 true, 1e-7.
  EXPECT_NE(r.out.find("\n0.0075,3,0.1,0.5000000000000001,1,1e-07\n"), std::string::npos) << r.out;
  const ProcessResult bad =
      frames({"csv", "--type", "RobotState", "--fields", "base_pose.positon.x"});
  EXPECT_EQ(bad.status, 64);
  EXPECT_NE(bad.err.find("Pose has no field \"positon\""), std::string::npos) << bad.err;
}

// frames make RobotModel carries the URDF and config text verbatim and the names lib/robot
// finds in them; a missing file exits 66 and a malformed URDF 65, each with one line.
TEST(FramesMake, RobotModelFromUrdfAndConfig) {
  const std::string robots = std::string(STRIDE_SOURCE_DIR) + "/examples/robots/";
  ProcessResult r = frames({"make", "RobotModel", "--robot", robots + "custom_names.urdf",
                            "--robot-config", robots + "custom_names.yaml"});
  ASSERT_EQ(r.status, 0) << r.err;
  auto got = test::decode(r.out);
  ASSERT_EQ(got.size(), 1u);
  const auto* m = got[0].payload<fb::RobotModel>();
  ASSERT_NE(m, nullptr);
  ASSERT_EQ(m->legs()->size(), 4u);
  EXPECT_EQ(m->legs()->Get(0)->str(), "LF");
  EXPECT_EQ(m->legs()->Get(3)->str(), "RH");
  EXPECT_EQ(m->feet()->size(), 4u);
  EXPECT_GE(m->joints()->size(), 12u);  // three per leg, plus the robot's other joints
  EXPECT_NE(m->urdf()->str().find("<robot"), std::string::npos);
  EXPECT_FALSE(m->config()->str().empty());

  r = frames({"make", "RobotModel", "--robot", robots + "does_not_exist.urdf"});
  EXPECT_EQ(r.status, 66);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  const std::string bad = testing::TempDir() + "/truncated.urdf";
  { std::ofstream(bad) << "<robot name=\"x\"><link name=\"a\"/>"; }
  r = frames({"make", "RobotModel", "--robot", bad});
  EXPECT_EQ(r.status, 65);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

// The RobotModel frame carries every robot parameter with its source, and `frames robot` prints
// the same table: the config's stance as config, the derived reach polygon as derived.
TEST(FramesRobot, PrintsAndCarriesEveryParameterWithItsSource) {
  const std::string robots = std::string(STRIDE_SOURCE_DIR) + "/examples/robots/";
  ProcessResult r = frames({"make", "RobotModel", "--robot", robots + "anymal_class.urdf",
                            "--robot-config", robots + "anymal_class.yaml"});
  ASSERT_EQ(r.status, 0) << r.err;
  auto got = test::decode(r.out);
  ASSERT_EQ(got.size(), 1u);
  const auto* m = got[0].payload<fb::RobotModel>();
  ASSERT_NE(m, nullptr);
  ASSERT_NE(m->parameters(), nullptr);
  std::map<std::string, const fb::RobotParameter*> by_name;
  for (const fb::RobotParameter* p : *m->parameters()) by_name[p->name()->str()] = p;
  ASSERT_TRUE(by_name.count("LF.nominal_joints"));
  EXPECT_EQ(by_name["LF.nominal_joints"]->source(), fb::ParameterSource::Config);
  EXPECT_EQ(by_name["LF.nominal_joints"]->values()->size(), 3u);
  EXPECT_DOUBLE_EQ(by_name["LF.nominal_joints"]->values()->Get(1), 0.7);
  ASSERT_TRUE(by_name.count("RH.reach_polygon"));
  EXPECT_EQ(by_name["RH.reach_polygon"]->source(), fb::ParameterSource::Derived);
  ASSERT_TRUE(by_name.count("d_max"));
  EXPECT_DOUBLE_EQ(by_name["d_max"]->values()->Get(0), 0.58);
  EXPECT_EQ(by_name["gait_period_scale"]->values()->Get(0), 1.0);

  r = frames({"robot", robots + "small_quad.urdf"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("robot small_quad: 4 legs, 12 joints"), std::string::npos) << r.out;
  static const std::regex stance("\\nLF\\.nominal_joints +rad +derived +[-0-9.e]+ [-0-9.e]+ ");
  EXPECT_TRUE(std::regex_search(r.out, stance)) << r.out;
  r = frames({"--json", "robot", robots + "small_quad.urdf"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("{\"name\":\"gait_period_scale\",\"unit\":\"1\",\"values\":[0.8"),
            std::string::npos)
      << r.out;
  r = frames({"robot", robots + "does_not_exist.urdf"});
  EXPECT_EQ(r.status, 66);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(FramesMake, VelocityCommandAndEvent) {
  ProcessResult r = frames({"make", "VelocityCommand", "--vx", "0.5", "--vy", "-0.1", "--wz",
                            "1e-7", "--gait", "trot", "--stamp", "1.25", "--seq", "500"});
  ASSERT_EQ(r.status, 0) << r.err;
  auto got = test::decode(r.out);
  ASSERT_EQ(got.size(), 1u);
  const auto* v = got[0].payload<fb::VelocityCommand>();
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->v_x(), 0.5);
  EXPECT_EQ(v->v_y(), -0.1);
  EXPECT_EQ(v->omega_z(), 1e-7);
  EXPECT_EQ(v->gait()->str(), "trot");
  EXPECT_EQ(got[0].stamp(), 1.25);
  EXPECT_EQ(got[0].seq(), 500u);
  EXPECT_EQ(got[0].source(), "frames");

  r = frames({"make", "--json", "Event", "--level", "Error", "--code", "fell", "--text",
              "base below 0.1 m"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out,
            "{\"version\":1,\"stamp\":0,\"seq\":0,\"source\":\"frames\",\"compute_time\":0,"
            "\"payload_type\":"
            "\"Event\",\"payload\":{\"level\":\"Error\",\"code\":\"fell\",\"text\":\"base below "
            "0.1 m\"}}\n");
  EXPECT_EQ(frames({"make", "Event", "--level", "Loud", "--code", "x"}).status, 64);
  r = frames({"make", "VelocityCommand", "--vx", "nan"});
  EXPECT_EQ(r.status, 64);
  EXPECT_NE(r.err.find("NaN at payload.v_x"), std::string::npos) << r.err;
}

// The sample frames without their RobotModel (its URDF is a stub lib/robot rejects).
std::string withoutRobotModel() {
  std::vector<io::Frame> frames;
  for (const io::Frame& f : test::sampleFrames())
    if (f.type() != fb::Payload::RobotModel) frames.push_back(f);
  return binaryStream(frames);
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// frames mcap and frames view: exit statuses and the file's frame; the MCAP reader and the
// browser check the contents (tests/viz).
TEST(FramesExport, McapAndViewWriteTheirFilesAndKeepTheContracts) {
  const std::string dir = ::testing::TempDir();
  const std::string mcap = dir + "/frames_test.mcap", html = dir + "/frames_test.html";
  ProcessResult r = frames({"mcap", "-o", mcap}, withoutRobotModel());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string magic("\x89MCAP0\r\n", 8);
  const std::string file = readAll(mcap);
  ASSERT_GT(file.size(), 16u);
  EXPECT_EQ(file.substr(0, 8), magic);
  EXPECT_EQ(file.substr(file.size() - 8), magic);
  r = frames({"view", "-o", html}, withoutRobotModel());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string page = readAll(html);
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("window.strideView"), std::string::npos);
  EXPECT_NE(page.find("OrbitControls"), std::string::npos);  // three.js inlined

  for (const char* sub : {"mcap", "view"}) {
    const std::string out = std::string(sub) == "mcap" ? mcap : html;
    // A robot model lib/robot rejects is malformed input, named by type and index.
    r = frames({sub, "-o", out}, binaryStream(test::sampleFrames()));
    EXPECT_EQ(r.status, 65) << sub;
    ASSERT_EQ(r.errLines().size(), 1u) << r.err;
    EXPECT_EQ(r.err.rfind("frames: RobotModel frame ", 0), 0u) << r.err;
    const std::string one = binaryStream({test::sampleFrames()[1]});
    expectMalformed(frames({sub, "-o", out}, one + one.substr(0, 16)), 1, one.size(),
                    "truncated frame");
    EXPECT_EQ(frames({sub}, one).status, 64) << sub;  // -o is required
    EXPECT_EQ(frames({sub, "-o", "/nonexistent/dir/out"}, one).status, 74) << sub;
  }
  r = frames({"view", "-o", html, "--three", "/nonexistent"}, withoutRobotModel());
  EXPECT_EQ(r.status, 66);
  EXPECT_NE(r.err.find("libjs-three"), std::string::npos) << r.err;
  EXPECT_EQ(frames({"mcap", "-o", mcap, "--compression", "brotli"}).status, 64);
}

TEST(FramesHelp, HelpVersionAndOptionTable) {
  ProcessResult r = frames({"--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--max-frame-size"), std::string::npos);
  r = frames({"--version"});
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("frames (stride) ", 0), 0u) << r.out;
  r = frames({"--print-option-table"});
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("frames csv\t--fields\t"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("frames\t--max-frame-size\t"), std::string::npos) << r.out;
}

TEST(FramesPipe, ForwardsAFrameWithoutWaitingForMoreInput) {
  // Lockstep: one frame written to a live `frames cat` (stdin left open) must come out
  // whole. The 20 s poll is only a guard against hanging; nothing is timed.
  int to_child[2], from_child[2];
  ASSERT_EQ(::pipe(to_child), 0);
  ASSERT_EQ(::pipe(from_child), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(to_child[0], 0);
    ::dup2(from_child[1], 1);
    ::close(to_child[1]);
    ::close(from_child[0]);
    ::execl(FRAMES_BINARY, FRAMES_BINARY, "cat", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(to_child[0]);
  ::close(from_child[1]);
  for (std::size_t which : {1u, 4u}) {  // a RobotState, then a VelocityCommand
    const std::string frame = binaryStream({test::sampleFrames()[which]});
    ASSERT_EQ(::write(to_child[1], frame.data(), frame.size()), static_cast<ssize_t>(frame.size()));
    std::string got;
    while (got.size() < frame.size()) {
      pollfd p{from_child[0], POLLIN, 0};
      ASSERT_EQ(::poll(&p, 1, 20000), 1) << "frames cat held the frame back";
      char buf[4096];
      const ssize_t n = ::read(from_child[0], buf, sizeof buf);
      ASSERT_GT(n, 0);
      got.append(buf, static_cast<std::size_t>(n));
    }
    EXPECT_EQ(got, frame);
  }
  ::close(to_child[1]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  ::close(from_child[0]);
}

}  // namespace
}  // namespace stride
