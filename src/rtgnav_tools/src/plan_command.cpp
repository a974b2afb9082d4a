// rtgnav plan SCENARIO.yaml: plans on the scenario's true terrain (no loop, no DDS) and
// reports the paper's planning metrics per planner mode.
#include "plan_command.hpp"

#include <cstdio>
#include <fstream>

#include "rtgnav_planner/planner.hpp"
#include "planner_map.hpp"
#include "scenario_world.hpp"

namespace rtgnav_tools {

using namespace rtgnav;

int plan_command(const PlanOptions& options) {
  try {
    const ScenarioWorld world = load_scenario_world(options.scenario);
    const terrain::TerrainGrid map = planner_map(world.terrain.grid, world.power.rover);
    const terrain::SurfaceMapper terrain(world.terrain.grid, rover_footprint(world.power.rover));
    std::vector<planner::PlannerMode> modes;
    if (options.planner == "all") {
      modes = {planner::PlannerMode::Energy, planner::PlannerMode::Baseline, planner::PlannerMode::SpeedCap};
    } else {
      modes = {planner::parse_planner_mode(options.planner)};
    }
    planner::PlannerConfig config;
    config.optimizer.solver = planner::parse_solver(options.solver);
    planner::PlanRequest request;
    request.start_pose = world.start;
    request.goal_pose = world.goal;
    if (!options.json) {
      std::printf("%s: %s\n%-9s %9s %9s %10s %10s %9s %10s %8s %8s %8s %9s\n", options.scenario.c_str(), world.name.c_str(),
                  "planner", "p_pmax_w", "limit_w", "plan_ms", "duration_s", "length_m", "energy_wh", "wait_s",
                  "min_soc", "t_lb_s", "dur/t_lb");
    }
    if (options.json) std::printf("[");
    for (size_t i = 0; i < modes.size(); ++i) {
      const planner::Plan plan = planner::plan_trajectory(map, terrain, world.power, request, modes[i], config);
      if (options.json) {
        std::printf("%s{\"planner\": \"%s\", \"p_pmax_w\": %.3f, \"power_limit_w\": %.3f, \"plan_time_ms\": %.2f, "
                    "\"duration_s\": %.3f, \"length_m\": %.3f, \"energy_wh\": %.4f, \"wait_s\": %.1f, \"min_soc\": %.4f, "
                    "\"t_lb_s\": %.3f, \"duration_over_t_lb\": %.4f}",
                    i ? ", " : "", planner::to_string(plan.mode), plan.planned_peak_w, plan.power_limit_w,
                    plan.planning_time_ms, plan.duration_s, plan.length_m, plan.energy_wh, plan.wait_s,
                    plan.min_soc, plan.lower_bound_s, plan.duration_s / plan.lower_bound_s);
      } else {
        std::printf("%-9s %9.2f %9.2f %10.1f %10.2f %9.2f %10.4f %8.1f %8.4f %8.2f %9.3f\n", planner::to_string(plan.mode),
                    plan.planned_peak_w, plan.power_limit_w, plan.planning_time_ms, plan.duration_s, plan.length_m,
                    plan.energy_wh, plan.wait_s, plan.min_soc, plan.lower_bound_s,
                    plan.duration_s / plan.lower_bound_s);
      }
      if (!options.export_csv.empty() && i == 0) {
        std::ofstream csv(options.export_csv);
        if (!csv) throw std::runtime_error("cannot write " + options.export_csv);
        planner::write_csv(csv, planner::evaluate_trajectory(plan.trajectory, terrain, world.power, 100.0).samples);
      }
    }
    if (options.json) std::printf("]\n");
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "rtgnav plan: %s\n", error.what());
    return 1;
  }
}

}  // namespace rtgnav_tools
