#include "planner_map.hpp"

#include "rtgnav_perception/traversability.hpp"

namespace rtgnav_tools {

using namespace rtgnav;

terrain::TerrainGrid planner_map(const terrain::TerrainGrid& truth, const power::RoverParameters& rover,
                                 double resolution_m) {
  terrain::TerrainGrid map = terrain::resampled(truth, resolution_m);
  perception::TraversabilityConfig traversability;
  traversability.tilt_max_deg = rover.limits.tilt_max_deg;
  traversability.step_max_m = rover.limits.step_max_m;
  perception::update_traversability(map, traversability, {0, 0}, {int(map.cols()) - 1, int(map.rows()) - 1});
  return map;
}

terrain::FootprintSampling rover_footprint(const power::RoverParameters& rover) {
  return {rover.footprint_length_m, rover.footprint_width_m};
}

}  // namespace rtgnav_tools
