#pragma once
// The errors of the stream layer. A FormatError is malformed input (exit 65 in the tools): it
// carries where in the stream the bad frame starts and why, so every tool reports it as
// "frame 3 at byte 1208: truncated frame: header says 5000 bytes, stream ends after 12".
// InputError and OutputError are failures of the file descriptors themselves.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace stride::io {

class FormatError : public std::runtime_error {
 public:
  // frame_index counts frames from 0; byte_offset is where the frame (its length prefix or
  // its JSON line) starts in the stream.
  FormatError(std::uint64_t frame_index, std::uint64_t byte_offset, std::string reason);
  std::uint64_t frameIndex() const { return frame_index_; }
  std::uint64_t byteOffset() const { return byte_offset_; }
  const std::string& reason() const { return reason_; }

 private:
  std::uint64_t frame_index_;
  std::uint64_t byte_offset_;
  std::string reason_;
};

// read(2) failed (EIO, EISDIR, ...): the input can't be read.
class InputError : public std::runtime_error {
 public:
  InputError(std::string what, int error_number);
  int errorNumber() const { return errno_; }

 private:
  int errno_;
};

// write(2) failed; brokenPipe() when the reader went away (EPIPE), timedOut() when a writer's
// wait limit passed without the reader taking anything (ETIMEDOUT).
class OutputError : public std::runtime_error {
 public:
  OutputError(std::string what, int error_number);
  int errorNumber() const { return errno_; }
  bool brokenPipe() const;
  bool timedOut() const;

 private:
  int errno_;
};

}  // namespace stride::io
