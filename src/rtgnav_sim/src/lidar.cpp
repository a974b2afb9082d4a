#include "rtgnav_sim/lidar.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rtgnav::sim {

Lidar::Lidar(const terrain::TerrainGrid& grid, const LidarParameters& parameters)
    : caster_(grid), parameters_(parameters) {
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
}

double Lidar::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const {
  return caster_.cast(origin, direction, parameters_.range_m);
}

std::vector<LidarPoint> Lidar::scan(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
                                    std::mt19937_64* noise_rng) const {
  std::vector<LidarPoint> points;
  points.reserve(directions_.size() / 2);
  const Eigen::Matrix3d rotation = orientation.toRotationMatrix();
  // The rays are independent: cast on all cores (OpenMP); the noise is drawn after, in beam
  // order, so a scan is the same to the bit on any number of threads.
  std::vector<double> ranges(directions_.size());
  const long beams = long(directions_.size());
  // Chunks of 256 beams dealt in turn: beams are ordered by channel, and the downward
  // channels (which hit the ground) cost most; halves would leave one thread all of them.
#pragma omp parallel for schedule(static, 256)
  for (long i = 0; i < beams; ++i) ranges[size_t(i)] = cast(position, rotation * directions_[size_t(i)]);
  std::normal_distribution<double> noise(0.0, std::max(parameters_.noise_m, 0.0));
  for (size_t i = 0; i < directions_.size(); ++i) {
    const Eigen::Vector3d& beam = directions_[i];
    const double range = ranges[i];
    if (range < 0) continue;
    const double measured = (noise_rng && parameters_.noise_m > 0) ? range + noise(*noise_rng) : range;
    const Eigen::Vector3d p = measured * beam;
    points.push_back({float(p.x()), float(p.y()), float(p.z()), float(1.0 - range / parameters_.range_m)});
  }
  return points;
}

}  // namespace rtgnav::sim
