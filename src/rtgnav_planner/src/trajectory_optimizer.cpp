#include "rtgnav_planner/trajectory_optimizer.hpp"

#include <lbfgs.h>

#include <cmath>
#include <exception>
#include <limits>
#include <vector>

#include "rtgnav_planner/trajectory_evaluation.hpp"
#include "rtgnav_power/smooth_penalty.hpp"

namespace rtgnav::planner {
namespace {

// max(0, g)^3 and its derivative: a C2 hinge.
struct Hinge {
  double value, derivative;
};
Hinge cubic_hinge(double g) {
  if (g <= 0) return {0.0, 0.0};
  return {g * g * g, 3 * g * g};
}

// t^0 .. t^5 by multiplication (std::pow was 7 % of planning time); t^k for k < 0 is 0,
// so k * t^(k-1) and its kin need no special case at k = 0.
struct TimePowers {
  explicit TimePowers(double t) {
    for (int k = 1; k < 6; ++k) values[k] = values[k - 1] * t;
  }
  double operator()(int k) const { return k < 0 ? 0.0 : values[k]; }
  double values[6] = {1, 0, 0, 0, 0, 0};
};

}  // namespace

TrajectoryObjective::TrajectoryObjective(const TrajectoryProblem& problem, const terrain::SurfaceMapper& terrain,
                                         const power::PowerConfig& power, const OptimizerConfig& config)
    : problem_(problem), terrain_(terrain), power_(power), config_(config),
      power_limit_w_(power.cap_w() - config.cap_headroom_w - config.power_margin_w) {}

double excess_over_cap(const power::PowerProfile& profile, double headroom_w) {
  double excess = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < profile.consumed_w.size(); ++i) {
    excess = std::max(excess, profile.consumed_w[i] - (profile.limit_w[i] - headroom_w));
  }
  return excess;
}

Eigen::VectorXd TrajectoryObjective::pack(const std::vector<Eigen::Vector3d>& waypoints,
                                          const std::vector<double>& durations) const {
  Eigen::VectorXd x(Eigen::Index(3 * waypoints.size() + durations.size()));
  for (size_t j = 0; j < waypoints.size(); ++j) x.segment<3>(Eigen::Index(3 * j)) = waypoints[j];
  for (size_t i = 0; i < durations.size(); ++i) x[Eigen::Index(3 * waypoints.size() + i)] = std::log(durations[i]);
  return x;
}

void TrajectoryObjective::unpack(const Eigen::VectorXd& x, std::vector<Eigen::Vector3d>* waypoints,
                                 std::vector<double>* durations) const {
  const size_t inner = problem_.waypoints.size(), pieces = problem_.durations.size();
  waypoints->resize(inner);
  durations->resize(pieces);
  for (size_t j = 0; j < inner; ++j) (*waypoints)[j] = x.segment<3>(Eigen::Index(3 * j));
  for (size_t i = 0; i < pieces; ++i) (*durations)[i] = std::exp(x[Eigen::Index(3 * inner + i)]);  // T = e^tau > 0
}

