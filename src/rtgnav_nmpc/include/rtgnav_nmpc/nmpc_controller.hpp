// The NMPC tracker (paper IV): at each control step, from the measured projected pose,
// solve NmpcProblem with Ipopt (exact derivatives, MUMPS), warm-started from the previous
// solution shifted by one step with its multipliers, apply the first input and map it to
// the body frame, v_B = v / cos(phi), omega_B = omega / cos(xi), with the terrain angles at
// the current pose (rtgnav_terrain). A solve that fails or runs past its deadline falls
// back to the last good solution's input for now; after max_failures in a row the command
// brakes to a stop within the rate limits — never an uncontrolled command.
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rtgnav_nmpc/command_profile.hpp"
#include "rtgnav_nmpc/nmpc_problem.hpp"
#include "rtgnav_nmpc/tracking_reference.hpp"
#include "rtgnav_terrain/surface_pose.hpp"

namespace rtgnav::nmpc {

// The terrain angles at a projected pose (x, y, psi): pitch along the heading and attitude
// (the tilt of the body z axis). From a map (angles_on) or, in the component, from the
// odometry's attitude.
struct TerrainAngles {
  double pitch_rad = 0, attitude_rad = 0;
};
using TerrainAnglesAt = std::function<TerrainAngles(const Eigen::Vector3d& pose)>;
TerrainAnglesAt angles_on(const terrain::SurfaceMapper& mapper);  // the mapper must outlive it

struct ControllerConfig {
  NmpcConfig nmpc;
  double deadline_s = 0.025;       // half a 20 Hz cycle: Ipopt stops at the first iteration past it
  double cold_deadline_s = 0.045;  // without a last good solution (nothing to fall back on): most of the cycle
  int max_failures = 3;            // fallbacks in a row before the safe stop
  double goal_tolerance_m = 0.05;  // past the reference's end and this close: stopped at the goal
  double end_grace_s = 20.0;       // past the end by more, not at the goal: a stale trajectory (stop)
  double turn_rate_rad_s = 0.3;    // past the end with the goal behind (> 90 deg) ...
  double turn_min_distance_m = 0.25;  // ... by more than this (nearer, turning chased a goal that flipped sides):
  double turn_done_rad = 0.2;      // turn in place at most turn_rate_rad_s until it is this close to ahead
  double tolerance = 1e-5;         // Ipopt tol (1e-6 doubles the iterations, same tracking)
  int max_iterations = 100;
  // The KKT systems' solver: "eigen_ldlt" (Eigen's sparse LDL^T in MA27's place,
  // eigen_ldlt_as_ma27.hpp: 30-40 % faster solves here) or "mumps" (Debian's Ipopt's own).
  std::string linear_solver = "eigen_ldlt";
  // The bias is an exponential mean of measured - model samples with this time constant: a
  // patch of ground that resists more is learnt within 0.15 s (samples at 100 Hz; a sensor's
  // noise sigma leaves sqrt(dt / 2 tau) sigma = 0.32 sigma in it). Chosen on lunar_paper's
  // terrain with 11 seeds (docs/nmpc_real_time.md): 0.05 s kept the rover within the cap
  // on all, 0.1 s (and the 10 Hz /power/status bias before) not.
  double power_bias_time_constant_s = 0.05;
  // The wheels this far below the last command (the body speed odometry measured): a command
  // that came late, its ramp up still under way. The solve then starts from the measured speed,
  // not from the last command: from the command, the next one asked the wheels for more than
  // the rate and the power it was solved for (real time: 10 % harder, ~3 W over the cap; near
  // the cap the steps are small, 0.005 m/s at 0.1 m/s^2, and a 20 ms late one lags by 0.002).
  // A fallback likewise applies its solution's change from the measured speed.
  double speed_lag_threshold_m_s = 5e-4;
};

// The wheels' speed now, from odometry `age_s` old that measured `measured_m_s` changing at
// `rate_m_s2`: carried on at that rate, but not past `commanded_m_s` (the wheels ramp to a
// command and stop there). A stale odometry of a finished ramp then reads no lag.
double wheel_speed_now(double measured_m_s, double rate_m_s2, double age_s, double commanded_m_s);

enum class CommandSource {
  Solved,          // this step's solve
  Fallback,        // the last good solution's input for now (solve failed or late)
  SafeStop,        // braking to a stop: too many failures, bad input or no trajectory
  Arrived,         // at the goal: zero
  TurningToGoal,   // past the end with the goal behind: turning in place to face it
};

struct ControlOutput {
  double v_m_s = 0, omega_rad_s = 0;            // projected (the NMPC's input)
  double v_body_m_s = 0, omega_body_rad_s = 0;  // what the wheels are told (/cmd_vel)
  CommandSource source = CommandSource::SafeStop;
  int ipopt_status = 0;                         // Ipopt::ApplicationReturnStatus of this step's solve
  int iterations = 0;
  double solve_time_ms = 0;
  double cross_track_error_m = 0;               // lateral error to the reference pose now
  double speed_error_m_s = 0;                   // previous commanded speed - reference speed now
  std::string warning;                          // why this step did not solve normally
  bool from_measured_speed = false;             // solved (or a fallback's change taken) from the measured speed: the wheels lagged the last command
  // The projected inputs as planned from this step's start (t = 0): from U_-1 to this step's
  // input at dt, then the solution's next inputs; a command no solve made is held.
  CommandProfile plan;
};

class NmpcController {
 public:
  // `power` is the model of the power-aware mode (copied).
  explicit NmpcController(const ControllerConfig& config, const power::PowerConfig& power = {});
  ~NmpcController();

