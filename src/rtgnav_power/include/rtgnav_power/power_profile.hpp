// The power profile of a sampled trajectory: the one evaluation every metric of the
// project uses (planned peak P_pmax, energy, time above the cap, battery along the way).
#pragma once

#include <limits>
#include <vector>

#include "rtgnav_power/battery.hpp"
#include "rtgnav_power/motion_power.hpp"
#include "rtgnav_power/power_sources.hpp"

namespace rtgnav::power {

struct TrajectorySample {
  double time_s = 0;      // mission time
  MotionState state;      // projected derivatives and terrain angles at time_s
  bool shadowed = false;
  Eigen::Vector3d panel_normal = Eigen::Vector3d::UnitZ();
  // P_cons at `state` when the caller has already evaluated motion_power for it (dense
  // trajectory evaluations do, for their per-term columns); NaN: evaluated here.
  double consumed_w = std::numeric_limits<double>::quiet_NaN();
};

struct PowerProfile {
  std::vector<double> time_s;
  std::vector<double> consumed_w;   // P_cons
  std::vector<double> limit_w;      // P_avail (+ battery allowance) at each sample
  std::vector<double> battery_soc;  // after each sample's interval
  double peak_consumed_w = 0;
  double peak_time_s = 0;
  double max_excess_w = 0;          // max(P_cons - limit), 0 if never above
  double time_over_limit_s = 0;     // piecewise-linear P_cons and limit, crossings interpolated
  double energy_consumed_wh = 0;    // trapezoid of P_cons
  double energy_available_wh = 0;   // trapezoid of P_avail
  double min_battery_soc = 1;
  bool below_reserve = false;
};

// Samples must be in increasing time. Throws std::invalid_argument on an invalid sample
// (naming its index and field) or out-of-order times.
PowerProfile evaluate_power_profile(const std::vector<TrajectorySample>& samples,
                                    const RoverParameters& rover, const PowerSources& sources,
                                    const BatteryConfig& battery, const MotionPowerOptions& options = {});

}  // namespace rtgnav::power
