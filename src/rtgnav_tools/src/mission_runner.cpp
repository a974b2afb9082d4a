#include "mission_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "mission_recorder.hpp"
#include "planner_map.hpp"
#include "rtgnav_core/component.hpp"
#include "rtgnav_core/executor.hpp"
#include "rtgnav_terrain/heightmap_io.hpp"

namespace rtgnav_tools {

using namespace rtgnav;

namespace {

// The coarse DEM the planner starts from (what orbital imagery would give): the true terrain
// sampled every resolution_m, as a 16-bit heightmap for perception's prior.* parameters.
std::vector<Parameter> prior_map(const ScenarioWorld& world, const std::string& work_dir) {
  if (world.prior_map_resolution_m <= 0) return {};
  const terrain::TerrainGrid coarse = terrain::resampled(world.terrain.grid, world.prior_map_resolution_m);
  const float lowest = coarse.elevation().minCoeff(), highest = coarse.elevation().maxCoeff();
  const terrain::HeightmapScale scale{std::max(0.01, double(highest - lowest)), double(lowest)};
  const std::string path = work_dir + "/rtgnav_prior_" + world.name + ".png";
  terrain::save_heightmap(coarse, path, scale);
  return {{"prior.heightmap_file", path},
          {"prior.resolution_m", world.prior_map_resolution_m},
          {"prior.height_scale_m", scale.height_scale_m},
          {"prior.offset_m", scale.offset_m}};
}

}  // namespace

NodeOptions sim_time_options(const std::shared_ptr<Context>& context, std::vector<Parameter> parameters) {
  NodeOptions node_options;
  node_options.with_context(context);
  node_options.parameter_overrides = std::move(parameters);
  node_options.append_parameter_override("use_sim_time", true);
  return node_options;
}

std::shared_ptr<Context> mission_context(bool enable_dds, const std::string& log_level) {
  ContextOptions context_options;
  context_options.enable_dds = enable_dds;
  context_options.discovery_range = DiscoveryRange::Localhost;
  const auto context = Context::make(context_options);
  context->logging()->set_default_level(parse_log_level(log_level));
  return context;
}

std::vector<std::shared_ptr<Node>> load_mission_components(const std::string& scenario_path, const ScenarioWorld& world,
                                                           planner::PlannerMode mode,
                                                           const std::shared_ptr<Context>& context,
                                                           const std::string& work_dir) {
  auto options_with = [&](std::vector<Parameter> parameters) { return sim_time_options(context, std::move(parameters)); };
  const auto& rover = world.power.rover;
  const Eigen::Vector2d origin = world.terrain.grid.origin_m(), size = world.terrain.grid.size_m();
  std::vector<Parameter> perception{{"map.origin_m", std::vector<double>{origin.x(), origin.y()}},
                                    {"map.size_m", std::vector<double>{size.x(), size.y()}},
                                    {"traversability.tilt_max_deg", rover.limits.tilt_max_deg},
                                    {"traversability.step_max_m", rover.limits.step_max_m}};
  for (auto& parameter : prior_map(world, work_dir)) perception.push_back(std::move(parameter));
  return {
      load_component("rtgnav_sim::TerrainSimComponent",
                     options_with({{"scenario_file", scenario_path}, {"power_config_file", scenario_path}})),
      load_component("rtgnav_perception::TerrainPerceptionComponent", options_with(perception)),
      load_component("rtgnav_planner::PlannerComponent",
                     options_with({{"power_config_file", scenario_path}, {"mode", std::string(planner::to_string(mode))}})),
      // No solve deadline: sim time stands still during a callback, and a wall-clock
      // deadline would make the run depend on the machine's speed (not deterministic).
      load_component("rtgnav_nmpc::NmpcTrackerComponent",
                     options_with({{"power_config_file", scenario_path},
                                   {"deadline_s", 1.0},
                                   {"mode", std::string(world.power_aware_tracking ? "power_aware" : "paper")}})),
      load_component("rtgnav_power::PowerBudgetComponent", options_with({{"power_config_file", scenario_path}})),
  };
}

MissionLog run_mission(const std::string& scenario_path, const ScenarioWorld& world, planner::PlannerMode mode,
                       const MissionOptions& options) {
  const auto context = mission_context(options.enable_dds, options.log_level);
  const auto nodes = load_mission_components(scenario_path, world, mode, context, options.work_dir);

  MissionLog log;
  MissionRecorder recorder(sim_time_options(context), log);
  DiscreteEventExecutor executor(context, /*publish_clock=*/true);
  for (const auto& node : nodes) executor.add_node(node);
  executor.add_node(recorder.node());

  const auto wall_start = std::chrono::steady_clock::now();
  executor.spin_for(Duration::from_seconds(0.5));  // odometry and a first map before the goal
  recorder.send_goal(world);

  MissionEndings endings(world, options.stuck_after_s, executor.now().seconds());
  const double chunk_s = 0.5;
  while (true) {
    executor.spin_for(Duration::from_seconds(chunk_s));
    const double now_s = executor.now().seconds();
    if (options.real_time_factor > 0) {
      std::this_thread::sleep_until(wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                     std::chrono::duration<double>(now_s / options.real_time_factor)));
    }
    if (options.progress && !log.odometry.empty()) {
      std::fprintf(stderr, "\r%s   ", endings.progress(log, planner::to_string(mode), now_s).c_str());
    }
    if (const auto ending = endings.check(log, now_s)) {
      log.ending = *ending;
      break;
    }
  }
  if (options.progress) std::fprintf(stderr, "\n");
  log.goal_time_s = executor.now().seconds();
  log.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return log;
}

