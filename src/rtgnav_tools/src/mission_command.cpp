// rtgnav mission SCENARIO.yaml: the composed loop per planner, the evaluator's metrics as
// a table (with the paper's Table I beside it for --planner all) or JSON, and --out files.
#include "mission_command.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <vector>

#include "mission_evaluator.hpp"
#include "mission_runner.hpp"
#include "planner_map.hpp"
#include "report_command.hpp"
#include "rtgnav_planner/trajectory_evaluation.hpp"

namespace rtgnav_tools {

using namespace rtgnav;

namespace {

// The time series of one run, a row per odometry sample: pose, speed, the reference it was
// tracking and the errors, the planned P_cons there (the tracked trajectory on the true
// terrain), the measured power, the cap and the state of charge.
void write_series(const std::string& path, const MissionLog& log, const terrain::SurfaceMapper& truth,
                  const power::PowerConfig& power) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "t,x,y,yaw,pitch,v_body,x_ref,y_ref,yaw_ref,v_ref,lateral_error_m,speed_error_m_s,planned_power_w,"
         "measured_power_w,cap_w,soc,tracker_source,power_bias_w,commanded_speed_m_s\n";
  std::map<const TrackedTrajectory*, planner::TrajectoryEvaluation> planned;  // 100 Hz, once per trajectory
  const double cap_w = power.cap_w();
  size_t power_index = 0, battery_index = 0, tracker_index = 0;
  for (const auto& odom : log.odometry) {
    while (power_index + 1 < log.power.size() && log.power[power_index + 1].t_s <= odom.t_s) ++power_index;
    while (battery_index + 1 < log.battery.size() && log.battery[battery_index + 1].t_s <= odom.t_s) ++battery_index;
    while (tracker_index + 1 < log.tracker.size() && log.tracker[tracker_index + 1].t_s <= odom.t_s) ++tracker_index;
    const TrackingSample sample = tracking_sample(log, odom);
    double planned_w = NAN;
    Eigen::Vector3d ref = Eigen::Vector3d::Constant(NAN);
    if (sample.trajectory) {
      auto found = planned.find(sample.trajectory);
      if (found == planned.end()) {
        found = planned.emplace(sample.trajectory, planner::evaluate_trajectory(sample.trajectory->spline, truth, power,
                                                                                100.0, sample.trajectory->start_s)).first;
      }
      const auto& samples = found->second.samples;
      planned_w = samples[std::min(samples.size() - 1, size_t(std::lround(sample.t_in_trajectory_s * 100.0)))].p_cons_w;
      ref = sample.reference;
    }
    const double nan = NAN;
    out << odom.t_s << ',' << odom.pose.x() << ',' << odom.pose.y() << ',' << odom.pose.z() << ',' << odom.pitch_rad
        << ',' << odom.v_body_m_s << ',' << ref.x() << ',' << ref.y() << ',' << ref.z() << ','
        << (sample.trajectory ? sample.v_ref_m_s : nan) << ',' << (sample.trajectory ? sample.lateral_error_m : nan)
        << ',' << (sample.trajectory ? sample.speed_error_m_s : nan) << ',' << planned_w << ','
        << (log.power.empty() ? nan : log.power[power_index].consumed_w) << ',' << cap_w << ','
        << (log.battery.empty() ? nan : log.battery[battery_index].soc) << ','
        << (log.tracker.empty() ? -1 : log.tracker[tracker_index].source) << ','
        << (log.tracker.empty() ? nan : log.tracker[tracker_index].power_bias_w) << ','
        << (log.tracker.empty() ? nan : log.tracker[tracker_index].commanded_speed_m_s) << '\n';
  }
}

// The true terrain every 0.25 m for the plots: a comment line with the origin and spacing,
// then one row of heights per y.
void write_terrain(const std::string& path, const terrain::TerrainGrid& grid, const Eigen::Vector3d& start,
                   const Eigen::Vector3d& goal) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  const double step = 0.25;
  const Eigen::Vector2d size = grid.size_m();
  const int cols = int(size.x() / step) + 1, rows = int(size.y() / step) + 1;
  out << "# origin_x " << grid.origin_m().x() << " origin_y " << grid.origin_m().y() << " step " << step << " start_x "
      << start.x() << " start_y " << start.y() << " goal_x " << goal.x() << " goal_y " << goal.y() << '\n';
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < cols; ++col) {
      out << (col ? "," : "") << grid.height(grid.origin_m().x() + col * step, grid.origin_m().y() + row * step);
    }
    out << '\n';
  }
}

