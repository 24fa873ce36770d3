#pragma once
// What a report needs to know about the scenario a record was made in: its name, the goal
// region and the fall limits. A record carries it as an Event with code "scenario" (level
// Info, at tick 0, before the first RobotState) whose text is space-separated key=value pairs:
//
//   name=step-14cm seed=1 duration=16 goal_x=3,inf goal_y=-0.5,0.5 fall_min_height=0.15
//   fall_max_tilt=1
//
// goal_x, goal_y are [min, max) intervals of the base's x, y in W (m; "inf", "-inf" allowed),
// as simulate(1)'s `goal`; a missing one is unbounded, both missing means no goal. Unknown keys
// are ignored so the text can grow. (frames report --scenario FILE fills the same struct from
// a scenario YAML when the record has no such Event.)
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace stride::report {

inline constexpr const char* kScenarioEventCode = "scenario";

struct GoalRegion {
  double x_min = -std::numeric_limits<double>::infinity();
  double x_max = std::numeric_limits<double>::infinity();
  double y_min = -std::numeric_limits<double>::infinity();
  double y_max = std::numeric_limits<double>::infinity();
  // The base's x, y inside [x_min, x_max) x [y_min, y_max) (lib/sim's Region::contains).
  bool contains(double x, double y) const {
    return x >= x_min && x < x_max && y >= y_min && y < y_max;
  }
};

struct ScenarioInfo {
  std::string name;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration;         // s
  std::optional<GoalRegion> goal;         // none: the scenario has no goal
  std::optional<double> fall_min_height;  // m, base above the ground
  std::optional<double> fall_max_tilt;    // rad, base z axis against W's z axis
};

// Parses the Event text above; throws std::invalid_argument naming the bad pair.
ScenarioInfo parseScenarioEvent(std::string_view text);

// The Event text for info (what simulate should write), so both sides agree.
std::string formatScenarioEvent(const ScenarioInfo& info);

}  // namespace stride::report
