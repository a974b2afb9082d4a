#include "rtgnav_power/power_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rtgnav::power {
namespace {

// Time within [0, dt] that a linear function from e0 to e1 spends above zero.
double time_above_zero(double e0, double e1, double dt) {
  if (e0 > 0 && e1 > 0) return dt;
  if (e0 <= 0 && e1 <= 0) return 0.0;
  const double crossing = dt * e0 / (e0 - e1);  // where the line meets zero
  return e0 > 0 ? crossing : dt - crossing;
}

}  // namespace

PowerProfile evaluate_power_profile(const std::vector<TrajectorySample>& samples, const RoverParameters& rover,
                                    const PowerSources& sources, const BatteryConfig& battery_config,
                                    const MotionPowerOptions& options) {
  PowerProfile profile;
  Battery battery(battery_config);
  profile.min_battery_soc = battery.soc();
  const size_t n = samples.size();
  profile.time_s.reserve(n);
  profile.consumed_w.reserve(n);
  profile.limit_w.reserve(n);
  profile.battery_soc.reserve(n);
  std::vector<double> available(n);
  for (size_t i = 0; i < n; ++i) {
    const TrajectorySample& sample = samples[i];
    if (i > 0 && !(sample.time_s > samples[i - 1].time_s)) {
      throw std::invalid_argument("power profile: sample " + std::to_string(i) + " time_s=" +
                                  std::to_string(sample.time_s) + " does not follow " +
                                  std::to_string(samples[i - 1].time_s));
    }
    double consumed = sample.consumed_w;
    if (!std::isfinite(consumed)) {
      try {
        consumed = motion_power(rover, sample.state, options).consumed.value_w;
      } catch (const std::invalid_argument& error) {
        throw std::invalid_argument("power profile: sample " + std::to_string(i) + ": " + error.what());
      }
    }
    available[i] = sources.available_w(sample.time_s, sample.panel_normal, sample.shadowed);
    profile.time_s.push_back(sample.time_s);
    profile.consumed_w.push_back(consumed);
    if (consumed > profile.peak_consumed_w || i == 0) {
      profile.peak_consumed_w = consumed;
      profile.peak_time_s = sample.time_s;
    }
    if (i > 0) {
      // The interval from the previous sample: trapezoids for energy, the battery from the
      // interval's mean net power.
      const double dt = sample.time_s - samples[i - 1].time_s;
      const double mean_consumed = 0.5 * (consumed + profile.consumed_w[i - 1]);
      const double mean_available = 0.5 * (available[i] + available[i - 1]);
      profile.energy_consumed_wh += mean_consumed * dt / 3600.0;
      profile.energy_available_wh += mean_available * dt / 3600.0;
      battery.step(mean_available - mean_consumed, dt);
    }
    profile.limit_w.push_back(available[i] + battery.discharge_allowance_w());
    profile.battery_soc.push_back(battery.soc());
    profile.min_battery_soc = std::min(profile.min_battery_soc, battery.soc());
    profile.below_reserve = profile.below_reserve || battery.at_or_below_reserve();
    profile.max_excess_w = std::max(profile.max_excess_w, consumed - profile.limit_w.back());
    if (i > 0) {
      profile.time_over_limit_s += time_above_zero(profile.consumed_w[i - 1] - profile.limit_w[i - 1],
                                                   consumed - profile.limit_w[i], sample.time_s - samples[i - 1].time_s);
    }
  }
  return profile;
}

}  // namespace rtgnav::power
