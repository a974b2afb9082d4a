// The power books without DDS: episodes over the cap, time over it, the battery, the hold.
#include <gtest/gtest.h>

#include "rtgnav_power/power_budget.hpp"

using namespace rtgnav::power;

namespace {

TEST(PowerBudget, EpisodesTimeOverCapAndBattery) {
  PowerConfig config;
  PowerBudget budget(config);
  // 150 W for 1 s, 230 W for 1 s, 150 W for 1 s; P_avail 200 W; a sample every 0.1 s.
  int episodes_started = 0;
  for (int i = 1; i <= 30; ++i) {
    const double t = 0.1 * i;
    const double consumed = (i > 10 && i <= 20) ? 230.0 : 150.0;
    episodes_started += budget.add_sample(t, consumed, 200.0).over_limit_started;
  }
  const auto status = budget.status(3.0);
  EXPECT_EQ(episodes_started, 1);
  EXPECT_EQ(status.violation_count, 1u);
  EXPECT_NEAR(status.time_over_limit_s, 1.0, 1e-12);  // samples 11..20 each hold 0.1 s
  EXPECT_DOUBLE_EQ(status.peak_consumed_w, 230.0);
  // Held intervals: +50 W over 1.9 s (charging at 95 %), -30 W over 1.0 s.
  EXPECT_NEAR(status.battery_energy_wh, 450.0 + (50.0 * 0.95 * 1.9 - 30.0) / 3600.0, 1e-12);
  EXPECT_FALSE(status.over_limit);
  EXPECT_FALSE(status.stale);
  EXPECT_TRUE(budget.status(4.5).stale) << "no sample for more than 1 s";
  EXPECT_DOUBLE_EQ(budget.status(4.5).available_w, 200.0) << "the nominal cap stands in";
}

TEST(PowerBudget, HoldAtTheReserveUntilRecharged) {
  PowerConfig config;
  config.battery.capacity_wh = 1.0;
  config.battery.soc0 = 0.21;
  config.battery.reserve = 0.2;
  PowerBudgetOptions options;
  options.hold_lead_s = 0;  // only the reserve itself
  PowerBudget budget(config, options);
  bool hold_started = false;
  double t = 0;
  for (; t < 3.0 && !hold_started; t += 0.1) hold_started = budget.add_sample(t, 236.0, 200.0).hold_started;
  // 0.01 Wh at 36 W takes 1 s.
  EXPECT_TRUE(hold_started);
  EXPECT_NEAR(t, 1.1, 0.15);
  EXPECT_TRUE(budget.status(t).hold_requested);
  bool released = false;
  for (; t < 20.0 && !released; t += 0.1) released = budget.add_sample(t, 164.0, 200.0).hold_released;
  EXPECT_TRUE(released);
  EXPECT_GE(budget.status(t).battery_soc, 0.25);
  EXPECT_FALSE(budget.status(t).hold_requested);
}

// Energy safety (issue 12): the hold starts hold_lead_s before the reserve at the present
// discharge, so a rover that stops within that time never goes below it.
TEST(PowerBudget, TheHoldStartsTheLeadTimeBeforeTheReserveAndTheBatteryStaysAboveIt) {
  PowerConfig config;
  config.battery.capacity_wh = 1.0;
  config.battery.soc0 = 0.23;  // 0.03 Wh above the reserve: 3 s at 36 W net
  config.battery.reserve = 0.2;
  PowerBudgetOptions options;
  options.hold_lead_s = 2.0;
  PowerBudget budget(config, options);
  double t = 0, hold_at_s = NAN;
  for (int i = 0; i <= 40 && std::isnan(hold_at_s); ++i, t = 0.05 * i) {
    const auto events = budget.add_sample(t, 236.0, 200.0);
    if (events.hold_started) {
      hold_at_s = t;
      EXPECT_LE(events.seconds_to_reserve, 2.0);
      EXPECT_GT(events.seconds_to_reserve, 1.9) << "at the first sample within the lead";
    }
  }
  // 0.03 Wh - 36 W * t = 36 W * 2 s  ->  t = 1 s.
  EXPECT_NEAR(hold_at_s, 1.0, 0.051);
  // Braking within 1.5 s: the draw falls linearly to the base load (164 W < 200 W available).
  double lowest_soc = 1.0;
  for (double s = 0.05; s <= 6.0; s += 0.05) {
    const double consumed_w = s < 1.5 ? 236.0 - (236.0 - 164.0) * s / 1.5 : 164.0;
    budget.add_sample(hold_at_s + s, consumed_w, 200.0);
    lowest_soc = std::min(lowest_soc, budget.status(hold_at_s + s).battery_soc);
  }
  EXPECT_GT(lowest_soc, 0.2) << "never below the reserve";
  EXPECT_GE(budget.status(hold_at_s + 6.0).battery_soc, 0.25);
  EXPECT_FALSE(budget.status(hold_at_s + 6.0).hold_requested) << "released at reserve + resume_margin";
}

// A hold begun high above the reserve (a draw that would reach it within the lead) is not
// released while that draw goes on, only once the rover stands and charges.
TEST(PowerBudget, AHoldForAHeavyDrawLastsWhileTheDrawDoes) {
  PowerConfig config;
  config.battery.capacity_wh = 1.0;
  config.battery.soc0 = 0.5;  // 0.3 Wh above the reserve: 2.7 s at 400 W net
  config.battery.reserve = 0.2;
  config.battery.max_discharge_w = 0;
  PowerBudgetOptions options;
  options.hold_lead_s = 3.0;
  PowerBudget budget(config, options);
  EXPECT_TRUE(budget.add_sample(0.0, 600.0, 200.0).hold_started);
  EXPECT_FALSE(budget.add_sample(0.5, 600.0, 200.0).hold_released) << "soc 0.44, over reserve + resume_margin";
  EXPECT_TRUE(budget.status(0.5).hold_requested);
  EXPECT_TRUE(budget.add_sample(1.0, 164.0, 200.0).hold_released) << "standing, charging";
}

TEST(PowerBudget, PlannedProfileIsInterpolatedAndBadSamplesRejected) {
  PowerBudget budget{PowerConfig{}};
  EXPECT_FALSE(budget.planned_consumed_at(1.0));
  budget.set_planned_profile(10.0, 0.5, {100.0, 120.0, 160.0});
  EXPECT_DOUBLE_EQ(*budget.planned_consumed_at(10.25), 110.0);
  EXPECT_DOUBLE_EQ(*budget.planned_consumed_at(11.0), 160.0);
  EXPECT_FALSE(budget.planned_consumed_at(11.5));
  EXPECT_THROW(budget.add_sample(1.0, NAN, 200.0), std::invalid_argument);
}

}  // namespace
