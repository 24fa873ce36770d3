// Checks the scenario Event text: a parse of a known text, the round trip through
// formatScenarioEvent, and that malformed pairs are rejected.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "stride/report/scenario_info.hpp"

namespace stride::report {
namespace {

TEST(ScenarioInfo, ParsesEveryKey) {
  const ScenarioInfo s = parseScenarioEvent(
      "name=step-14cm seed=1 duration=16 goal_x=3,inf goal_y=-0.5,0.5 fall_min_height=0.15 "
      "fall_max_tilt=1 future_key=whatever");
  EXPECT_EQ(s.name, "step-14cm");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_DOUBLE_EQ(*s.duration, 16.0);
  ASSERT_TRUE(s.goal.has_value());
  EXPECT_DOUBLE_EQ(s.goal->x_min, 3.0);
  EXPECT_TRUE(std::isinf(s.goal->x_max));
  EXPECT_DOUBLE_EQ(s.goal->y_min, -0.5);
  EXPECT_TRUE(s.goal->contains(3.0, 0.0));
  EXPECT_FALSE(s.goal->contains(2.99, 0.0));
  EXPECT_FALSE(s.goal->contains(4.0, 0.5));  // [min, max): the max is outside
  EXPECT_DOUBLE_EQ(*s.fall_min_height, 0.15);
  EXPECT_DOUBLE_EQ(*s.fall_max_tilt, 1.0);
}

TEST(ScenarioInfo, NoGoalKeysMeanNoGoal) {
  const ScenarioInfo s = parseScenarioEvent("name=flat");
  EXPECT_FALSE(s.goal.has_value());
  EXPECT_FALSE(s.seed.has_value());
}

TEST(ScenarioInfo, RoundTrip) {
  ScenarioInfo s;
  s.name = "rough";
  s.seed = 7;
  s.duration = 12.5;
  s.goal = GoalRegion{};
  s.goal->x_min = 2.0;
  s.goal->y_min = -0.25;
  s.goal->y_max = 0.75;
  s.fall_min_height = 0.2;
  const ScenarioInfo t = parseScenarioEvent(formatScenarioEvent(s));
  EXPECT_EQ(t.name, s.name);
  EXPECT_EQ(t.seed, s.seed);
  EXPECT_EQ(t.duration, s.duration);
  ASSERT_TRUE(t.goal.has_value());
  EXPECT_EQ(t.goal->x_min, 2.0);
  EXPECT_TRUE(std::isinf(t.goal->x_max) && t.goal->x_max > 0);
  EXPECT_EQ(t.goal->y_max, 0.75);
  EXPECT_EQ(t.fall_min_height, 0.2);
  EXPECT_FALSE(t.fall_max_tilt.has_value());
}

TEST(ScenarioInfo, RejectsMalformedPairs) {
  EXPECT_THROW(parseScenarioEvent("name"), std::invalid_argument);
  EXPECT_THROW(parseScenarioEvent("seed=-1"), std::invalid_argument);
  EXPECT_THROW(parseScenarioEvent("duration=abc"), std::invalid_argument);
  EXPECT_THROW(parseScenarioEvent("goal_x=3"), std::invalid_argument);
  EXPECT_THROW(parseScenarioEvent("goal_x=3,1"), std::invalid_argument);
}

}  // namespace
}  // namespace stride::report
