#pragma once
// A periodic gait pattern (thesis 1.1, Fig. 1.1 "gait pattern"): the cycle time and, per leg, the
// phases of the cycle at which the foot lifts off and touches down. The pattern is pure data; the
// GaitScheduler turns it into contact intervals in time. The text format (YAML, one file per gait
// under examples/gaits/) is documented in lib/gait/README.md.
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace stride::gait {

// A gait file that does not follow the documented format; the message names the field.
class GaitFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// When one leg swings within the cycle, as phases in [0, 1). The swing covers
// [liftoff, touchdown) when liftoff < touchdown, and wraps over the cycle boundary
// ([liftoff, 1) ∪ [0, touchdown)) when touchdown < liftoff.
struct LegPhases {
  bool swings = false;     // false: the leg stays in stance for the whole cycle
  double liftoff = 0.0;    // phase of lift-off, [0, 1)
  double touchdown = 0.0;  // phase of touch-down, [0, 1), != liftoff
};

// Accepted cycle times: the scheduler keeps about horizon / cycle_time swings per leg, so a
// cycle of 1e-9 s would allocate gigabytes; ten seconds is slower than any walk.
inline constexpr double kMinCycleTime = 0.1;   // s
inline constexpr double kMaxCycleTime = 10.0;  // s

struct GaitPattern {
  std::string name;
  double cycle_time = 1.0;             // s, in [kMinCycleTime, kMaxCycleTime]
  std::vector<std::string> leg_names;  // as written in the file (may be empty strings)
  std::vector<LegPhases> legs;         // in the robot's leg order (LF, RF, LH, RH)

  int legCount() const { return static_cast<int>(legs.size()); }
  // Fraction of the cycle the leg is in the air, in [0, 1).
  double swingFraction(int leg) const;
  // Fraction of the cycle the leg is on the ground (duty factor), in (0, 1].
  double dutyFactor(int leg) const { return 1.0 - swingFraction(leg); }
  // Contact state of a leg at a phase of the cycle (phase taken modulo 1).
  bool inContactAtPhase(int leg, double phase) const;
  // Throws GaitFormatError unless cycle_time > 0, every phase is in [0, 1) and no swing has
  // zero length.
  void validate() const;
};

// Parses one gait file's text (the tool reads the file; lib/ does no I/O). Throws
// GaitFormatError with the offending field on anything that does not follow the format.
GaitPattern parseGaitPattern(std::string_view yaml_text);

}  // namespace stride::gait
