// The power profile of a sampled trajectory: peak, time over the cap, energy, battery.
#include <gtest/gtest.h>

#include <cmath>

#include "rtgnav_power/power_profile.hpp"

using namespace rtgnav::power;

namespace {

TrajectorySample climbing(double t, double speed_m_s, double pitch_deg) {
  TrajectorySample sample;
  sample.time_s = t;
  sample.state.xdot_m_s = speed_m_s;
  sample.state.phi_rad = pitch_deg * M_PI / 180;
  return sample;
}

TEST(PowerProfile, PeakEnergyAndCrossingsOfALinearRamp) {
  const RoverParameters rover;
  PowerSources sources;
  sources.limit_w = 160.0;
  // Pitch ramps 0 -> 20 deg over 10 s at 0.5 m/s projected: consumption rises through the cap.
  std::vector<TrajectorySample> samples;
  for (int i = 0; i <= 1000; ++i) samples.push_back(climbing(0.01 * i, 0.5, 2.0 * 0.01 * i));
  const auto profile = evaluate_power_profile(samples, rover, sources, BatteryConfig{});
  ASSERT_EQ(profile.consumed_w.size(), samples.size());
  const double last = motion_power(rover, samples.back().state).consumed.value_w;
  EXPECT_DOUBLE_EQ(profile.peak_consumed_w, last);  // monotone ramp: the peak is at the end
  EXPECT_DOUBLE_EQ(profile.peak_time_s, 10.0);
  EXPECT_NEAR(profile.max_excess_w, last - 160.0, 1e-9);
  // Time above 160 W: from the first crossing to the end (interpolated within 10 ms).
  size_t first_above = 0;
  while (profile.consumed_w[first_above] <= 160.0) ++first_above;
  const double c0 = profile.consumed_w[first_above - 1], c1 = profile.consumed_w[first_above];
  const double crossing = samples[first_above - 1].time_s + 0.01 * (160.0 - c0) / (c1 - c0);
  EXPECT_NEAR(profile.time_over_limit_s, 10.0 - crossing, 1e-9);
  // Energy: the trapezoid rule over the samples.
  double energy_wh = 0;
  for (size_t i = 1; i < samples.size(); ++i) {
    energy_wh += 0.5 * (profile.consumed_w[i] + profile.consumed_w[i - 1]) * 0.01 / 3600;
  }
  EXPECT_NEAR(profile.energy_consumed_wh, energy_wh, 1e-12);
  EXPECT_NEAR(profile.energy_available_wh, 160.0 * 10.0 / 3600, 1e-12);
}

// A sample whose P_cons the caller already has is taken as given (not evaluated again):
// the same states with their own values give the same profile; a different value is used.
TEST(PowerProfile, PrecomputedConsumptionIsTakenAsGiven) {
  const RoverParameters rover;
  const PowerSources sources;
  std::vector<TrajectorySample> samples, given;
  for (int i = 0; i <= 100; ++i) samples.push_back(climbing(0.1 * i, 0.8, 5.0));
  given = samples;
  for (auto& sample : given) sample.consumed_w = motion_power(rover, sample.state).consumed.value_w;
  const auto computed = evaluate_power_profile(samples, rover, sources, BatteryConfig{});
  const auto taken = evaluate_power_profile(given, rover, sources, BatteryConfig{});
  EXPECT_EQ(taken.consumed_w, computed.consumed_w);
  EXPECT_EQ(taken.battery_soc, computed.battery_soc);
  given[50].consumed_w = 500.0;
  EXPECT_DOUBLE_EQ(evaluate_power_profile(given, rover, sources, BatteryConfig{}).peak_consumed_w, 500.0);
}

TEST(PowerProfile, BatteryFollowsTheSurplus) {
  const RoverParameters rover;
  PowerSources sources;  // 200 W
  BatteryConfig battery;
  battery.soc0 = 0.5;
  std::vector<TrajectorySample> samples;
  for (int i = 0; i <= 3600; ++i) samples.push_back(climbing(i, 0.0, 0.0));  // an hour standing still
  const auto profile = evaluate_power_profile(samples, rover, sources, battery);
  // 100 W surplus at 95 %: 250 Wh + 95 Wh.
  EXPECT_NEAR(profile.battery_soc.back(), (250.0 + 95.0) / 500.0, 1e-12);
  EXPECT_DOUBLE_EQ(profile.time_over_limit_s, 0.0);
  EXPECT_DOUBLE_EQ(profile.peak_consumed_w, 100.0);
}

TEST(PowerProfile, BadSamplesNameTheirIndex) {
  std::vector<TrajectorySample> samples = {climbing(0.0, 0.5, 0), climbing(0.1, NAN, 0)};
  try {
    evaluate_power_profile(samples, RoverParameters{}, PowerSources{}, BatteryConfig{});
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("sample 1"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("xdot_m_s"), std::string::npos) << error.what();
  }
  samples = {climbing(1.0, 0.5, 0), climbing(0.5, 0.5, 0)};
  EXPECT_THROW(evaluate_power_profile(samples, RoverParameters{}, PowerSources{}, BatteryConfig{}),
               std::invalid_argument);
}

}  // namespace
