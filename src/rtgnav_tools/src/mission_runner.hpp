// A mission: the component graph composed in one process — terrain_sim, terrain_perception,
// planner, nmpc_tracker, power_budget, each loaded by class name with its parameters from
// the scenario — on the discrete-event executor (deterministic, as fast as the CPU
// allows). It sends the scenario's goal on /goal_pose and runs until the rover stops
// within the goal tolerance, the timeout passes, or it makes no progress for stuck_after_s;
// a `mission` node records what the evaluator needs.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rtgnav_core/context.hpp"
#include "rtgnav_core/node.hpp"

#include "mission_log.hpp"
#include "rtgnav_planner/planner.hpp"
#include "scenario_world.hpp"

namespace rtgnav_tools {

struct MissionOptions {
  bool progress = false;          // a live line on stderr (for a terminal)
  double stuck_after_s = 60.0;    // no 0.5 m of progress towards the goal for this long: stuck
  double real_time_factor = 0.0;  // 0: as fast as possible; 1: real time
  bool enable_dds = false;        // true: also on DDS (localhost), for ROS 2 tools to watch
  std::string work_dir = "/tmp";  // where the coarse prior DEM is written for perception
  std::string log_level = "warn"; // the components' log level (debug, info, warn, error, fatal)
};

// The mission's context: DDS only when asked (localhost), the components' log level.
std::shared_ptr<rtgnav::Context> mission_context(bool enable_dds, const std::string& log_level);
// Node options on `context` with simulated time and these parameters.
rtgnav::NodeOptions sim_time_options(const std::shared_ptr<rtgnav::Context>& context,
                                     std::vector<rtgnav::Parameter> parameters = {});
// The five components of a mission on `context`, configured from the scenario (the coarse
// prior DEM written to work_dir). Throws std::runtime_error as run_mission.
std::vector<std::shared_ptr<rtgnav::Node>> load_mission_components(const std::string& scenario_path,
                                                                   const ScenarioWorld& world,
                                                                   rtgnav::planner::PlannerMode mode,
                                                                   const std::shared_ptr<rtgnav::Context>& context,
                                                                   const std::string& work_dir);

// Throws std::runtime_error (a component that fails to load or to configure, a prior map
// that cannot be written) before the simulation starts.
MissionLog run_mission(const std::string& scenario_path, const ScenarioWorld& world, rtgnav::planner::PlannerMode mode,
                       const MissionOptions& options);

struct WatchOptions {
  bool progress = false;
  double stuck_after_s = 60.0;
  bool send_goal = true;          // false: someone else sends it (rtgnav topic pub /goal_pose ...)
  double graph_wait_s = 60.0;     // longest wall time to wait for the planner and odometry,
                                  // and for /clock to move on once it ran
  std::string label = "energy";   // for the progress line
};

// A mission whose components run elsewhere (rtgnav launch, one process or many): the
// `mission` node joins the graph over DDS, follows /clock, sends the scenario's goal once
// a planner subscribes to /goal_pose and odometry flows, and records until an ending.
// Throws std::runtime_error when no graph shows up within graph_wait_s, or its clock
// stands still that long (the graph went away).
MissionLog watch_mission(const ScenarioWorld& world, const WatchOptions& options);

}  // namespace rtgnav_tools
