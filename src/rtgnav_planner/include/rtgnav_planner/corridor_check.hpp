// Whether a new map blocks the rest of a trajectory: a point where the new map puts an
// obstacle within `min_clearance_m` (half the rover's width) and closer, by more than
// `closer_by_m` (a cell), than the map the trajectory was planned on. A trajectory that
// already passed that close when planned (the optimiser's clearance term is a soft
// penalty) is no reason to replan, or every map would trigger one.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "rtgnav_planner/quintic_spline.hpp"
#include "rtgnav_terrain/terrain_grid.hpp"

namespace rtgnav::planner {

struct BlockedPoint {
  Eigen::Vector2d position_m;
  double clearance_m;          // on the new map
  double planned_clearance_m;  // on the map the trajectory was planned on
};

// The first such point from from_s on, sampled every step_s over the part of the trajectory
// on the new map; clearances are planner::clearance_map()s of the two maps.
std::optional<BlockedPoint> first_newly_blocked(const QuinticSpline<3>& trajectory, double from_s,
                                                const terrain::TerrainGrid& clearance_now,
                                                const terrain::TerrainGrid& clearance_planned, double min_clearance_m,
                                                double closer_by_m, double step_s = 0.25);

}  // namespace rtgnav::planner
