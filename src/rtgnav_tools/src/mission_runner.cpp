#include "mission_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "geometry_msgs/msg/pose_stamped.hpp"
#include "nav_msgs/msg/odometry.hpp"
#include "planner_map.hpp"
#include "rtgnav_core/component.hpp"
#include "rtgnav_core/executor.hpp"
#include "rtgnav_msgs/msg/planner_status.hpp"
#include "rtgnav_msgs/msg/power_sample.hpp"
#include "rtgnav_msgs/msg/power_status.hpp"
#include "rtgnav_msgs/msg/spline_trajectory.hpp"
#include "rtgnav_msgs/msg/tracking_status.hpp"
#include "rtgnav_planner/trajectory_message.hpp"
#include "rtgnav_terrain/heightmap_io.hpp"
#include "rtgnav_terrain/surface_pose.hpp"

namespace rtgnav_tools {

using namespace rtgnav;

namespace {

// The coarse DEM the planner starts from (what orbital imagery would give): the true terrain
// sampled every resolution_m, as a 16-bit heightmap for perception's prior.* parameters.
std::vector<Parameter> prior_map(const ScenarioWorld& world, const std::string& work_dir) {
  if (world.prior_map_resolution_m <= 0) return {};
  const terrain::TerrainGrid coarse = resampled(world.terrain.grid, world.prior_map_resolution_m);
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

MissionLog run_mission(const std::string& scenario_path, const ScenarioWorld& world, planner::PlannerMode mode,
                       const MissionOptions& options) {
  ContextOptions context_options;
  context_options.enable_dds = options.enable_dds;
  context_options.discovery_range = DiscoveryRange::Localhost;
  const auto context = Context::make(context_options);
  context->logging()->set_default_level(parse_log_level(options.log_level));
  auto options_with = [&](std::vector<Parameter> parameters) {
    NodeOptions node_options;
    node_options.with_context(context);
    node_options.parameter_overrides = std::move(parameters);
    node_options.append_parameter_override("use_sim_time", true);
    return node_options;
  };
  const auto& rover = world.power.rover;
  const Eigen::Vector2d origin = world.terrain.grid.origin_m(), size = world.terrain.grid.size_m();
  std::vector<Parameter> perception{{"map.origin_m", std::vector<double>{origin.x(), origin.y()}},
                                    {"map.size_m", std::vector<double>{size.x(), size.y()}},
                                    {"traversability.tilt_max_deg", rover.limits.tilt_max_deg},
                                    {"traversability.step_max_m", rover.limits.step_max_m}};
  for (auto& parameter : prior_map(world, options.work_dir)) perception.push_back(std::move(parameter));
  std::vector<std::shared_ptr<Node>> nodes = {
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

  // The recorder, and the goal.
  MissionLog log;
  auto recorder = std::make_shared<Node>("mission", options_with({}));
  auto odom_sub = recorder->create_subscription<nav_msgs::msg::Odometry>(
      "/odom", SensorDataQoS(), [&](const nav_msgs::msg::Odometry& odom) {
        OdometrySample sample;
        sample.t_s = Time(odom.header().stamp()).seconds();
        const auto& q = odom.pose().pose().orientation();
        const terrain::BodyAngles body = terrain::body_angles(Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()));
        sample.pitch_rad = body.pitch_rad;
        sample.pose = {odom.pose().pose().position().x(), odom.pose().pose().position().y(), body.yaw_rad};
        sample.v_body_m_s = odom.twist().twist().linear().x();
        log.odometry.push_back(sample);
      });
  auto power_sub = recorder->create_subscription<rtgnav_msgs::msg::PowerSample>(
      "/power/measured", QoS(10), [&](const rtgnav_msgs::msg::PowerSample& sample) {
        log.power.push_back({Time(sample.header().stamp()).seconds(), sample.consumed_w()});
      });
  auto status_sub = recorder->create_subscription<rtgnav_msgs::msg::PowerStatus>(
      "/power/status", QoS(10), [&](const rtgnav_msgs::msg::PowerStatus& status) {
        log.battery.push_back({Time(status.header().stamp()).seconds(), status.battery_soc(), status.limit_w()});
      });
  auto trajectory_sub = recorder->create_subscription<rtgnav_msgs::msg::SplineTrajectory>(
      "/trajectory", TransientLocalQoS(1), [&](const rtgnav_msgs::msg::SplineTrajectory& message) {
        try {
          log.trajectories.push_back({recorder->now().seconds(), Time(message.start_time()).seconds(),
                                      message.trajectory_id(), planner::spline_from_message(message)});
        } catch (const std::invalid_argument&) {
          // The tracker refuses it too (and says why): nothing is followed.
        }
      });
  auto planner_sub = recorder->create_subscription<rtgnav_msgs::msg::PlannerStatus>(
      "/planner/status", TransientLocalQoS(1), [&](const rtgnav_msgs::msg::PlannerStatus& status) {
        namespace S = rtgnav_msgs::msg::PlannerStatus_Constants;
        if (status.state() == S::STATE_PLANNED || status.state() == S::STATE_FAILED) {
          log.plans.push_back({Time(status.header().stamp()).seconds(), status.state() == S::STATE_PLANNED,
                               status.planning_time_s(), status.reason()});
        }
      });
  auto tracker_sub = recorder->create_subscription<rtgnav_msgs::msg::TrackingStatus>(
      "/nmpc_tracker/status", QoS(10), [&](const rtgnav_msgs::msg::TrackingStatus& status) {
        log.tracker.push_back({Time(status.header().stamp()).seconds(), int(status.source()), status.power_bias_w(),
                               status.commanded_speed_m_s()});
      });
  auto goal_publisher = recorder->create_publisher<geometry_msgs::msg::PoseStamped>("/goal_pose", TransientLocalQoS(1));

  DiscreteEventExecutor executor(context, /*publish_clock=*/true);
  for (const auto& node : nodes) executor.add_node(node);
  executor.add_node(recorder);

  const auto wall_start = std::chrono::steady_clock::now();
  executor.spin_for(Duration::from_seconds(0.5));  // odometry and a first map before the goal
  geometry_msgs::msg::PoseStamped goal;
  goal.header().frame_id("map");
  goal.header().stamp(executor.now().to_msg());
  goal.pose().position().x(world.goal.x());
  goal.pose().position().y(world.goal.y());
  goal.pose().orientation().z(std::sin(world.goal.z() / 2));
  goal.pose().orientation().w(std::cos(world.goal.z() / 2));
  goal_publisher->publish(goal);

  const double chunk_s = 0.5;
  double best_distance = INFINITY, best_time = executor.now().seconds();
  while (true) {
    executor.spin_for(Duration::from_seconds(chunk_s));
    const double now_s = executor.now().seconds();
    if (options.real_time_factor > 0) {
      std::this_thread::sleep_until(wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                     std::chrono::duration<double>(now_s / options.real_time_factor)));
    }
    if (log.odometry.empty()) continue;
    const OdometrySample& last = log.odometry.back();
    const double distance = (last.pose.head<2>() - world.goal.head<2>()).norm();
    if (options.progress) {
      const double power_w = log.power.empty() ? 0.0 : log.power.back().consumed_w;
      const double soc = log.battery.empty() ? 1.0 : log.battery.back().soc;
      std::fprintf(stderr, "\r%s: t %6.1f s, %6.1f m to go, %6.1f W of %5.1f W, soc %5.1f %%, %zu replans   ",
                   planner::to_string(mode), now_s, distance, power_w,
                   world.power.cap_w(), 100 * soc,
                   log.trajectories.empty() ? 0 : log.trajectories.size() - 1);
    }
    if (distance <= world.goal_tolerance_m && std::abs(last.v_body_m_s) < 0.05) {
      log.ending = MissionEnding::ReachedGoal;
      break;
    }
    if (!log.trajectories.empty()) {  // a planned standstill (a recharging wait) is no lack of progress
      const TrackedTrajectory& active = log.trajectories.back();
      const double t = now_s - active.start_s;
      if (t < active.spline.duration() && active.spline.velocity(std::max(0.0, t)).head<2>().norm() < 1e-3) best_time = now_s;
    }
    if (distance < best_distance - 0.5) {
      best_distance = distance;
      best_time = now_s;
    }
    if (now_s - best_time > options.stuck_after_s) {
      log.ending = MissionEnding::Stuck;
      break;
    }
    if (now_s >= world.timeout_s) {
      log.ending = MissionEnding::Timeout;
      break;
    }
  }
  if (options.progress) std::fprintf(stderr, "\n");
  log.goal_time_s = executor.now().seconds();
  log.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return log;
}

}  // namespace rtgnav_tools
