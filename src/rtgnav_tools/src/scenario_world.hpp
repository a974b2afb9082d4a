// The world of a scenario file (../shared/scenario-reference.yaml): its terrain (generated
// from `terrain:` and `scenario.seed`, or a heightmap), the rover and power (rtgnav_power's
// loader), and the mission's start and goal. Unknown keys of `terrain:` and `mission:` are
// errors naming the file and line; the other sections belong to their own readers.
#pragma once

#include <Eigen/Core>
#include <string>

#include "rtgnav_power/power_config.hpp"
#include "rtgnav_terrain/lunar_terrain.hpp"

namespace rtgnav_tools {

struct ScenarioWorld {
  std::string name;
  rtgnav::terrain::LunarTerrain terrain;
  rtgnav::power::PowerConfig power;
  Eigen::Vector3d start{5, 5, 0};   // x, y, yaw
  Eigen::Vector3d goal{50, 45, 0};
  double timeout_s = 900.0;             // mission.timeout_s
  double goal_tolerance_m = 0.3;        // mission.goal_tolerance_m
  double prior_map_resolution_m = 1.0;  // mission.prior_map_resolution_m; 0 (null): no prior map
  bool power_aware_tracking = true;     // nmpc.power_aware
};

// Throws std::runtime_error naming the file, line and key at fault.
ScenarioWorld load_scenario_world(const std::string& path);

}  // namespace rtgnav_tools
