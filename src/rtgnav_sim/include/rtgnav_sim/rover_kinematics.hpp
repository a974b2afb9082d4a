// Kinematics of a differential-drive rover on the 3D surface. It follows body-frame
// commands (v_B, omega_B), integrates the projected motion
//   v_P = v_B cos(phi) (1 - slip),   omega_P = omega_B cos(xi)
// (the inverse of the paper's v_B = v_P / cos(phi), omega_B = omega_P / cos(xi)) exactly
// as a unicycle over each step, and sits on the terrain with the attitude of the surface
// under its footprint (rtgnav_terrain's SurfaceMapper). Commanded speeds are limited in
// magnitude and rate; with no command for command_timeout_s it brakes to a stop (a deadman).
// Optionally it slips when climbing and drifts sideways, downhill, on a cross slope.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "rtgnav_power/motion_power.hpp"
#include "rtgnav_terrain/surface_pose.hpp"

namespace rtgnav::sim {

struct KinematicsLimits {
  double v_max_m_s = 1.0;
  double omega_max_rad_s = 0.8;
  double a_max_m_s2 = 0.5;           // rate limit of v_B
  double omegadot_max_rad_s2 = 1.0;  // rate limit of omega_B
  double command_timeout_s = 0.5;    // deadman
  // A new command is reached at a constant rate over this time (the motor controller's
  // slew), within a_max and omegadot_max: commands at 20 Hz give a steady acceleration
  // instead of a jump at the rate limit on one integration step and none after it (which
  // drew m a_max v for one step: 30-60 W spikes in the measured power). 0: at once.
  double command_ramp_s = 0.05;
  double slip_per_radian = 0.0;      // slip ratio = slip_per_radian * max(phi, 0) (climbing), capped at 0.9
  double drift_per_radian = 0.0;     // sideways slide downhill on a cross slope: speed * this * roll
};

struct RoverState {
  double x_m = 0, y_m = 0, psi_rad = 0;       // projected pose
  double v_body_m_s = 0, omega_body_rad_s = 0;  // what the wheels do
  // Projected derivatives over the last step, for the power model.
  double v_projected_m_s = 0, omega_projected_rad_s = 0;
  double a_projected_m_s2 = 0, omegadot_projected_rad_s2 = 0;
  terrain::SurfacePose surface;               // height, attitude, orientation under the rover
};

class RoverKinematics {
 public:
  RoverKinematics(const terrain::SurfaceMapper& mapper, const KinematicsLimits& limits, double x_m, double y_m,
                  double psi_rad);

  // A command at time t (body frame).
  void command(double v_body_m_s, double omega_body_rad_s, double time_s);
  // Advances to time_s (> the current time).
  void step_to(double time_s);

  const RoverState& state() const { return state_; }
  double time_s() const { return time_s_; }
  // The projected trajectory state and terrain angles the power model takes.
  power::MotionState motion_state() const;
  // The 3D pose: position on the surface, orientation from the surface.
  Eigen::Vector3d position() const;
  bool command_timed_out() const { return time_s_ - last_command_time_s_ > limits_.command_timeout_s; }

 private:
  const terrain::SurfaceMapper& mapper_;
  KinematicsLimits limits_;
  RoverState state_;
  double time_s_ = 0;
  double previous_step_s_ = 0;  // 0 at the start: the speeds there are values at time_s_, not means
  double last_command_time_s_ = -1e9;
  double commanded_v_ = 0, commanded_omega_ = 0;
  double slew_v_ = 0, slew_omega_ = 0;  // rates towards the command [m/s^2, rad/s^2]
};

}  // namespace rtgnav::sim