  // One control step at reference time t_s (seconds into the reference) from the
  // measured pose; `angles` (empty: flat) gives the body mapping at the pose, the speed
  // limit v_max cos(phi) and, in the power-aware mode, the angles along the horizon.
  // `measured_body_speed_m_s` (NaN: not known) is the wheels' speed now: see speed_lag_threshold_m_s.
  ControlOutput step(const Eigen::Vector3d& pose, const TrackingReference& reference, double t_s,
                     const TerrainAnglesAt& angles = {}, double measured_body_speed_m_s = std::nan(""));
  // Without a trajectory, with a bad one or bad odometry: command zero now (the wheels'
  // own rate limits brake). After max_failures solver failures step() brakes within the
  // NMPC's rate limits instead (`immediate` false).
  ControlOutput stop(const std::string& why, bool immediate = true);
  // Power-aware mode: the cap now, and a measured power sample taken at `t_s` with the
  // measured motion state it was drawn at: the bias is a filtered mean of measured -
  // model(state). A sample not later than the last one teaches nothing.
  void set_power_limit(double limit_w) { power_limit_w_ = limit_w; }
  double power_limit_w() const { return power_limit_w_; }
  void add_power_measurement(double measured_w, const power::MotionState& measured_state, double t_s);
  double power_bias_w() const { return power_bias_w_; }
  // Forget the warm start (a new trajectory).
  void reset();

  const ControllerConfig& config() const { return config_; }
  const Eigen::Vector2d& last_input() const { return last_input_; }

 private:
  struct Solver;
  ControllerConfig config_;
  power::PowerConfig power_;
  std::unique_ptr<Solver> solver_;
  Eigen::Vector2d last_input_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d last_body_scale_ = Eigen::Vector2d::Ones();  // 1/cos(phi), 1/cos(xi) of the last command
  // The last input moved towards (v, omega) within the rate limits.
  void ramp_input_towards(double v_m_s, double omega_rad_s);
  // The last input as a command that no solve made (stop, turn to the goal).
  ControlOutput unsolved_command(CommandSource source, const std::string& why);
  ControlOutput turn_to_goal(double heading_error_rad, double distance_m, const TerrainAngles& here);

  int failures_ = 0;
  bool turning_to_goal_ = false;
  int steps_since_solution_ = 0;
  bool have_solution_ = false;
  double power_limit_w_ = 0, power_bias_w_ = 0;
  bool have_bias_ = false;
  double last_bias_sample_s_ = 0;
};

}  // namespace rtgnav::nmpc
