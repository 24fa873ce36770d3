// Reader tests against hand-made byte streams: frames are returned as soon as their bytes are
// there (lockstep through pipes), any split of the bytes gives the same frames, and every kind
// of malformed input is reported with frame index, byte offset and a reason, before anything
// big is allocated.
#include <gtest/gtest.h>

#include <poll.h>
#include <unistd.h>

#include <cstring>
#include <random>

#include "sample_frames.hpp"
#include "stream_buffers.hpp"
#include "stride/io/error.hpp"
#include "stride/io/frame_builder.hpp"
#include "stride/io/json_writer.hpp"

namespace stride {
namespace {

using io::Encoding;
using test::bytesOf;

class Pipe {
 public:
  Pipe() {
    if (::pipe(fds_) != 0) throw std::runtime_error("pipe");
  }
  ~Pipe() {
    closeWrite();
    ::close(fds_[0]);
  }
  int readFd() const { return fds_[0]; }
  void write(const std::string& s) {
    ASSERT_EQ(::write(fds_[1], s.data(), s.size()), static_cast<ssize_t>(s.size()));
  }
  void closeWrite() {
    if (fds_[1] >= 0) ::close(fds_[1]);
    fds_[1] = -1;
  }
  bool readable() const {
    pollfd p{fds_[0], POLLIN, 0};
    return ::poll(&p, 1, 0) == 1;
  }

 private:
  int fds_[2];
};

// Expects `stream` to fail on its frame `index` at byte `offset` with a reason containing
// `reason`.
void expectFormatError(const std::string& stream, std::uint64_t index, std::uint64_t offset,
                       const std::string& reason, io::ReaderOptions options = {}) {
  try {
    test::decode(stream, std::move(options));
    ADD_FAILURE() << "no error; expected: " << reason;
  } catch (const io::FormatError& e) {
    EXPECT_EQ(e.frameIndex(), index) << e.what();
    EXPECT_EQ(e.byteOffset(), offset) << e.what();
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
    EXPECT_EQ(
        std::string(e.what()).rfind(
            "frame " + std::to_string(index) + " at byte " + std::to_string(offset) + ": ", 0),
        0u)
        << e.what();
  }
}

std::string le32(std::uint32_t v) {
  std::string s(4, '\0');
  std::memcpy(s.data(), &v, 4);
  return s;
}

TEST(Reader, ReturnsAFrameWithoutWaitingForMoreBytes) {
  // Lockstep: with exactly one frame in a pipe whose writer is still open, next() must return
  // it; the before_read hook sees whether the reader would block on an empty pipe first.
  for (Encoding enc : {Encoding::Binary, Encoding::Json}) {
    const auto frames = test::sampleFrames();
    Pipe pipe;
    bool blocked_early = false;
    std::size_t returned = 0;
    io::ReaderOptions options;
    options.before_read = [&] {
      if (!pipe.readable()) {
        if (returned < 2) blocked_early = true;
        pipe.closeWrite();  // never hang the test: end the stream instead
      }
    };
    io::Reader reader(pipe.readFd(), options);
    const std::string one = test::encode({frames[1]}, enc);
    const std::string two = test::encode({frames[4]}, enc);
    io::Frame f;
    pipe.write(one);
    ASSERT_TRUE(reader.next(f));
    ++returned;
    EXPECT_EQ(f.type(), fb::Payload::RobotState);
    pipe.write(two);
    ASSERT_TRUE(reader.next(f));
    ++returned;
    EXPECT_EQ(f.type(), fb::Payload::VelocityCommand);
    EXPECT_FALSE(blocked_early) << (enc == Encoding::Json ? "json" : "binary");
    EXPECT_FALSE(reader.next(f));
  }
}

TEST(Reader, AnySplitOfTheBytesGivesTheSameFrames) {
  // Bytes arriving one at a time, or in random chunks (fixed seed), decode to the same frames
  // as the whole stream; the hook feeds the pipe only when the reader asks for more.
  const auto frames = test::sampleFrames();
  for (Encoding enc : {Encoding::Binary, Encoding::Json}) {
    const std::string stream = test::encode(frames, enc);
    for (int mode = 0; mode < 2; ++mode) {
      Pipe pipe;
      std::size_t fed = 0;
      std::mt19937 rng(7);
      io::ReaderOptions options;
      options.before_read = [&] {
        if (pipe.readable()) return;
        if (fed == stream.size()) {
          pipe.closeWrite();
          return;
        }
        const std::size_t n =
            mode == 0 ? 1 : std::min<std::size_t>(1 + rng() % 300, stream.size() - fed);
        pipe.write(stream.substr(fed, n));
        fed += n;
      };
      io::Reader reader(pipe.readFd(), options);
      io::Frame f;
      std::size_t i = 0;
      while (reader.next(f)) {
        ASSERT_LT(i, frames.size());
        EXPECT_EQ(io::toJson(f.root()), io::toJson(frames[i].root())) << i;
        EXPECT_EQ(f.index(), i);
        ++i;
      }
      EXPECT_EQ(i, frames.size());
    }
  }
}

TEST(Reader, ReportsOffsetsOfEachFrame) {
  // Offsets are where each frame's length prefix (or line) starts: the running sum of sizes.
  const auto frames = test::sampleFrames();
  const auto back = test::decode(test::encode(frames, Encoding::Binary));
  std::uint64_t offset = 0;
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].offset(), offset);
    offset += frames[i].bytes().size();
  }
}

