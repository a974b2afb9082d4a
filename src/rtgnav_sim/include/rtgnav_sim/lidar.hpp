// A spinning multi-channel LiDAR over the heightfield: channels spread evenly over the
// vertical field of view, horizontal_samples azimuths per turn, each ray cast exactly
// against the terrain's bilinear surface (HeightfieldRayCaster).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <vector>

#include "rtgnav_sim/heightfield_ray_caster.hpp"
#include "rtgnav_terrain/terrain_grid.hpp"

namespace rtgnav::sim {

struct LidarParameters {
  int channels = 32;
  int horizontal_samples = 1024;
  double vertical_fov_min_deg = -25.0;
  double vertical_fov_max_deg = 15.0;
  double range_m = 20.0;
  double rate_hz = 10.0;
  double mount_height_m = 1.0;   // along body z above the rover's reference point
  double noise_m = 0.0;          // standard deviation of range noise
};

struct LidarPoint {
  float x, y, z, intensity;  // sensor frame [m]; intensity: 1 at zero range falling to 0 at max range
};

class Lidar {
 public:
  Lidar(const terrain::TerrainGrid& grid, const LidarParameters& parameters);

  // One full turn from a sensor at `position` with orientation `orientation` (sensor axes
  // in the global frame). Points in the sensor frame, rays without a hit left out.
  std::vector<LidarPoint> scan(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
                               std::mt19937_64* noise_rng = nullptr) const;
  // The range along a global-frame unit direction, or a negative value for no hit.
  double cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;
  const std::vector<Eigen::Vector3d>& beam_directions() const { return directions_; }  // sensor frame

 private:
  HeightfieldRayCaster caster_;
  LidarParameters parameters_;
  std::vector<Eigen::Vector3d> directions_;
};

}  // namespace rtgnav::sim
