// The clearance map: for every cell of a terrain map, the Euclidean distance to the nearest
// hard obstacle (traversability 0), by the exact linear-time squared distance transform of
// Felzenszwalb and Huttenlocher, run over rows then columns. It is returned as a
// TerrainGrid whose elevation layer is the distance [m], so TerrainGrid::sample gives the
// bilinear distance and its gradient anywhere.
#pragma once

#include "rtgnav_terrain/terrain_grid.hpp"

namespace rtgnav::planner {

// Cells with traversability <= obstacle_below are obstacles; with no obstacle at all every
// distance is `cap_m`. Distances are capped at cap_m.
terrain::TerrainGrid clearance_map(const terrain::TerrainGrid& map, double cap_m = 10.0, float obstacle_below = 0.0f,
                                   const char* traversability_layer = "traversability");

}  // namespace rtgnav::planner
