// The simulator's power sensor: P_cons of the rover's actual motion on the true terrain,
// computed with rtgnav_power's model, with an optional model mismatch (the resistance
// coefficients of each terrain patch differ from the nominal by up to a set percentage)
// and measurement noise.
#pragma once

#include <cstdint>
#include <random>

#include "rtgnav_power/motion_power.hpp"
#include "rtgnav_power/power_sources.hpp"

namespace rtgnav::sim {

struct PowerSensorParameters {
  double resistance_mismatch_pct = 0.0;  // per patch, uniform in [-pct, +pct]
  double patch_size_m = 5.0;
  double noise_w = 0.0;                  // standard deviation of the measurement noise
  uint64_t seed = 1;
};

struct PowerReading {
  power::MotionPower true_power;  // of the world (mismatched coefficients)
  double measured_consumed_w;     // true P_cons + noise
  double available_w;
  double rtg_w, solar_w;
};

class PowerSensor {
 public:
  PowerSensor(const power::RoverParameters& nominal, const power::PowerSources& sources,
              const power::MotionPowerOptions& options, const PowerSensorParameters& parameters);

  PowerReading read(const power::MotionState& state, double x_m, double y_m, double mission_time_s,
                    const Eigen::Vector3d& panel_normal, bool shadowed);
  // The world's resistance scale at a position: 1 without mismatch. Deterministic per patch.
  double resistance_scale_at(double x_m, double y_m) const;

 private:
  power::RoverParameters nominal_;
  power::PowerSources sources_;
  power::MotionPowerOptions options_;
  PowerSensorParameters parameters_;
  std::mt19937_64 noise_rng_;
};

}  // namespace rtgnav::sim