TrajectoryObjective::SampleCost TrajectoryObjective::sample_cost(const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                                                                 const Eigen::Vector3d& a) const {
  SampleCost cost;
  const double c = std::cos(p.z()), s = std::sin(p.z());
  const auto& limits = power_.rover.limits;
  // Nonholonomy: the body has no lateral velocity.
  const double v_lat = -v.x() * s + v.y() * c;
  cost.value += config_.weight_nonholonomy * v_lat * v_lat;
  cost.d_velocity += config_.weight_nonholonomy * 2 * v_lat * Eigen::Vector3d(-s, c, 0);
  cost.d_position.z() += config_.weight_nonholonomy * 2 * v_lat * (-v.x() * c - v.y() * s);
  // The terrain under the rover: its pitch sets the body speed, its attitude the tilt limit.
  const auto [pose, risk] = terrain_.pose_and_risk(p.x(), p.y(), p.z());
  // Body speed v_B = v_G / cos(phi) (what the wheels drive and the rover's v_max bounds),
  // longitudinal and lateral acceleration, yaw rate: cubic hinges aimed limit_margin
  // inside the limits (a soft penalty settles a little past what it aims at).
  const double aim = 1.0 - config_.limit_margin;
  const double v_max = aim * limits.v_max_m_s, a_lon_max = aim * limits.a_lon_max_m_s2,
               a_lat_max = aim * limits.a_lat_max_m_s2, omega_max = aim * limits.omega_max_rad_s;
  const double cos_pitch = std::cos(pose.pitch_rad), ground_speed_sq = v.x() * v.x() + v.y() * v.y();
  const Hinge speed = cubic_hinge(ground_speed_sq / (cos_pitch * cos_pitch) - v_max * v_max);
  cost.value += config_.weight_limits * speed.value;
  cost.d_velocity += config_.weight_limits * speed.derivative / (cos_pitch * cos_pitch) * Eigen::Vector3d(2 * v.x(), 2 * v.y(), 0);
  cost.d_position += config_.weight_limits * speed.derivative * 2 * ground_speed_sq * std::sin(pose.pitch_rad) /
                     (cos_pitch * cos_pitch * cos_pitch) * pose.d_pitch;
  const double a_lon = a.x() * c + a.y() * s, a_lat = -a.x() * s + a.y() * c;
  const Hinge lon = cubic_hinge(a_lon * a_lon - a_lon_max * a_lon_max);
  const Hinge lat = cubic_hinge(a_lat * a_lat - a_lat_max * a_lat_max);
  cost.value += config_.weight_limits * (lon.value + lat.value);
  cost.d_acceleration += config_.weight_limits * (lon.derivative * 2 * a_lon * Eigen::Vector3d(c, s, 0) +
                                                  lat.derivative * 2 * a_lat * Eigen::Vector3d(-s, c, 0));
  cost.d_position.z() += config_.weight_limits * (lon.derivative * 2 * a_lon * a_lat +
                                                  lat.derivative * 2 * a_lat * (-a_lon));
  const Hinge yaw_rate = cubic_hinge(v.z() * v.z() - omega_max * omega_max);
  cost.value += config_.weight_limits * yaw_rate.value;
  cost.d_velocity.z() += config_.weight_limits * yaw_rate.derivative * 2 * v.z();

  // Attitude limit, clearance and risk.
  const Hinge tilt = cubic_hinge(pose.attitude_rad - limits.tilt_max_deg * M_PI / 180);
  cost.value += config_.weight_limits * tilt.value;
  cost.d_position += config_.weight_limits * tilt.derivative * pose.d_attitude;
  if (problem_.clearance) {
    const terrain::HeightSample distance = problem_.clearance->sample(p.x(), p.y());
    const Hinge close = cubic_hinge(config_.clearance_m - distance.height_m);
    cost.value += config_.weight_clearance * close.value;
    cost.d_position -= config_.weight_clearance * close.derivative * Eigen::Vector3d(distance.dh_dx, distance.dh_dy, 0);
  }
  cost.value += config_.weight_risk * (risk.slope_rad * risk.slope_rad + risk.step_m * risk.step_m);
  cost.d_position += config_.weight_risk * (2 * risk.slope_rad * risk.d_slope + 2 * risk.step_m * risk.d_step);

  if (config_.power_term) {
    power::MotionState state;
    state.xdot_m_s = v.x();
    state.ydot_m_s = v.y();
    state.xddot_m_s2 = a.x();
    state.yddot_m_s2 = a.y();
    state.psi_rad = p.z();
    state.omega_rad_s = v.z();
    state.omegadot_rad_s2 = a.z();
    state.phi_rad = pose.pitch_rad;
    state.xi_rad = pose.attitude_rad;
    const power::MotionPower motion = power::motion_power(power_.rover, state, power_.options);
    const power::Penalty penalty = power::power_limit_penalty(motion.consumed.value_w, power_limit_w_,
                                                              config_.weight_power, config_.power_kappa);
    const power::MotionGradient& g = motion.consumed.gradient;
    cost.value += penalty.value;
    cost.d_velocity += penalty.derivative * Eigen::Vector3d(g.xdot_m_s, g.ydot_m_s, g.omega_rad_s);
    cost.d_acceleration += penalty.derivative * Eigen::Vector3d(g.xddot_m_s2, g.yddot_m_s2, g.omegadot_rad_s2);
    cost.d_position.z() += penalty.derivative * g.psi_rad;
    // The terrain angles move with the pose.
    cost.d_position += penalty.derivative * (g.phi_rad * pose.d_pitch + g.xi_rad * pose.d_attitude);
  }
  return cost;
}

