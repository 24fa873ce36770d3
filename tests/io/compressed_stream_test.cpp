// Compressed streams (records, formats/README.md "Compressed files") and the Writer's wait
// limit. The independent truth for compression is libzstd's one-shot decoder (what `zstd -d`
// does): a compressed Writer's bytes decompress to exactly the bytes a plain Writer writes, and
// the Reader finds the same frames in both, however the compressed bytes arrive.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>
#include <zstd.h>

#include <random>

#include "sample_frames.hpp"
#include "stream_buffers.hpp"
#include "stride/io/error.hpp"
#include "stride/io/json_writer.hpp"

namespace stride {
namespace {

using io::Encoding;

std::string compressedStream(const std::vector<io::Frame>& frames, Encoding encoding, int level) {
  test::MemoryFd out;
  {
    io::Writer w(out.fd(), encoding);
    w.compress(level);
    for (const io::Frame& f : frames) w.write(f);
    w.finish();
  }
  return out.contents();
}

std::string zstdDecompress(const std::string& bytes) {
  const unsigned long long size = ZSTD_getFrameContentSize(bytes.data(), bytes.size());
  std::string out;
  if (size != ZSTD_CONTENTSIZE_UNKNOWN && size != ZSTD_CONTENTSIZE_ERROR) {
    out.resize(size);
  } else {
    out.resize(64 << 20);
  }
  const std::size_t n = ZSTD_decompress(out.data(), out.size(), bytes.data(), bytes.size());
  if (ZSTD_isError(n)) throw std::runtime_error(ZSTD_getErrorName(n));
  out.resize(n);
  return out;
}

// Sample frames plus big maps (frames written around the buffer with writev).
std::vector<io::Frame> manyFrames() {
  std::vector<io::Frame> frames = test::sampleFrames();
  for (int k = 0; k < 3; ++k) {
    frames.push_back(test::pack(test::elevationMapObject(120, 120, 4)));
    frames.push_back(test::pack(test::robotStateObject(k)));
  }
  return frames;
}

TEST(CompressedStream, DecompressesToThePlainStreamAndReadsTheSameFrames) {
  const auto frames = manyFrames();
  for (Encoding enc : {Encoding::Binary, Encoding::Json}) {
    const std::string plain = test::encode(frames, enc);
    const std::string packed = compressedStream(frames, enc, 3);
    ASSERT_GE(packed.size(), 4u);
    EXPECT_EQ(static_cast<unsigned char>(packed[0]), 0x28);  // the zstd magic, little-endian
    EXPECT_LT(packed.size(), plain.size());
    EXPECT_EQ(zstdDecompress(packed), plain);
    const auto read = test::decode(packed);
    ASSERT_EQ(read.size(), frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i) {
      EXPECT_EQ(io::toJson(read[i].root()), io::toJson(frames[i].root())) << i;
      if (enc == Encoding::Binary) {
        EXPECT_EQ(test::bytesOf(read[i]), test::bytesOf(frames[i])) << i;
      }
      EXPECT_EQ(read[i].index(), i);
    }
  }
}

TEST(CompressedStream, SameFramesSameBytes) {
  const auto frames = manyFrames();
  EXPECT_EQ(compressedStream(frames, Encoding::Binary, 3),
            compressedStream(frames, Encoding::Binary, 3));
}

TEST(CompressedStream, AnySplitOfTheBytesGivesTheSameFrames) {
  const auto frames = test::sampleFrames();
  const std::string stream = compressedStream(frames, Encoding::Binary, 3);
  for (int mode = 0; mode < 2; ++mode) {
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    std::size_t fed = 0;
    std::mt19937 rng(11);
    io::ReaderOptions options;
    options.before_read = [&] {
      pollfd p{fds[0], POLLIN, 0};
      if (::poll(&p, 1, 0) == 1) return;
      if (fed == stream.size()) {
        if (fds[1] >= 0) ::close(fds[1]);
        fds[1] = -1;
        return;
      }
      const std::size_t n =
          mode == 0 ? 1 : std::min<std::size_t>(1 + rng() % 300, stream.size() - fed);
      ASSERT_EQ(::write(fds[1], stream.data() + fed, n), static_cast<ssize_t>(n));
      fed += n;
    };
    {
      io::Reader reader(fds[0], options);
      io::Frame f;
      std::size_t i = 0;
      while (reader.next(f)) {
        ASSERT_LT(i, frames.size());
        EXPECT_EQ(test::bytesOf(f), test::bytesOf(frames[i])) << i;
        ++i;
      }
      EXPECT_EQ(i, frames.size());
    }
    ::close(fds[0]);
    if (fds[1] >= 0) ::close(fds[1]);
  }
}

TEST(CompressedStream, TruncatedOrCorruptIsAFormatError) {
  const std::string stream = compressedStream(manyFrames(), Encoding::Binary, 3);
  try {
    test::decode(stream.substr(0, stream.size() / 2));
    ADD_FAILURE() << "a truncated compressed stream was accepted";
  } catch (const io::FormatError& e) {
    EXPECT_NE(e.reason().find("compressed stream"), std::string::npos) << e.what();
  }
  std::string corrupt = stream;
  for (std::size_t i = 20; i < corrupt.size(); i += 97) corrupt[i] ^= 0x5a;
  EXPECT_THROW(test::decode(corrupt), io::FormatError);
  EXPECT_THROW(test::decode(stream + "garbage"), io::FormatError);
}

// Only the first four bytes decide: a plain stream is read as before.
TEST(CompressedStream, PlainStreamsAreNotMistaken) {
  const auto frames = test::sampleFrames();
  EXPECT_EQ(test::decode(test::encode(frames, Encoding::Binary)).size(), frames.size());
  EXPECT_TRUE(test::decode("").empty());
}

TEST(WriterWaitLimit, NonBlockingWriteToAStalledReaderTimesOut) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ::fcntl(fds[1], F_SETFL, ::fcntl(fds[1], F_GETFL) | O_NONBLOCK);
  io::Writer w(fds[1]);
  w.setWaitLimit(std::chrono::milliseconds(50));
  const io::Frame map = test::pack(test::elevationMapObject(256, 256, 4));  // > the pipe's 64 KiB
  try {
    w.write(map);
    w.flush();
    ADD_FAILURE() << "the write did not time out";
  } catch (const io::OutputError& e) {
    EXPECT_TRUE(e.timedOut()) << e.what();
    EXPECT_FALSE(e.brokenPipe());
  }
  ::close(fds[0]);
  ::close(fds[1]);
}

}  // namespace
}  // namespace stride
