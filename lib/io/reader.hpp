#pragma once
// Reads frames from a file descriptor with read(2), never through stdio or iostreams: a
// frame whose bytes have arrived is returned at once, without waiting to fill a buffer, so
// tools connected by pipes run in lockstep (the closed loop's tick protocol). The encoding is
// detected from the first frame: binary when its file identifier `STRD` is in place (stream
// bytes 8-11, after the length prefix and the root offset), JSON Lines when the stream starts
// with '{' after an optional UTF-8 byte order mark and whitespace, binary otherwise (so random
// bytes get the binary reader's errors).
//
// A stream that starts with the zstd magic number (28 b5 2f fd: a compressed record,
// formats/README.md "Compressed files") is decompressed on the way in, below the framing: frame
// indices and byte offsets in messages count the decompressed stream.
//
// A delta frame (identifier "STRX": ElevationMap and PointCloud frames in a record file,
// delta_frame.hpp) is restored to the frame's original bytes before it is checked; one that
// cannot be restored exactly is malformed input.
//
// Hostile input costs little: the length prefix (or the JSON line length) is checked against
// the frame-size limit before anything is allocated, and a frame's buffer grows only as its
// bytes actually arrive, so a prefix that lies costs at most about twice what was sent. Every
// frame then passes checkFrame (Verifier, then the semantic check) before it is returned.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include "stride/io/frame.hpp"
#include "stride/io/schema.hpp"

namespace stride::io {

class DeltaDecoder;
class JsonParser;

struct ReaderOptions {
  // Largest accepted frame: binary length prefix or JSON line (bytes).
  std::size_t max_frame_size = kDefaultMaxFrameSize;
  // Called before every read(2) that may block: the tools flush their output here, so no
  // process ever waits for input while holding frames another process waits for.
  std::function<void()> before_read;
};

class Reader {
 public:
  explicit Reader(int fd, ReaderOptions options = {});
  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // Reads the next frame into `frame`, reusing its allocation. Returns false at the end of
  // the stream (and `frame` is then empty, as after an exception). Throws FormatError (malformed
  // input, naming frame index, byte offset and reason) or InputError (read(2) failed).
  bool next(Frame& frame);

  // The detected encoding, once the first byte has been read.
  std::optional<Encoding> encoding() const { return encoding_; }
  std::uint64_t framesRead() const { return frames_; }
  // Offset of the first byte not yet returned as part of a frame.
  std::uint64_t position() const { return read_total_ - (end_ - begin_); }

 private:
  bool fill();  // one read(2) into the staging buffer; false at end of stream
  std::size_t readSome(std::uint8_t* into, std::size_t n);  // stream bytes (decompressed)
  std::size_t readRaw(std::uint8_t* into, std::size_t n);   // the descriptor's bytes
  std::size_t decompress(std::uint8_t* into, std::size_t n);
  std::size_t available() const { return end_ - begin_; }
  bool detectEncoding();  // false at the end of an empty stream
  bool nextBinary(Frame& frame);
  bool nextJson(Frame& frame);

  int fd_;
  ReaderOptions options_;
  std::unique_ptr<std::uint8_t[]> staging_;
  std::size_t begin_ = 0;
  std::size_t end_ = 0;
  std::uint64_t read_total_ = 0;
  std::uint64_t frames_ = 0;
  bool eof_ = false;
  std::optional<Encoding> encoding_;
  std::unique_ptr<JsonParser> json_;
  bool sniffed_ = false;  // the first bytes were checked for the zstd magic
  struct Decompressor;
  std::unique_ptr<Decompressor> zstd_;
  std::unique_ptr<DeltaDecoder> delta_;  // made at the first delta frame
};

}  // namespace stride::io
