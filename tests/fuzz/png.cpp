// libFuzzer target: heightmap images (lib/sim's decodeHeightmapImage on libpng), as a
// scenario's `terrain: {heightmap: {file: ...}}` loads them. Every input must decode to an
// image of the size its pixels fill, or throw std::runtime_error; never a crash or overflow.
#include <cstdint>
#include <cstdlib>
#include <span>
#include <stdexcept>

#include "stride/sim/heightmap_image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const stride::sim::HeightmapImage image =
        stride::sim::decodeHeightmapImage(std::span<const std::uint8_t>(data, size), "fuzz.png");
    // The invariant a Heightmap terrain indexes by.
    if (image.rows <= 0 || image.cols <= 0 ||
        image.pixels.size() != static_cast<std::size_t>(image.rows) * image.cols ||
        (image.bit_depth != 8 && image.bit_depth != 16)) {
      std::abort();
    }
  } catch (const std::runtime_error&) {
    // Not an image libpng decodes, or not 8 or 16 bits: the scenario is refused.
  }
  return 0;
}
