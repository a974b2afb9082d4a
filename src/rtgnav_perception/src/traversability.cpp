#include "rtgnav_perception/traversability.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace rtgnav::perception {

namespace {

void ensure_layers(terrain::TerrainGrid& grid) {
  for (const char* name : {kSlope, kRoughness, kStep, kTraversability, kNormalX, kNormalY}) {
    if (!grid.has_layer(name)) grid.add_layer(name, std::numeric_limits<float>::quiet_NaN());
  }
}

// Calls evaluate(row, col) for every cell of [min, max] (clamped), each once.
template <typename Evaluate>
void for_cells(const terrain::TerrainGrid& grid, Eigen::Vector2i min_cell, Eigen::Vector2i max_cell, Evaluate&& evaluate) {
  for (int row = std::max(0, min_cell.y()); row <= std::min(int(grid.rows()) - 1, max_cell.y()); ++row) {
    for (int col = std::max(0, min_cell.x()); col <= std::min(int(grid.cols()) - 1, max_cell.x()); ++col) {
      evaluate(row, col);
    }
  }
}

// The layers one evaluation reads and writes, looked up once per update.
struct Layers {
  explicit Layers(terrain::TerrainGrid& grid)
      : z(grid.elevation()), slope(grid.layer(kSlope)), roughness(grid.layer(kRoughness)), step(grid.layer(kStep)),
        traversable(grid.layer(kTraversability)), normal_x(grid.layer(kNormalX)), normal_y(grid.layer(kNormalY)) {}
  const terrain::Layer& z;
  terrain::Layer &slope, &roughness, &step, &traversable, &normal_x, &normal_y;
};

void evaluate_cell(const terrain::TerrainGrid& grid, Layers& layers, const TraversabilityConfig& config, int row,
                   int col) {
  const terrain::Layer& z = layers.z;
  terrain::Layer& slope = layers.slope;
  terrain::Layer& roughness = layers.roughness;
  terrain::Layer& step = layers.step;
  terrain::Layer& traversable = layers.traversable;
  terrain::Layer& normal_x = layers.normal_x;
  terrain::Layer& normal_y = layers.normal_y;
  const int cols = int(grid.cols()), rows = int(grid.rows());
  const int reach = window_reach_cells(grid, config);
  const double res = grid.resolution_m();
  const double tilt_max = config.tilt_max_deg * M_PI / 180.0;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // A cell between LiDAR rings may have no return of its own; its known neighbours in
  // the window still say what the ground there is like (below: at least min_cells_for_fit).
  // Least squares plane z = a + b dx + c dy over the known cells of the window.
  Eigen::Matrix3d normal_matrix = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  int known = 0;
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      const int r = row + dr, c = col + dc;
      if (r < 0 || c < 0 || r >= rows || c >= cols || dr * dr + dc * dc > reach * reach) continue;
      const double h = z(r, c);
      if (std::isnan(h)) continue;
      const Eigen::Vector3d basis(1.0, dc * res, dr * res);
      normal_matrix += basis * basis.transpose();
      rhs += basis * h;
      ++known;
    }
  }
  if (known < config.min_cells_for_fit) {
    slope(row, col) = roughness(row, col) = step(row, col) = traversable(row, col) = nan;
    normal_x(row, col) = normal_y(row, col) = nan;
    return;
  }
  const Eigen::Vector3d plane = normal_matrix.ldlt().solve(rhs);
  // Residuals from the plane: their RMS is the roughness, their range a step (a slope
  // alone is no step).
  double residual_sq = 0, lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      const int r = row + dr, c = col + dc;
      if (r < 0 || c < 0 || r >= rows || c >= cols || dr * dr + dc * dc > reach * reach) continue;
      if (std::isnan(z(r, c))) continue;
      const double e = z(r, c) - (plane[0] + plane[1] * dc * res + plane[2] * dr * res);
      residual_sq += e * e;
      lowest = std::min(lowest, e);
      highest = std::max(highest, e);
    }
  }
  const double slope_rad = std::atan(std::hypot(plane[1], plane[2]));
  const double normal_norm = std::sqrt(1 + plane[1] * plane[1] + plane[2] * plane[2]);  // n = (-b, -c, 1) / |.|
  normal_x(row, col) = float(-plane[1] / normal_norm);
  normal_y(row, col) = float(-plane[2] / normal_norm);
  const double rms = std::sqrt(residual_sq / known);
  const double step_m = highest - lowest;
  slope(row, col) = float(slope_rad);
  roughness(row, col) = float(rms);
  step(row, col) = float(step_m);
  if (slope_rad > tilt_max || step_m > config.step_max_m) {
    traversable(row, col) = 0.0f;  // a hard obstacle
    return;
  }
  const double cost = config.slope_weight * slope_rad / tilt_max + config.step_weight * step_m / config.step_max_m +
                      config.roughness_weight * std::min(1.0, rms / config.roughness_max_m);
  traversable(row, col) = float(std::clamp(1.0 - cost, 0.0, 1.0));
}

}  // namespace

int window_reach_cells(const terrain::TerrainGrid& grid, const TraversabilityConfig& config) {
  // (+1e-9: 0.6 / 0.2 is 2.9999999999999996 in doubles; without it 0.6 m gave a 0.4 m window.)
  return std::max(1, int(std::floor(config.window_radius_m / grid.resolution_m() + 1e-9)));
}

void update_traversability(terrain::TerrainGrid& grid, const TraversabilityConfig& config, Eigen::Vector2i min_cell,
                           Eigen::Vector2i max_cell) {
  ensure_layers(grid);
  Layers layers(grid);
  for_cells(grid, min_cell, max_cell, [&](int row, int col) { evaluate_cell(grid, layers, config, row, col); });
}

void update_traversability_around(terrain::TerrainGrid& grid, const TraversabilityConfig& config,
                                  const std::vector<Eigen::Vector2i>& changed) {
  ensure_layers(grid);
  Layers layers(grid);
  const int reach = window_reach_cells(grid, config);
  // Each cell once, however many changed cells its window holds.
  Eigen::Matrix<uint8_t, Eigen::Dynamic, Eigen::Dynamic> pending =
      Eigen::Matrix<uint8_t, Eigen::Dynamic, Eigen::Dynamic>::Zero(Eigen::Index(grid.rows()), Eigen::Index(grid.cols()));
  std::vector<Eigen::Vector2i> cells;
  for (const Eigen::Vector2i& cell : changed) {
    for_cells(grid, cell - Eigen::Vector2i::Constant(reach), cell + Eigen::Vector2i::Constant(reach), [&](int row, int col) {
      if (pending(row, col)) return;
      pending(row, col) = 1;
      cells.emplace_back(col, row);
    });
  }
  // A cell's evaluation reads the elevation and writes that cell only: on all cores, the
  // same numbers in any order.
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < cells.size(); ++i) evaluate_cell(grid, layers, config, cells[i].y(), cells[i].x());
}

}  // namespace rtgnav::perception
