#include "rtgnav_planner/planner.hpp"

#include <chrono>
#include <cmath>

#include "rtgnav_planner/distance_field.hpp"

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

namespace {

// The battery along the plan: if it falls below the reserve, wait at the start first.
// `drive` is plan.trajectory's dense evaluation on the real battery.
void add_waiting_if_needed(Plan& plan, const TrajectoryEvaluation& drive, const terrain::SurfaceMapper& terrain,
                           const power::PowerConfig& power, const PlanRequest& request) {
  const auto& battery = power.battery;
  plan.min_soc = drive.profile.min_battery_soc;
  if (plan.min_soc >= battery.reserve) return;
  const auto start_pose = terrain.pose(request.start_pose.x(), request.start_pose.y(), request.start_pose.z());
  const double surplus_w = power.sources.available_w(0.0, start_pose.normal) - power.rover.base_load.total_w();
  if (surplus_w <= 0) {
    throw PlanningError("the route needs " + std::to_string((battery.reserve - plan.min_soc) * battery.capacity_wh) +
                        " Wh more than the battery holds above its reserve, and standing still the sources (" +
                        std::to_string(surplus_w + power.rover.base_load.total_w()) +
                        " W) do not even cover the base load: waiting cannot recharge it");
  }
  // How low the stored energy would go if the battery could go below empty: the same
  // drive on a bottomless battery offset far above zero.
  const double start_wh = battery.soc0 * battery.capacity_wh, offset_wh = 1e5, bottomless_wh = 1e6;
  power::PowerConfig bottomless = power;
  bottomless.battery.capacity_wh = bottomless_wh;
  bottomless.battery.soc0 = (start_wh + offset_wh) / bottomless_wh;
  bottomless.battery.reserve = 0.0;
  const double lowest_wh =
      evaluate_trajectory(plan.trajectory, terrain, bottomless, 100.0).profile.min_battery_soc * bottomless_wh - offset_wh;
  // Charge at the start what keeps the lowest point at the reserve, 1 % of capacity to spare.
  const double deficit_wh = (battery.reserve + 0.01) * battery.capacity_wh - lowest_wh;
  plan.wait_s = deficit_wh * 3600.0 / (battery.charge_efficiency * surplus_w);
  power::PowerConfig after_wait = power;
  after_wait.battery.soc0 = battery.soc0 + battery.charge_efficiency * surplus_w * plan.wait_s / 3600.0 / battery.capacity_wh;
  if (after_wait.battery.soc0 > 1.0) {
    throw PlanningError("the route needs more energy than the battery holds: it would have to start at " +
                        std::to_string(100 * after_wait.battery.soc0) + " % charge");
  }
  plan.min_soc = evaluate_trajectory(plan.trajectory, terrain, after_wait, 100.0).profile.min_battery_soc;
}

}  // namespace

Plan plan_trajectory(const terrain::TerrainGrid& map, const terrain::SurfaceMapper& terrain,
                     const power::PowerConfig& power, const PlanRequest& request, PlannerMode mode,
                     const PlannerConfig& config) {
  const auto started = std::chrono::steady_clock::now();
  const double limit = power.nominal_limit_w() + power.battery.max_discharge_w;
  if (limit < power.rover.base_load.total_w()) {
    throw PlanningError("the cap " + std::to_string(limit) + " W is below the base load " +
                        std::to_string(power.rover.base_load.total_w()) + " W: the rover cannot move");
  }
  Plan plan;
  plan.mode = mode;
  plan.power_limit_w = limit;
  const terrain::TerrainGrid clearance = clearance_map(map);
  PathSearchConfig search = config.search;
  search.inflation_m = 0.5 * power.rover.footprint_width_m;
  plan.path = search_path(map, power.rover, request.start_pose.head<2>(), request.goal_pose.head<2>(), search, &clearance);
  const auto points = resample_path(plan.path.points, config.waypoint_spacing_m);
  plan.lower_bound_s = power_limited_minimum_time(points, terrain, power);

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
    model.rover.limits.v_max_m_s = std::max(0.05, power_limited_speed(power.rover, steepest, limit, power.options));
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
  for (int round = 0; mode == PlannerMode::SpeedCap && dense.profile.max_excess_w > 0 && round < 20; ++round) {
    model.rover.limits.v_max_m_s *= 0.95;
    for (double& duration : problem.durations) duration /= 0.95;
    result = optimize_within_power_limit(problem, terrain, model, optimizer);
    dense = evaluate_trajectory(result.optimized.trajectory, terrain, power, 100.0);
  }
  plan.trajectory = result.optimized.trajectory;
  plan.exactness_rounds = result.rounds;
  add_waiting_if_needed(plan, dense, terrain, power, request);
  plan.planned_peak_w = dense.profile.peak_consumed_w;
  plan.energy_wh = dense.profile.energy_consumed_wh;
  plan.duration_s = plan.trajectory.duration();
  for (size_t i = 1; i < dense.samples.size(); ++i) {
    plan.length_m += std::hypot(dense.samples[i].x_m - dense.samples[i - 1].x_m, dense.samples[i].y_m - dense.samples[i - 1].y_m);
  }
  plan.planning_time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  return plan;
}

}  // namespace rtgnav::planner