TEST(Reader, FrameIsEmptyAfterAFailedOrFinalRead) {
  // A frame whose buffer was reused for a bad frame must not keep pointing into it.
  const std::string good = test::bytesOf(test::sampleFrames()[4]);
  test::MemoryFd in(good + good.substr(0, 10));
  io::Reader reader(in.fd());
  io::Frame f;
  ASSERT_TRUE(reader.next(f));
  EXPECT_FALSE(f.empty());
  EXPECT_THROW(reader.next(f), io::FormatError);
  EXPECT_TRUE(f.empty());
}

TEST(Reader, EmptyStreamIsValid) {
  // End of input before any byte is a stream of zero frames, not an error.
  EXPECT_TRUE(test::decode("").empty());
}

TEST(Reader, JsonAllowsBlankLinesAndAMissingFinalNewline) {
  const std::string line = "{\"stamp\":1,\"payload_type\":\"Event\",\"payload\":{\"code\":\"a\"}}";
  const auto frames = test::decode(line + "\n\n  \r\n" + line);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[1].offset(), line.size() + 1 + 1 + 4);
  EXPECT_EQ(frames[1].index(), 1u);
}

TEST(Reader, JsonMayStartWithAByteOrderMarkBlankLinesAndSpaces) {
  // Detection looks past an optional UTF-8 BOM and whitespace for the '{'.
  const std::string line = "{\"stamp\":1,\"payload_type\":\"Event\",\"payload\":{\"code\":\"a\"}}";
  for (const std::string lead : {"\xef\xbb\xbf", "\n", " ", "\r\n\t  \n", "\xef\xbb\xbf\n  "}) {
    test::MemoryFd in(lead + line + "\n  " + line + "\n");
    io::Reader reader(in.fd());
    io::Frame f;
    ASSERT_TRUE(reader.next(f)) << testing::PrintToString(lead);
    EXPECT_EQ(reader.encoding(), Encoding::Json);
    EXPECT_EQ(f.type(), fb::Payload::Event);
    ASSERT_TRUE(reader.next(f));
    EXPECT_FALSE(reader.next(f));
  }
}

TEST(Reader, BinaryIsDetectedByTheIdentifierNotTheFirstByte) {
  // A frame whose length prefix has low byte 0x7b ('{'): a FlatBufferBuilder never writes one
  // (its sizes are multiples of 4), but a frame with trailing bytes is a valid frame.
  std::string bytes = bytesOf(test::sampleFrames()[4]);
  while ((bytes.size() - 4) % 256 != 0x7b) bytes += '\0';
  const std::uint32_t length = static_cast<std::uint32_t>(bytes.size() - 4);
  std::memcpy(bytes.data(), &length, 4);
  ASSERT_EQ(bytes[0], '{');
  test::MemoryFd in(bytes + bytes);
  io::Reader reader(in.fd());
  io::Frame f;
  ASSERT_TRUE(reader.next(f));
  EXPECT_EQ(reader.encoding(), Encoding::Binary);
  EXPECT_EQ(f.type(), test::sampleFrames()[4].type());
  ASSERT_TRUE(reader.next(f));
  EXPECT_FALSE(reader.next(f));
}

TEST(Reader, ByteOrderMarkInFrontOfBinaryIsNotJson) {
  // Only JSON may follow a BOM: anything else is read as binary and refused as such.
  expectFormatError("\xef\xbb\xbf" + bytesOf(test::sampleFrames()[4]), 0, 0, "exceeds the limit");
}

TEST(ReaderErrors, TruncatedFrame) {
  const io::Frame f = test::sampleFrames()[1];
  const std::string whole = bytesOf(f);
  const std::string stream = whole + whole.substr(0, 16);
  expectFormatError(stream, 1, whole.size(),
                    "truncated frame: header says " + std::to_string(whole.size() - 4) +
                        " bytes, stream ends after 12");
}

TEST(ReaderErrors, TruncatedLengthPrefix) {
  expectFormatError(std::string("\x10\x00", 2), 0, 0, "stream ends after 2 of the 4 length-prefix");
}