double TrajectoryObjective::evaluate(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) const {
  std::vector<Eigen::Vector3d> waypoints;
  std::vector<double> durations;
  unpack(x, &waypoints, &durations);
  const MinimumJerkSystem<3> system(problem_.start, problem_.end, waypoints, durations);
  const QuinticSpline<3>& spline = system.spline();
  const Eigen::Vector3d jerk_weights(config_.weight_jerk, config_.weight_jerk, config_.weight_yaw_jerk);

  std::vector<QuinticSpline<3>::Coefficients> d_coefficients;
  std::vector<double> d_durations;
  double total = spline.jerk_cost(jerk_weights);
  spline.jerk_cost_gradient(&d_coefficients, &d_durations, jerk_weights);
  const int samples = config_.samples_per_piece;
  // Each sample's state and cost are independent of the others: computed on all cores
  // (OpenMP, one static share each); the sums below run in one fixed order, so the result is
  // the same to the bit on any number of threads.
  struct Evaluated {
    Eigen::Vector3d v, a, jerk;
    SampleCost cost;
  };
  const long per_piece = samples + 1, count = long(durations.size()) * per_piece;
  std::vector<Evaluated> evaluated(static_cast<size_t>(count));
  std::vector<std::exception_ptr> failures(static_cast<size_t>(count));
#pragma omp parallel for schedule(static)
  for (long n = 0; n < count; ++n) {
    const size_t i = size_t(n / per_piece);
    // Trapezoid rule over the piece: sample j at t = (j / K) T.
    const double t = double(n % per_piece) / samples * durations[i];
    const TimePowers t_pow(t);
    const auto& c = spline.coefficients(i);
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    Evaluated& e = evaluated[size_t(n)];
    e.v = e.a = e.jerk = p;
    for (int k = 0; k < 6; ++k) {
      const Eigen::Vector3d ck = c.row(k).transpose();
      p += t_pow(k) * ck;
      e.v += k * t_pow(k - 1) * ck;
      e.a += k * (k - 1) * t_pow(k - 2) * ck;
      e.jerk += k * (k - 1) * (k - 2) * t_pow(k - 3) * ck;
    }
    try {  // nothing may leave an OpenMP region: rethrown below, the first in sample order
      e.cost = sample_cost(p, e.v, e.a);
    } catch (...) {
      failures[size_t(n)] = std::current_exception();
    }
  }
  for (const auto& failure : failures) {
    if (failure) std::rethrow_exception(failure);
  }
  for (size_t i = 0; i < durations.size(); ++i) {
    const double T = durations[i];
    total += config_.weight_time * T;
    d_durations[i] += config_.weight_time;
    for (int j = 0; j <= samples; ++j) {
      // Weight (T / K) w_j.
      const double fraction = double(j) / samples, t = fraction * T;
      const double w = (j == 0 || j == samples) ? 0.5 : 1.0;
      const TimePowers t_pow(t);
      const Evaluated& e = evaluated[i * size_t(per_piece) + size_t(j)];
      const SampleCost& s = e.cost;
      const double dt = T / samples;
      total += w * dt * s.value;
      for (int k = 0; k < 6; ++k) {
        d_coefficients[i].row(k) += w * dt *
                                    (t_pow(k) * s.d_position + k * t_pow(k - 1) * s.d_velocity +
                                     k * (k - 1) * t_pow(k - 2) * s.d_acceleration)
                                        .transpose();
      }
      // T moves both the sample's time (t = fraction T) and its weight (dt = T / K).
      d_durations[i] += w * s.value / samples +
                        w * dt * fraction * (s.d_position.dot(e.v) + s.d_velocity.dot(e.a) + s.d_acceleration.dot(e.jerk));
    }
  }
  if (gradient) {
    std::vector<Eigen::Vector3d> d_waypoints;
    std::vector<double> d_implicit;
    system.backpropagate(d_coefficients, &d_waypoints, &d_implicit);
    gradient->resize(x.size());
    for (size_t j = 0; j < waypoints.size(); ++j) gradient->segment<3>(Eigen::Index(3 * j)) = d_waypoints[j];
    for (size_t i = 0; i < durations.size(); ++i) {
      // tau = ln T: dJ/dtau = dJ/dT T.
      (*gradient)[Eigen::Index(3 * waypoints.size() + i)] = (d_durations[i] + d_implicit[i]) * durations[i];
    }
  }
  return total;
}

