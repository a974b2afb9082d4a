// What the tools plan on: the true terrain resampled to the planner's map with its
// traversability from the rover's own tilt and step limits (the thresholds perception
// uses), and the rover's footprint for the surface mapper. One definition, so
// `rtgnav plan` and `rtgnav bench planner` plan on the same model.
#pragma once

#include "rtgnav_power/rover_parameters.hpp"
#include "rtgnav_terrain/surface_pose.hpp"
#include "rtgnav_terrain/terrain_grid.hpp"

namespace rtgnav_tools {

rtgnav::terrain::TerrainGrid planner_map(const rtgnav::terrain::TerrainGrid& truth,
                                         const rtgnav::power::RoverParameters& rover, double resolution_m = 0.2);

rtgnav::terrain::FootprintSampling rover_footprint(const rtgnav::power::RoverParameters& rover);

}  // namespace rtgnav_tools