// Table or JSON on stdout, metrics.json, <planner>.csv and the plots under --out; the exit
// code: 0, or 3 when a run ended without reaching the goal.
int report(const MissionCommandOptions& options, const ScenarioWorld& world,
           const std::vector<std::pair<MissionMetrics, MissionLog>>& runs) {
  const terrain::SurfaceMapper truth(world.terrain.grid, rover_footprint(world.power.rover));
  std::vector<MissionMetrics> results;
  for (const auto& [metrics, log] : runs) {
    if (!options.out_dir.empty()) write_series(options.out_dir + "/" + metrics.planner + ".csv", log, truth, world.power);
    results.push_back(metrics);
  }
  std::string json = results.size() == 1 ? to_json(results[0]) : "[";
  if (results.size() > 1) {
    for (size_t i = 0; i < results.size(); ++i) json += (i ? ", " : "") + to_json(results[i]);
    json += "]";
  }
  if (!options.out_dir.empty()) std::ofstream(options.out_dir + "/metrics.json") << json << '\n';
  if (options.json) {
    std::printf("%s\n", json.c_str());
  } else {
    std::printf("%s: %s\n%-9s %8s %9s %9s %8s %9s %8s %10s %9s %8s %8s %8s %9s\n", options.scenario.c_str(),
                world.name.c_str(), "planner", "reached", "P_pmax_W", "P_tmax_W", "e_y_m", "e_vx_m/s", "plan_ms",
                "duration_s", "energy_Wh", "viol_s", "min_soc", "replans", "sim/wall");
    for (const auto& m : results) {
      std::printf("%-9s %8s %9.2f %9.2f %8.3f %9.3f %8.1f %10.1f %9.3f %8.2f %8.3f %8d %9.1f\n", m.planner.c_str(),
                  m.reached_goal ? "yes" : m.ending.c_str(), m.p_pmax_w, m.p_tmax_w, m.e_y_rms_m, m.e_vx_rms_m_s,
                  m.plan_time_ms, m.duration_s, m.energy_wh, m.violation_s, m.min_soc, m.replans,
                  m.sim_time_s / std::max(1e-9, m.wall_time_s));
    }
    if (results.size() > 1) {
      std::printf("the paper's Table I: energy P_pmax 198.9 W, P_tmax 202.52 W, e_y 0.10 m, e_vx 0.05 m/s; "
                  "Xu et al. P_pmax 235.8 W, Li et al. 234.7 W\n");
    }
  }
  if (!options.out_dir.empty() && report_command(options.out_dir) != 0) {
    std::fprintf(stderr, "rtgnav mission: the plots were not drawn (see above); the data is in %s\n", options.out_dir.c_str());
  }
  bool all_reached = true;
  for (const auto& m : results) all_reached = all_reached && m.reached_goal;
  return all_reached ? 0 : 3;  // 3: a run ended without reaching the goal
}

// The scenario, and --out's directory with the terrain for the plots: every error before
// any run starts.
ScenarioWorld prepare(const MissionCommandOptions& options) {
  ScenarioWorld world = load_scenario_world(options.scenario);
  if (!options.out_dir.empty()) {
    std::filesystem::create_directories(options.out_dir);
    write_terrain(options.out_dir + "/terrain.csv", world.terrain.grid, world.start, world.goal);
  }
  return world;
}

}  // namespace

int mission_command(const MissionCommandOptions& options) {
  try {
    const ScenarioWorld world = prepare(options);
    std::vector<planner::PlannerMode> modes;
    if (options.planner == "all") {
      modes = {planner::PlannerMode::Energy, planner::PlannerMode::Baseline, planner::PlannerMode::SpeedCap};
    } else {
      modes = {planner::parse_planner_mode(options.planner)};
    }
    const terrain::SurfaceMapper truth(world.terrain.grid, rover_footprint(world.power.rover));
    MissionOptions run;
    run.progress = !options.json && isatty(STDERR_FILENO);
    run.real_time_factor = options.real_time_factor;
    run.enable_dds = options.dds;
    run.log_level = options.log_level;
    run.work_dir = options.out_dir.empty() ? std::filesystem::temp_directory_path().string() : options.out_dir;
    std::vector<std::pair<MissionMetrics, MissionLog>> runs;
    for (const auto mode : modes) {
      MissionLog log = run_mission(options.scenario, world, mode, run);
      MissionMetrics metrics = evaluate_mission(log, truth, world.power);
      metrics.planner = planner::to_string(mode);
      runs.emplace_back(std::move(metrics), std::move(log));
    }
    return report(options, world, runs);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "rtgnav mission: %s\n", error.what());
    return 1;
  }
}

int evaluate_command(const MissionCommandOptions& options, const WatchOptions& watch) {
  try {
    const ScenarioWorld world = prepare(options);
    const terrain::SurfaceMapper truth(world.terrain.grid, rover_footprint(world.power.rover));
    WatchOptions run = watch;
    run.progress = !options.json && isatty(STDERR_FILENO);
    run.label = options.planner;
    MissionLog log = watch_mission(world, run);
    MissionMetrics metrics = evaluate_mission(log, truth, world.power);
    metrics.planner = options.planner;
    std::vector<std::pair<MissionMetrics, MissionLog>> runs;
    runs.emplace_back(std::move(metrics), std::move(log));
    return report(options, world, runs);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "rtgnav evaluate: %s\n", error.what());
    return 1;
  }
}

}  // namespace rtgnav_tools
