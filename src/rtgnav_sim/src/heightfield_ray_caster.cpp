#include "rtgnav_sim/heightfield_ray_caster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rtgnav::sim {

HeightfieldRayCaster::HeightfieldRayCaster(const terrain::TerrainGrid& grid)
    : elevation_(grid.elevation()), origin_m_(grid.origin_m()), resolution_m_(grid.resolution_m()),
      cells_x_(long(grid.cols()) - 1), cells_y_(long(grid.rows()) - 1) {
  terrain::Layer level(cells_y_, cells_x_);
  for (long row = 0; row < cells_y_; ++row) {
    for (long col = 0; col < cells_x_; ++col) {
      level(row, col) = std::max({elevation_(row, col), elevation_(row, col + 1), elevation_(row + 1, col),
                                  elevation_(row + 1, col + 1)});
    }
  }
  max_m_.push_back(std::move(level));
  while (max_m_.back().rows() > 1 || max_m_.back().cols() > 1) {
    const terrain::Layer& fine = max_m_.back();
    terrain::Layer coarse((fine.rows() + 1) / 2, (fine.cols() + 1) / 2);
    for (Eigen::Index row = 0; row < coarse.rows(); ++row) {
      for (Eigen::Index col = 0; col < coarse.cols(); ++col) {
        const Eigen::Index r1 = std::min(2 * row + 1, fine.rows() - 1), c1 = std::min(2 * col + 1, fine.cols() - 1);
        coarse(row, col) = std::max({fine(2 * row, 2 * col), fine(2 * row, c1), fine(r1, 2 * col), fine(r1, c1)});
      }
    }
    max_m_.push_back(std::move(coarse));
  }
}

double HeightfieldRayCaster::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                  double max_range_m) const {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  // Work in cell units: u, v are continuous level-0 cell coordinates.
  const double u0 = (origin.x() - origin_m_.x()) / resolution_m_, v0 = (origin.y() - origin_m_.y()) / resolution_m_;
  const double du = direction.x() / resolution_m_, dv = direction.y() / resolution_m_;
  if (!(u0 >= 0 && v0 >= 0 && u0 <= cells_x_ && v0 <= cells_y_)) return -1;  // starts off the grid
  // The ray ends at the range or where it leaves the grid, whichever comes first.
  double s_end = max_range_m;
  if (du > 0) s_end = std::min(s_end, (cells_x_ - u0) / du);
  if (du < 0) s_end = std::min(s_end, -u0 / du);
  if (dv > 0) s_end = std::min(s_end, (cells_y_ - v0) / dv);
  if (dv < 0) s_end = std::min(s_end, -v0 / dv);
  {
    // At or below the surface at the origin: no return (the sensor is inside the ground).
    const long col = std::min(long(u0), cells_x_ - 1), row = std::min(long(v0), cells_y_ - 1);
    if (intersect_cell(origin, direction, col, row, 0.0, 0.0) == 0.0) return -1;
  }
  const int top = int(max_m_.size()) - 1;
  int level = top;
  double s = 0;
  while (s < s_end) {
    // The block of this level holding the ray just past s (so a boundary belongs to the
    // block the ray enters, whichever way it travels).
    const double probe = s + 1e-9 * (1.0 + s);
    const long cell_u = std::clamp(long(std::floor(u0 + du * probe)), 0L, cells_x_ - 1);
    const long cell_v = std::clamp(long(std::floor(v0 + dv * probe)), 0L, cells_y_ - 1);
    const long block_u = cell_u >> level, block_v = cell_v >> level;
    const double u_low = double(block_u << level), u_high = double(std::min((block_u + 1) << level, cells_x_));
    const double v_low = double(block_v << level), v_high = double(std::min((block_v + 1) << level, cells_y_));
    // Where the ray leaves the block across each axis; an exit not ahead of the probe is a
    // ray running along that boundary (a direction component of ~1e-16): it never crosses.
    auto exit_across = [&](double start, double rate, double low, double high) {
      const double exit = rate > 0 ? (high - start) / rate : rate < 0 ? (low - start) / rate : kInfinity;
      return exit > probe ? exit : kInfinity;
    };
    const double s_exit = std::min({s_end, exit_across(u0, du, u_low, u_high), exit_across(v0, dv, v_low, v_high)});
    // The ray is straight: its lowest point over the block is at an end.
    const double lowest_z = origin.z() + direction.z() * (direction.z() < 0 ? s_exit : s);
    if (lowest_z > max_m_[level](block_v, block_u)) {
      s = s_exit;  // passes above everything in the block
      level = std::min(level + 1, top);
    } else if (level > 0) {
      --level;  // might touch: look closer
    } else {
      const double hit = intersect_cell(origin, direction, cell_u, cell_v, s, s_exit);
      if (hit >= 0) return hit;
      s = s_exit;
    }
  }
  return -1;
}

double HeightfieldRayCaster::intersect_cell(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                            long col, long row, double s_begin, double s_end) const {
  const double z00 = elevation_(row, col), z10 = elevation_(row, col + 1);
  const double z01 = elevation_(row + 1, col), z11 = elevation_(row + 1, col + 1);
  const double e1 = z10 - z00, e2 = z01 - z00, e3 = z00 - z10 - z01 + z11;  // patch: z00 + e1 fu + e2 fv + e3 fu fv
  // Offsets within the cell, linear in t = s - s_begin (small numbers: no cancellation).
  const double a = (origin.x() - origin_m_.x()) / resolution_m_ + direction.x() / resolution_m_ * s_begin - double(col);
  const double b = direction.x() / resolution_m_;
  const double c = (origin.y() - origin_m_.y()) / resolution_m_ + direction.y() / resolution_m_ * s_begin - double(row);
  const double d = direction.y() / resolution_m_;
  // g(t) = ray height - patch height = A t^2 + B t + C, positive while the ray is above.
  const double A = -e3 * b * d;
  const double B = direction.z() - e1 * b - e2 * d - e3 * (a * d + b * c);
  const double C = origin.z() + direction.z() * s_begin - (z00 + e1 * a + e2 * c + e3 * a * c);
  if (C <= 0) return s_begin;
  const double discriminant = B * B - 4 * A * C;
  if (discriminant < 0) return -1;
  // Both roots without cancellation: q / A and C / q.
  const double q = -0.5 * (B + std::copysign(std::sqrt(discriminant), B));
  if (q == 0) return -1;
  const double length = s_end - s_begin;
  double first = std::numeric_limits<double>::infinity();
  for (const double t : {A != 0 ? q / A : -1.0, C / q}) {
    if (t >= 0 && t <= length) first = std::min(first, t);
  }
  return std::isfinite(first) ? s_begin + first : -1;
}

}  // namespace rtgnav::sim
