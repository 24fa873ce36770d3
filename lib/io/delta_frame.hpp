#pragma once
// Delta frames: how a record file stores its two big frame types compactly (formats/README.md,
// "Delta frames"), losslessly. The frame keeps its FlatBuffer, byte for byte, except for its
// big float arrays: each 32-bit word is replaced by its XOR with a prediction, and the words are
// then split into byte planes (all first bytes, then all second bytes, ...).
//   * ElevationMap: each layer is predicted by the layer of the same name in the previous map
//     of the same source, moved by the whole cells the map moved; cells the reference does not
//     cover are predicted unknown (quiet NaN). Unchanged cells become zero words.
//   * PointCloud: each coordinate is predicted by the same coordinate of the previous point
//     (the points are in pixel order, so neighbours), the first point by zero.
// Words that change slowly keep their sign, exponent and high mantissa bits, so the high byte
// planes become long runs of zeros, which zstd (the record's compression) takes to almost
// nothing. The stored frame has the file identifier "STRX" instead of "STRD" and a 16-byte
// trailer after the FlatBuffer (in its length): the reference map's seq and CRC-32 and the
// CRC-32 of the original FlatBuffer, so a reader restores the original bytes exactly and
// knows when it could not (a wrong or missing reference, a corrupt record).
//
// Written here because no library codes FlatBuffers arrays this way; the XOR predictor is the
// one float time-series coders use (Gorilla), the byte planes are Blosc's "shuffle" filter.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "stride/formats/frame_generated.h"
#include "stride/io/frame.hpp"

namespace stride::io {

// The file identifier of a stored delta frame (bytes 4-7 of its FlatBuffer).
inline constexpr char kDeltaFrameIdentifier[] = "STRX";
inline constexpr std::size_t kDeltaTrailerSize = 16;

// Does the size-prefixed buffer (at least 12 bytes) carry the delta frame identifier?
bool isDeltaFrame(const std::uint8_t* size_prefixed);

// The previous map of a source, as both sides of the coding keep it.
struct DeltaReference {
  std::uint64_t seq = 0;
  std::uint32_t crc = 0;
  double resolution = 0.0;
  std::uint32_t nx = 0;
  std::uint32_t ny = 0;
  double origin_x = 0.0;
  double origin_y = 0.0;
  std::map<std::string, std::vector<std::uint32_t>, std::less<>> layers;  // words by name
};

class DeltaEncoder {
 public:
  // Frame types stored as delta frames.
  static bool applies(const Frame& frame);
  // The stored form (size-prefixed) of a checked frame of such a type, into `out`.
  void encode(const Frame& frame, AlignedBytes& out);

 private:
  std::map<std::string, DeltaReference, std::less<>> maps_;  // by source
  std::vector<std::uint32_t> words_;
};

class DeltaDecoder {
 public:
  // Turns a stored delta frame (size-prefixed, as read) back into the original frame in place:
  // its length shrinks by the trailer. Returns "" or why the frame cannot be restored (a
  // malformed stored frame, a reference that is not the previous map of its source in this
  // stream, a CRC-32 that does not match: the record is corrupt).
  std::string restore(AlignedBytes& bytes);

 private:
  std::map<std::string, DeltaReference, std::less<>> maps_;  // by source
  std::vector<std::uint32_t> words_;
};

}  // namespace stride::io
