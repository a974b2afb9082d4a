#include "rtgnav_planner/planner.hpp"

#include <chrono>
#include <cmath>

#include "rtgnav_planner/distance_field.hpp"
#include "rtgnav_planner/energy_budget.hpp"

namespace rtgnav::planner {

PlannerMode parse_planner_mode(const std::string& text) {
  if (text == "energy") return PlannerMode::Energy;
  if (text == "baseline") return PlannerMode::Baseline;
  if (text == "speedcap") return PlannerMode::SpeedCap;
  throw std::invalid_argument("unknown planner mode '" + text + "' (energy, baseline, speedcap)");
}

const char* to_string(PlannerMode mode) {
  switch (mode) {
    case PlannerMode::Energy: return "energy";
    case PlannerMode::Baseline: return "baseline";
    case PlannerMode::SpeedCap: return "speedcap";
  }
  return "?";
}

Plan plan_trajectory(const terrain::TerrainGrid& map, const terrain::SurfaceMapper& terrain,
                     const power::PowerConfig& power, const PlanRequest& request, PlannerMode mode,
                     const PlannerConfig& config, const terrain::TerrainGrid* given_clearance) {
  const auto started = std::chrono::steady_clock::now();
  const double limit = power.cap_w();
  if (limit < power.rover.base_load.total_w()) {
    throw PlanningError("the cap " + std::to_string(limit) + " W is below the base load " +
                        std::to_string(power.rover.base_load.total_w()) + " W: the rover cannot move");
  }
  Plan plan;
  plan.mode = mode;
  plan.power_limit_w = limit;
  const terrain::TerrainGrid computed = given_clearance ? terrain::TerrainGrid() : clearance_map(map);
  const terrain::TerrainGrid& clearance = given_clearance ? *given_clearance : computed;
  PathSearchConfig search = config.search;
  search.inflation_m = 0.5 * power.rover.footprint_width_m;
  plan.path = search_path(map, power.rover, request.start_pose.head<2>(), request.goal_pose.head<2>(), search, &clearance);
  const auto points = resample_path(plan.path.points, config.waypoint_spacing_m);

  power::PowerConfig model = power;
  OptimizerConfig optimizer = config.optimizer;
  optimizer.power_term = mode == PlannerMode::Energy;
  if (mode == PlannerMode::SpeedCap) {
    // The steepest pitch along the route decides one speed for all of it.
    double steepest = 0;
    for (size_t i = 1; i < points.size(); ++i) {
      const Eigen::Vector2d d = points[i] - points[i - 1];
      steepest = std::max(steepest, terrain.pose(points[i].x(), points[i].y(), std::atan2(d.y(), d.x())).pitch_rad);
    }
    const double aim_w = limit - optimizer.cap_headroom_w;
    model.rover.limits.v_max_m_s = std::max(0.05, power_limited_speed(power.rover, steepest, aim_w, power.options));
  }

  // Waypoints along the path with headings along it; durations at the power-limited speed.
  TrajectoryProblem problem;
  problem.clearance = &clearance;
  problem.start.position = request.start_pose;
  problem.start.velocity = request.start_velocity;
  problem.start.acceleration = request.start_acceleration;
  problem.end.position = request.goal_pose;
  double previous_heading = request.start_pose.z();
  for (size_t i = 1; i + 1 < points.size(); ++i) {
    const Eigen::Vector2d d = points[i + 1] - points[i - 1];
    double heading = std::atan2(d.y(), d.x());
    heading = previous_heading + std::remainder(heading - previous_heading, 2 * M_PI);  // unwrapped
    problem.waypoints.emplace_back(points[i].x(), points[i].y(), heading);
    previous_heading = heading;
  }
  problem.end.position.z() = previous_heading + std::remainder(request.goal_pose.z() - previous_heading, 2 * M_PI);
  for (size_t i = 1; i < points.size(); ++i) {
    const double length = (points[i] - points[i - 1]).norm();
    problem.durations.push_back(std::max(0.5, length / (0.7 * model.rover.limits.v_max_m_s)));
  }
  CappedTrajectory result = optimize_within_power_limit(problem, terrain, model, optimizer);
  auto dense = evaluate_trajectory(result.optimized.trajectory, terrain, power, 100.0);
  // speedcap: the steady speed ignores what accelerating costs; lower v_max until the
  // plan itself fits (that is what makes it the naive *safe* planner).
  for (int round = 0; mode == PlannerMode::SpeedCap && excess_over_cap(dense.profile, optimizer.cap_headroom_w) > 0 &&
                      round < 20; ++round) {
    model.rover.limits.v_max_m_s *= 0.95;
    for (double& duration : problem.durations) duration /= 0.95;
    result = optimize_within_power_limit(problem, terrain, model, optimizer);
    dense = evaluate_trajectory(result.optimized.trajectory, terrain, power, 100.0);
  }
  plan.exactness_rounds = result.rounds;
  const auto solve = [&](const TrajectoryProblem& part) {
    return optimize_within_power_limit(part, terrain, model, optimizer).optimized;
  };
  BudgetedTrajectory budgeted = budget_energy(problem, result.optimized, std::move(dense), solve, terrain, power);
  plan.trajectory = std::move(budgeted.trajectory);
  plan.piece_is_wait = std::move(budgeted.piece_is_wait);
  plan.wait_s = budgeted.wait_s;
  const auto& profile = budgeted.dense.profile;
  plan.min_soc = profile.min_battery_soc;
  plan.planned_peak_w = profile.peak_consumed_w;
  plan.energy_wh = profile.energy_consumed_wh;
  plan.duration_s = plan.trajectory.duration() - plan.wait_s;
  // Length and T_lb along the path the trajectory drives (points 5 cm apart): the front
  // end's path is longer (grid corners), its T_lb no bound on the smoothed one.
  const auto& samples = budgeted.dense.samples;
  std::vector<Eigen::Vector2d> driven;
  for (size_t i = 0; i < samples.size(); ++i) {
    const Eigen::Vector2d p(samples[i].x_m, samples[i].y_m);
    if (i > 0) plan.length_m += std::hypot(p.x() - samples[i - 1].x_m, p.y() - samples[i - 1].y_m);
    if (driven.empty() || (p - driven.back()).norm() >= 0.05) driven.push_back(p);
  }
  if ((driven.back() - Eigen::Vector2d(samples.back().x_m, samples.back().y_m)).norm() > 0) {
    driven.emplace_back(samples.back().x_m, samples.back().y_m);
  }
  plan.lower_bound_s = power_limited_minimum_time(driven, terrain, power);
  plan.planning_time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  return plan;
}

}  // namespace rtgnav::planner
