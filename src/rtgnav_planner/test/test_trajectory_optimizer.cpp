// The back end: the whole objective's gradient against central differences through the
// real code, and what the optimised trajectories do.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "rtgnav_planner/ipopt_clock.hpp"
#include "rtgnav_planner/trajectory_evaluation.hpp"
#include "rtgnav_planner/trajectory_optimizer.hpp"

using namespace rtgnav;
using planner::OptimizerConfig;
using planner::TrajectoryProblem;

namespace {

terrain::TerrainGrid ground(const std::function<double(double, double)>& height, double resolution = 0.1) {
  terrain::TerrainGrid grid = terrain::TerrainGrid::covering({0, 0}, {40, 30}, resolution);
  for (size_t row = 0; row < grid.rows(); ++row) {
    for (size_t col = 0; col < grid.cols(); ++col) {
      const Eigen::Vector2d p = grid.node_position(col, row);
      grid.height_at_node(col, row) = float(height(p.x(), p.y()));
    }
  }
  return grid;
}

// From (x0, 15) to (x1, 15) heading +x, at rest at both ends, `pieces` pieces.
TrajectoryProblem straight(double x0, double x1, int pieces, double speed_guess) {
  TrajectoryProblem problem;
  problem.start.position = {x0, 15, 0};
  problem.end.position = {x1, 15, 0};
  for (int i = 1; i < pieces; ++i) problem.waypoints.emplace_back(x0 + (x1 - x0) * i / pieces, 15.0, 0.0);
  problem.durations.assign(size_t(pieces), (x1 - x0) / pieces / speed_guess);
  return problem;
}

TEST(TrajectoryObjective, GradientMatchesCentralDifferencesThroughTheRealCode) {
  // Rolling ground, so terrain angles and their gradients matter; a cap the motion exceeds.
  // 0.0731 m cells: no footprint sample of these round poses lies on a cell edge, where the
  // bilinear surface has a kink that central differences would straddle.
  const auto grid = ground([](double x, double y) { return 0.15 * x + 0.3 * std::sin(0.4 * x) * std::cos(0.3 * y); },
                           0.0731);
  const terrain::SurfaceMapper terrain(grid);
  power::PowerConfig power;
  power.sources.limit_w = 150.0;
  power.rover.limits.v_max_m_s = 0.6;  // below the 0.8 m/s guess: the body-speed hinge is active on the slope
  TrajectoryProblem problem = straight(5, 20, 4, 0.8);
  problem.waypoints[1].y() += 0.4;   // off the straight line: nonholonomy and yaw terms active
  problem.waypoints[2].z() += 0.2;
  problem.start.velocity = {0.3, 0.05, 0.1};
  OptimizerConfig config;
  config.weight_limits = 10;  // moderate weights keep central differences well conditioned
  config.weight_nonholonomy = 10;
  // The step height is a max over footprint samples (a kink where the argmax changes):
  // checked on its own in rtgnav_terrain's tests; here it would blur the differences.
  config.weight_risk = 0;
  const planner::TrajectoryObjective objective(problem, terrain, power, config);
  const Eigen::VectorXd x = objective.pack(problem.waypoints, problem.durations);
  Eigen::VectorXd gradient;
  const double value = objective.evaluate(x, &gradient);
  ASSERT_TRUE(std::isfinite(value));
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    const double h = 1e-6;
    Eigen::VectorXd plus = x, minus = x;
    plus[k] += h;
    minus[k] -= h;
    const double numeric = (objective.evaluate(plus, nullptr) - objective.evaluate(minus, nullptr)) / (2 * h);
    EXPECT_NEAR(gradient[k], numeric, 1e-5 * std::max(1.0, std::abs(numeric))) << "variable " << k;
  }
}

TEST(TrajectoryOptimizer, FlatOpenGroundGivesAStraightLineNearTopSpeed) {
  const auto grid = ground([](double, double) { return 0.0; });
  const terrain::SurfaceMapper terrain(grid);
  power::PowerConfig power;  // 200 W: never binding on the flat (161 W at 1 m/s)
  const auto result = planner::optimize_trajectory(straight(5, 25, 5, 0.5), terrain, power, OptimizerConfig{});
  const auto evaluation = planner::evaluate_trajectory(result.trajectory, terrain, power);
  double top_speed = 0, worst_lateral = 0;
  for (const auto& s : evaluation.samples) {
    top_speed = std::max(top_speed, s.v_body_m_s);
    worst_lateral = std::max(worst_lateral, std::abs(s.y_m - 15));
  }
  // Rest to rest over 20 m at v_max 1 m/s, a_max 0.5 m/s^2: 22 s at the very least.
  std::printf("flat: duration %.2f s, top speed %.3f m/s, %d iterations, status %d\n",
              result.trajectory.duration(), top_speed, result.iterations, result.status);
  // Nothing in the objective holds the route to a line (the clearance term will): rounding
  // lets it wander a few centimetres sideways, which costs nothing.
  EXPECT_LT(worst_lateral, 0.15);
  EXPECT_GT(top_speed, 0.9);
  EXPECT_LT(top_speed, 1.05);
  EXPECT_LT(result.trajectory.duration(), 22.0 * 1.3);
  EXPECT_LT(evaluation.profile.peak_consumed_w, 200.0);
}

