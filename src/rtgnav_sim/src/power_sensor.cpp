#include "rtgnav_sim/power_sensor.hpp"

#include <cmath>

namespace rtgnav::sim {
namespace {

// splitmix64: a fixed, portable hash of (patch, seed) -> 64 bits.
uint64_t mix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double unit_interval(uint64_t bits) { return double(bits >> 11) * 0x1.0p-53; }

}  // namespace

PowerSensor::PowerSensor(const power::RoverParameters& nominal, const power::PowerSources& sources,
                         const power::MotionPowerOptions& options, const PowerSensorParameters& parameters)
    : nominal_(nominal), sources_(sources), options_(options), parameters_(parameters), noise_rng_(parameters.seed) {}

double PowerSensor::resistance_scale_at(double x_m, double y_m) const {
  if (parameters_.resistance_mismatch_pct == 0) return 1.0;
  const auto patch_x = static_cast<int64_t>(std::floor(x_m / parameters_.patch_size_m));
  const auto patch_y = static_cast<int64_t>(std::floor(y_m / parameters_.patch_size_m));
  const uint64_t bits = mix(mix(uint64_t(patch_x) ^ (parameters_.seed << 1)) ^ uint64_t(patch_y));
  return 1.0 + parameters_.resistance_mismatch_pct / 100.0 * (2.0 * unit_interval(bits) - 1.0);
}

PowerReading PowerSensor::read(const power::MotionState& state, double x_m, double y_m, double mission_time_s,
                               const Eigen::Vector3d& panel_normal, bool shadowed) {
  power::RoverParameters world = nominal_;
  const double scale = resistance_scale_at(x_m, y_m);
  world.resistance.c0_n *= scale;
  world.resistance.c1_n_s_m *= scale;
  world.resistance.c2_n_s2_m2 *= scale;
  PowerReading reading;
  reading.true_power = power::motion_power(world, state, options_);
  double noise = 0;
  if (parameters_.noise_w > 0) {
    // Box-Muller from the raw generator: the same seed gives the same noise everywhere.
    const double u1 = std::max(unit_interval(noise_rng_()), 1e-300), u2 = unit_interval(noise_rng_());
    noise = parameters_.noise_w * std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
  }
  reading.measured_consumed_w = reading.true_power.consumed.value_w + noise;
  reading.rtg_w = sources_.rtg.power_at(mission_time_s);
  reading.solar_w = sources_.solar.power_at(panel_normal, shadowed);
  reading.available_w = sources_.available_w(mission_time_s, panel_normal, shadowed);
  return reading;
}

}  // namespace rtgnav::sim
