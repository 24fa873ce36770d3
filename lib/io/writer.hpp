#pragma once
// Writes frames to a file descriptor with write(2) through a buffer that is flushed
// explicitly (the tool skeleton flushes at the end of every tick and before it blocks on
// input) and whenever it passes 256 KiB, so a tick's frames leave in one write(2). A frame is
// forwarded as its original bytes when it arrived in the output encoding (pass-through without
// re-encoding), else converted: binary frames are printed with the canonical JSON emitter, JSON
// frames written as the binary the parser produced. A big binary frame is not copied into the
// buffer: it leaves with the buffered frames before it in one writev(2).
//
// Three options, all off by default:
//   * compress(level): the stream goes out as one zstd frame (records, formats/README.md
//     "Compressed files"); compression runs on a libzstd worker thread, and finish() (or the
//     destructor) ends the zstd frame. Never for the pipes between stages.
//   * storeDeltas(): binary ElevationMap and PointCloud frames go out as delta frames
//     (delta_frame.hpp, formats/README.md "Delta frames"), which every Reader restores to the
//     original bytes. For record files only, with compress(): never for the pipes.
//   * setWaitLimit(s): on a non-blocking descriptor, a write that cannot make progress for s
//     throws OutputError with timedOut() (simulate's --timeout towards its controller).
//
// A reader that has gone away shows as OutputError with brokenPipe(); ignore SIGPIPE (the
// tool skeleton does) to get it instead of being killed.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "stride/io/delta_frame.hpp"
#include "stride/io/frame.hpp"

namespace stride::io {

class Writer {
 public:
  explicit Writer(int fd, Encoding encoding = Encoding::Binary);
  ~Writer();  // flushes and finishes, ignoring errors; call finish() to see them
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // zstd level 1..19 for everything written from now on (call before the first write).
  void compress(int level);
  // Delta frames for ElevationMap and PointCloud (binary encoding only; call before writing).
  void storeDeltas();
  // Longest time a write may wait for a non-blocking descriptor to take bytes.
  void setWaitLimit(std::chrono::duration<double> limit) { wait_limit_ = limit; }

  Encoding encoding() const { return encoding_; }
  void write(const Frame& frame);
  // Raw bytes into the same buffer (the text outputs of `frames stats` and `frames csv`).
  void writeRaw(std::string_view bytes);
  void flush();
  // Flushes and, when compressing, ends the zstd frame; nothing may be written after it.
  void finish();
  std::uint64_t framesWritten() const { return frames_; }
  // Bytes of the stream (before compression).
  std::uint64_t bytesWritten() const { return bytes_; }

 private:
  struct Compressor;
  void writeBinary(std::span<const std::uint8_t> bytes);
  void send(const std::uint8_t* data, std::size_t n, const std::uint8_t* more = nullptr,
            std::size_t more_n = 0);
  void writeAll(const std::uint8_t* data, std::size_t n, const std::uint8_t* more = nullptr,
                std::size_t more_n = 0);
  void waitWritable();
  void flushIfFull();

  int fd_;
  Encoding encoding_;
  std::string buffer_;
  std::uint64_t frames_ = 0;
  std::uint64_t bytes_ = 0;
  std::optional<std::chrono::duration<double>> wait_limit_;
  std::unique_ptr<Compressor> zstd_;
  std::unique_ptr<DeltaEncoder> delta_;
  AlignedBytes delta_bytes_;
};

}  // namespace stride::io
