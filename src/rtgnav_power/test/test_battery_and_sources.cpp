// Battery books against closed forms over 10 hours; RTG decay and solar geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "rtgnav_power/battery.hpp"
#include "rtgnav_power/power_sources.hpp"

using rtgnav::power::Battery;
using rtgnav::power::BatteryConfig;

namespace {

// Ten hours of 20 ms steps at a constant net power.
Battery run_ten_hours(BatteryConfig config, double net_power_w) {
  Battery battery(config);
  const double dt = 0.02;
  for (int i = 0; i < 10 * 3600 * 50; ++i) battery.step(net_power_w, dt);
  return battery;
}

TEST(Battery, TenHoursBelowTheSourcesMatchesClosedForm) {
  BatteryConfig config;
  config.capacity_wh = 500;
  config.soc0 = 0.1;
  config.charge_efficiency = 0.95;
  // P_avail 200 W, P_cons 190 W: E(10 h) = 50 Wh + 0.95 * 10 W * 10 h = 145 Wh
  const Battery battery = run_ten_hours(config, 200.0 - 190.0);
  EXPECT_NEAR(battery.energy_wh(), 145.0, 1e-9);
  EXPECT_NEAR(battery.soc(), 0.29, 1e-12);
  EXPECT_DOUBLE_EQ(battery.total_wasted_wh(), 0.0);
}

TEST(Battery, TenHoursAboveTheSourcesMatchesClosedForm) {
  BatteryConfig config;
  config.capacity_wh = 500;
  config.soc0 = 0.9;
  config.discharge_efficiency = 0.9;
  // P_cons 210 W, P_avail 200 W: E(10 h) = 450 Wh - 10 W * 10 h / 0.9 = 338.888... Wh
  const Battery battery = run_ten_hours(config, 200.0 - 210.0);
  EXPECT_NEAR(battery.energy_wh(), 450.0 - 100.0 / 0.9, 1e-9);
}

TEST(Battery, NeverAboveFullNorBelowEmpty) {
  BatteryConfig config;
  config.capacity_wh = 500;
  config.soc0 = 0.5;
  // +50 W at 95 %: full after 250 / 47.5 = 5.263 h; the rest of the surplus is wasted.
  const Battery charged = run_ten_hours(config, 50.0);
  EXPECT_DOUBLE_EQ(charged.energy_wh(), 500.0);
  EXPECT_NEAR(charged.total_wasted_wh(), 50.0 * (10.0 - 250.0 / 47.5), 1e-6);
  // -100 W: empty after 2.5 h; 750 Wh of demand is not met.
  const Battery drained = run_ten_hours(config, -100.0);
  EXPECT_DOUBLE_EQ(drained.energy_wh(), 0.0);
  EXPECT_NEAR(drained.total_unmet_wh(), 100.0 * 7.5, 1e-6);
}

TEST(Battery, OneLongStepEqualsManyShortOnes) {
  BatteryConfig config;
  config.soc0 = 0.95;
  Battery one(config), many(config);
  one.step(80.0, 3600.0);  // reaches full part-way
  for (int i = 0; i < 3600; ++i) many.step(80.0, 1.0);
  EXPECT_DOUBLE_EQ(one.energy_wh(), many.energy_wh());
  EXPECT_NEAR(one.total_wasted_wh(), many.total_wasted_wh(), 1e-9);
}

TEST(Battery, DischargeAllowanceOnlyAboveReserve) {
  BatteryConfig config;
  config.capacity_wh = 1.0;
  config.soc0 = 0.25;
  config.reserve = 0.2;
  config.max_discharge_w = 40.0;
  Battery battery(config);
  EXPECT_DOUBLE_EQ(battery.discharge_allowance_w(), 40.0);
  battery.step(-36.0, 6.0);  // 0.06 Wh out of 0.25 Wh
  EXPECT_TRUE(battery.at_or_below_reserve());
  EXPECT_DOUBLE_EQ(battery.discharge_allowance_w(), 0.0);
}

TEST(Battery, BadConfigNamesTheField) {
  BatteryConfig config;
  config.soc0 = 1.5;
  try {
    Battery battery(config);
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("battery.soc0"), std::string::npos) << error.what();
  }
}

TEST(PowerSources, RtgDecaysWithItsHalfLife) {
  rtgnav::power::RtgSource rtg;
  EXPECT_DOUBLE_EQ(rtg.power_at(1e9), 110.0);  // constant without a half-life
  rtg.half_life_years = 87.7;
  const double half_life_s = 87.7 * 365.25 * 86400.0;
  EXPECT_NEAR(rtg.power_at(half_life_s), 55.0, 1e-9);
  EXPECT_NEAR(rtg.power_at(2 * half_life_s), 27.5, 1e-9);
}

TEST(PowerSources, SolarFollowsTheSunAndTheShadow) {
  rtgnav::power::SolarSource solar;
  EXPECT_DOUBLE_EQ(solar.power_at(Eigen::Vector3d::UnitZ(), true), 90.0);  // constant: the paper's
  solar.sun_model = true;
  solar.peak_w = 120.0;
  solar.sun_elevation_deg = 30.0;
  solar.sun_azimuth_deg = 0.0;
  // Flat panel: 120 sin(30 deg) = 60 W.
  EXPECT_NEAR(solar.power_at(Eigen::Vector3d::UnitZ(), false), 60.0, 1e-12);
  // Tilted towards the sun by 60 deg: normal incidence.
  const Eigen::Vector3d towards(std::sin(60 * M_PI / 180), 0, std::cos(60 * M_PI / 180));
  EXPECT_NEAR(solar.power_at(towards, false), 120.0, 1e-9);
  EXPECT_DOUBLE_EQ(solar.power_at(Eigen::Vector3d::UnitZ(), true), 0.0);  // shadowed
  solar.sun_elevation_deg = -5.0;
  EXPECT_DOUBLE_EQ(solar.power_at(Eigen::Vector3d::UnitZ(), false), 0.0);  // below the horizon
  rtgnav::power::PowerSources sources;
  EXPECT_DOUBLE_EQ(sources.available_w(0.0), 200.0);  // the paper's 110 + 90
  sources.limit_w = 180.0;
  EXPECT_DOUBLE_EQ(sources.available_w(0.0), 180.0);
}

}  // namespace
