// Motion power: every analytic gradient against central differences of the same library
// function, hand-worked cases, and the paper's printed gradient of P_lin.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "rtgnav_power/motion_power.hpp"

using rtgnav::power::MotionPower;
using rtgnav::power::MotionPowerOptions;
using rtgnav::power::MotionState;
using rtgnav::power::PowerTerm;
using rtgnav::power::RoverParameters;

namespace {

constexpr double kDeg = M_PI / 180.0;

using TermOf = std::function<const PowerTerm&(const MotionPower&)>;

const std::vector<std::pair<const char*, TermOf>>& all_terms() {
  static const std::vector<std::pair<const char*, TermOf>> terms = {
      {"P_lin", [](const MotionPower& p) -> const PowerTerm& { return p.linear; }},
      {"P_rot", [](const MotionPower& p) -> const PowerTerm& { return p.rotational; }},
      {"P_res", [](const MotionPower& p) -> const PowerTerm& { return p.resistance; }},
      {"P_mot", [](const MotionPower& p) -> const PowerTerm& { return p.motion; }},
      {"P_cons", [](const MotionPower& p) -> const PowerTerm& { return p.consumed; }},
  };
  return terms;
}

// Central differences of each term's value, field by field, against its gradient.
void expect_gradients_match(const RoverParameters& rover, const MotionState& state,
                            const MotionPowerOptions& options, const std::string& label) {
  const MotionPower at = rtgnav::power::motion_power(rover, state, options);
  const auto x = state.to_array();
  for (size_t i = 0; i < MotionState::kSize; ++i) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[i]));
    auto plus = x, minus = x;
    plus[i] += h;
    minus[i] -= h;
    const MotionPower p = rtgnav::power::motion_power(rover, MotionState::from_array(plus), options);
    const MotionPower m = rtgnav::power::motion_power(rover, MotionState::from_array(minus), options);
    for (const auto& [name, term] : all_terms()) {
      const double numeric = (term(p).value_w - term(m).value_w) / (2 * h);
      const double analytic = term(at).gradient.to_array()[i];
      const double scale = std::max({1.0, std::abs(numeric), std::abs(analytic)});
      EXPECT_LT(std::abs(analytic - numeric) / scale, 1e-6)
          << label << ": d" << name << "/d" << MotionState::field_names()[i] << " analytic " << analytic
          << " numeric " << numeric;
    }
  }
}

MotionState random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  MotionState s;
  s.xdot_m_s = unit(rng);
  s.ydot_m_s = unit(rng);
  s.xddot_m_s2 = 0.5 * unit(rng);
  s.yddot_m_s2 = 0.5 * unit(rng);
  s.psi_rad = M_PI * unit(rng);
  s.omega_rad_s = 0.8 * unit(rng);
  s.omegadot_rad_s2 = unit(rng);
  s.phi_rad = 30 * kDeg * unit(rng);
  s.xi_rad = 30 * kDeg * std::abs(unit(rng));
  return s;
}

TEST(MotionPowerGradients, MatchCentralDifferencesAtRandomStates) {
  std::mt19937 rng(20261213);
  const RoverParameters rover;
  for (bool regenerative : {false, true}) {
    for (bool yaw_braking_credit : {true, false}) {
      MotionPowerOptions options;
      options.regenerative = regenerative;
      options.yaw_braking_credit = yaw_braking_credit;
      for (int trial = 0; trial < 200; ++trial) {
        expect_gradients_match(rover, random_state(rng), options,
                               "trial " + std::to_string(trial) + (regenerative ? " regen" : "") +
                                   (yaw_braking_credit ? "" : " no yaw braking credit"));
      }
    }
  }
}

TEST(MotionPowerGradients, MatchAtSteepPitchZeroSpeedAndTurningInPlace) {
  const RoverParameters rover;
  MotionState steep;
  steep.xdot_m_s = 0.6;
  steep.ydot_m_s = 0.3;
  steep.xddot_m_s2 = 0.2;
  steep.psi_rad = 0.4;
  steep.phi_rad = 30 * kDeg;
  steep.xi_rad = 30 * kDeg;
  steep.omega_rad_s = 0.3;
  steep.omegadot_rad_s2 = -0.4;
  expect_gradients_match(rover, steep, {}, "pitch +30 deg");
  steep.phi_rad = -30 * kDeg;
  expect_gradients_match(rover, steep, {}, "pitch -30 deg");

  MotionState stopped;  // zero speed, accelerating from rest on a slope
  stopped.xddot_m_s2 = 0.3;
  stopped.phi_rad = 15 * kDeg;
  expect_gradients_match(rover, stopped, {}, "zero speed");

  MotionState turning;  // in place: v = 0, spinning up
  turning.omega_rad_s = 0.6;
  turning.omegadot_rad_s2 = 0.5;
  turning.xi_rad = 10 * kDeg;
  expect_gradients_match(rover, turning, {}, "turning in place");
}

