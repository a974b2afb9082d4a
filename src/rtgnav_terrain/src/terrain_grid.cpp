#include "rtgnav_terrain/terrain_grid.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

namespace rtgnav::terrain {

TerrainGrid::TerrainGrid(const Eigen::Vector2d& origin_m, double resolution_m, size_t cols, size_t rows)
    : origin_m_(origin_m), resolution_m_(resolution_m), cols_(cols), rows_(rows) {
  if (!(resolution_m > 0) || !std::isfinite(resolution_m)) {
    throw std::invalid_argument("terrain grid: resolution_m = " + std::to_string(resolution_m) + " must be > 0");
  }
  if (cols < 2 || rows < 2) {
    throw std::invalid_argument("terrain grid: " + std::to_string(cols) + " x " + std::to_string(rows) +
                                " nodes; at least 2 x 2 are needed");
  }
  add_layer(kElevation);
}

TerrainGrid TerrainGrid::covering(const Eigen::Vector2d& origin_m, const Eigen::Vector2d& size_m,
                                  double resolution_m) {
  if (!(resolution_m > 0)) {
    throw std::invalid_argument("terrain grid: resolution_m = " + std::to_string(resolution_m) + " must be > 0");
  }
  if (!(size_m.x() > 0) || !(size_m.y() > 0)) {
    throw std::invalid_argument("terrain grid: size_m must be positive");
  }
  const auto nodes = [&](double extent) { return static_cast<size_t>(std::llround(extent / resolution_m)) + 1; };
  return TerrainGrid(origin_m, resolution_m, nodes(size_m.x()), nodes(size_m.y()));
}

Eigen::Vector2d TerrainGrid::size_m() const {
  return {resolution_m_ * static_cast<double>(cols_ - 1), resolution_m_ * static_cast<double>(rows_ - 1)};
}

Eigen::Vector2d TerrainGrid::node_position(size_t col, size_t row) const {
  return origin_m_ + resolution_m_ * Eigen::Vector2d(static_cast<double>(col), static_cast<double>(row));
}

bool TerrainGrid::contains(double x_m, double y_m) const {
  const Eigen::Vector2d far = origin_m_ + size_m();
  return x_m >= origin_m_.x() && y_m >= origin_m_.y() && x_m <= far.x() && y_m <= far.y();
}

HeightSample TerrainGrid::sample(const Layer& z, double x_m, double y_m) const {
  // Continuous node coordinates, clamped to the grid: outside, the nearest edge value.
  const double u = (x_m - origin_m_.x()) / resolution_m_;
  const double v = (y_m - origin_m_.y()) / resolution_m_;
  const double max_u = static_cast<double>(cols_ - 1), max_v = static_cast<double>(rows_ - 1);
  const bool outside_u = u < 0 || u > max_u, outside_v = v < 0 || v > max_v;
  const double cu = std::clamp(u, 0.0, max_u), cv = std::clamp(v, 0.0, max_v);
  // The cell: its lower-left node, never the last node (so the far edge belongs to the last cell).
  const size_t col = std::min(static_cast<size_t>(cu), cols_ - 2);
  const size_t row = std::min(static_cast<size_t>(cv), rows_ - 2);
  const double fu = cu - static_cast<double>(col), fv = cv - static_cast<double>(row);
  assert(z.rows() == static_cast<Eigen::Index>(rows_) && z.cols() == static_cast<Eigen::Index>(cols_));
  const auto r = static_cast<Eigen::Index>(row), c = static_cast<Eigen::Index>(col);
  const double z00 = z(r, c), z10 = z(r, c + 1), z01 = z(r + 1, c), z11 = z(r + 1, c + 1);
  HeightSample s;
  s.height_m = (1 - fu) * (1 - fv) * z00 + fu * (1 - fv) * z10 + (1 - fu) * fv * z01 + fu * fv * z11;
  s.dh_dx = outside_u ? 0.0 : ((1 - fv) * (z10 - z00) + fv * (z11 - z01)) / resolution_m_;
  s.dh_dy = outside_v ? 0.0 : ((1 - fu) * (z01 - z00) + fu * (z11 - z10)) / resolution_m_;
  return s;
}

Layer& TerrainGrid::add_layer(const std::string& name, float fill) {
  Layer layer = Layer::Constant(static_cast<Eigen::Index>(rows_), static_cast<Eigen::Index>(cols_), fill);
  return layers_[name] = std::move(layer);
}

Layer& TerrainGrid::layer(const std::string& name) {
  auto found = layers_.find(name);
  if (found == layers_.end()) throw std::out_of_range("terrain grid: no layer '" + name + "'");
  return found->second;
}

const Layer& TerrainGrid::layer(const std::string& name) const {
  auto found = layers_.find(name);
  if (found == layers_.end()) throw std::out_of_range("terrain grid: no layer '" + name + "'");
  return found->second;
}

std::vector<std::string> TerrainGrid::layer_names() const {
  std::vector<std::string> names;
  for (const auto& entry : layers_) names.push_back(entry.first);
  return names;
}

TerrainGrid resampled(const TerrainGrid& grid, double resolution_m) {
  TerrainGrid out = TerrainGrid::covering(grid.origin_m(), grid.size_m(), resolution_m);
  for (size_t row = 0; row < out.rows(); ++row) {
    for (size_t col = 0; col < out.cols(); ++col) {
      const Eigen::Vector2d p = out.node_position(col, row);
      out.height_at_node(col, row) = float(grid.height(p.x(), p.y()));
    }
  }
  return out;
}

}  // namespace rtgnav::terrain