// The paper's claim on one climb: with the power term the dense peak stays within the
// 200 W cap yet uses it (>= 99 %); without it the same climb goes over.
TEST(TrajectoryOptimizer, TenDegreeClimbStaysWithinTheCapOnlyWithThePowerTerm) {
  const double slope = std::tan(10 * M_PI / 180);
  const auto grid = ground([&](double x, double) { return slope * x; });
  const terrain::SurfaceMapper terrain(grid);
  const power::PowerConfig power;  // the paper's rover: base 100 W, cap 200 W
  const TrajectoryProblem problem = straight(5, 30, 6, 0.6);

  const auto energy = planner::optimize_within_power_limit(problem, terrain, power, OptimizerConfig{});
  std::printf("energy: peak %.2f W after %d rounds (margin %.2f W), duration %.2f s\n", energy.dense_peak_w,
              energy.rounds, energy.margin_w, energy.optimized.trajectory.duration());
  EXPECT_TRUE(energy.within_cap);
  EXPECT_LE(energy.dense_peak_w, 200.0);
  EXPECT_GE(energy.dense_peak_w, 0.99 * 200.0) << "safe because tight, not because slow";

  OptimizerConfig baseline;
  baseline.power_term = false;
  const auto unconstrained = planner::optimize_within_power_limit(problem, terrain, power, baseline);
  std::printf("baseline: peak %.2f W, duration %.2f s\n", unconstrained.dense_peak_w,
              unconstrained.optimized.trajectory.duration());
  EXPECT_GT(unconstrained.dense_peak_w, 200.0);
  EXPECT_LT(unconstrained.optimized.trajectory.duration(), energy.optimized.trajectory.duration());
}

// The same objective through the other minimiser behind OptimizerConfig::solver: Ipopt
// with its limited-memory Hessian also brings the climb within the cap.
TEST(TrajectoryOptimizer, IpoptMinimisesTheSameObjective) {
  const double slope = std::tan(10 * M_PI / 180);
  const auto grid = ground([&](double x, double) { return slope * x; });
  const terrain::SurfaceMapper terrain(grid);
  const power::PowerConfig power;
  const TrajectoryProblem problem = straight(5, 30, 6, 0.6);
  OptimizerConfig config;
  config.solver = OptimizerConfig::Solver::Ipopt;
  const planner::TrajectoryObjective objective(problem, terrain, power, config);
  const double initial_cost = objective.evaluate(objective.pack(problem.waypoints, problem.durations), nullptr);
  const auto once = planner::optimize_trajectory(problem, terrain, power, config);
  std::printf("ipopt: cost %.1f from %.1f in %d iterations, status %d\n", once.cost, initial_cost, once.iterations,
              once.status);
  EXPECT_LT(once.cost, 0.5 * initial_cost);
  EXPECT_GT(once.iterations, 0);
  const auto ipopt = planner::optimize_within_power_limit(problem, terrain, power, config);
  std::printf("ipopt: peak %.2f W after %d rounds, duration %.2f s\n", ipopt.dense_peak_w, ipopt.rounds,
              ipopt.optimized.trajectory.duration());
  EXPECT_TRUE(ipopt.within_cap);
  EXPECT_GE(ipopt.dense_peak_w, 0.97 * 200.0);
  EXPECT_THROW(planner::parse_solver("newton"), std::invalid_argument);
}

// Ipopt times each step of each iteration: with ipopt_clock.cpp's definitions in force it
// reads rtgnav's clock (several times an iteration), not getrusage().
TEST(TrajectoryOptimizer, IpoptReadsTheUserSpaceClock) {
  const auto grid = ground([](double, double) { return 0.0; });
  const terrain::SurfaceMapper terrain(grid);
  OptimizerConfig config;
  config.solver = OptimizerConfig::Solver::Ipopt;
  const long before = planner::ipopt_clock_reads();
  const auto once = planner::optimize_trajectory(straight(5, 15, 3, 0.6), terrain, power::PowerConfig{}, config);
  const long reads = planner::ipopt_clock_reads() - before;
  std::printf("ipopt: %ld clock reads in %d iterations\n", reads, once.iterations);
  ASSERT_GT(once.iterations, 0);
  EXPECT_GT(reads, 2L * once.iterations);
}

}  // namespace