TEST(MotionPower, ClimbingTenDegreesAtHalfAMetrePerSecond) {
  // Body speed 0.5 m/s up a 10 deg slope, constant speed, heading along x:
  //   v_G = 0.5 cos(10 deg) = 0.492404 m/s projected, v_B = 0.5 m/s
  //   P_lin = m g sin(phi) v_B = 243 N * 0.173648 * 0.5 m/s        = 21.0983 W
  //   P_res = (C0 + C1 v_B + C2 v_B^2) v_B = (36 + 10 + 1.25) * 0.5 = 23.625 W
  //   P_cons = 100 + 21.0983 + 23.625                                = 144.7233 W
  MotionState s;
  s.xdot_m_s = 0.5 * std::cos(10 * kDeg);
  s.phi_rad = 10 * kDeg;
  const MotionPower p = rtgnav::power::motion_power(RoverParameters{}, s);
  EXPECT_NEAR(p.linear.value_w, 21.0983, 1e-4);
  EXPECT_NEAR(p.resistance.value_w, 23.625, 1e-9);
  EXPECT_DOUBLE_EQ(p.rotational.value_w, 0.0);
  EXPECT_NEAR(p.consumed.value_w, 144.7233, 1e-4);
  EXPECT_NEAR(p.body_speed_m_s, 0.5, 1e-12);
}

TEST(MotionPower, TurningInPlaceHasNoLinearPower) {
  MotionState s;
  s.omega_rad_s = 0.5;
  s.omegadot_rad_s2 = 0.8;
  s.xi_rad = 20 * kDeg;
  s.phi_rad = 5 * kDeg;
  const MotionPower p = rtgnav::power::motion_power(RoverParameters{}, s);
  EXPECT_DOUBLE_EQ(p.linear.value_w, 0.0);
  EXPECT_DOUBLE_EQ(p.resistance.value_w, 0.0);
  // I_z omegadot omega / cos^2(xi) = 68 * 0.8 * 0.5 / cos^2(20 deg) = 27.2 / 0.883022 = 30.8033 W
  EXPECT_NEAR(p.rotational.value_w, 30.8033, 1e-4);
}

TEST(MotionPower, LinearGradientIsThePapersVector) {
  // Paper III.C, nabla P_lin with a, b, v_G, s, c as it defines them.
  const RoverParameters rover;
  MotionState st;
  st.xdot_m_s = 0.4;
  st.ydot_m_s = -0.3;
  st.xddot_m_s2 = 0.25;
  st.yddot_m_s2 = -0.1;
  st.psi_rad = -0.7;
  st.phi_rad = 12 * kDeg;
  const double m = rover.mass_kg, g = rover.gravity_m_s2;
  const double a = st.xddot_m_s2 * std::cos(st.psi_rad) + st.yddot_m_s2 * std::sin(st.psi_rad);
  const double b = -st.xddot_m_s2 * std::sin(st.psi_rad) + st.yddot_m_s2 * std::cos(st.psi_rad);
  const double v = std::sqrt(st.xdot_m_s * st.xdot_m_s + st.ydot_m_s * st.ydot_m_s);
  const double s = std::sin(st.phi_rad), c = std::cos(st.phi_rad);
  const double paper[6] = {m * (a / c + g * s) * st.xdot_m_s / (c * v),
                           m * (a / c + g * s) * st.ydot_m_s / (c * v),
                           m * v / (c * c) * std::cos(st.psi_rad),
                           m * v / (c * c) * std::sin(st.psi_rad),
                           m * v / (c * c) * b,
                           m * v * (2 * a * s / (c * c * c) + g / (c * c))};
  const auto gradient = rtgnav::power::motion_power(rover, st).linear.gradient;
  const double library[6] = {gradient.xdot_m_s, gradient.ydot_m_s, gradient.xddot_m_s2,
                             gradient.yddot_m_s2, gradient.psi_rad, gradient.phi_rad};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(library[i], paper[i], 1e-12 * std::max(1.0, std::abs(paper[i]))) << i;
}

TEST(MotionPower, RotationalPowerUsesCosineSquaredOfAttitude) {
  MotionState s;
  s.omega_rad_s = 0.4;
  s.omegadot_rad_s2 = 0.5;
  s.xi_rad = 25 * kDeg;
  const RoverParameters rover;
  const double body_omega = s.omega_rad_s / std::cos(s.xi_rad);
  const double body_omegadot = s.omegadot_rad_s2 / std::cos(s.xi_rad);
  EXPECT_NEAR(rtgnav::power::motion_power(rover, s).rotational.value_w,
              rover.inertia_z_kg_m2 * body_omegadot * body_omega, 1e-12);
}

