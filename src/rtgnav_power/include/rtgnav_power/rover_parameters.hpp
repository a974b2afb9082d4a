// The rover's physical parameters (paper III.C-D; defaults and their sources in
// config/rover.yaml). Every value in SI units, named with its unit.
#pragma once

#include <string>

namespace rtgnav::power {

// P_base = P_perc + P_plan + P_ctrl + P_misc (paper III.D): constant loads.
struct BaseLoad {
  double perception_w = 30.0;
  double planning_w = 20.0;
  double control_w = 10.0;
  double misc_w = 40.0;
  double total_w() const { return perception_w + planning_w + control_w + misc_w; }
};

// P_res = (C0 + C1 |v_B| + C2 v_B^2) v_B (paper III.C).
struct Resistance {
  double c0_n = 36.0;        // rolling resistance force [N]
  double c1_n_s_m = 20.0;    // velocity-proportional soil losses [N s/m]
  double c2_n_s2_m2 = 5.0;   // quadratic soil deformation losses [N s^2/m^2]
};

struct DriveLimits {
  double v_max_m_s = 1.0;
  double a_lon_max_m_s2 = 0.5;
  double a_lat_max_m_s2 = 0.5;
  double omega_max_rad_s = 0.8;
  double tilt_max_deg = 25.0;
  double step_max_m = 0.25;
};

struct RoverParameters {
  double mass_kg = 150.0;
  double inertia_z_kg_m2 = 68.0;
  double gravity_m_s2 = 1.62;  // the Moon
  Resistance resistance;
  BaseLoad base_load;
  DriveLimits limits;
  double footprint_length_m = 1.2;
  double footprint_width_m = 2.0;

  // Throws std::invalid_argument naming the first parameter out of its physical range.
  void validate() const;
};

}  // namespace rtgnav::power
