// TerrainGrid <-> rtgnav_msgs/TerrainMap, for the components that send and receive maps
// (perception, planner, the simulator's prior DEM). MapMetaData's origin is the corner of
// cell (0, 0) where the grid's nodes are cell centres; layers go by name, row-major.
// A separate library (rtgnav_terrain_messages): rtgnav_terrain itself knows no messages.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "builtin_interfaces/msg/time.hpp"
#include "nav_msgs/msg/map_meta_data.hpp"
#include "rtgnav_msgs/msg/terrain_map.hpp"
#include "rtgnav_terrain/terrain_grid.hpp"

namespace rtgnav::terrain {

nav_msgs::msg::MapMetaData map_meta_data(const TerrainGrid& grid, const builtin_interfaces::msg::Time& stamp);

// The named layers (name, unit) of the grid, in that order; frame "map".
rtgnav_msgs::msg::TerrainMap terrain_map_message(const TerrainGrid& grid,
                                                 const std::vector<std::pair<std::string, std::string>>& layers,
                                                 const builtin_interfaces::msg::Time& stamp);

// Every layer of the message; std::invalid_argument when a layer's size does not fit the grid.
TerrainGrid grid_from_message(const rtgnav_msgs::msg::TerrainMap& message);

}  // namespace rtgnav::terrain
