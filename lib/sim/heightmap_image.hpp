#pragma once
// Decoding a heightmap image (PNG, decoded by libpng) from bytes in memory into the
// pixel array a Heightmap terrain takes. Reading the file is the tool's job (lib/ does no I/O);
// this is the one place that knows about image formats.
#include <cstdint>
#include <span>
#include <string>

#include "stride/sim/terrain.hpp"

namespace stride::sim {

// At most this many pixels (the scenario's bound on heightfield nodes).
inline constexpr double kMaxHeightmapPixels = 64e6;

// Grey 8- or 16-bit images keep their depth; colour images are converted to grey first.
// Throws std::runtime_error naming `what` (e.g. the file name) when the bytes are not an image
// libpng can decode, the depth is neither 8 nor 16 bits or the image has more than
// kMaxHeightmapPixels pixels (checked before anything is allocated for them).
HeightmapImage decodeHeightmapImage(std::span<const std::uint8_t> bytes, const std::string& what);

}  // namespace stride::sim
