// What the power system can deliver: P_avail(t) = P_RTG(t) + P_solar(t) (paper III.B).
#pragma once

#include <Eigen/Core>
#include <optional>

namespace rtgnav::power {

// An RTG: constant (the paper) or decaying with its fuel's half-life,
// P(t) = P_0 2^(-t / t_half) (Pu-238: 87.7 years; thermocouple ageing not modelled).
struct RtgSource {
  double power_w = 110.0;
  std::optional<double> half_life_years;  // empty: constant
  double power_at(double mission_time_s) const;
};

// Body-mounted solar panels: constant (the paper), or peak_w times the cosine between the
// panel normal (body z) and the sun, zero below the horizon or in shadow.
struct SolarSource {
  double constant_w = 90.0;  // used when !sun_model
  bool sun_model = false;
  double peak_w = 120.0;     // at normal incidence: panel area x efficiency x 1361 W/m^2
  double sun_elevation_deg = 10.0;
  double sun_azimuth_deg = 90.0;  // from global x towards global y
  bool shadowing = true;          // honour the shadowed flag

  Eigen::Vector3d sun_direction() const;  // unit vector towards the sun, global frame
  // panel_normal: unit body z in the global frame (up on flat ground).
  double power_at(const Eigen::Vector3d& panel_normal, bool shadowed) const;
};

struct PowerSources {
  RtgSource rtg;
  SolarSource solar;
  std::optional<double> limit_w;  // a fixed instantaneous cap overriding rtg + solar
  // P_avail at mission time t with the panel pointing along panel_normal.
  double available_w(double mission_time_s, const Eigen::Vector3d& panel_normal = Eigen::Vector3d::UnitZ(),
                     bool shadowed = false) const;
};

}  // namespace rtgnav::power
