#include "rtgnav_power/rover_parameters.hpp"

#include <cmath>
#include <stdexcept>

namespace rtgnav::power {
namespace {

void require(bool ok, const std::string& field, double value, const char* rule) {
  if (!ok) throw std::invalid_argument("rover." + field + " = " + std::to_string(value) + ": must be " + rule);
}

}  // namespace

void RoverParameters::validate() const {
  require(mass_kg > 0 && std::isfinite(mass_kg), "mass_kg", mass_kg, "> 0");
  require(inertia_z_kg_m2 > 0 && std::isfinite(inertia_z_kg_m2), "inertia_z_kg_m2", inertia_z_kg_m2, "> 0");
  require(gravity_m_s2 > 0 && std::isfinite(gravity_m_s2), "gravity_m_s2", gravity_m_s2, "> 0");
  require(resistance.c0_n >= 0, "resistance.c0_n", resistance.c0_n, ">= 0");
  require(resistance.c1_n_s_m >= 0, "resistance.c1_n_s_m", resistance.c1_n_s_m, ">= 0");
  require(resistance.c2_n_s2_m2 >= 0, "resistance.c2_n_s2_m2", resistance.c2_n_s2_m2, ">= 0");
  for (const auto& [name, value] : {std::pair<const char*, double>{"perception", base_load.perception_w},
                                    {"planning", base_load.planning_w},
                                    {"control", base_load.control_w},
                                    {"misc", base_load.misc_w}}) {
    require(value >= 0 && std::isfinite(value), std::string("base load ") + name, value, ">= 0 W");
  }
  require(limits.v_max_m_s > 0, "limits.v_max_m_s", limits.v_max_m_s, "> 0");
  require(limits.a_lon_max_m_s2 > 0, "limits.a_lon_max_m_s2", limits.a_lon_max_m_s2, "> 0");
  require(limits.a_lat_max_m_s2 > 0, "limits.a_lat_max_m_s2", limits.a_lat_max_m_s2, "> 0");
  require(limits.omega_max_rad_s > 0, "limits.omega_max_rad_s", limits.omega_max_rad_s, "> 0");
  require(limits.tilt_max_deg > 0 && limits.tilt_max_deg < 90, "limits.tilt_max_deg", limits.tilt_max_deg,
          "in (0, 90)");
  require(limits.step_max_m >= 0, "limits.step_max_m", limits.step_max_m, ">= 0");
  require(footprint_length_m > 0, "footprint_m.length", footprint_length_m, "> 0");
  require(footprint_width_m > 0, "footprint_m.width", footprint_width_m, "> 0");
}

}  // namespace rtgnav::power
