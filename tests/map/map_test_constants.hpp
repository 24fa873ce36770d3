#pragma once
// Constants several lib/map tests share (one definition, so a unity build of the test binary
// sees no repeats).
#include <limits>

namespace stride::map::testing {

inline constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
inline constexpr double kRes = 0.02;  // m, the maps' default resolution

}  // namespace stride::map::testing
