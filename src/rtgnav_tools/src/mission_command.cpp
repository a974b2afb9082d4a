// rtgnav mission SCENARIO.yaml: the composed loop per planner, the evaluator's metrics as
// a table (with the paper's Table I beside it for --planner all) or JSON, and --out files.
#include "mission_command.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "mission_evaluator.hpp"
#include "mission_runner.hpp"
#include "planner_map.hpp"

namespace rtgnav_tools {

using namespace rtgnav;

namespace {

// The time series of one run: odometry with the reference it was tracking, and power.
void write_series(const std::string& path, const MissionLog& log) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "t,x,y,yaw,pitch,v_body,x_ref,y_ref,yaw_ref,v_ref,measured_power_w,soc\n";
  size_t power = 0, battery = 0;
  const TrackedTrajectory* active = nullptr;
  size_t next_trajectory = 0;
  for (const auto& odom : log.odometry) {
    while (next_trajectory < log.trajectories.size() && log.trajectories[next_trajectory].received_s <= odom.t_s) {
      active = &log.trajectories[next_trajectory++];
    }
    while (power + 1 < log.power.size() && log.power[power + 1].t_s <= odom.t_s) ++power;
    while (battery + 1 < log.battery.size() && log.battery[battery + 1].t_s <= odom.t_s) ++battery;
    Eigen::Vector3d ref = Eigen::Vector3d::Constant(NAN);
    double v_ref = NAN;
    if (active && odom.t_s >= active->start_s) {
      const double t = odom.t_s - active->start_s;
      ref = active->spline.position(t);
      const Eigen::Vector3d v = t < active->spline.duration() ? active->spline.velocity(t) : Eigen::Vector3d::Zero();
      v_ref = std::hypot(v.x(), v.y());
    }
    out << odom.t_s << ',' << odom.pose.x() << ',' << odom.pose.y() << ',' << odom.pose.z() << ',' << odom.pitch_rad << ',' << odom.v_body_m_s
        << ',' << ref.x() << ',' << ref.y() << ',' << ref.z() << ',' << v_ref << ','
        << (log.power.empty() ? NAN : log.power[power].consumed_w) << ','
        << (log.battery.empty() ? NAN : log.battery[battery].soc) << '\n';
  }
}

}  // namespace

int mission_command(const MissionCommandOptions& options) {
  try {
    const ScenarioWorld world = load_scenario_world(options.scenario);  // every error before the simulation
    std::vector<planner::PlannerMode> modes;
    if (options.planner == "all") {
      modes = {planner::PlannerMode::Energy, planner::PlannerMode::Baseline, planner::PlannerMode::SpeedCap};
    } else {
      modes = {planner::parse_planner_mode(options.planner)};
    }
    if (!options.out_dir.empty()) std::filesystem::create_directories(options.out_dir);
    const terrain::SurfaceMapper truth(world.terrain.grid, rover_footprint(world.power.rover));
    MissionOptions run;
    run.progress = !options.json && isatty(STDERR_FILENO);
    run.real_time_factor = options.real_time_factor;
    run.enable_dds = options.dds;
    run.work_dir = options.out_dir.empty() ? std::filesystem::temp_directory_path().string() : options.out_dir;
    std::vector<MissionMetrics> results;
    for (const auto mode : modes) {
      const MissionLog log = run_mission(options.scenario, world, mode, run);
      MissionMetrics metrics = evaluate_mission(log, truth, world.power);
      metrics.planner = planner::to_string(mode);
      if (!options.out_dir.empty()) write_series(options.out_dir + "/" + metrics.planner + ".csv", log);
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
    bool all_reached = true;
    for (const auto& m : results) all_reached = all_reached && m.reached_goal;
    return all_reached ? 0 : 3;  // 3: a run ended without reaching the goal
  } catch (const std::exception& error) {
    std::fprintf(stderr, "rtgnav mission: %s\n", error.what());
    return 1;
  }
}

}  // namespace rtgnav_tools