TEST(MotionPower, BrakingDrawsNothingUnlessRegenerative) {
  MotionState braking;  // decelerating hard downhill: raw motion power well below zero
  braking.xdot_m_s = 0.8;
  braking.xddot_m_s2 = -0.5;
  braking.phi_rad = -15 * kDeg;
  const RoverParameters rover;
  const MotionPower no_regen = rtgnav::power::motion_power(rover, braking);
  const double raw = no_regen.linear.value_w + no_regen.rotational.value_w + no_regen.resistance.value_w;
  ASSERT_LT(raw, -10.0);
  EXPECT_DOUBLE_EQ(no_regen.motion.value_w, 0.0);
  EXPECT_DOUBLE_EQ(no_regen.consumed.value_w, rover.base_load.total_w());
  MotionPowerOptions regen;
  regen.regenerative = true;
  EXPECT_NEAR(rtgnav::power::motion_power(rover, braking, regen).consumed.value_w,
              rover.base_load.total_w() + raw, 1e-9);
  // The blend: exact at and below 0 and from `blend` up; in between within 4 blend / 27.
  MotionPowerOptions blend;
  for (double x = -0.5; x <= 0.75; x += 0.01) {
    const auto r = rtgnav::power::apply_regeneration_policy(x, blend);
    EXPECT_LE(std::abs(r.value_w - std::max(x, 0.0)), 4 * blend.regeneration_blend_w / 27 + 1e-12) << x;
    if (x <= 0 || x >= blend.regeneration_blend_w) {
      EXPECT_DOUBLE_EQ(r.value_w, std::max(x, 0.0)) << x;
    }
  }
  const double eps = 1e-9, edge = blend.regeneration_blend_w;
  EXPECT_NEAR(rtgnav::power::apply_regeneration_policy(edge - eps, blend).derivative, 1.0, 1e-8);
  EXPECT_NEAR(rtgnav::power::apply_regeneration_policy(eps, blend).derivative, 0.0, 1e-8);
}

TEST(MotionPower, WithoutYawBrakingCreditASlowingTurnAddsNothing) {
  // Climbing while a 0.8 rad/s turn slows at 1 rad/s^2: I omega omegadot = -54.4 W, which
  // the paper's model nets against the climb's power; the bound does not.
  MotionState s;
  s.xdot_m_s = 0.8;
  s.xddot_m_s2 = 0.3;
  s.phi_rad = 10 * kDeg;
  s.omega_rad_s = 0.8;
  s.omegadot_rad_s2 = -1.0;
  const RoverParameters rover;
  const MotionPower paper = rtgnav::power::motion_power(rover, s);
  EXPECT_NEAR(paper.rotational.value_w, -rover.inertia_z_kg_m2 * 0.8, 1e-12);
  MotionPowerOptions bound;
  bound.yaw_braking_credit = false;
  const MotionPower bounded = rtgnav::power::motion_power(rover, s, bound);
  // blend softplus(-54.4 / blend) = blend ln(1 + e^-54.4): 0 to double precision.
  EXPECT_NEAR(bounded.rotational.value_w, 0.0, 1e-20);
  EXPECT_NEAR(bounded.consumed.value_w, paper.consumed.value_w + rover.inertia_z_kg_m2 * 0.8, 1e-9);
  s.omegadot_rad_s2 = 1.0;  // a turn speeding up costs the same either way, to within blend ln(1 + e^-54.4)
  EXPECT_NEAR(rtgnav::power::motion_power(rover, s, bound).consumed.value_w,
              rtgnav::power::motion_power(rover, s).consumed.value_w, 1e-9);
  s.omegadot_rad_s2 = 0.0;  // at the kink of max(P_rot, 0): the bound's largest excess, blend ln 2
  EXPECT_NEAR(rtgnav::power::motion_power(rover, s, bound).rotational.value_w, bound.yaw_braking_blend_w * std::log(2.0),
              1e-12);
}

TEST(MotionPower, InvalidStatesNameTheField) {
  MotionState s;
  s.omega_rad_s = NAN;
  try {
    rtgnav::power::motion_power(RoverParameters{}, s);
    FAIL() << "NaN must be rejected";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("omega_rad_s"), std::string::npos) << error.what();
  }
  MotionState vertical;
  vertical.phi_rad = M_PI / 2;
  EXPECT_THROW(rtgnav::power::motion_power(RoverParameters{}, vertical), std::invalid_argument);
}

}  // namespace