MissionLog watch_mission(const ScenarioWorld& world, const WatchOptions& options) {
  const auto context = Context::make();
  MissionLog log;
  MissionRecorder recorder(sim_time_options(context), log);
  SingleThreadedExecutor executor;
  executor.add_node(recorder.node());
  const auto wall_start = std::chrono::steady_clock::now();
  auto wall_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); };
  auto now_s = [&] { return recorder.node()->now().seconds(); };

  // The graph: a planner to take the goal, odometry, and a clock that runs.
  while (log.odometry.empty() || (options.send_goal && recorder.goal_subscribers() == 0) || now_s() <= 0) {
    if (wall_s() > options.graph_wait_s) {
      throw std::runtime_error("no running graph seen in " + std::to_string(int(options.graph_wait_s)) +
                               " s (odometry: " + (log.odometry.empty() ? "none" : "yes") + ", /goal_pose subscribers: " +
                               std::to_string(recorder.goal_subscribers()) + "): start it with rtgnav launch");
    }
    executor.spin_once(Duration::from_seconds(0.05));
  }
  const double first_s = now_s();
  while (now_s() < first_s + 0.5) executor.spin_once(Duration::from_seconds(0.05));  // a first map, as a mission
  if (options.send_goal) recorder.send_goal(world);

  MissionEndings endings(world, options.stuck_after_s, now_s());
  double next_check_s = now_s() + 0.5, last_sim_s = now_s(), last_advance_wall_s = wall_s();
  while (context->ok()) {
    executor.spin_once(Duration::from_seconds(0.05));
    if (now_s() > last_sim_s) {
      last_sim_s = now_s();
      last_advance_wall_s = wall_s();
    } else if (wall_s() - last_advance_wall_s > options.graph_wait_s) {
      // The graph went away (or its simulator): no clock will end this mission.
      throw std::runtime_error("the graph's /clock stopped at " + std::to_string(last_sim_s) + " s for " +
                               std::to_string(int(options.graph_wait_s)) + " s of wall time");
    }
    if (now_s() < next_check_s) continue;
    next_check_s = now_s() + 0.5;
    if (options.progress && !log.odometry.empty()) {
      std::fprintf(stderr, "\r%s   ", endings.progress(log, options.label, now_s()).c_str());
    }
    if (const auto ending = endings.check(log, now_s())) {
      log.ending = *ending;
      break;
    }
  }
  if (options.progress) std::fprintf(stderr, "\n");
  log.goal_time_s = now_s();
  log.wall_time_s = wall_s();
  return log;
}

}  // namespace rtgnav_tools
