// libFuzzer target: one JSON Lines line through io::JsonParser (strict RFC 8259 syntax plus
// the documented NaN/Infinity tokens, then the schema). The reader target (reader.cpp) gets
// here only after a stream's framing; this one spends every input on the line itself, with
// json.dict's tokens. A line the parser and then checkFrame accept must give canonical JSON
// that parses again to the same JSON (JSON -> binary -> JSON is the identity).
#include <cstdint>
#include <cstdlib>
#include <string>

#include "stride/io/frame_check.hpp"
#include "stride/io/json_parser.hpp"
#include "stride/io/json_writer.hpp"

namespace {

void require(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stride;
  static io::JsonParser parser;
  const std::string line(reinterpret_cast<const char*>(data), size);
  if (line.find('\0') != std::string::npos) return 0;  // the reader never passes NUL bytes on
  io::AlignedBytes bytes;
  if (!parser.parse(line, bytes).empty()) return 0;  // rejected, with a reason: fine
  // The reader checks the frame next (NaN where a finite number is required, layer sizes...):
  // a frame it refuses, with a reason, is a correct answer too.
  if (!io::checkFrame({bytes.data(), bytes.size()}).empty()) return 0;
  const auto* frame = flatbuffers::GetSizePrefixedRoot<fb::Frame>(bytes.data());
  const std::string json = io::toJson(*frame);
  io::AlignedBytes again;
  require(parser.parse(json, again).empty());
  require(io::toJson(*flatbuffers::GetSizePrefixedRoot<fb::Frame>(again.data())) == json);
  return 0;
}
