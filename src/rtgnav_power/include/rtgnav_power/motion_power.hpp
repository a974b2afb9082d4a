// Motion power of a differential-drive rover on uneven terrain, from its projected SE(2)
// trajectory state and the terrain angles under it (paper III.A-C; DESIGN.md "The model"):
//
//   v_G = sqrt(xdot^2 + ydot^2)                 projected speed
//   a   = xddot cos(psi) + yddot sin(psi)       projected acceleration along the heading
//   v_B = v_G / cos(phi),  a_B = a / cos(phi)   along the body x axis (phi: pitch)
//   omega_B = omega / cos(xi), omegadot_B = omegadot / cos(xi)   (xi: attitude, tilt of body z)
//   P_lin = m (a_B + g sin(phi)) v_B
//   P_rot = I_z omegadot_B omega_B = I_z omegadot omega / cos^2(xi)
//   P_res = (C0 + C1 |v_B| + C2 v_B^2) v_B
//   P_mot = P_lin + P_rot + P_res, then the regeneration policy; P_cons = P_base + P_mot
//
// P_rot: the paper prints I_z omegadot omega / cos(xi), which contradicts its own
// omega_B = omega/cos(xi) and omegadot_B = omegadot/cos(xi) (their product has cos^2);
// the consistent 1/cos^2(xi) is implemented.
//
// Regeneration: with `regenerative` false (the default) braking power is neither drawn nor
// returned: P_mot = max(raw, 0), made C1-smooth by a cubic blend on 0 < raw < blend
// (regeneration_blend_w). It is exact for raw <= 0 — standing still costs exactly P_base —
// and for raw >= blend; inside it under-states by at most 4 blend / 27 (0.074 W for the
// default 0.5 W), only where motion draws almost nothing, far below any cap.
//
// Every function returns its value and the analytic gradient with respect to every input.
// v_G = 0 is a cone point of sqrt: the gradient there is taken as 0, the value central
// differences give.
#pragma once

#include <array>
#include <string>

#include "rtgnav_power/rover_parameters.hpp"

namespace rtgnav::power {

// The inputs of the power model: projected trajectory derivatives and terrain angles.
struct MotionState {
  double xdot_m_s = 0, ydot_m_s = 0;         // projected velocity
  double xddot_m_s2 = 0, yddot_m_s2 = 0;     // projected acceleration
  double psi_rad = 0;                        // yaw
  double omega_rad_s = 0;                    // projected yaw rate
  double omegadot_rad_s2 = 0;                // projected yaw acceleration
  double phi_rad = 0;                        // pitch along the heading
  double xi_rad = 0;                         // attitude: angle between global z and body z

  static constexpr size_t kSize = 9;
  // Fields in declaration order, for generic code (finite differences, packing).
  std::array<double, kSize> to_array() const;
  static MotionState from_array(const std::array<double, kSize>& values);
  static const std::array<const char*, kSize>& field_names();
  // Throws std::invalid_argument naming a non-finite field, or |phi| or |xi| >= 90 deg.
  void validate() const;
};

// d(value)/d(each input), in MotionState's layout.
using MotionGradient = MotionState;

struct PowerTerm {
  double value_w = 0;
  MotionGradient gradient;  // [W per unit of each input]
};

struct MotionPower {
  PowerTerm linear;       // P_lin
  PowerTerm rotational;   // P_rot
  PowerTerm resistance;   // P_res
  PowerTerm motion;       // P_mot after the regeneration policy
  PowerTerm consumed;     // P_cons = P_base + P_mot
  double body_speed_m_s = 0;         // v_B
  double body_acceleration_m_s2 = 0; // a_B
  double body_yaw_rate_rad_s = 0;    // omega_B
};

struct MotionPowerOptions {
  bool regenerative = false;
  double regeneration_blend_w = 0.5;
  // The paper nets a slowing turn's P_rot < 0 against the other terms. false: P_rot is
  // replaced by blend * softplus(P_rot / blend) >= max(P_rot, 0) — a bound that does not
  // count on the turn's stored energy being released exactly when the model says.
  bool yaw_braking_credit = true;
  double yaw_braking_blend_w = 1.0;  // the bound's excess over max(P_rot, 0): at most blend ln 2
};

// All terms with their gradients. Throws std::invalid_argument for invalid states.
MotionPower motion_power(const RoverParameters& rover, const MotionState& state,
                         const MotionPowerOptions& options = {});

// The regeneration policy alone: P_mot from the raw sum, and dP_mot/draw.
struct Regenerated {
  double value_w;
  double derivative;
};
Regenerated apply_regeneration_policy(double raw_motion_power_w, const MotionPowerOptions& options);

}  // namespace rtgnav::power
