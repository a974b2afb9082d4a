#include "planner_map.hpp"

#include "rtgnav_perception/traversability.hpp"

namespace rtgnav_tools {

using namespace rtgnav;

terrain::TerrainGrid resampled(const terrain::TerrainGrid& truth, double resolution_m) {
  terrain::TerrainGrid map = terrain::TerrainGrid::covering(truth.origin_m(), truth.size_m(), resolution_m);
  for (size_t row = 0; row < map.rows(); ++row) {
    for (size_t col = 0; col < map.cols(); ++col) {
      const Eigen::Vector2d p = map.node_position(col, row);
      map.height_at_node(col, row) = float(truth.height(p.x(), p.y()));
    }
  }
  return map;
}

terrain::TerrainGrid planner_map(const terrain::TerrainGrid& truth, const power::RoverParameters& rover,
                                 double resolution_m) {
  terrain::TerrainGrid map = resampled(truth, resolution_m);
  perception::TraversabilityConfig traversability;
  traversability.tilt_max_deg = rover.limits.tilt_max_deg;
  traversability.step_max_m = rover.limits.step_max_m;
  perception::update_traversability(map, traversability, {0, 0}, {int(map.cols()) - 1, int(map.rows()) - 1});
  return map;
}

terrain::FootprintSampling rover_footprint(const power::RoverParameters& rover) {
  return {rover.footprint_length_m, rover.footprint_width_m, 5, 7};
}

}  // namespace rtgnav_tools
