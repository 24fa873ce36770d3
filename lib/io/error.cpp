#include "stride/io/error.hpp"

#include <cerrno>

namespace stride::io {

FormatError::FormatError(std::uint64_t frame_index, std::uint64_t byte_offset, std::string reason)
    : std::runtime_error("frame " + std::to_string(frame_index) + " at byte " +
                         std::to_string(byte_offset) + ": " + reason),
      frame_index_(frame_index),
      byte_offset_(byte_offset),
      reason_(std::move(reason)) {}

InputError::InputError(std::string what, int error_number)
    : std::runtime_error(std::move(what)), errno_(error_number) {}

OutputError::OutputError(std::string what, int error_number)
    : std::runtime_error(std::move(what)), errno_(error_number) {}

bool OutputError::brokenPipe() const {
  return errno_ == EPIPE;
}

bool OutputError::timedOut() const {
  return errno_ == ETIMEDOUT;
}

}  // namespace stride::io
