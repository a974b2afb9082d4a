// CommandProfile against hand-worked values.
#include <gtest/gtest.h>

#include "rtgnav_nmpc/command_profile.hpp"

using rtgnav::nmpc::CommandProfile;

// From (0.50, 0.10) at t = 0 to (0.55, 0.00) at 0.05 s, then (0.57, -0.02) at 0.10 s.
TEST(CommandProfile, RampsFromItsStartInputThroughEachPlannedInputThenHoldsTheLast) {
  const CommandProfile profile(0.05, {0.50, 0.10}, {{0.55, 0.00}, {0.57, -0.02}});
  EXPECT_NEAR(profile.at(-0.01).x(), 0.50, 1e-12) << "before the start: where it starts";
  EXPECT_NEAR(profile.at(0.0).x(), 0.50, 1e-12);
  EXPECT_NEAR(profile.at(0.01).x(), 0.51, 1e-12);
  EXPECT_NEAR(profile.at(0.01).y(), 0.08, 1e-12);
  EXPECT_NEAR(profile.at(0.05).x(), 0.55, 1e-12);
  EXPECT_NEAR(profile.at(0.075).x(), 0.56, 1e-12);
  EXPECT_NEAR(profile.at(0.075).y(), -0.01, 1e-12);
  EXPECT_NEAR(profile.at(0.10).x(), 0.57, 1e-12);
  EXPECT_NEAR(profile.at(3.0).y(), -0.02, 1e-12) << "after the end: the last input held";
}

TEST(CommandProfile, WithNothingPlannedHoldsItsInput) {
  const CommandProfile held(0.05, {0.3, 0.0}, {});
  EXPECT_EQ(held.at(0.0), Eigen::Vector2d(0.3, 0.0));
  EXPECT_EQ(held.at(9.0), Eigen::Vector2d(0.3, 0.0));
  const CommandProfile longer_steps(0.1, {0.0, 0.0}, {{0.2, 0.0}});
  EXPECT_NEAR(longer_steps.at(0.05).x(), 0.1, 1e-12);
  EXPECT_EQ(CommandProfile().at(1.0), Eigen::Vector2d::Zero());
  EXPECT_THROW(CommandProfile(0.0, {0, 0}, {}), std::invalid_argument);
}

// Found at 0.49 m/s by a plan from 0.50 to 0.48, 0.46: lowered by 0.01 throughout, its
// turn rates as they were; found at 0.51 (ahead of it), as it is.
TEST(CommandProfile, StartingNoFasterThanTheWheelsLowersTheWholePlan) {
  const CommandProfile down(0.05, {0.50, 0.1}, {{0.48, 0.2}, {0.46, 0.3}});
  const CommandProfile lowered = down.starting_no_faster_than(0.49);
  EXPECT_NEAR(lowered.at(0.0).x(), 0.49, 1e-12);
  EXPECT_NEAR(lowered.at(0.025).x(), 0.48, 1e-12);
  EXPECT_NEAR(lowered.at(0.1).x(), 0.45, 1e-12);
  EXPECT_NEAR(lowered.at(0.075).y(), 0.25, 1e-12);
  EXPECT_NEAR(down.starting_no_faster_than(0.51).at(0.1).x(), 0.46, 1e-12);
}

// A stream with a 40 ms lead. Plan 1, taken at 1.0 s: 0.50 -> 0.48 (1.05 s) -> 0.46 (1.10 s);
// at 1.0 s it asks for 0.484 (40 ms on). Plan 2, taken late at 1.075 s, was solved from
// 0.48 towards 0.47; plan 1 has taken the wheels to 0.47 by then, so plan 2 is lowered by
// 0.01 and timed from 1.075 s: 0.47 -> 0.46 at 1.125 s, and the command 40 ms on is 0.462.
TEST(CommandStream, TimesEachPlanFromWhenItIsTakenLoweredToWhereTheLastTookTheWheels) {
  rtgnav::nmpc::CommandStream stream(0.04);
  EXPECT_EQ(stream.command_at(0.5), Eigen::Vector2d::Zero()) << "nothing planned yet: still";
  stream.take(CommandProfile(0.05, {0.50, 0.0}, {{0.48, 0.0}, {0.46, 0.0}}), 1.0);
  EXPECT_NEAR(stream.command_at(1.0).x(), 0.484, 1e-12);
  stream.take(CommandProfile(0.05, {0.48, 0.0}, {{0.47, 0.0}}), 1.075);
  EXPECT_NEAR(stream.command_at(1.075).x(), 0.462, 1e-12);
  EXPECT_NEAR(stream.command_at(2.0).x(), 0.46, 1e-12) << "its last input held";
}
