// The planner's front end: A* over the cells of a terrain map (rtgnav_terrain's grid with
// perception's layers) from the start to the goal. An edge costs its length, plus terrain
// risk (1 - traversability, per metre), plus the energy of the climb (m g dh, in metres of
// flat driving: divided by the rolling-resistance force C0), so the search prefers flatter
// routes when they cost little distance. Its path seeds the back end.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

#include "rtgnav_power/rover_parameters.hpp"
#include "rtgnav_terrain/terrain_grid.hpp"

namespace rtgnav::planner {

// Thrown when no path can be planned; what() names the cause (goal off the map, in an
// obstacle, unreachable, an empty map, ...).
struct PlanningError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct PathSearchConfig {
  double risk_weight = 2.0;      // extra metres per metre at traversability 0+
  double energy_weight = 1.0;    // 1: a climb costs as much as driving on the flat with the same energy
  bool allow_unknown = true;     // unknown cells (NaN traversability) are passable ...
  double unknown_traversability = 0.5;  // ... at this traversability
  const char* traversability_layer = "traversability";
  double inflation_m = 1.0;      // with a clearance map: cells nearer an obstacle are blocked (half the 2 m width)
};

struct SearchPath {
  std::vector<Eigen::Vector2d> points;  // cell centres from start to goal (start and goal exact)
  double length_m = 0;
  double cost = 0;         // in metres-equivalent
  double climb_m = 0;      // total ascent along it
  size_t expanded = 0;     // nodes A* expanded
};

// Throws PlanningError. The grid must hold an elevation and a traversability layer.
// `clearance` (planner::clearance_map of the same grid), if given, blocks cells within
// config.inflation_m of an obstacle — the rover's body must fit, not only its centre.
SearchPath search_path(const terrain::TerrainGrid& map, const power::RoverParameters& rover,
                       const Eigen::Vector2d& start_m, const Eigen::Vector2d& goal_m,
                       const PathSearchConfig& config = {}, const terrain::TerrainGrid* clearance = nullptr);

// Every `spacing_m` along the path (start and goal included): the back end's waypoints.
std::vector<Eigen::Vector2d> resample_path(const std::vector<Eigen::Vector2d>& points, double spacing_m);

}  // namespace rtgnav::planner