namespace {

// What liblbfgs hands back to its callbacks.
struct LbfgsContext {
  const TrajectoryObjective* objective;
  int iterations = 0;
};

lbfgsfloatval_t evaluate_for_lbfgs(void* instance, const lbfgsfloatval_t* x, lbfgsfloatval_t* g, const int n,
                                   const lbfgsfloatval_t) {
  const auto& objective = *static_cast<LbfgsContext*>(instance)->objective;
  const Eigen::Map<const Eigen::VectorXd> point(x, n);
  Eigen::VectorXd gradient;
  try {
    const double value = objective.evaluate(point, &gradient);
    Eigen::Map<Eigen::VectorXd>(g, n) = gradient;
    return value;
  } catch (const std::exception&) {
    // A trial step the model rejects (a vertical pitch, a degenerate duration): make the
    // line search back off.
    Eigen::Map<Eigen::VectorXd>(g, n).setZero();
    return std::numeric_limits<double>::max() / 4;
  }
}

int count_iterations(void* instance, const lbfgsfloatval_t*, const lbfgsfloatval_t*, const lbfgsfloatval_t,
                     const lbfgsfloatval_t, const lbfgsfloatval_t, const lbfgsfloatval_t, const int, int iteration, int) {
  static_cast<LbfgsContext*>(instance)->iterations = iteration;
  return 0;
}

}  // namespace

OptimizerConfig::Solver parse_solver(const std::string& text) {
  if (text == "lbfgs") return OptimizerConfig::Solver::Lbfgs;
  if (text == "ipopt") return OptimizerConfig::Solver::Ipopt;
  throw std::invalid_argument("unknown solver '" + text + "' (lbfgs, ipopt)");
}

SolverResult minimize_with_lbfgs(const TrajectoryObjective& objective, Eigen::VectorXd x, int max_iterations) {
  lbfgs_parameter_t parameters;
  lbfgs_parameter_init(&parameters);
  parameters.max_iterations = max_iterations;
  parameters.epsilon = 1e-6;
  parameters.past = 3;
  parameters.delta = 1e-6;
  parameters.linesearch = LBFGS_LINESEARCH_BACKTRACKING_STRONG_WOLFE;
  LbfgsContext context{&objective};
  lbfgsfloatval_t cost = 0;
  SolverResult result;
  result.status = lbfgs(int(x.size()), x.data(), &cost, evaluate_for_lbfgs, count_iterations, &context, &parameters);
  result.cost = cost;
  result.iterations = context.iterations;
  result.x = std::move(x);
  return result;
}

OptimizedTrajectory optimize_trajectory(const TrajectoryProblem& problem, const terrain::SurfaceMapper& terrain,
                                        const power::PowerConfig& power, const OptimizerConfig& config) {
  const TrajectoryObjective objective(problem, terrain, power, config);
  Eigen::VectorXd x0 = objective.pack(problem.waypoints, problem.durations);
  const SolverResult solved = config.solver == OptimizerConfig::Solver::Ipopt
                                  ? minimize_with_ipopt(objective, std::move(x0), config.max_iterations)
                                  : minimize_with_lbfgs(objective, std::move(x0), config.max_iterations);
  OptimizedTrajectory result;
  result.status = solved.status;
  result.cost = solved.cost;
  result.iterations = solved.iterations;
  objective.unpack(solved.x, &result.waypoints, &result.durations);
  result.trajectory = QuinticSpline<3>::minimum_jerk(problem.start, problem.end, result.waypoints, result.durations);
  return result;
}

CappedTrajectory optimize_within_power_limit(const TrajectoryProblem& problem, const terrain::SurfaceMapper& terrain,
                                             const power::PowerConfig& power, OptimizerConfig config, int max_rounds,
                                             double rate_hz) {
  CappedTrajectory result;
  result.power_limit_w = power.cap_w();
  // The cap is P_avail plus the allowed discharge, as if the battery were always above its
  // reserve: whether it is, the energy budget decides (waiting segments), not the cap.
  power::PowerConfig capped = power;
  capped.battery.capacity_wh = 1e9;
  capped.battery.soc0 = 0.5;
  capped.battery.reserve = 0.0;
  TrajectoryProblem current = problem;
  for (result.rounds = 1; result.rounds <= max_rounds; ++result.rounds) {
    result.optimized = optimize_trajectory(current, terrain, power, config);
    // The dense check uses the true model at >= 100 Hz, not the optimiser's samples.
    const auto dense = evaluate_trajectory(result.optimized.trajectory, terrain, capped, rate_hz);
    result.dense_peak_w = dense.profile.peak_consumed_w;
    result.margin_w = config.power_margin_w;
    const double excess = excess_over_cap(dense.profile, config.cap_headroom_w);
    if (excess <= 0 || !config.power_term) {
      result.within_cap = excess <= 0;
      return result;
    }
    config.power_margin_w += excess + 0.1;  // aim lower by what went over, and a little more
    current.waypoints = result.optimized.waypoints;  // warm start
    current.durations = result.optimized.durations;
  }
  result.rounds = max_rounds;
  return result;
}

}  // namespace rtgnav::planner
