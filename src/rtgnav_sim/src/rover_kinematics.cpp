#include "rtgnav_sim/rover_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rtgnav::sim {
namespace {

double rate_limited(double current, double target, double max_rate, double dt) {
  return current + std::clamp(target - current, -max_rate * dt, max_rate * dt);
}

}  // namespace

RoverKinematics::RoverKinematics(const terrain::SurfaceMapper& mapper, const KinematicsLimits& limits, double x_m,
                                 double y_m, double psi_rad)
    : mapper_(mapper), limits_(limits) {
  state_.x_m = x_m;
  state_.y_m = y_m;
  state_.psi_rad = psi_rad;
  state_.surface = mapper_.pose(x_m, y_m, psi_rad);
}

void RoverKinematics::command(double v_body_m_s, double omega_body_rad_s, double time_s) {
  if (!std::isfinite(v_body_m_s) || !std::isfinite(omega_body_rad_s)) return;  // never act on garbage
  commanded_v_ = std::clamp(v_body_m_s, -limits_.v_max_m_s, limits_.v_max_m_s);
  commanded_omega_ = std::clamp(omega_body_rad_s, -limits_.omega_max_rad_s, limits_.omega_max_rad_s);
  last_command_time_s_ = time_s;
  auto slew = [&](double change, double limit) {
    return limits_.command_ramp_s > 0 ? std::clamp(std::abs(change) / limits_.command_ramp_s, 0.01 * limit, limit) : limit;
  };
  slew_v_ = slew(commanded_v_ - state_.v_body_m_s, limits_.a_max_m_s2);
  slew_omega_ = slew(commanded_omega_ - state_.omega_body_rad_s, limits_.omegadot_max_rad_s2);
}

void RoverKinematics::step_to(double time_s) {
  const double dt = time_s - time_s_;
  if (!(dt > 0)) return;
  const bool stale = time_s - last_command_time_s_ > limits_.command_timeout_s;
  const double target_v = stale ? 0.0 : commanded_v_, target_omega = stale ? 0.0 : commanded_omega_;
  const double v0 = state_.v_body_m_s, omega0 = state_.omega_body_rad_s;
  state_.v_body_m_s = rate_limited(v0, target_v, stale ? limits_.a_max_m_s2 : slew_v_, dt);  // deadman: brake hard
  state_.omega_body_rad_s = rate_limited(omega0, target_omega, stale ? limits_.omegadot_max_rad_s2 : slew_omega_, dt);

  // Projected motion over the step: the mean wheel speeds (exact for a constant rate of
  // change on a straight line), mapped through the surface under the rover at its start.
  const double phi = state_.surface.pitch_rad, xi = state_.surface.attitude_rad;
  const double slip = std::min(0.9, limits_.slip_per_radian * std::max(phi, 0.0));
  const double v_p = 0.5 * (v0 + state_.v_body_m_s) * std::cos(phi) * (1 - slip);
  const double omega_p = 0.5 * (omega0 + state_.omega_body_rad_s) * std::cos(xi);
  const double psi0 = state_.psi_rad;
  if (std::abs(omega_p) > 1e-12) {  // an exact unicycle arc
    state_.x_m += v_p / omega_p * (std::sin(psi0 + omega_p * dt) - std::sin(psi0));
    state_.y_m -= v_p / omega_p * (std::cos(psi0 + omega_p * dt) - std::cos(psi0));
  } else {
    state_.x_m += v_p * std::cos(psi0) * dt;
    state_.y_m += v_p * std::sin(psi0) * dt;
  }
  // Drift: on a cross slope (roll > 0: left side up) the rover slides to its right.
  const double lateral = -limits_.drift_per_radian * state_.surface.roll_rad * std::abs(v_p);
  state_.x_m += -lateral * std::sin(psi0) * dt;
  state_.y_m += lateral * std::cos(psi0) * dt;
  state_.psi_rad = std::remainder(psi0 + omega_p * dt, 2 * M_PI);
  // v_p and omega_p are means over the step, i.e. values at its midpoint; the previous ones
  // belong to the previous step's midpoint, (previous + this step) / 2 earlier. Dividing by
  // this step alone overstates the rate when the steps differ: in real time a 20 ms step late
  // by the scheduler, then a 1 ms one, made 12x the acceleration (375 W peaks of measured power).
  // Equal steps (the discrete-event executor's) divide by the step itself: the same value,
  // and the same last bit as before, which the deterministic missions' figures depend on
  // (mission_small's energy run is chaotic in it: README, "Known limits").
  const double midpoint_spacing_s = std::abs(dt - previous_step_s_) < 1e-12 ? dt : 0.5 * (previous_step_s_ + dt);
  state_.a_projected_m_s2 = (v_p - state_.v_projected_m_s) / midpoint_spacing_s;
  state_.omegadot_projected_rad_s2 = (omega_p - state_.omega_projected_rad_s) / midpoint_spacing_s;
  previous_step_s_ = dt;
  state_.v_projected_m_s = v_p;
  state_.omega_projected_rad_s = omega_p;
  state_.surface = mapper_.pose(state_.x_m, state_.y_m, state_.psi_rad);
  time_s_ = time_s;
}

power::MotionState RoverKinematics::motion_state() const {
  const double c = std::cos(state_.psi_rad), s = std::sin(state_.psi_rad);
  const double v = state_.v_projected_m_s, omega = state_.omega_projected_rad_s, a = state_.a_projected_m_s2;
  power::MotionState m;
  m.xdot_m_s = v * c;
  m.ydot_m_s = v * s;
  // Tangential plus centripetal acceleration of the projected path.
  m.xddot_m_s2 = a * c - v * omega * s;
  m.yddot_m_s2 = a * s + v * omega * c;
  m.psi_rad = state_.psi_rad;
  m.omega_rad_s = omega;
  m.omegadot_rad_s2 = state_.omegadot_projected_rad_s2;
  m.phi_rad = state_.surface.pitch_rad;
  m.xi_rad = state_.surface.attitude_rad;
  return m;
}

Eigen::Vector3d RoverKinematics::position() const { return {state_.x_m, state_.y_m, state_.surface.height_m}; }

}  // namespace rtgnav::sim
