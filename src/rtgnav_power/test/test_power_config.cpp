// Rover and power sections of scenario files: defaults, the shipped config/rover.yaml, and
// errors that name the file, line and key.
#include <gtest/gtest.h>

#include "rtgnav_power/power_config.hpp"

using rtgnav::power::ConfigError;
using rtgnav::power::parse_power_config;

namespace {

void expect_error(const std::string& yaml, const std::string& fragment) {
  try {
    parse_power_config(yaml, "test.yaml");
    FAIL() << "expected an error containing: " << fragment;
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
  }
}

TEST(PowerConfig, ShippedRoverYamlIsThePapersRover) {
  const auto config = rtgnav::power::load_power_config(RTGNAV_CONFIG_DIR "/rover.yaml");
  EXPECT_DOUBLE_EQ(config.rover.mass_kg, 150.0);
  EXPECT_DOUBLE_EQ(config.rover.gravity_m_s2, 1.62);
  EXPECT_DOUBLE_EQ(config.rover.base_load.total_w(), 100.0);
  EXPECT_DOUBLE_EQ(config.nominal_limit_w(), 200.0);
  EXPECT_FALSE(config.options.regenerative);
  EXPECT_DOUBLE_EQ(config.battery.max_discharge_w, 0.0);
}

TEST(PowerConfig, DefaultsAndOverrides) {
  const auto defaults = parse_power_config("", "empty.yaml");
  EXPECT_DOUBLE_EQ(defaults.rover.inertia_z_kg_m2, 68.0);
  const auto config = parse_power_config(
      "rover: {mass_kg: 200.0, resistance: {c0_n: 40}}\n"
      "power:\n  base_w: 120\n  solar_w: {peak_w: 150, sun_elevation_deg: 20}\n"
      "  battery: {capacity_wh: 800, discharge_efficiency: 0.9}\n",
      "custom.yaml");
  EXPECT_DOUBLE_EQ(config.rover.mass_kg, 200.0);
  EXPECT_DOUBLE_EQ(config.rover.resistance.c0_n, 40.0);
  EXPECT_DOUBLE_EQ(config.rover.resistance.c1_n_s_m, 20.0);
  EXPECT_NEAR(config.rover.base_load.total_w(), 120.0, 1e-12);
  EXPECT_TRUE(config.sources.solar.sun_model);
  EXPECT_DOUBLE_EQ(config.battery.capacity_wh, 800.0);
}

TEST(PowerConfig, BadValuesNameFileLineAndKey) {
  expect_error("rover:\n  mass_kg: -5\n", "test.yaml:2: key 'rover.mass_kg' = -5 is out of range");
  expect_error("rover:\n  mass_kg: heavy\n", "key 'rover.mass_kg' must be a number, not 'heavy'");
  expect_error("rover:\n  massa_kg: 150\n", "test.yaml:2: key 'rover.massa_kg' is not a known key");
  expect_error("power:\n  battery: {soc0: 1.5}\n", "key 'power.battery.soc0' = 1.5 is out of range");
  expect_error("power: {limit_w: 80}\n", "the cap 80.000000 W (limit_w) is below the base load 100.000000 W");
  expect_error("power:\n  regenerative: maybe\n", "key 'power.regenerative' must be true or false");
  expect_error("rover: [1, 2\n", "test.yaml:");
}

}  // namespace
