#include "stride/io/reader.hpp"

#include <poll.h>
#include <unistd.h>
#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "stride/formats/frame_generated.h"
#include "stride/io/delta_frame.hpp"
#include "stride/io/error.hpp"
#include "stride/io/json_parser.hpp"

namespace stride::io {

namespace {

constexpr std::size_t kStagingSize = 64 * 1024;
constexpr std::size_t kPrefixSize = sizeof(std::uint32_t);
// First allocation for a frame body larger than what is staged; then the buffer doubles with
// the bytes received.
constexpr std::size_t kFirstChunk = 64 * 1024;

constexpr std::uint8_t kZstdMagic[4] = {0x28, 0xb5, 0x2f, 0xfd};
// A size-prefixed FlatBuffer keeps its identifier after the length prefix and the root offset.
constexpr std::size_t kIdentifierAt = 2 * kPrefixSize;

bool isBlank(const std::string& s) {
  return s.find_first_not_of(" \t\r\n") == std::string::npos;
}

}  // namespace

Reader::Reader(int fd, ReaderOptions options)
    : fd_(fd), options_(std::move(options)), staging_(new std::uint8_t[kStagingSize]) {
  options_.max_frame_size = std::min(options_.max_frame_size, kMaxFrameSizeCeiling);
}

Reader::~Reader() = default;

struct Reader::Decompressor {
  ZSTD_DCtx* dctx = nullptr;
  std::unique_ptr<std::uint8_t[]> input{new std::uint8_t[ZSTD_DStreamInSize()]};
  ZSTD_inBuffer in{nullptr, 0, 0};
  bool frame_done = true;  // no zstd frame is open (its end has been decoded)
  ~Decompressor() { ZSTD_freeDCtx(dctx); }
};

std::size_t Reader::readSome(std::uint8_t* into, std::size_t n) {
  std::size_t got;
  if (zstd_) {
    got = decompress(into, n);
  } else {
    got = readRaw(into, n);
    if (!sniffed_ && got > 0) {
      // The first read (into the empty staging buffer, n >= 4): a compressed stream?
      sniffed_ = true;
      while (got < sizeof kZstdMagic && std::memcmp(into, kZstdMagic, got) == 0) {
        const std::size_t more = readRaw(into + got, n - got);
        if (more == 0) break;
        got += more;
      }
      if (got >= sizeof kZstdMagic && std::memcmp(into, kZstdMagic, sizeof kZstdMagic) == 0) {
        zstd_ = std::make_unique<Decompressor>();
        zstd_->dctx = ZSTD_createDCtx();
        if (zstd_->dctx == nullptr) throw std::bad_alloc();
        // The decoder's default window limit (128 MiB), stated: it bounds its memory.
        ZSTD_DCtx_setParameter(zstd_->dctx, ZSTD_d_windowLogMax, 27);
        std::memcpy(zstd_->input.get(), into, got);
        zstd_->in = {zstd_->input.get(), got, 0};
        zstd_->frame_done = false;
        got = decompress(into, n);
      }
    }
  }
  read_total_ += got;
  return got;
}

std::size_t Reader::decompress(std::uint8_t* into, std::size_t n) {
  Decompressor& z = *zstd_;
  ZSTD_outBuffer out{into, n, 0};
  for (;;) {
    // Called even without new input: the decoder may hold decoded bytes from the last call.
    const bool had_input = z.in.pos < z.in.size;
    if (had_input || !z.frame_done) {
      const std::size_t r = ZSTD_decompressStream(z.dctx, &out, &z.in);
      if (ZSTD_isError(r))
        throw FormatError(frames_, position(),
                          std::string("compressed stream: ") + ZSTD_getErrorName(r));
      z.frame_done = r == 0;
      if (out.pos > 0) return out.pos;
      if (z.in.pos < z.in.size) continue;
    }
    const std::size_t got = readRaw(z.input.get(), ZSTD_DStreamInSize());
    if (got == 0) {
      if (!z.frame_done)
        throw FormatError(frames_, position(),
                          "truncated compressed stream: it ends inside a zstd frame");
      return 0;
    }
    z.in = {z.input.get(), got, 0};
  }
}

std::size_t Reader::readRaw(std::uint8_t* into, std::size_t n) {
  if (eof_) return 0;
  if (options_.before_read) options_.before_read();
  for (;;) {
    const ssize_t r = ::read(fd_, into, n);
    if (r > 0) return static_cast<std::size_t>(r);
    if (r == 0) {
      eof_ = true;
      return 0;
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) {  // a non-blocking descriptor: wait for data
      pollfd p{fd_, POLLIN, 0};
      ::poll(&p, 1, -1);
      continue;
    }
    throw InputError(std::string("read failed: ") + std::strerror(errno), errno);
  }
}

bool Reader::fill() {
  if (begin_ == end_) {
    begin_ = end_ = 0;
  } else if (kStagingSize - end_ < kStagingSize / 4) {  // keep reads large: compact
    std::memmove(staging_.get(), staging_.get() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  const std::size_t n = readSome(staging_.get() + end_, kStagingSize - end_);
  end_ += n;
  return n > 0;
}

bool Reader::next(Frame& frame) {
  frame.root_ = nullptr;  // the buffer is about to be reused: empty until a frame is adopted
  if (!encoding_ && !detectEncoding()) return false;  // an empty stream is a valid, empty one
  return *encoding_ == Encoding::Json ? nextJson(frame) : nextBinary(frame);
}

bool Reader::detectEncoding() {
  // Every frame is longer than its identifier's end, so waiting for these bytes never stalls
  // lockstep.
  constexpr std::size_t kSniff = kIdentifierAt + flatbuffers::kFileIdentifierLength;
  while (available() < kSniff && fill()) {
  }
  if (available() == 0) return false;
  const std::uint8_t* p = staging_.get() + begin_;
  const std::size_t n = available();
  if (n >= kSniff && (std::memcmp(p + kIdentifierAt, fb::FrameIdentifier(),
                                  flatbuffers::kFileIdentifierLength) == 0 ||
                      isDeltaFrame(p))) {
    encoding_ = Encoding::Binary;
    return true;
  }
  const std::size_t bom = n >= 3 && p[0] == 0xef && p[1] == 0xbb && p[2] == 0xbf ? 3 : 0;
  std::size_t i = bom;
  while (i < n && (p[i] == ' ' || p[i] == '\t' || p[i] == '\r' || p[i] == '\n')) ++i;
  if (i == n || p[i] == '{') {
    encoding_ = Encoding::Json;
    begin_ += bom;  // RFC 8259 §8.1: a reader may ignore a leading byte order mark
    return true;
  }
  // Neither: read as binary, so the error speaks of length prefixes and identifiers.
  encoding_ = Encoding::Binary;
  return true;
}

bool Reader::nextBinary(Frame& frame) {
  const std::uint64_t offset = position();
  const std::uint64_t index = frames_;
  while (available() < kPrefixSize) {
    if (!fill()) {
      if (available() == 0) return false;
      throw FormatError(index, offset,
                        "truncated frame: stream ends after " + std::to_string(available()) +
                            " of the 4 length-prefix bytes");
    }
  }
  std::uint32_t length;
  std::memcpy(&length, staging_.get() + begin_, kPrefixSize);  // little-endian hosts only
  if (length > options_.max_frame_size) {
    throw FormatError(index, offset,
                      "frame size " + std::to_string(length) + " bytes exceeds the limit of " +
                          std::to_string(options_.max_frame_size) + " bytes");
  }
  const std::size_t total = kPrefixSize + length;
  AlignedBytes& bytes = frame.bytes_;
  bytes.resize(0);
  auto truncated = [&] {
    return FormatError(index, offset,
                       "truncated frame: header says " + std::to_string(length) +
                           " bytes, stream ends after " +
                           std::to_string(bytes.size() - kPrefixSize));
  };
  // What is already staged; never more than this frame's bytes.
  std::size_t n = std::min(available(), total);
  bytes.reserve(std::max(n, std::min(total, kFirstChunk)));
  std::memcpy(bytes.data(), staging_.get() + begin_, n);
  begin_ += n;
  bytes.resize(n);
  while (bytes.size() < total) {
    const std::size_t remaining = total - bytes.size();
    if (remaining < kStagingSize / 2) {
      // Small rest: read through the staging buffer, so the next frames come in the same call.
      if (!fill()) throw truncated();
      n = std::min(available(), remaining);
      const std::size_t at = bytes.size();
      bytes.resize(at + n);
      std::memcpy(bytes.data() + at, staging_.get() + begin_, n);
      begin_ += n;
    } else {
      // Large rest: read straight into the frame, growing only as bytes arrive.
      if (bytes.capacity() == bytes.size()) {
        bytes.reserve(std::min(total, std::max(bytes.size() * 2, bytes.size() + kFirstChunk)));
      }
      const std::size_t at = bytes.size();
      n = readSome(bytes.data() + at, std::min(remaining, bytes.capacity() - at));
      if (n == 0) throw truncated();
      bytes.resize(at + n);
    }
  }
  frame.json_.clear();
  ++frames_;
  if (total >= kIdentifierAt + flatbuffers::kFileIdentifierLength && isDeltaFrame(bytes.data())) {
    if (!delta_) delta_ = std::make_unique<DeltaDecoder>();
    std::string reason = delta_->restore(bytes);
    if (!reason.empty()) throw FormatError(index, offset, std::move(reason));
  }
  frame.adopt(Encoding::Binary, index, offset);
  return true;
}

bool Reader::nextJson(Frame& frame) {
  std::string& line = frame.json_;
  for (;;) {
    const std::uint64_t offset = position();
    const std::uint64_t index = frames_;
    line.clear();
    bool at_end = false;
    for (;;) {
      const std::uint8_t* start = staging_.get() + begin_;
      const auto* nl = static_cast<const std::uint8_t*>(std::memchr(start, '\n', available()));
      const std::size_t n = nl != nullptr ? static_cast<std::size_t>(nl - start) : available();
      if (line.size() + n > options_.max_frame_size) {
        throw FormatError(index, offset,
                          "JSON line longer than the frame-size limit of " +
                              std::to_string(options_.max_frame_size) + " bytes");
      }
      line.append(reinterpret_cast<const char*>(start), n);
      begin_ += n;
      if (nl != nullptr) {
        ++begin_;  // the newline
        break;
      }
      if (!fill()) {
        at_end = true;
        break;
      }
    }
    if (isBlank(line)) {
      if (at_end) return false;
      continue;  // blank lines between frames are allowed
    }
    if (!json_) json_ = std::make_unique<JsonParser>();
    std::string reason = json_->parse(line, frame.bytes_);
    if (!reason.empty()) throw FormatError(index, offset, std::move(reason));
    ++frames_;
    frame.adopt(Encoding::Json, index, offset);
    return true;
  }
}

}  // namespace stride::io
