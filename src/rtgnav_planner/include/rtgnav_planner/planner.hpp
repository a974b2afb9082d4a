// The planning pipeline: front end (A* on the terrain map) -> waypoints every few metres
// and durations from the power-limited speed -> back end in one of three modes:
//   energy    the paper's: the power penalty, then the dense exactness loop
//   baseline  no power term (jerk + time + terrain risk, the same kinematic limits): what
//             planners without a power term (Xu et al., Li et al.) do
//   speedcap  baseline with v_max lowered until the steepest slope on the route fits the
//             cap at steady speed, then further (by 5 %) until the plan's dense peak does:
//             the naive safe planner
// and the metrics of the result (P_pmax, duration, length, energy, T_lb).
// Energy budget (energy_budget.hpp): where the battery would fall below its reserve, the
// plan stops at the foot of the descent into it and waits there (at rest, charging with
// P_avail - P_base) long enough to stay above the reserve; if the sources cannot even
// cover the base load, or the battery cannot hold the energy the route needs, that is a
// PlanningError saying so.
#pragma once

#include <string>
#include <vector>

#include "rtgnav_planner/path_search.hpp"
#include "rtgnav_planner/trajectory_evaluation.hpp"
#include "rtgnav_planner/trajectory_optimizer.hpp"

namespace rtgnav::planner {

enum class PlannerMode { Energy, Baseline, SpeedCap };
PlannerMode parse_planner_mode(const std::string& text);  // "energy" | "baseline" | "speedcap"
const char* to_string(PlannerMode mode);

struct PlannerConfig {
  PathSearchConfig search;
  OptimizerConfig optimizer;
  double waypoint_spacing_m = 3.0;
};

struct PlanRequest {
  Eigen::Vector3d start_pose{0, 0, 0};      // x, y, yaw
  Eigen::Vector3d start_velocity{0, 0, 0};  // projected xdot, ydot, yaw rate
  Eigen::Vector3d start_acceleration{0, 0, 0};  // xddot, yddot, yaw acceleration
  Eigen::Vector3d goal_pose{0, 0, 0};       // reached at rest
};

struct Plan {
  PlannerMode mode = PlannerMode::Energy;
  QuinticSpline<3> trajectory;     // the drive and its recharging waits (constant pieces)
  std::vector<bool> piece_is_wait;  // per piece of `trajectory`
  SearchPath path;
  double planned_peak_w = 0;       // P_pmax: dense (100 Hz) peak of P_cons
  double power_limit_w = 0;
  double duration_s = 0;           // driving: trajectory.duration() - wait_s
  double length_m = 0, energy_wh = 0;  // energy_wh: consumed over the whole trajectory, waits included
  double lower_bound_s = 0;        // T_lb along the path the trajectory drives
  double wait_s = 0;               // standing still to recharge, all waits together
  double min_soc = 1;              // lowest state of charge along the plan
  double planning_time_ms = 0;
  int exactness_rounds = 0;
};

// Throws PlanningError naming the cause (see search_path), or for a cap below the base load.
// `clearance`: planner::clearance_map(map) when the caller already has it (else computed).
Plan plan_trajectory(const terrain::TerrainGrid& map, const terrain::SurfaceMapper& terrain,
                     const power::PowerConfig& power, const PlanRequest& request, PlannerMode mode,
                     const PlannerConfig& config = {}, const terrain::TerrainGrid* clearance = nullptr);

}  // namespace rtgnav::planner
