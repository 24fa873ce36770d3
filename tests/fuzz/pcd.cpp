// libFuzzer target: PCD files as `map-fuse --pcd FILE` reads them (lib/map's readPcdFile on
// PCL's reader, behind its own header check). Every input must give a cloud of finite points
// or std::runtime_error (exit 65 in map-fuse), never a crash, a leak or an overflow.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

#include "fuzz_support.hpp"
#include "stride/map/pcd_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static stride::fuzz::InputFile input("pcd");
  try {
    const stride::map::PcdCloud cloud = stride::map::readPcdFile(input.write(data, size));
    if (!cloud.points.allFinite()) std::abort();  // documented: non-finite points are dropped
  } catch (const std::runtime_error&) {
    // Malformed: reported by map-fuse as one line, exit 65.
  }
  return 0;
}
