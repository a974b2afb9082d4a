#include "rtgnav_perception/terrain_perception.hpp"

#include "scan_voxel_sets.hpp"

#include <octomap/OcTree.h>
#include <pcl/filters/crop_box.h>
#include <pcl/filters/filter.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

namespace rtgnav::perception {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Clock = std::chrono::steady_clock;

double elapsed_ms(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

// The view's x, y, z into a PCL cloud: one bulk copy per row when the bytes already are
// PointXYZ's (x, y, z at 0, 4, 8 in 16 bytes), else field by field.
void to_pcl(const PointCloudView& view, const XyzLayout& layout, Cloud& cloud) {
  cloud.resize(view.point_count());
  cloud.width = view.width;
  cloud.height = view.height;
  cloud.is_dense = false;
  static_assert(sizeof(pcl::PointXYZ) == 16, "PointXYZ is x, y, z and 4 bytes of padding");
  for (uint32_t row = 0; row < view.height; ++row) {
    const uint8_t* source = view.data + size_t(row) * view.row_step;
    pcl::PointXYZ* target = cloud.points.data() + size_t(row) * view.width;
    if (layout.matches_pcl_point_xyz(view.point_step)) {
      // (memcpy of an empty row from a null pointer is undefined behaviour: UBSan.)
      if (view.width > 0) std::memcpy(static_cast<void*>(target), source, size_t(view.width) * 16);
      continue;
    }
    for (uint32_t i = 0; i < view.width; ++i) {
      const uint8_t* point = source + size_t(i) * view.point_step;
      std::memcpy(&target[i].x, point + layout.x_offset, 4);
      std::memcpy(&target[i].y, point + layout.y_offset, 4);
      std::memcpy(&target[i].z, point + layout.z_offset, 4);
    }
  }
}

}  // namespace

struct TerrainPerception::Octree {
  explicit Octree(double resolution) : tree(resolution) {}
  octomap::OcTree tree;
  ScanVoxelSets insertion;  // OcTree::insertPointCloud's work, without its hash sets
};

TerrainPerception::TerrainPerception(const PerceptionConfig& config) : config_(config) {
  const double res = config.octree_resolution_m;
  if (!(res > 0)) throw std::invalid_argument("perception: octree_resolution_m must be > 0");
  if (config.surface_fusion_scans < 1 || config.surface_fusion_scans > kMaxSurfaceFusionScans) {
    throw std::invalid_argument("perception: surface_fusion_scans must be 1-" + std::to_string(kMaxSurfaceFusionScans));
  }
  octree_ = std::make_unique<Octree>(res);
  octree_->tree.setProbHit(config.occupancy_hit);
  octree_->tree.setProbMiss(config.occupancy_miss);
  // Map nodes at the octree's voxel centres ((k + 1/2) res), so a column is one cell.
  const Eigen::Vector2d first_centre =
      (config.map_origin_m / res).array().floor().matrix() * res + Eigen::Vector2d::Constant(res / 2);
  const auto cells = [&](double extent) { return std::max<size_t>(2, size_t(std::ceil(extent / res))); };
  map_ = terrain::TerrainGrid(first_centre, res, cells(config.map_size_m.x()), cells(config.map_size_m.y()));
  map_.elevation().setConstant(std::numeric_limits<float>::quiet_NaN());
  map_.add_layer(kObserved, 0.0f);
  prior_elevation_ = map_.elevation();
  surface_ = map_.elevation();
  surface_scans_ = terrain::Layer::Zero(map_.elevation().rows(), map_.elevation().cols());
  scan_top_ = terrain::Layer::Constant(map_.elevation().rows(), map_.elevation().cols(),
                                       -std::numeric_limits<float>::infinity());
  update_traversability(map_, config_.traversability, {0, 0}, {int(map_.cols()) - 1, int(map_.rows()) - 1});
}

TerrainPerception::~TerrainPerception() = default;

ScanResult TerrainPerception::add_scan(const PointCloudView& view, const Eigen::Isometry3d& sensor_pose) {
  ScanResult result;
  result.points_in = view.point_count();
  std::string reason;
  const auto layout = xyz_layout(view, &reason);
  if (!layout) {
    result.warning = "cloud ignored: " + reason;
    return result;
  }
  auto start = Clock::now();
  // One cloud, NaN and infinite points dropped in place: no copy before the filters.
  auto valid = std::make_shared<Cloud>();
  to_pcl(view, *layout, *valid);
  std::vector<int> kept_indices;
  pcl::removeNaNFromPointCloud(*valid, *valid, kept_indices);
  result.points_valid = valid->size();
  result.timings.convert_ms = elapsed_ms(start);
  if (valid->empty()) {
    result.warning = "cloud ignored: no finite point";
    return result;
  }

  start = Clock::now();
  const FilterConfig& f = config_.filter;
  auto cropped = std::make_shared<Cloud>(), thinned = std::make_shared<Cloud>();
  pcl::CropBox<pcl::PointXYZ> band;  // range square and height band around the sensor
  band.setInputCloud(valid);
  band.setMin(Eigen::Vector4f(-f.max_range_m, -f.max_range_m, f.min_height_m, 1));
  band.setMax(Eigen::Vector4f(f.max_range_m, f.max_range_m, f.max_height_m, 1));
  band.filter(*cropped);
  pcl::CropBox<pcl::PointXYZ> body;  // the rover's own body
  body.setInputCloud(cropped);
  body.setMin(Eigen::Vector4f(f.body_min.x(), f.body_min.y(), f.body_min.z(), 1));
  body.setMax(Eigen::Vector4f(f.body_max.x(), f.body_max.y(), f.body_max.z(), 1));
  body.setNegative(true);
  body.filter(*thinned);
  if (f.voxel_leaf_m > 0) {
    pcl::VoxelGrid<pcl::PointXYZ> voxel;
    voxel.setInputCloud(thinned);
    voxel.setLeafSize(float(f.voxel_leaf_m), float(f.voxel_leaf_m), float(f.voxel_leaf_m));
    auto voxelized = std::make_shared<Cloud>();
    voxel.filter(*voxelized);
    thinned = voxelized;
  }
  result.timings.filter_ms = elapsed_ms(start);
  if (f.outlier_removal) {
    start = Clock::now();
    pcl::StatisticalOutlierRemoval<pcl::PointXYZ> outliers;
    outliers.setInputCloud(thinned);
    outliers.setMeanK(f.outlier_neighbours);
    outliers.setStddevMulThresh(f.outlier_stddev);
    auto inliers = std::make_shared<Cloud>();
    outliers.filter(*inliers);
    thinned = inliers;
    result.timings.outlier_ms = elapsed_ms(start);
  }

  start = Clock::now();
  // To the map frame, keeping only what lies over the map's extent (bounded memory).
  octomap::Pointcloud world;
  world.reserve(thinned->size());
  const Eigen::Vector3d origin = sensor_pose.translation();
  const Eigen::Vector2d map_min = map_.origin_m() - Eigen::Vector2d::Constant(map_.resolution_m() / 2);
  const Eigen::Vector2d map_max = map_min + map_.resolution_m() * Eigen::Vector2d(double(map_.cols()), double(map_.rows()));
  Eigen::Vector2d touched_min = origin.head<2>(), touched_max = origin.head<2>();
  inserted_z_min_m_ = std::min(inserted_z_min_m_, origin.z());
  inserted_z_max_m_ = std::max(inserted_z_max_m_, origin.z());
  for (const auto& p : thinned->points) {
    const Eigen::Vector3d w = sensor_pose * Eigen::Vector3d(p.x, p.y, p.z);
    if ((w.head<2>().array() < map_min.array()).any() || (w.head<2>().array() >= map_max.array()).any()) continue;
    world.push_back(float(w.x()), float(w.y()), float(w.z()));
    // The highest return in each column: the surface within its top voxel, finer than the voxel.
    const Eigen::Index col = Eigen::Index((w.x() - map_min.x()) / map_.resolution_m());
    const Eigen::Index row = Eigen::Index((w.y() - map_min.y()) / map_.resolution_m());
    if (col < scan_top_.cols() && row < scan_top_.rows()) scan_top_(row, col) = std::max(scan_top_(row, col), float(w.z()));
    touched_min = touched_min.cwiseMin(w.head<2>());
    touched_max = touched_max.cwiseMax(w.head<2>());
    inserted_z_min_m_ = std::min(inserted_z_min_m_, w.z());
    inserted_z_max_m_ = std::max(inserted_z_max_m_, w.z());
  }
  result.points_inserted = world.size();
  octree_->insertion.insert(octree_->tree, world, octomap::point3d(float(origin.x()), float(origin.y()), float(origin.z())),
                            config_.max_insert_range_m, /*lazy_eval=*/true);
  // The inner nodes' occupancy is left as the lazy insertion leaves it: nothing here reads
  // it (the columns iterate leaves, the .bt file records the structure and the leaves), and
  // updateInnerOccupancy() would walk the whole tree after every scan.
  result.timings.insert_ms = elapsed_ms(start);

  start = Clock::now();
  update_columns(touched_min, touched_max);
  result.timings.traversability_ms = elapsed_ms(start);
  result.accepted = true;
  ++version_;
  return result;
}

void TerrainPerception::update_columns(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m) {
  const double res = map_.resolution_m();
  const Eigen::Vector2d corner = map_.origin_m() - Eigen::Vector2d::Constant(res / 2);
  auto cell_of = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2i(int(std::floor((p.x() - corner.x()) / res)), int(std::floor((p.y() - corner.y()) / res)));
  };
  const Eigen::Vector2i lo = cell_of(min_m).cwiseMax(Eigen::Vector2i::Zero());
  const Eigen::Vector2i hi = cell_of(max_m).cwiseMin(Eigen::Vector2i(int(map_.cols()) - 1, int(map_.rows()) - 1));
  if ((hi.array() < lo.array()).any()) return;
  terrain::Layer& elevation = map_.elevation();
  terrain::Layer& observed = map_.layer(kObserved);
  // Recomputed from the tree: a column whose voxels were cleared loses its height.
  terrain::Layer tops = terrain::Layer::Constant(hi.y() - lo.y() + 1, hi.x() - lo.x() + 1,
                                                 -std::numeric_limits<float>::infinity());
  // Every leaf's voxel holds a point of an inserted ray: within one voxel of their heights.
  const double z_min_m = inserted_z_min_m_ - res, z_max_m = inserted_z_max_m_ + res;
  const octomap::point3d box_min(float(corner.x() + lo.x() * res), float(corner.y() + lo.y() * res), float(z_min_m));
  const octomap::point3d box_max(float(corner.x() + (hi.x() + 1) * res - 1e-4), float(corner.y() + (hi.y() + 1) * res - 1e-4),
                                 float(z_max_m));
  for (auto it = octree_->tree.begin_leafs_bbx(box_min, box_max), end = octree_->tree.end_leafs_bbx(); it != end; ++it) {
    if (!octree_->tree.isNodeOccupied(*it)) continue;
    // A pruned leaf may span several columns: its top covers each of them.
    const double half = it.getSize() / 2, x = it.getX(), y = it.getY(), top = it.getZ();
    const Eigen::Vector2i from = cell_of({x - half + 1e-6, y - half + 1e-6}), to = cell_of({x + half - 1e-6, y + half - 1e-6});
    for (int row = std::max(from.y(), lo.y()); row <= std::min(to.y(), hi.y()); ++row) {
      for (int col = std::max(from.x(), lo.x()); col <= std::min(to.x(), hi.x()); ++col) {
        float& cell = tops(row - lo.y(), col - lo.x());
        cell = std::max(cell, float(top + half - res / 2));  // the centre of the top voxel
      }
    }
  }
  const float half = float(res / 2);
  std::vector<Eigen::Vector2i> changed;
  for (int row = lo.y(); row <= hi.y(); ++row) {
    for (int col = lo.x(); col <= hi.x(); ++col) {
      const float top = tops(row - lo.y(), col - lo.x());
      const float before = elevation(row, col);
      float& surface = surface_(row, col);
      float& scans = surface_scans_(row, col);
      float& returned = scan_top_(row, col);
      if (std::isfinite(top)) {
        // The top voxel says where the surface is to within res; the highest returns in it
        // (to 1e-4 m: float rounding), averaged over the scans since it became the top, say
        // where exactly.
        const auto in_top_voxel = [&](float z) { return z >= top - half - 1e-4f && z <= top + half + 1e-4f; };
        if (!in_top_voxel(surface)) {
          surface = top;  // a new top voxel: what was averaged lay in another one
          scans = 0;
        }
        if (in_top_voxel(returned)) {
          scans = std::min(scans + 1, float(config_.surface_fusion_scans));
          // The first replaces the centre's placeholder (exactly: 1 scan is the latest return).
          surface = scans == 1 ? returned : surface + (returned - surface) / scans;
        }
        elevation(row, col) = surface;
        observed(row, col) = 1.0f;
      } else {
        surface = std::numeric_limits<float>::quiet_NaN();
        scans = 0;
        // Nothing occupied (any more): the prior where there is one, else unknown.
        elevation(row, col) = prior_elevation_(row, col);
        observed(row, col) = 0.0f;
      }
      returned = -std::numeric_limits<float>::infinity();
      const float after = elevation(row, col);
      if (std::isnan(before) != std::isnan(after) || std::abs(after - before) > 1e-4f) changed.emplace_back(col, row);
    }
  }
  // Only the windows that hold a changed cell: most of a scan re-observes what was known.
  update_traversability_around(map_, config_.traversability, changed);
}

