#include "stride/report/scenario_info.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "stride/io/number_format.hpp"

namespace stride::report {

namespace {

double number(std::string_view key, std::string_view s) {
  if (s == "inf" || s == "+inf" || s == ".inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf" || s == "-.inf") return -std::numeric_limits<double>::infinity();
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || std::isnan(v))
    throw std::invalid_argument("scenario event: " + std::string(key) + "=" + std::string(s) +
                                ": not a number");
  return v;
}

void interval(std::string_view key, std::string_view s, double& lo, double& hi) {
  const std::size_t comma = s.find(',');
  if (comma == std::string_view::npos)
    throw std::invalid_argument("scenario event: " + std::string(key) + "=" + std::string(s) +
                                ": expected MIN,MAX");
  lo = number(key, s.substr(0, comma));
  hi = number(key, s.substr(comma + 1));
  if (!(lo < hi))
    throw std::invalid_argument("scenario event: " + std::string(key) + "=" + std::string(s) +
                                ": expected MIN < MAX");
}

std::string text(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::string s;
  io::appendNumber(s, v);
  return s;
}

}  // namespace

ScenarioInfo parseScenarioEvent(std::string_view s) {
  ScenarioInfo info;
  GoalRegion goal;
  bool has_goal = false;
  while (!s.empty()) {
    const std::size_t start = s.find_first_not_of(' ');
    if (start == std::string_view::npos) break;
    s.remove_prefix(start);
    const std::size_t end = std::min(s.find(' '), s.size());
    const std::string_view pair = s.substr(0, end);
    s.remove_prefix(end);
    const std::size_t eq = pair.find('=');
    if (eq == std::string_view::npos || eq == 0)
      throw std::invalid_argument("scenario event: \"" + std::string(pair) + "\" is not key=value");
    const std::string_view key = pair.substr(0, eq), value = pair.substr(eq + 1);
    if (key == "name") {
      info.name = value;
    } else if (key == "seed") {
      std::uint64_t seed = 0;
      const auto [p, ec] = std::from_chars(value.data(), value.data() + value.size(), seed);
      if (ec != std::errc() || p != value.data() + value.size())
        throw std::invalid_argument("scenario event: seed=" + std::string(value) +
                                    ": not an unsigned integer");
      info.seed = seed;
    } else if (key == "duration") {
      info.duration = number(key, value);
    } else if (key == "goal_x") {
      interval(key, value, goal.x_min, goal.x_max);
      has_goal = true;
    } else if (key == "goal_y") {
      interval(key, value, goal.y_min, goal.y_max);
      has_goal = true;
    } else if (key == "fall_min_height") {
      info.fall_min_height = number(key, value);
    } else if (key == "fall_max_tilt") {
      info.fall_max_tilt = number(key, value);
    }
  }
  if (has_goal) info.goal = goal;
  return info;
}

std::string formatScenarioEvent(const ScenarioInfo& info) {
  std::string s = "name=" + info.name;
  if (info.seed) s += " seed=" + std::to_string(*info.seed);
  if (info.duration) s += " duration=" + text(*info.duration);
  if (info.goal) {
    s += " goal_x=" + text(info.goal->x_min) + "," + text(info.goal->x_max);
    s += " goal_y=" + text(info.goal->y_min) + "," + text(info.goal->y_max);
  }
  if (info.fall_min_height) s += " fall_min_height=" + text(*info.fall_min_height);
  if (info.fall_max_tilt) s += " fall_max_tilt=" + text(*info.fall_max_tilt);
  return s;
}

}  // namespace stride::report
