#include "rtgnav_sim/lidar.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rtgnav::sim {

Lidar::Lidar(const terrain::TerrainGrid& grid, const LidarParameters& parameters)
    : grid_(grid), elevation_(grid.elevation()), lower_m_(grid.origin_m()), upper_m_(grid.origin_m() + grid.size_m()),
      parameters_(parameters) {
  if (parameters.channels < 1 || parameters.horizontal_samples < 1 || !(parameters.range_m > 0) ||
      parameters.vertical_fov_max_deg < parameters.vertical_fov_min_deg) {
    throw std::invalid_argument("lidar: channels and horizontal_samples must be >= 1, range_m > 0, "
                                "vertical_fov_deg [min, max] with min <= max");
  }
  const double deg = M_PI / 180.0;
  for (int channel = 0; channel < parameters.channels; ++channel) {
    const double fraction = parameters.channels == 1 ? 0.5 : double(channel) / (parameters.channels - 1);
    const double elevation = deg * (parameters.vertical_fov_min_deg +
                                    fraction * (parameters.vertical_fov_max_deg - parameters.vertical_fov_min_deg));
    for (int sample = 0; sample < parameters.horizontal_samples; ++sample) {
      const double azimuth = 2 * M_PI * sample / parameters.horizontal_samples;
      directions_.emplace_back(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                               std::sin(elevation));
    }
  }
  // The steepest slope of the bilinear surface bounds how fast a ray can close on it.
  const terrain::Layer& z = grid.elevation();
  double gx = 0, gy = 0;
  for (Eigen::Index r = 0; r < z.rows(); ++r) {
    for (Eigen::Index c = 0; c + 1 < z.cols(); ++c) gx = std::max(gx, double(std::abs(z(r, c + 1) - z(r, c))));
  }
  for (Eigen::Index r = 0; r + 1 < z.rows(); ++r) {
    for (Eigen::Index c = 0; c < z.cols(); ++c) gy = std::max(gy, double(std::abs(z(r + 1, c) - z(r, c))));
  }
  max_slope_ = std::hypot(gx, gy) / grid.resolution_m();
}

double Lidar::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const {
  auto clearance = [&](double s) {
    const Eigen::Vector3d p = origin + s * direction;
    return p.z() - grid_.sample(elevation_, p.x(), p.y()).height_m;
  };
  const double horizontal = std::hypot(direction.x(), direction.y());
  // Clearance can shrink at most this fast per metre of ray.
  const double closing_rate = max_slope_ * horizontal + std::max(0.0, -direction.z());
  const double min_step = 0.25 * grid_.resolution_m();
  double s = 0, gap = clearance(0);
  if (gap <= 0) return -1;  // the sensor is inside the ground
  while (s < parameters_.range_m) {
    const double step = closing_rate > 0 ? std::max(gap / closing_rate, min_step) : parameters_.range_m;
    double next = std::min(s + step, parameters_.range_m);
    const Eigen::Vector3d p = origin + next * direction;
    if (p.x() < lower_m_.x() || p.y() < lower_m_.y() || p.x() > upper_m_.x() || p.y() > upper_m_.y()) {
      return -1;  // left the map
    }
    const double next_gap = clearance(next);
    if (next_gap <= 0) {
      // Bracketed between s (above) and next (below): bisect to the surface.
      double above = s, below = next;
      while (below - above > parameters_.hit_tolerance_m) {
        const double middle = 0.5 * (above + below);
        (clearance(middle) > 0 ? above : below) = middle;
      }
      return 0.5 * (above + below);
    }
    if (next >= parameters_.range_m) break;
    s = next;
    gap = next_gap;
  }
  return -1;
}

std::vector<LidarPoint> Lidar::scan(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
                                    std::mt19937_64* noise_rng) const {
  std::vector<LidarPoint> points;
  points.reserve(directions_.size() / 2);
  const Eigen::Matrix3d rotation = orientation.toRotationMatrix();
  std::normal_distribution<double> noise(0.0, std::max(parameters_.noise_m, 0.0));
  for (const Eigen::Vector3d& beam : directions_) {
    const double range = cast(position, rotation * beam);
    if (range < 0) continue;
    const double measured = (noise_rng && parameters_.noise_m > 0) ? range + noise(*noise_rng) : range;
    const Eigen::Vector3d p = measured * beam;
    points.push_back({float(p.x()), float(p.y()), float(p.z()), float(1.0 - range / parameters_.range_m)});
  }
  return points;
}

}  // namespace rtgnav::sim