void TerrainPerception::set_prior(const terrain::TerrainGrid& prior) {
  for (size_t row = 0; row < map_.rows(); ++row) {
    for (size_t col = 0; col < map_.cols(); ++col) {
      const Eigen::Vector2d p = map_.node_position(col, row);
      const float height = prior.contains(p.x(), p.y()) ? float(prior.height(p.x(), p.y()))
                                                        : std::numeric_limits<float>::quiet_NaN();
      prior_elevation_(Eigen::Index(row), Eigen::Index(col)) = height;
      if (map_.layer(kObserved)(Eigen::Index(row), Eigen::Index(col)) == 0.0f) {
        map_.elevation()(Eigen::Index(row), Eigen::Index(col)) = height;
      }
    }
  }
  update_traversability(map_, config_.traversability, {0, 0}, {int(map_.cols()) - 1, int(map_.rows()) - 1});
  ++version_;
}

double TerrainPerception::observed_fraction() const {
  const terrain::Layer& observed = map_.layer(kObserved);
  return double(observed.sum()) / double(observed.size());
}

size_t TerrainPerception::octree_nodes() const { return octree_->tree.size(); }

bool TerrainPerception::save_octree(const std::string& path) const { return octree_->tree.writeBinaryConst(path); }

}  // namespace rtgnav::perception
