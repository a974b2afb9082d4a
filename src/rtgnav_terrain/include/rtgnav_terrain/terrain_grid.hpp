// A terrain grid: heights at the nodes of a regular grid, bilinear in between, with named
// float layers (elevation plus derived ones: slope, roughness, step, traversability, ...)
// laid out as rtgnav_msgs/TerrainMap's: row-major, rows along y, columns along x,
// node (col, row) at origin + (col, row) * resolution. Pure: Eigen only.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace rtgnav::terrain {

using Layer = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;  // (rows, cols)

struct HeightSample {
  double height_m = 0;
  double dh_dx = 0;  // analytic gradient of the bilinear surface (one-sided on cell edges)
  double dh_dy = 0;
};

class TerrainGrid {
 public:
  static constexpr const char* kElevation = "elevation";

  TerrainGrid() = default;
  // cols x rows nodes; throws std::invalid_argument for resolution <= 0 or fewer than 2 nodes a side.
  TerrainGrid(const Eigen::Vector2d& origin_m, double resolution_m, size_t cols, size_t rows);
  // The grid covering [origin, origin + size] at resolution (the scenario's size_m).
  static TerrainGrid covering(const Eigen::Vector2d& origin_m, const Eigen::Vector2d& size_m, double resolution_m);

  const Eigen::Vector2d& origin_m() const { return origin_m_; }
  double resolution_m() const { return resolution_m_; }
  size_t cols() const { return cols_; }
  size_t rows() const { return rows_; }
  Eigen::Vector2d size_m() const;  // extent covered by the nodes
  Eigen::Vector2d node_position(size_t col, size_t row) const;
  bool contains(double x_m, double y_m) const;

  Layer& elevation() { return layers_.at(kElevation); }
  const Layer& elevation() const { return layers_.at(kElevation); }
  float& height_at_node(size_t col, size_t row) { return elevation()(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(col)); }
  float height_at_node(size_t col, size_t row) const { return elevation()(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(col)); }

  // Bilinear height and gradient; points outside the grid take the nearest edge's value
  // (and a zero gradient across it).
  double height(double x_m, double y_m) const { return sample(x_m, y_m).height_m; }
  HeightSample sample(double x_m, double y_m) const { return sample(elevation(), x_m, y_m); }
  // The same for a layer of this grid's shape, looked up once by callers in hot loops
  // (a layer lookup is a string-keyed map search).
  HeightSample sample(const Layer& layer, double x_m, double y_m) const;

  // Named layers over the same grid.
  Layer& add_layer(const std::string& name, float fill = 0.0f);
  bool has_layer(const std::string& name) const { return layers_.count(name) > 0; }
  Layer& layer(const std::string& name);
  const Layer& layer(const std::string& name) const;
  std::vector<std::string> layer_names() const;

 private:
  Eigen::Vector2d origin_m_ = Eigen::Vector2d::Zero();
  double resolution_m_ = 1.0;
  size_t cols_ = 0, rows_ = 0;
  std::map<std::string, Layer> layers_;
};

// The grid's elevation sampled (bilinearly) on a grid of another resolution over the same
// extent: a coarse prior DEM from the true terrain, or the planner's map.
TerrainGrid resampled(const TerrainGrid& grid, double resolution_m);

}  // namespace rtgnav::terrain
