// The rover and power sections of a scenario file (the schema of
// ../shared/scenario-reference.yaml: `rover:`, `power:`, and `terrain.gravity_m_s2`),
// e.g. config/rover.yaml. Keys left out take the defaults documented there; an unknown
// key, a wrong type or an out-of-range value is a ConfigError that names the file, the
// line and the key.
#pragma once

#include <stdexcept>
#include <string>

#include "rtgnav_power/battery.hpp"
#include "rtgnav_power/motion_power.hpp"
#include "rtgnav_power/power_sources.hpp"
#include "rtgnav_power/rover_parameters.hpp"

namespace rtgnav::power {

struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct PowerConfig {
  RoverParameters rover;
  PowerSources sources;
  BatteryConfig battery;
  MotionPowerOptions options;

  // The nominal instantaneous cap: limit_w, else RTG + solar at mission start, panels up.
  double nominal_limit_w() const;
  // The instantaneous cap planners and controllers keep under: the nominal limit plus the
  // battery's allowed discharge.
  double cap_w() const { return nominal_limit_w() + battery.max_discharge_w; }
  // Physical ranges of every part, and a cap that covers the base load (a rover whose
  // base load exceeds its supply could not even stand still). Throws std::invalid_argument.
  void validate() const;
};

PowerConfig load_power_config(const std::string& path);
// The same from YAML text; `source_name` stands for the file in error messages.
PowerConfig parse_power_config(const std::string& yaml_text, const std::string& source_name);

}  // namespace rtgnav::power
