#include "rtgnav_power/motion_power.hpp"

#include <cmath>
#include <stdexcept>

#include "rtgnav_power/smooth_penalty.hpp"

namespace rtgnav::power {
namespace {

constexpr double kHalfPi = 1.5707963267948966;

// The fields of MotionState, in declaration order (one list for every generic use).
constexpr std::array<double MotionState::*, MotionState::kSize> kFields = {
    &MotionState::xdot_m_s,    &MotionState::ydot_m_s,    &MotionState::xddot_m_s2,
    &MotionState::yddot_m_s2,  &MotionState::psi_rad,     &MotionState::omega_rad_s,
    &MotionState::omegadot_rad_s2, &MotionState::phi_rad, &MotionState::xi_rad};

MotionGradient scaled(const MotionGradient& g, double factor) {
  auto values = g.to_array();
  for (double& v : values) v *= factor;
  return MotionState::from_array(values);
}

MotionGradient sum(const MotionGradient& a, const MotionGradient& b, const MotionGradient& c) {
  auto x = a.to_array(), y = b.to_array(), z = c.to_array();
  for (size_t i = 0; i < x.size(); ++i) x[i] += y[i] + z[i];
  return MotionState::from_array(x);
}

}  // namespace

std::array<double, MotionState::kSize> MotionState::to_array() const {
  std::array<double, kSize> values{};
  for (size_t i = 0; i < kSize; ++i) values[i] = this->*kFields[i];
  return values;
}

MotionState MotionState::from_array(const std::array<double, kSize>& values) {
  MotionState state;
  for (size_t i = 0; i < kSize; ++i) state.*kFields[i] = values[i];
  return state;
}

const std::array<const char*, MotionState::kSize>& MotionState::field_names() {
  static const std::array<const char*, kSize> names = {
      "xdot_m_s", "ydot_m_s", "xddot_m_s2", "yddot_m_s2", "psi_rad",
      "omega_rad_s", "omegadot_rad_s2", "phi_rad", "xi_rad"};
  return names;
}

void MotionState::validate() const {
  const auto values = to_array();
  for (size_t i = 0; i < kSize; ++i) {
    if (!std::isfinite(values[i])) {
      throw std::invalid_argument(std::string("motion state: ") + field_names()[i] + " is " +
                                  std::to_string(values[i]) + ", not a finite number");
    }
  }
  if (std::abs(phi_rad) >= kHalfPi || std::abs(xi_rad) >= kHalfPi) {
    throw std::invalid_argument("motion state: pitch phi_rad=" + std::to_string(phi_rad) + " and attitude xi_rad=" +
                                std::to_string(xi_rad) + " must be within (-pi/2, pi/2)");
  }
}

Regenerated apply_regeneration_policy(double raw, const MotionPowerOptions& options) {
  if (options.regenerative) return {raw, 1.0};
  const double blend = options.regeneration_blend_w;
  if (blend <= 0.0) return raw > 0.0 ? Regenerated{raw, 1.0} : Regenerated{0.0, 0.0};
  if (raw <= 0.0) return {0.0, 0.0};
  if (raw >= blend) return {raw, 1.0};
  // raw^2 (2 blend - raw) / blend^2: value and slope meet 0 at 0 and raw at blend.
  const double b2 = blend * blend;
  return {raw * raw * (2.0 * blend - raw) / b2, raw * (4.0 * blend - 3.0 * raw) / b2};
}

MotionPower motion_power(const RoverParameters& rover, const MotionState& s, const MotionPowerOptions& options) {
  s.validate();
  const double m = rover.mass_kg, g = rover.gravity_m_s2, inertia = rover.inertia_z_kg_m2;

  const double v = std::hypot(s.xdot_m_s, s.ydot_m_s);
  // dv/dxdot, dv/dydot; 0 at the cone point v = 0 (the central-difference value).
  const double dv_dxdot = v > 0.0 ? s.xdot_m_s / v : 0.0;
  const double dv_dydot = v > 0.0 ? s.ydot_m_s / v : 0.0;
  const double cos_psi = std::cos(s.psi_rad), sin_psi = std::sin(s.psi_rad);
  const double a = s.xddot_m_s2 * cos_psi + s.yddot_m_s2 * sin_psi;      // along the heading
  const double b = -s.xddot_m_s2 * sin_psi + s.yddot_m_s2 * cos_psi;     // da/dpsi
  const double cos_phi = std::cos(s.phi_rad), sin_phi = std::sin(s.phi_rad);
  const double cos_xi = std::cos(s.xi_rad), sin_xi = std::sin(s.xi_rad);

  MotionPower result;
  result.body_speed_m_s = v / cos_phi;
  result.body_acceleration_m_s2 = a / cos_phi;
  result.body_yaw_rate_rad_s = s.omega_rad_s / cos_xi;

  // P_lin = m a v / cos^2(phi) + m g v tan(phi)
  PowerTerm& lin = result.linear;
  lin.value_w = m * (a / cos_phi + g * sin_phi) * v / cos_phi;
  const double dlin_dv = m * (a / (cos_phi * cos_phi) + g * sin_phi / cos_phi);
  const double m_v_over_c2 = m * v / (cos_phi * cos_phi);
  lin.gradient.xdot_m_s = dlin_dv * dv_dxdot;
  lin.gradient.ydot_m_s = dlin_dv * dv_dydot;
  lin.gradient.xddot_m_s2 = m_v_over_c2 * cos_psi;
  lin.gradient.yddot_m_s2 = m_v_over_c2 * sin_psi;
  lin.gradient.psi_rad = m_v_over_c2 * b;
  lin.gradient.phi_rad = m * v * (2.0 * a * sin_phi / (cos_phi * cos_phi * cos_phi) + g / (cos_phi * cos_phi));

  // P_rot = I_z omegadot omega / cos^2(xi)
  PowerTerm& rot = result.rotational;
  const double inv_c2 = 1.0 / (cos_xi * cos_xi);
  rot.value_w = inertia * s.omegadot_rad_s2 * s.omega_rad_s * inv_c2;
  rot.gradient.omega_rad_s = inertia * s.omegadot_rad_s2 * inv_c2;
  rot.gradient.omegadot_rad_s2 = inertia * s.omega_rad_s * inv_c2;
  rot.gradient.xi_rad = rot.value_w * 2.0 * sin_xi / cos_xi;
  if (!options.yaw_braking_credit) {
    // softplus: smooth to every order (an optimiser's Newton steps stall on a kink or a
    // jump in curvature), above max(P_rot, 0) by at most blend ln 2; blend <= 0: the kink.
    const double blend = options.yaw_braking_blend_w;
    const double slope = blend > 0.0 ? logistic(rot.value_w / blend) : (rot.value_w > 0.0 ? 1.0 : 0.0);
    rot.value_w = blend > 0.0 ? softplus(rot.value_w, 1.0 / blend) : std::max(rot.value_w, 0.0);
    rot.gradient = scaled(rot.gradient, slope);
  }

  // P_res = (C0 + C1 v_B + C2 v_B^2) v_B, v_B >= 0 since v >= 0 and |phi| < pi/2
  PowerTerm& res = result.resistance;
  const auto& c = rover.resistance;
  const double v_b = result.body_speed_m_s;
  res.value_w = (c.c0_n + c.c1_n_s_m * v_b + c.c2_n_s2_m2 * v_b * v_b) * v_b;
  const double dres_dvb = c.c0_n + 2.0 * c.c1_n_s_m * v_b + 3.0 * c.c2_n_s2_m2 * v_b * v_b;
  res.gradient.xdot_m_s = dres_dvb * dv_dxdot / cos_phi;
  res.gradient.ydot_m_s = dres_dvb * dv_dydot / cos_phi;
  res.gradient.phi_rad = dres_dvb * v * sin_phi / (cos_phi * cos_phi);

  const double raw = lin.value_w + rot.value_w + res.value_w;
  const Regenerated motion = apply_regeneration_policy(raw, options);
  result.motion.value_w = motion.value_w;
  result.motion.gradient = scaled(sum(lin.gradient, rot.gradient, res.gradient), motion.derivative);
  result.consumed.value_w = rover.base_load.total_w() + motion.value_w;
  result.consumed.gradient = result.motion.gradient;
  return result;
}

}  // namespace rtgnav::power
