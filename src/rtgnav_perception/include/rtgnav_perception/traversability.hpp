// Traversability of a 2.5D elevation grid, cell by cell over a window of the rover's
// footprint scale: plane fit -> slope, roughness (RMS residual of the fit), step (range of
// the residuals: a ledge or boulder, not the slope itself), and a cost in [0, 1]. Hard
// obstacles: slope above the rover's tilt limit or a step above its clearance. A cell
// without a return of its own (between LiDAR rings) is judged from its window; one whose
// window holds fewer than min_cells_for_fit known cells stays unknown (NaN).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rtgnav_terrain/terrain_grid.hpp"

namespace rtgnav::perception {

struct TraversabilityConfig {
  double window_radius_m = 0.4;    // what every table was measured with (README "Perception": 0.6 m tried)
  int min_cells_for_fit = 5;       // fewer known cells in the window: unknown
  double tilt_max_deg = 25.0;      // rover.limits.tilt_max_deg: a hard obstacle above
  double step_max_m = 0.25;        // rover.limits.step_max_m (wheel radius scale): a hard obstacle above
  double roughness_max_m = 0.1;    // roughness at which its part of the cost saturates
  double slope_weight = 0.5, step_weight = 0.3, roughness_weight = 0.2;  // sum to 1
};

// Layer names (units: rad, m, m, cost 1 = free .. 0 = impassable, 0/1).
inline constexpr const char* kSlope = "slope";
inline constexpr const char* kRoughness = "roughness";
inline constexpr const char* kStep = "step";
inline constexpr const char* kTraversability = "traversability";
inline constexpr const char* kObserved = "observed";
inline constexpr const char* kNormalX = "normal_x";  // the fitted surface normal's x and y (z = sqrt(1 - x^2 - y^2))
inline constexpr const char* kNormalY = "normal_y";

// The fit's disc in cells: floor(window_radius_m / resolution), at least 1 (the cells within
// that many of the centre, by Euclidean distance in cells).
int window_reach_cells(const terrain::TerrainGrid& grid, const TraversabilityConfig& config);

// Adds the layers if missing and recomputes them for cells in [min, max] (inclusive node
// indices, clamped to the grid). Elevation NaN = unknown.
void update_traversability(terrain::TerrainGrid& grid, const TraversabilityConfig& config,
                           Eigen::Vector2i min_cell, Eigen::Vector2i max_cell);
// The same for the cells whose window holds one of `changed` (cells whose elevation
// changed): the incremental update after a scan.
void update_traversability_around(terrain::TerrainGrid& grid, const TraversabilityConfig& config,
                                  const std::vector<Eigen::Vector2i>& changed);

}  // namespace rtgnav::perception
