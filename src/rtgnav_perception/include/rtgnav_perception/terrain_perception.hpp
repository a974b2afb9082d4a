// The perception pipeline, without DDS: a PointCloud2 view and the sensor's pose in, the
// OctoMap updated, the elevation and traversability layers out.
//   view -> PCL cloud (one bulk copy when the layout is PointXYZ's) -> NaN removal ->
//   crop (range, height band, rover body) -> voxel grid -> [statistical outlier removal]
//   -> world frame -> the OcTree updated as insertPointCloud(discretize) would (ray-cast
//   free space, lazy inner nodes; ScanVoxelSets, its voxel sets on bit grids)
//   -> column tops in the touched area (the top occupied voxel, refined to the highest
//   return inside it, averaged over scans) -> traversability there.
// PCL and OctoMap stay behind this interface (pimpl): users include neither.
#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <string>

#include "rtgnav_perception/point_cloud_view.hpp"
#include "rtgnav_perception/traversability.hpp"
#include "rtgnav_terrain/terrain_grid.hpp"

namespace rtgnav::perception {

struct FilterConfig {
  double min_range_m = 0.5, max_range_m = 20.0;           // around the sensor
  double min_height_m = -5.0, max_height_m = 3.0;         // band in the sensor frame
  Eigen::Vector3d body_min{-0.8, -1.1, -1.5}, body_max{0.8, 1.1, 0.5};  // the rover itself, sensor frame
  double voxel_leaf_m = 0.2;       // 0: no voxel grid; the octree resolution keeps one return per voxel
  bool outlier_removal = false;    // statistical outlier removal (the costly stage)
  int outlier_neighbours = 8;
  double outlier_stddev = 2.0;
};

// Past this, a mean's steps per scan fall under the 1e-4 m that counts as a changed height
// (the traversability is not recomputed for them): at most 100 x 1e-4 = 0.01 m unaccounted.
inline constexpr int kMaxSurfaceFusionScans = 100;

struct PerceptionConfig {
  FilterConfig filter;
  double octree_resolution_m = 0.2;
  double max_insert_range_m = 20.0;
  Eigen::Vector2d map_origin_m{0.0, 0.0};
  Eigen::Vector2d map_size_m{60.0, 60.0};  // the extent kept: bounded memory over a long drive
  double occupancy_hit = 0.7, occupancy_miss = 0.4;
  // A column's surface: the running mean of its scans' highest returns in the top voxel,
  // exponential (weight 1/N) once N = surface_fusion_scans have come; one scan's highest
  // return depends on which rays hit the column. 1 = the latest return alone.
  int surface_fusion_scans = 10;
  TraversabilityConfig traversability;
};

struct ScanTimings {
  double convert_ms = 0, filter_ms = 0, outlier_ms = 0, insert_ms = 0, traversability_ms = 0;
  double total_ms() const { return convert_ms + filter_ms + outlier_ms + insert_ms + traversability_ms; }
};

struct ScanResult {
  bool accepted = false;
  std::string warning;        // why a cloud was not used
  size_t points_in = 0, points_valid = 0, points_inserted = 0;
  ScanTimings timings;
};

class TerrainPerception {
 public:
  explicit TerrainPerception(const PerceptionConfig& config);
  ~TerrainPerception();

  // sensor_pose: the sensor frame in the map frame at the cloud's stamp.
  ScanResult add_scan(const PointCloudView& cloud, const Eigen::Isometry3d& sensor_pose);
  // A coarse prior DEM (e.g. orbital): its heights seed the elevation where nothing was
  // observed yet (observed = 0 there); LiDAR overrides it cell by cell.
  void set_prior(const terrain::TerrainGrid& prior);
  // The 2.5D map: elevation (NaN unknown), slope, roughness, step, traversability, observed.
  const terrain::TerrainGrid& map() const { return map_; }
  uint64_t map_version() const { return version_; }
  double observed_fraction() const;
  size_t octree_nodes() const;
  bool save_octree(const std::string& path) const;  // .bt (binary OctoMap)

 private:
  struct Octree;
  void update_columns(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m);

  PerceptionConfig config_;
  std::unique_ptr<Octree> octree_;
  terrain::TerrainGrid map_;
  terrain::Layer prior_elevation_;  // NaN where there is no prior
  terrain::Layer surface_;          // the surface within each column's top voxel, NaN if none
  terrain::Layer surface_scans_;    // the scans averaged into surface_ (0: the voxel's centre, none yet)
  terrain::Layer scan_top_;         // the highest return of the current scan per column
  // The heights every ray inserted into the octree spans (origins and returns): bounds its
  // leaves' z without OctoMap's getMetricMin/Max, which walk the whole tree after each scan.
  double inserted_z_min_m_ = std::numeric_limits<double>::infinity();
  double inserted_z_max_m_ = -std::numeric_limits<double>::infinity();
  uint64_t version_ = 0;
};

}  // namespace rtgnav::perception
