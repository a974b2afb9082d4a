// Exact ray casting against a terrain grid's bilinear surface, accelerated by a maximum
// mipmap (Tevs, Ihrke, Seidel 2008): level 0 holds each cell's highest corner (the bilinear
// patch never rises above it), level k the maximum over 2^k x 2^k cells. A ray skips every
// block it passes above, descends where it might touch, and in a level-0 cell solves the
// quadratic of ray height minus patch height for the first root — no march, no bisection.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rtgnav_terrain/terrain_grid.hpp"

namespace rtgnav::sim {

class HeightfieldRayCaster {
 public:
  explicit HeightfieldRayCaster(const terrain::TerrainGrid& grid);

  // Distance along the unit `direction` from `origin` to the first point of the surface,
  // or a negative value when there is none within max_range_m or before the ray leaves the
  // grid, or when the origin is at or below the surface.
  double cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range_m) const;

 private:
  // First s in [s_begin, s_end] where the ray meets the patch of level-0 cell (col, row), or < 0.
  double intersect_cell(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, long col, long row,
                        double s_begin, double s_end) const;

  const terrain::Layer& elevation_;
  Eigen::Vector2d origin_m_;
  double resolution_m_;
  long cells_x_, cells_y_;             // level-0 cells: one fewer than nodes a side
  std::vector<terrain::Layer> max_m_;  // max_m_[k](row, col): highest node over block (col, row) of level k
};

}  // namespace rtgnav::sim
