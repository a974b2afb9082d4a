// The planner's back end: x(t), y(t), psi(t) as one minimum-jerk piecewise quintic whose
// free variables are the inner waypoints and the piece durations (T_i = e^tau_i keeps
// them positive), optimised with L-BFGS (liblbfgs) on
//   J = w_jerk int |(x, y)'''|^2 + w_yaw int psi'''^2 + rho_T T
//     + sum over K samples per piece of (T_i / K) [penalties]
// with penalties (cubic hinges max(0, g)^3, C2 as Xu et al. use them):
//   nonholonomy (no lateral body velocity), v <= v_max, |a_lon| <= a_max, |a_lat| <= a_lat_max,
//   |omega| <= omega_max, attitude xi <= tilt_max, terrain risk (slope^2 + step^2),
//   clearance from hard obstacles (distance field) >= clearance_m,
// and, in energy mode, the smooth power-limit penalty J_P = w_E SP(P_cons - P_limit)^2
// from rtgnav_power with the terrain angles from rtgnav_terrain. Every gradient analytic,
// end to end (through the surface mapping and MINCO's adjoint).
#pragma once

#include <string>
#include <vector>

#include "rtgnav_planner/quintic_spline.hpp"
#include "rtgnav_power/power_config.hpp"
#include "rtgnav_power/power_profile.hpp"
#include "rtgnav_terrain/surface_pose.hpp"

namespace rtgnav::planner {

struct OptimizerConfig {
  double weight_jerk = 1.0;
  double weight_yaw_jerk = 0.1;
  double weight_time = 20.0;            // rho_T [cost per second]
  double weight_nonholonomy = 1e4;
  double weight_limits = 1e4;
  double limit_margin = 0.02;           // kinematic hinges aim this fraction inside the rover's limits
  double weight_risk = 10.0;            // rho_r
  double weight_clearance = 1e4;
  double clearance_m = 1.1;             // half the rover's 2 m width and a margin
  bool power_term = true;               // false: the baseline (no power term)
  double weight_power = 10.0;           // w_E
  double power_kappa = 1.0;             // softplus sharpness [1/W]
  double power_margin_w = 0.0;          // the cap used: P_limit - margin (the exactness loop raises it)
  double cap_headroom_w = 0.0;          // plans keep this far under the cap, dense check included (a
                                        // perceived map's slopes are not the ground's)
  int samples_per_piece = 16;
  int max_iterations = 300;
  // The minimiser of the penalised objective: liblbfgs (the default: measured faster at
  // the same plan, see the README) or Ipopt 3.11 with its limited-memory quasi-Newton
  // Hessian on the same objective and gradient.
  enum class Solver { Lbfgs, Ipopt } solver = Solver::Lbfgs;
};
OptimizerConfig::Solver parse_solver(const std::string& text);  // 'lbfgs' or 'ipopt'

// The most P_cons rises above the cap less `headroom_w` over a dense profile; <= 0: within.
double excess_over_cap(const power::PowerProfile& profile, double headroom_w);

struct TrajectoryProblem {
  BoundaryState<3> start, end;           // (x, y, psi) with derivatives
  std::vector<Eigen::Vector3d> waypoints;  // initial inner waypoints
  std::vector<double> durations;           // initial piece durations
  const terrain::TerrainGrid* clearance = nullptr;  // planner::clearance_map of the terrain; none: no clearance term
};

struct OptimizedTrajectory {
  QuinticSpline<3> trajectory;
  std::vector<Eigen::Vector3d> waypoints;
  std::vector<double> durations;
  double cost = 0;
  int iterations = 0;
  int status = 0;  // the solver's return code (liblbfgs or Ipopt::ApplicationReturnStatus)
};

// The objective and its gradient at packed variables x = [q_1..q_{N-1} (3 each), tau_1..tau_N].
class TrajectoryObjective {
 public:
  TrajectoryObjective(const TrajectoryProblem& problem, const terrain::SurfaceMapper& terrain,
                      const power::PowerConfig& power, const OptimizerConfig& config);
  double evaluate(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) const;
  Eigen::VectorXd pack(const std::vector<Eigen::Vector3d>& waypoints, const std::vector<double>& durations) const;
  void unpack(const Eigen::VectorXd& x, std::vector<Eigen::Vector3d>* waypoints, std::vector<double>* durations) const;

 private:
  struct SampleCost {
    double value = 0;
    Eigen::Vector3d d_position = Eigen::Vector3d::Zero(), d_velocity = Eigen::Vector3d::Zero(),
                    d_acceleration = Eigen::Vector3d::Zero();
  };
  SampleCost sample_cost(const Eigen::Vector3d& p, const Eigen::Vector3d& v, const Eigen::Vector3d& a) const;

  TrajectoryProblem problem_;
  const terrain::SurfaceMapper& terrain_;
  power::PowerConfig power_;
  OptimizerConfig config_;
  double power_limit_w_;
};

// The two minimisers behind optimize_trajectory: from x0, at most max_iterations.
struct SolverResult {
  Eigen::VectorXd x;
  double cost = 0;
  int iterations = 0;
  int status = 0;  // the library's own return code
};
SolverResult minimize_with_lbfgs(const TrajectoryObjective& objective, Eigen::VectorXd x0, int max_iterations);
SolverResult minimize_with_ipopt(const TrajectoryObjective& objective, Eigen::VectorXd x0, int max_iterations);

OptimizedTrajectory optimize_trajectory(const TrajectoryProblem& problem, const terrain::SurfaceMapper& terrain,
                                        const power::PowerConfig& power, const OptimizerConfig& config);

// Exactness: optimise, evaluate P_cons densely (rate_hz), and while the dense peak exceeds
// the cap anywhere, lower the cap the penalty aims at by the excess (plus a small step) and
// re-solve from the last solution. The result's dense peak never exceeds the cap (or
// `rounds` says the loop gave up: max_rounds reached).
struct CappedTrajectory {
  OptimizedTrajectory optimized;
  double dense_peak_w = 0;
  double power_limit_w = 0;
  double margin_w = 0;  // how far below the cap the penalty finally aimed
  int rounds = 0;
  bool within_cap = false;
};
CappedTrajectory optimize_within_power_limit(const TrajectoryProblem& problem, const terrain::SurfaceMapper& terrain,
                                             const power::PowerConfig& power, OptimizerConfig config,
                                             int max_rounds = 8, double rate_hz = 100.0);

}  // namespace rtgnav::planner
