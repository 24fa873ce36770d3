// libFuzzer target for the stream reader (built with STRIDE_FUZZ=ON and clang). Any byte
// string is fed to io::Reader through a real file descriptor; the reader must either return
// frames or throw FormatError, never crash, leak or read out of bounds (ASan/UBSan). Every
// frame it accepts must also satisfy the codec's properties: it passes checkFrame again, its
// JSON parses back, and that gives the same JSON text (JSON -> binary -> JSON is the identity).
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "stride/io/error.hpp"
#include "stride/io/frame_check.hpp"
#include "stride/io/json_parser.hpp"
#include "stride/io/json_writer.hpp"
#include "stride/io/reader.hpp"

namespace {

int inputFd() {
  static const int fd = ::memfd_create("fuzz-input", 0);
  return fd;
}

void require(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stride;
  const int fd = inputFd();
  require(::ftruncate(fd, 0) == 0);
  require(size == 0 || ::pwrite(fd, data, size, 0) == static_cast<ssize_t>(size));
  ::lseek(fd, 0, SEEK_SET);

  io::ReaderOptions options;
  options.max_frame_size = 1 << 20;  // keep each run small; the limit logic is the same
  io::Reader reader(fd, options);
  io::Frame frame;
  static io::JsonParser parser;
  try {
    for (int n = 0; n < 64 && reader.next(frame); ++n) {
      require(io::checkFrame(frame.bytes()).empty());
      const std::string json = io::toJson(frame.root());
      io::AlignedBytes back;
      require(parser.parse(json, back).empty());
      require(io::checkFrame({back.data(), back.size()}).empty());
      const auto* again = flatbuffers::GetSizePrefixedRoot<fb::Frame>(back.data());
      require(io::toJson(*again) == json);
    }
  } catch (const io::FormatError&) {
    // Malformed input, reported: the expected outcome for most inputs.
  }
  return 0;
}
