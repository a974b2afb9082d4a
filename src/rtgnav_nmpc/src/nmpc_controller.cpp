#include "rtgnav_nmpc/nmpc_controller.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "rtgnav_nmpc/eigen_ldlt_as_ma27.hpp"
#include "rtgnav_nmpc/unicycle_model.hpp"
#include "rtgnav_power/motion_power.hpp"

namespace rtgnav::nmpc {

TerrainAnglesAt angles_on(const terrain::SurfaceMapper& mapper) {
  return [&mapper](const Eigen::Vector3d& pose) {
    const terrain::SurfacePose surface = mapper.pose(pose.x(), pose.y(), pose.z());
    return TerrainAngles{surface.pitch_rad, surface.attitude_rad};
  };
}

struct NmpcController::Solver {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<NmpcProblem> problem;
  // The last good solution (primal, bound and constraint multipliers).
  Eigen::VectorXd x, z_lower, z_upper, lambda;
  bool optimised_once = false;
};

NmpcController::NmpcController(const ControllerConfig& config, const power::PowerConfig& power)
    : config_(config), power_(power), solver_(std::make_unique<Solver>()) {
  solver_->problem = new NmpcProblem(config.nmpc, power_);
  solver_->app = IpoptApplicationFactory();
  auto options = solver_->app->Options();
  options->SetIntegerValue("print_level", 0);
  options->SetStringValue("sb", "yes");
  options->SetNumericValue("tol", config.tolerance);
  options->SetNumericValue("acceptable_tol", 1e-4);
  // Measured with `rtgnav bench nmpc` (README): the adaptive barrier update halves the
  // iterations of warm-started solves.
  options->SetStringValue("mu_strategy", "adaptive");
  options->SetIntegerValue("max_iter", config.max_iterations);
  if (config.linear_solver == "eigen_ldlt") {
    // Eigen's LDL^T behind Ipopt's MA27 interface: MUMPS's fixed cost per call dwarfed the
    // numbers of these ~180-row systems (README, "The NMPC tracker"). Its pivot tolerance
    // is MA27's alone: fixed, so that Ipopt never refactorises to raise it.
    install_eigen_ldlt_as_ma27();
    options->SetStringValue("linear_solver", "ma27");
    options->SetNumericValue("ma27_pivtolmax", 1e-8);
    options->SetNumericValue("ma27_la_init_factor", 1.0);  // the sizes asked for are exact
    options->SetNumericValue("ma27_liw_init_factor", 1.0);
  } else if (config.linear_solver == "mumps") {
    options->SetStringValue("linear_solver", "mumps");
    // MUMPS's scaling and its default ordering cost more than they save on a KKT system of
    // ~150 rows.
    options->SetIntegerValue("mumps_scaling", 0);
    options->SetIntegerValue("mumps_pivot_order", 0);
    options->SetIntegerValue("mumps_permuting_scaling", 0);
  } else {
    throw std::invalid_argument("nmpc: linear_solver '" + config.linear_solver + "' is not eigen_ldlt or mumps");
  }
  // Each linear-solver call carries a fixed cost (MUMPS's memory bookkeeping, the save sizes
  // since skipped by rtgnav_planner's mumps_memory_save.cpp) that dwarfs the numbers of a
  // ~180-row system: no iterative refinement unless a solve's residual asks for it (Ipopt
  // still checks every one against residual_ratio_max). Solves 2.34 -> 2.16 ms on the
  // lunar_paper energy mission, 6.4 -> 5.1 ms on its baseline, where the cap binds hardest
  // (with MUMPS).
  options->SetIntegerValue("min_refinement_steps", 0);
  // Warm starts: start near the previous optimum, multipliers included, with little push
  // into the interior and a small barrier parameter.
  options->SetNumericValue("warm_start_bound_push", 1e-6);
  options->SetNumericValue("warm_start_bound_frac", 1e-6);
  options->SetNumericValue("warm_start_slack_bound_push", 1e-6);
  options->SetNumericValue("warm_start_slack_bound_frac", 1e-6);
  options->SetNumericValue("warm_start_mult_bound_push", 1e-6);
  if (solver_->app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("nmpc: Ipopt failed to initialise");
}

NmpcController::~NmpcController() = default;


void NmpcController::reset() {
  have_solution_ = false;
  failures_ = 0;
  steps_since_solution_ = 0;
}

void NmpcController::add_power_measurement(double measured_w, const power::MotionState& measured_state, double t_s) {
  if (!std::isfinite(t_s) || (have_bias_ && !(t_s > last_bias_sample_s_))) return;
  double model_w;
  try {
    // The bias is taken against the world's model (the paper's, with the yaw braking
    // credit), not the rows' bound: against the bound a slowing turn would read as a
    // negative bias and hand the credit back to the rows through it.
    model_w = power::motion_power(power_.rover, measured_state, power_.options).consumed.value_w;
  } catch (const std::invalid_argument&) {
    return;  // a state the model rejects (non-finite, vertical) teaches nothing
  }
  const double sample = measured_w - model_w;
  if (!std::isfinite(sample)) return;
  // The weight of a sample by the time since the last: the same filter at any sample rate.
  const double weight = have_bias_ ? 1 - std::exp(-(t_s - last_bias_sample_s_) / config_.power_bias_time_constant_s) : 1.0;
  power_bias_w_ += weight * (sample - power_bias_w_);
  have_bias_ = true;
  last_bias_sample_s_ = t_s;
}

void NmpcController::ramp_input_towards(double v_m_s, double omega_rad_s) {
  const double dv = config_.nmpc.a_max_m_s2 * config_.nmpc.dt_s, dw = config_.nmpc.omegadot_max_rad_s2 * config_.nmpc.dt_s;
  last_input_.x() += std::clamp(v_m_s - last_input_.x(), -dv, dv);
  last_input_.y() += std::clamp(omega_rad_s - last_input_.y(), -dw, dw);
}

ControlOutput NmpcController::unsolved_command(CommandSource source, const std::string& why) {
  have_solution_ = false;
  ControlOutput out;
  out.source = source;
  out.v_m_s = last_input_.x();
  out.omega_rad_s = last_input_.y();
  out.v_body_m_s = out.v_m_s * last_body_scale_.x();
  out.omega_body_rad_s = out.omega_rad_s * last_body_scale_.y();
  out.warning = why;
  out.plan = CommandProfile(config_.nmpc.dt_s, last_input_, {});
  return out;
}

double wheel_speed_now(double measured_m_s, double rate_m_s2, double age_s, double commanded_m_s) {
  const double carried_on = measured_m_s + rate_m_s2 * std::max(age_s, 0.0);
  // Towards the command from the measurement, never beyond it.
  return measured_m_s <= commanded_m_s ? std::clamp(carried_on, measured_m_s, commanded_m_s)
                                       : std::clamp(carried_on, commanded_m_s, measured_m_s);
}

ControlOutput NmpcController::stop(const std::string& why, bool immediate) {
  if (immediate) {
    last_input_.setZero();
  } else {
    ramp_input_towards(0.0, 0.0);
  }
  return unsolved_command(CommandSource::SafeStop, why);
}

ControlOutput NmpcController::turn_to_goal(double heading_error_rad, double distance_m, const TerrainAngles& here) {
  // Stop, and turn towards the goal at most turn_rate_rad_s, within the rate limits.
  ramp_input_towards(0.0, std::clamp(heading_error_rad, -config_.turn_rate_rad_s, config_.turn_rate_rad_s));
  last_body_scale_ = {1.0 / std::cos(here.pitch_rad), 1.0 / std::cos(here.attitude_rad)};
  char why[160];
  std::snprintf(why, sizeof why, "past the trajectory's end, its goal %.2f m behind: turning to face it", distance_m);
  return unsolved_command(CommandSource::TurningToGoal, why);
}

ControlOutput NmpcController::step(const Eigen::Vector3d& pose, const TrackingReference& reference, double t_s,
                                   const TerrainAnglesAt& angles, double measured_body_speed_m_s) {
  if (!pose.allFinite()) return stop("odometry is not finite: stopping");
  if (!(reference.duration_s() > 0)) return stop("empty trajectory: stopping");
  if (!std::isfinite(t_s)) return stop("reference time is not finite: stopping");
  const NmpcConfig& c = config_.nmpc;
  const int Np = c.prediction_horizon, Nc = c.control_horizon;
  const double dt = c.dt_s;

  ControlOutput out;
  const ReferencePoint now = reference.at(t_s);
  const Eigen::Vector2d offset = pose.head<2>() - now.pose.head<2>();
  out.cross_track_error_m = -std::sin(now.pose.z()) * offset.x() + std::cos(now.pose.z()) * offset.y();
  if (t_s >= reference.duration_s() && offset.norm() <= config_.goal_tolerance_m) {
    last_input_.setZero();
    have_solution_ = false;
    turning_to_goal_ = false;
    out.source = CommandSource::Arrived;
    out.plan = CommandProfile(dt, last_input_, {});
    return out;
  }
  if (t_s < reference.duration_s()) {
    turning_to_goal_ = false;  // tracking: a turn begun past an earlier trajectory's end is over
  } else {
    // Past the end with the goal behind (an overshoot on a final climb): the 1 s horizon of a
    // forward-only rover sees no way to it and the solve stands still, for good (seen: 0.65 m
    // short on mission_small's hill top). Turn in place to face it, then track again.
    const double heading_error_rad = std::remainder(std::atan2(-offset.y(), -offset.x()) - pose.z(), 2 * M_PI);
    if (std::abs(heading_error_rad) > M_PI / 2 && offset.norm() > config_.turn_min_distance_m) turning_to_goal_ = true;
    if (std::abs(heading_error_rad) < config_.turn_done_rad) turning_to_goal_ = false;
    if (turning_to_goal_) return turn_to_goal(heading_error_rad, offset.norm(), angles ? angles(pose) : TerrainAngles{});
  }
  if (t_s > reference.duration_s() + config_.end_grace_s) {
    // The same text every step once the rover stands (the component logs each new one once:
    // with the seconds in it, it logged 20 lines a second until the next trajectory).
    char why[160];
    std::snprintf(why, sizeof why, "the trajectory ended over %.1f s ago, %.2f m from its goal: stopping",
                  config_.end_grace_s, offset.norm());
    return stop(why);
  }

  NmpcInputs inputs;
  inputs.state = pose;
  inputs.previous_input = last_input_;
  // U_{-1} is what the wheels do: the last command, unless they are still speeding up to it.
  // (Still slowing down to one, the next ramp up is gentler than solved and one down draws
  // less: no power over the cap either way, and the deterministic missions keep their figures.)
  if (last_input_.x() * last_body_scale_.x() - measured_body_speed_m_s > config_.speed_lag_threshold_m_s) {
    inputs.previous_input.x() = measured_body_speed_m_s / last_body_scale_.x();
    out.from_measured_speed = true;
  }
  double previous_yaw = pose.z();
  for (int k = 1; k <= Np; ++k) {
    Eigen::Vector3d p = reference.at(t_s + k * dt).pose;
    p.z() = previous_yaw + std::remainder(p.z() - previous_yaw, 2 * M_PI);  // unwrapped to the measured yaw
    previous_yaw = p.z();
    inputs.state_reference.push_back(p);
  }
  for (int k = 0; k < Np; ++k) {
    const ReferencePoint r = reference.at(t_s + (k + 0.5) * dt);  // the input holds over [t_k, t_k+1]
    inputs.input_reference.emplace_back(r.v_m_s, r.omega_rad_s);
    const TerrainAngles along = angles ? angles(inputs.state_reference[size_t(k)]) : TerrainAngles{};
    inputs.pitch_rad.push_back(along.pitch_rad);
    inputs.attitude_rad.push_back(along.attitude_rad);
    if (k < Nc) {  // the body's limits, projected
      inputs.speed_limit_m_s.push_back(c.v_max_m_s * std::cos(along.pitch_rad));
      inputs.acceleration_limit_m_s2.push_back(c.a_max_m_s2 * std::cos(along.pitch_rad));
      inputs.yaw_acceleration_limit_rad_s2.push_back(c.omegadot_max_rad_s2 * std::cos(along.attitude_rad));
    }
  }
  inputs.power_limit_w = power_limit_w_;
  inputs.power_bias_w = power_bias_w_;

  NmpcProblem& problem = *solver_->problem;
  const int n = problem.variables(), m = problem.constraints();
  Eigen::VectorXd x(n), z_lower = Eigen::VectorXd::Zero(n), z_upper = Eigen::VectorXd::Zero(n),
      lambda = Eigen::VectorXd::Zero(m);
  const bool warm = have_solution_ && steps_since_solution_ == 0;
  if (warm) {
    // The last solution shifted by one step; its last state rolled forward.
    const Eigen::VectorXd& s = solver_->x;
    for (int k = 1; k < Np; ++k) x.segment<3>(problem.state_index(k, 0)) = s.segment<3>(problem.state_index(k + 1, 0));
    const Eigen::Vector2d last_u = s.segment<2>(problem.input_index(Nc - 1, 0));
    x.segment<3>(problem.state_index(Np, 0)) =
        unicycle_step(s.segment<3>(problem.state_index(Np, 0)), last_u.x(), last_u.y(), dt, false).next;
    for (int j = 0; j < Nc; ++j) {
      const int from = problem.input_index(std::min(j + 1, Nc - 1), 0), to = problem.input_index(j, 0);
      x.segment<2>(to) = s.segment<2>(from);
      z_lower.segment<2>(to) = solver_->z_lower.segment<2>(from);
      z_upper.segment<2>(to) = solver_->z_upper.segment<2>(from);
    }
    for (int k = 0; k < Np; ++k) lambda.segment<3>(3 * k) = solver_->lambda.segment<3>(3 * std::min(k + 1, Np - 1));
    for (int j = 0; j < Nc; ++j) {
      lambda.segment<2>(3 * Np + 2 * j) = solver_->lambda.segment<2>(3 * Np + 2 * std::min(j + 1, Nc - 1));
    }
    if (c.power_aware) {
      for (int k = 0; k < Np; ++k) lambda[problem.power_row(k, false)] = solver_->lambda[problem.power_row(std::min(k + 1, Np - 1), false)];
      for (int k = 0; k < Nc; ++k) lambda[problem.power_row(k, true)] = solver_->lambda[problem.power_row(std::min(k + 1, Nc - 1), true)];
    }
  } else {
    // Cold: the reference inputs (within bounds), rolled out from the measured pose.
    Eigen::Vector3d state = pose;
    for (int k = 0; k < Np; ++k) {
      const int j = problem.input_of_step(k);
      Eigen::Vector2d u = inputs.input_reference[size_t(k)];
      u.x() = std::clamp(u.x(), c.v_min_m_s, inputs.speed_limit_m_s[size_t(j)]);
      u.y() = std::clamp(u.y(), -c.omega_max_rad_s, c.omega_max_rad_s);
      if (k < Nc) x.segment<2>(problem.input_index(j, 0)) = u;
      const Eigen::Vector2d applied = x.segment<2>(problem.input_index(j, 0));
      state = unicycle_step(state, applied.x(), applied.y(), dt, false).next;
      x.segment<3>(problem.state_index(k + 1, 0)) = state;
    }
  }
  problem.set_inputs(inputs);
  problem.set_start(x, z_lower, z_upper, lambda);
  solver_->app->Options()->SetStringValue("warm_start_init_point", warm ? "yes" : "no");
  solver_->app->Options()->SetNumericValue("mu_init", warm ? 1e-4 : 0.1);

  // A cold solve takes several times a warm one and has nothing to fall back on but
  // braking, after which the next is cold again: with the warm deadline, under load the
  // rover braked for seconds at a time (CI). It may take most of the period instead.
  const double deadline_s = have_solution_ ? config_.deadline_s : std::max(config_.deadline_s, config_.cold_deadline_s);
  const auto started = std::chrono::steady_clock::now();
  problem.set_deadline(started + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                     std::chrono::duration<double>(deadline_s)));
  // The structure never changes: after the first solve Ipopt re-optimises the same TNLP,
  // keeping its adapter (Ipopt 3.11 redoes the linear solver's analysis each time, which
  // reads the constraint-row count set here).
  set_eigen_ldlt_constraint_rows(problem.constraints());
  const Ipopt::SmartPtr<Ipopt::TNLP> nlp(GetRawPtr(solver_->problem));
  const Ipopt::ApplicationReturnStatus status =
      solver_->optimised_once ? solver_->app->ReOptimizeTNLP(nlp) : solver_->app->OptimizeTNLP(nlp);
  solver_->optimised_once = true;
  out.solve_time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  out.ipopt_status = int(status);
  if (Ipopt::IsValid(solver_->app->Statistics())) out.iterations = solver_->app->Statistics()->IterationCount();
  bool solved = (status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level) &&
                out.solve_time_ms <= 1000 * deadline_s && problem.solution().allFinite();
  if (solved) {
    // Never apply an input outside the bounds and rate limits it was solved for.
    const Eigen::Vector2d first = problem.solution().segment<2>(problem.input_index(0, 0));
    const double tolerance = 1e-6;
    solved = first.x() >= c.v_min_m_s - tolerance && first.x() <= inputs.speed_limit_m_s[0] + tolerance &&
             std::abs(first.y()) <= c.omega_max_rad_s + tolerance &&
             std::abs(first.x() - inputs.previous_input.x()) <= inputs.acceleration_limit_m_s2[0] * dt + tolerance &&
             std::abs(first.y() - inputs.previous_input.y()) <= inputs.yaw_acceleration_limit_rad_s2[0] * dt + tolerance;
    if (!solved) out.ipopt_status = 100;  // "solved" outside its own bounds
  }

  Eigen::Vector2d u;
  std::vector<Eigen::Vector2d> planned;  // this step's input and the solution's after it
  if (solved) {
    solver_->x = problem.solution();
    solver_->z_lower = problem.solution_z_lower();
    solver_->z_upper = problem.solution_z_upper();
    solver_->lambda = problem.solution_lambda();
    have_solution_ = true;
    steps_since_solution_ = 0;
    failures_ = 0;
    u = solver_->x.segment<2>(problem.input_index(0, 0));
    for (int j = 0; j < Nc; ++j) planned.push_back(solver_->x.segment<2>(problem.input_index(j, 0)));
    out.source = CommandSource::Solved;
  } else {
    ++failures_;
    const std::string why = "solve " + std::string(out.solve_time_ms > 1000 * deadline_s ? "ran past its deadline"
                                                    : out.ipopt_status == 100 ? "returned an input outside its bounds"
                                                                               : "failed") +
                            " (Ipopt status " + std::to_string(out.ipopt_status) + ", " + std::to_string(failures_) + " in a row)";
    if (!have_solution_ || failures_ > config_.max_failures) return stop(why + ": braking to a stop", false);
    ++steps_since_solution_;  // the last good solution's input for this step
    u = solver_->x.segment<2>(problem.input_index(std::min(steps_since_solution_, Nc - 1), 0));
    // That input was solved as a change from the solution's input before it. From wheels
    // still behind that one (a command that came late: a fallback itself leaves after the
    // deadline), or after a fallback so cut, it would ramp harder than solved, over the cap
    // (real time: 215 W on the flat). The same change, from the wheels or the cut input.
    const double solved_before_m_s = solver_->x[problem.input_index(std::min(steps_since_solution_ - 1, Nc - 1), 0)];
    if (inputs.previous_input.x() < solved_before_m_s) {
      u.x() = std::max(c.v_min_m_s, std::min(u.x(), inputs.previous_input.x() + (u.x() - solved_before_m_s)));
    }
    // The solution's inputs after it, cut by as much.
    const double cut_m_s = u.x() - solver_->x[problem.input_index(std::min(steps_since_solution_, Nc - 1), 0)];
    for (int j = std::min(steps_since_solution_, Nc - 1); j < Nc; ++j) {
      Eigen::Vector2d next = solver_->x.segment<2>(problem.input_index(j, 0));
      next.x() = std::max(c.v_min_m_s, next.x() + cut_m_s);
      planned.push_back(next);
    }
    out.source = CommandSource::Fallback;
    out.warning = why + ": following the last good solution";
  }
  last_input_ = u;
  out.plan = CommandProfile(dt, inputs.previous_input, std::move(planned));
  out.v_m_s = u.x();
  out.omega_rad_s = u.y();
  const TerrainAngles here = angles ? angles(pose) : TerrainAngles{};
  last_body_scale_ = {1.0 / std::cos(here.pitch_rad), 1.0 / std::cos(here.attitude_rad)};
  out.v_body_m_s = u.x() * last_body_scale_.x();
  out.omega_body_rad_s = u.y() * last_body_scale_.y();
  out.speed_error_m_s = u.x() - now.v_m_s;
  return out;
}

}  // namespace rtgnav::nmpc
