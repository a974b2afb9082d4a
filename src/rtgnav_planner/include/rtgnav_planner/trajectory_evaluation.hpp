// A planned SE(2) trajectory on the terrain, sampled densely: the states the power model
// takes (projected derivatives plus the terrain angles from rtgnav_terrain's mapping),
// the power profile from rtgnav_power, and the power-limited lower bound on duration.
#pragma once

#include <ostream>
#include <vector>

#include "rtgnav_planner/quintic_spline.hpp"
#include "rtgnav_power/power_config.hpp"
#include "rtgnav_power/power_profile.hpp"
#include "rtgnav_terrain/surface_pose.hpp"

namespace rtgnav::planner {

// One dense sample: the model's inputs and its terms (the CSV export's columns).
struct DenseSample {
  double t_s;
  double x_m, y_m, psi_rad;
  double v_body_m_s, a_body_m_s2, omega_rad_s, omegadot_rad_s2, phi_rad, xi_rad;
  double p_lin_w, p_rot_w, p_res_w, p_cons_w;
};

struct TrajectoryEvaluation {
  std::vector<DenseSample> samples;
  power::PowerProfile profile;  // peak (P_pmax), time over the cap, energy, battery
};

// Samples x(t), y(t), psi(t) (a QuinticSpline<3>) at rate_hz (>= 100 for the metrics).
TrajectoryEvaluation evaluate_trajectory(const QuinticSpline<3>& trajectory, const terrain::SurfaceMapper& terrain,
                                         const power::PowerConfig& power, double rate_hz = 100.0,
                                         double start_time_s = 0.0);

// The header `t,x,y,psi,v_B,a_B,omega,omegadot,phi,xi,P_lin,P_rot,P_res,P_cons` and one
// row per sample (SI units, radians).
void write_csv(std::ostream& out, const std::vector<DenseSample>& samples);

// The highest steady body speed (no acceleration, no turning) at pitch phi with
// P_cons <= limit_w and v_B <= v_max: the power-limited speed v*. 0 when even standing
// still exceeds the limit.
double power_limited_speed(const power::RoverParameters& rover, double phi_rad, double limit_w,
                           const power::MotionPowerOptions& options = {});

// T_lb = integral of ds / v*(s) along a path (projected metres), with the pitch at each
// point taken along the path's heading on the terrain.
double power_limited_minimum_time(const std::vector<Eigen::Vector2d>& path, const terrain::SurfaceMapper& terrain,
                                  const power::PowerConfig& power, double step_m = 0.1);

}  // namespace rtgnav::planner