TEST(ReaderErrors, LengthPrefixOf4GiBIsRejectedBeforeAllocating) {
  expectFormatError(le32(0xffffffffu) + "STRDxxxx", 0, 0,
                    "frame size 4294967295 bytes exceeds the limit of 268435456 bytes");
}

TEST(ReaderErrors, ConfigurableFrameSizeLimit) {
  const io::Frame f = test::sampleFrames()[1];
  io::ReaderOptions options;
  options.max_frame_size = 100;
  expectFormatError(bytesOf(f), 0, 0, "exceeds the limit of 100 bytes", options);
  options.max_frame_size = 100;
  const std::string json = io::toJson(f.root()) + "\n";
  expectFormatError(json, 0, 0, "JSON line longer than the frame-size limit of 100 bytes", options);
}

TEST(ReaderErrors, LyingPrefixCostsOnlyWhatWasSent) {
  // A prefix of 200 MiB (under the limit) followed by 100 kB: the buffer grows with the bytes
  // that arrive, so the reader holds a few hundred kB, not 200 MiB.
  const std::string stream = le32(200u << 20) + std::string(100000, 'x');
  test::MemoryFd in(stream);
  io::Reader reader(in.fd());
  io::Frame f;
  try {
    reader.next(f);
    ADD_FAILURE() << "no error";
  } catch (const io::FormatError& e) {
    EXPECT_NE(e.reason().find("stream ends after 100000"), std::string::npos) << e.what();
  }
  EXPECT_LT(f.allocated(), std::size_t{400000});
}

TEST(ReaderErrors, WrongIdentifier) {
  std::string bytes = bytesOf(test::sampleFrames()[4]);
  std::memcpy(bytes.data() + 8, "ABCD", 4);
  expectFormatError(bytes, 0, 0, "wrong file identifier \"ABCD\" (expected \"STRD\")");
}

TEST(ReaderErrors, RandomBytes) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 200; ++trial) {
    std::string bytes(1 + rng() % 200, '\0');
    for (char& c : bytes) c = static_cast<char>(rng());
    if (bytes[0] == '{') bytes[0] = 'x';
    try {
      test::decode(bytes);
      ADD_FAILURE() << "random bytes accepted";
    } catch (const io::FormatError& e) {
      EXPECT_EQ(e.frameIndex(), 0u);
    }
  }
}

TEST(ReaderErrors, VerifierRejectsBadOffsets) {
  // A valid frame whose root offset points past the end: only the Verifier can tell.
  std::string bytes = bytesOf(test::sampleFrames()[4]);
  const std::uint32_t bad_root = 0x00fffff0u;
  std::memcpy(bytes.data() + 4, &bad_root, 4);
  expectFormatError(bytes, 0, 0, "FlatBuffers verifier rejected the frame");
}

TEST(ReaderErrors, TooSmallFrame) {
  expectFormatError(le32(3) + "abc", 0, 0, "frame of 3 bytes is too small");
}

TEST(ReaderErrors, InvalidJson) {
  expectFormatError("{\"stamp\":1,\n", 0, 0, "invalid JSON at column");
  const std::string good = "{\"stamp\":1,\"payload_type\":\"Event\",\"payload\":{}}\n";
  expectFormatError(good + "{\"stamp\":1,\"bogus\":2}\n", 1, good.size(),
                    "invalid JSON at column 20: unknown field: bogus");
  expectFormatError(good + good.substr(0, 20) + '\0' + "x\n", 1, good.size(), "NUL byte");
  expectFormatError(good + "{\"stamp\":1} trailing\n", 1, good.size(),
                    "invalid JSON at column 13: text after the object");
}

TEST(ReaderErrors, JsonOfAnUnknownPayloadType) {
  expectFormatError("{\"stamp\":1,\"payload_type\":\"Teleport\",\"payload\":{}}\n", 0, 0,
                    "unknown payload_type \"Teleport\" (known: RobotModel, RobotState,");
}

TEST(ReaderErrors, JsonWithoutPayload) {
  expectFormatError("{\"stamp\":1}\n", 0, 0, "frame has no payload");
}

TEST(ReaderErrors, NaNInAForbiddenField) {
  const std::string line =
      "{\"stamp\":1,\"payload_type\":\"RobotState\",\"payload\":{\"joint_position\":[0,1,NaN]}}\n";
  expectFormatError(line, 0, 0, "NaN at payload.joint_position[2], a field that must be finite");
  expectFormatError("{\"stamp\":-Infinity,\"payload_type\":\"Event\",\"payload\":{}}", 0, 0,
                    "-Infinity at stamp");
}

TEST(ReaderErrors, NewerFormatVersion) {
  expectFormatError("{\"version\":2,\"stamp\":1,\"payload_type\":\"Event\",\"payload\":{}}", 0, 0,
                    "format version 2 is newer than this reader's (1)");
}

}  // namespace
}  // namespace stride
