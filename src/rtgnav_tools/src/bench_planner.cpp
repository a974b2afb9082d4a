// rtgnav bench planner: planning time (energy mode) against route length on generated
// lunar terrains, several seeds per length, one thread.
#include "bench_planner.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

#include "rtgnav_planner/planner.hpp"
#include "rtgnav_terrain/lunar_terrain.hpp"
#include "planner_map.hpp"
#include "statistics.hpp"

namespace rtgnav_tools {

using namespace rtgnav;

int bench_planner(bool json, int trials, const std::string& solver) {
  planner::PlannerConfig config;
  config.optimizer.solver = planner::parse_solver(solver);
  const std::vector<double> lengths_m = {12.0, 25.0, 50.0, 100.0};
  const power::PowerConfig power;
  std::map<double, std::vector<double>> times_ms, ratios;
  for (const double length : lengths_m) {
    for (int trial = 0; trial < trials; ++trial) {
      terrain::LunarTerrainParameters p;
      p.size_m = {length + 10.0, 30.0};
      p.seed = uint64_t(100 + trial);
      p.hills.count = int(length / 15) + 1;
      p.craters.count = int(length / 8) + 1;
      p.rocks.count = int(length * 1.5);
      const Eigen::Vector3d start(5, 15, 0), goal(5 + length, 15, 0);
      p.keep_clear = {{start.head<2>(), 3.0}, {goal.head<2>(), 3.0}};
      const auto world = terrain::generate_lunar_terrain(p);
      const terrain::TerrainGrid map = planner_map(world.grid, power.rover);  // as `rtgnav plan` does
      const terrain::SurfaceMapper terrain(world.grid, rover_footprint(power.rover));
      planner::PlanRequest request;
      request.start_pose = start;
      request.goal_pose = goal;
      try {
        const auto plan = planner::plan_trajectory(map, terrain, power, request, planner::PlannerMode::Energy, config);
        times_ms[length].push_back(plan.planning_time_ms);
        ratios[length].push_back(plan.duration_s / plan.lower_bound_s);
      } catch (const std::exception& error) {
        // On its own line, after the progress line it interrupts; the generator's seed.
        std::fprintf(stderr, "%sroute %.0f m, seed %llu: %s\n", json ? "" : "\n", length,
                     static_cast<unsigned long long>(p.seed), error.what());
      }
      if (!json) std::fprintf(stderr, "\rroute %.0f m: trial %d/%d", length, trial + 1, trials);
    }
    if (!json) std::fprintf(stderr, "\n");
  }
  auto percentile = [](const std::vector<double>& values, double q) {
    return values.empty() ? 0.0 : rtgnav_tools::percentile(values, q);  // a length with no plan: 0
  };
  if (json) {
    std::printf("{\"trials\": %d", trials);
    for (const double length : lengths_m) {
      std::printf(", \"route_%.0fm_median_ms\": %.2f, \"route_%.0fm_p90_ms\": %.2f, \"route_%.0fm_duration_over_t_lb\": %.4f",
                  length, percentile(times_ms[length], 0.5), length, percentile(times_ms[length], 0.9), length,
                  percentile(ratios[length], 0.5));
    }
    std::printf("}\n");
  } else {
    std::printf("planner (energy mode), %d generated terrains per route length\n", trials);
    std::printf("%-10s %10s %10s %16s %8s\n", "route_m", "median_ms", "p90_ms", "duration/T_lb", "plans");
    for (const double length : lengths_m) {
      std::printf("%-10.0f %10.1f %10.1f %16.3f %8zu\n", length, percentile(times_ms[length], 0.5),
                  percentile(times_ms[length], 0.9), percentile(ratios[length], 0.5), times_ms[length].size());
    }
  }
  return 0;
}

}  // namespace rtgnav_tools
