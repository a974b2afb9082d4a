// The perception pipeline on simulated scans (rtgnav_sim's LiDAR over rtgnav_terrain's
// terrain), no DDS: elevation, slope, obstacles, unknown cells, free-space clearing, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "rtgnav_perception/pose_history.hpp"
#include "rtgnav_perception/terrain_perception.hpp"
#include "rtgnav_sim/lidar.hpp"
#include "rtgnav_terrain/lunar_terrain.hpp"
#include "rtgnav_terrain/surface_pose.hpp"

using namespace rtgnav;
using perception::PerceptionConfig;
using perception::TerrainPerception;

namespace {

constexpr double kMountHeight = 1.0;

terrain::TerrainGrid grid_from(const std::function<double(double, double)>& height, double size = 30.0) {
  terrain::TerrainGrid grid = terrain::TerrainGrid::covering({0, 0}, {size, size}, 0.05);
  for (size_t row = 0; row < grid.rows(); ++row) {
    for (size_t col = 0; col < grid.cols(); ++col) {
      const Eigen::Vector2d p = grid.node_position(col, row);
      grid.height_at_node(col, row) = float(height(p.x(), p.y()));
    }
  }
  return grid;
}

// A PointCloud2-shaped view of the LiDAR's points (x, y, z, intensity float32, 16 bytes).
perception::PointCloudView view_of(const std::vector<sim::LidarPoint>& points) {
  perception::PointCloudView view;
  view.data = reinterpret_cast<const uint8_t*>(points.data());
  view.data_size = points.size() * sizeof(sim::LidarPoint);
  view.width = uint32_t(points.size());
  view.height = 1;
  view.point_step = 16;
  view.row_step = 16 * view.width;
  view.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"intensity", 12, 7, 1}};
  return view;
}

// Scans the true terrain from the rover at (x, y, psi) and feeds the perception.
perception::ScanResult scan_into(TerrainPerception& perception, const terrain::TerrainGrid& truth, double x, double y,
                                 double psi) {
  const terrain::SurfaceMapper mapper(truth);
  const auto pose = mapper.pose(x, y, psi);
  const Eigen::Vector3d sensor = Eigen::Vector3d(x, y, pose.height_m) + kMountHeight * pose.normal;
  sim::LidarParameters lidar;
  lidar.channels = 32;
  lidar.horizontal_samples = 512;
  const auto points = sim::Lidar(truth, lidar).scan(sensor, pose.orientation);
  Eigen::Isometry3d sensor_pose = Eigen::Isometry3d::Identity();
  sensor_pose.translate(sensor);
  sensor_pose.rotate(pose.orientation);
  return perception.add_scan(view_of(points), sensor_pose);
}

PerceptionConfig config_for(double size) {
  PerceptionConfig config;
  config.map_size_m = {size, size};
  return config;
}

TEST(TerrainPerception, ElevationMatchesTheTerrainWithinOneVoxel) {
  terrain::LunarTerrainParameters p;
  p.size_m = {30, 30};
  p.resolution_m = 0.05;
  p.hills.count = 2;
  p.craters.count = 3;
  p.craters.diameter_m = {3.0, 6.0};
  p.rocks.count = 0;
  p.roughness.amplitude_m = 0.01;
  p.keep_clear = {{{15, 15}, 4.0}};
  const auto truth = terrain::generate_lunar_terrain(p).grid;
  TerrainPerception perception(config_for(30));
  for (const auto& [x, y, psi] : std::vector<std::tuple<double, double, double>>{{15, 15, 0}, {13, 15, 1.5}, {17, 14, 3.0}}) {
    const auto result = scan_into(perception, truth, x, y, psi);
    ASSERT_TRUE(result.accepted) << result.warning;
  }
  const auto& map = perception.map();
  size_t observed = 0, within = 0;
  double worst = 0;
  for (size_t row = 0; row < map.rows(); ++row) {
    for (size_t col = 0; col < map.cols(); ++col) {
      if (map.layer(perception::kObserved)(row, col) != 1.0f) continue;
      const Eigen::Vector2d p = map.node_position(col, row);
      const double error = std::abs(map.elevation()(row, col) - truth.height(p.x(), p.y()));
      ++observed;
      within += error <= 0.2;  // one voxel
      worst = std::max(worst, error);
    }
  }
  std::printf("%zu observed cells, %.2f %% within one voxel, worst %.3f m\n", observed, 100.0 * within / observed, worst);
  EXPECT_GT(observed, 3000u);
  EXPECT_EQ(within, observed) << "every observed cell within one voxel (0.2 m); worst " << worst << " m";
  EXPECT_GT(perception.observed_fraction(), 0.1);
}

TEST(TerrainPerception, FifteenDegreePlaneGivesFifteenDegreesOfSlope) {
  const double slope = std::tan(15 * M_PI / 180);
  const auto truth = grid_from([&](double x, double) { return slope * x; });
  TerrainPerception perception(config_for(30));
  ASSERT_TRUE(scan_into(perception, truth, 15, 15, 0).accepted);
  ASSERT_TRUE(scan_into(perception, truth, 15, 15, M_PI).accepted);
  const auto& map = perception.map();
  double sum = 0;
  int count = 0;
  for (size_t row = 0; row < map.rows(); ++row) {
    for (size_t col = 0; col < map.cols(); ++col) {
      const Eigen::Vector2d p = map.node_position(col, row);
      const float s = map.layer(perception::kSlope)(row, col);
      if (std::isnan(s) || (p - Eigen::Vector2d(15, 15)).norm() > 6) continue;
      sum += s;
      ++count;
    }
  }
  ASSERT_GT(count, 200);
  EXPECT_NEAR(sum / count * 180 / M_PI, 15.0, 1.0);
  // The normal of z = tan(15 deg) x, (-sin 15 deg, 0, cos 15 deg), averaged over the same cells.
  double normal_x = 0, normal_y = 0;
  int normals = 0;
  for (size_t row = 0; row < map.rows(); ++row) {
    for (size_t col = 0; col < map.cols(); ++col) {
      const Eigen::Vector2d p = map.node_position(col, row);
      const float nx = map.layer(perception::kNormalX)(row, col);
      if (std::isnan(nx) || (p - Eigen::Vector2d(15, 15)).norm() > 6) continue;
      normal_x += nx;
      normal_y += map.layer(perception::kNormalY)(row, col);
      ++normals;
    }
  }
  EXPECT_NEAR(normal_x / normals, -std::sin(15 * M_PI / 180), 0.02);
  EXPECT_NEAR(normal_y / normals, 0.0, 0.02);
}

TEST(TerrainPerception, BoulderAboveClearanceIsAHardObstacleAndUnseenIsUnknown) {
  // Flat ground, a 0.5 m boulder (1 m across) 4 m ahead; step_max 0.25 m.
  const auto truth = grid_from([](double x, double y) {
    return std::hypot(x - 19.0, y - 15.0) < 0.5 ? 0.5 : 0.0;
  });
  TerrainPerception perception(config_for(30));
  ASSERT_TRUE(scan_into(perception, truth, 15, 15, 0).accepted);
  const auto& map = perception.map();
  auto at = [&](const char* layer, double x, double y) {
    const auto col = size_t(std::floor((x - map.origin_m().x()) / map.resolution_m() + 0.5));
    const auto row = size_t(std::floor((y - map.origin_m().y()) / map.resolution_m() + 0.5));
    return map.layer(layer)(row, col);
  };
  EXPECT_EQ(at(perception::kTraversability, 18.6, 15.0), 0.0f) << "step " << at(perception::kStep, 18.6, 15.0);
  EXPECT_GT(at(perception::kTraversability, 11.5, 15.0), 0.8f) << "flat open ground, 3.5 m behind";
  EXPECT_TRUE(std::isnan(at(perception::kTraversability, 0.3, 29.7))) << "never seen: unknown";
  EXPECT_TRUE(std::isnan(map.elevation()(map.rows() - 1, 0)));
}

TEST(TerrainPerception, FreeSpaceClearsABoxThatLeft) {
  auto with_box = grid_from([](double x, double y) { return (std::abs(x - 19) < 0.6 && std::abs(y - 15) < 0.6) ? 0.8 : 0.0; });
  auto without = grid_from([](double, double) { return 0.0; });
  TerrainPerception perception(config_for(30));
  ASSERT_TRUE(scan_into(perception, with_box, 15, 15, 0).accepted);
  const auto& map = perception.map();
  // The highest known elevation over the box's place (its front face is what the LiDAR sees).
  auto highest_over_box = [&] {
    float highest = -1;
    for (size_t row = 0; row < map.rows(); ++row) {
      for (size_t col = 0; col < map.cols(); ++col) {
        const Eigen::Vector2d p = map.node_position(col, row);
        if (std::abs(p.x() - 19) < 0.6 && std::abs(p.y() - 15) < 0.6 && !std::isnan(map.elevation()(row, col))) {
          highest = std::max(highest, map.elevation()(row, col));
        }
      }
    }
    return highest;
  };
  EXPECT_GT(highest_over_box(), 0.5f) << "the box is seen";
  // Rays passing over the empty place lower the box's voxels below the occupancy threshold.
  // From 3 m, every ray over the box's place meets the ground within range and the map.
  for (int i = 0; i < 6; ++i) ASSERT_TRUE(scan_into(perception, without, 16, 15, 0).accepted);
  EXPECT_LT(highest_over_box(), 0.2f) << "cleared down to the ground";
}

// One return per scan into a single column, from a sensor 1.3 m up at the origin: the
// column's height is the running mean of the returns in its top voxel, reset when the top
// voxel changes.
TEST(TerrainPerception, AColumnsHeightIsTheMeanOfItsScansHighestReturns) {
  auto height_after = [](int fusion_scans, const std::vector<float>& returns_z) {
    PerceptionConfig config = config_for(10);
    config.surface_fusion_scans = fusion_scans;
    TerrainPerception perception(config);
    Eigen::Isometry3d sensor_pose = Eigen::Isometry3d::Identity();
    sensor_pose.translate(Eigen::Vector3d(0, 0, 1.3));
    for (float z : returns_z) {
      const std::vector<sim::LidarPoint> point{{3.1f, 3.1f, z - 1.3f, 0}};  // the column x, y in [3.0, 3.2)
      EXPECT_TRUE(perception.add_scan(view_of(point), sensor_pose).accepted);
    }
    const auto& map = perception.map();
    const auto cell = Eigen::Index(std::floor(3.1 / map.resolution_m()));
    return double(map.elevation()(cell, cell));
  };
  // All in the voxel z in [0, 0.2): 0.05, then (0.05 + 0.09) / 2, then the mean of three.
  EXPECT_NEAR(height_after(10, {0.05f}), 0.05, 1e-6);
  EXPECT_NEAR(height_after(10, {0.05f, 0.09f}), 0.07, 1e-6);
  EXPECT_NEAR(height_after(10, {0.05f, 0.09f, 0.13f}), 0.09, 1e-6);
  EXPECT_NEAR(height_after(1, {0.05f, 0.09f, 0.13f}), 0.13, 1e-6) << "1 scan: the latest return alone";
  // To the bit: the return's height in the map frame (0.013 - 1.3 back on the sensor's 1.3 m),
  // where s + (r - s) from the 0.05 m before would round to the next float.
  EXPECT_EQ(height_after(1, {0.05f, 0.013f}), double(float(double(0.013f - 1.3f) + 1.3)));
  // Past 2 scans an exponential mean: 0.07 + (0.13 - 0.07) / 2.
  EXPECT_NEAR(height_after(2, {0.05f, 0.09f, 0.13f}), 0.10, 1e-6);
  // A return in the voxel above makes it the top: its height alone, not a mean with the old voxel's.
  EXPECT_NEAR(height_after(10, {0.05f, 0.09f, 0.33f}), 0.33, 1e-6);
  EXPECT_THROW(TerrainPerception([] {
                 PerceptionConfig config;
                 config.surface_fusion_scans = 0;
                 return config;
               }()),
               std::invalid_argument);
}

// Every cell of the slope fit's disc round (row, col) has a height (a cell off the map has none).
bool window_known(const terrain::TerrainGrid& map, const perception::TraversabilityConfig& config, int row, int col) {
  const int reach = perception::window_reach_cells(map, config);
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      const int r = row + dr, c = col + dc;
      if (dr * dr + dc * dc > reach * reach) continue;
      if (r < 0 || c < 0 || r >= int(map.rows()) || c >= int(map.cols()) || std::isnan(map.elevation()(r, c))) return false;
    }
  }
  return true;
}

// Driving towards a 22 deg face (under the 25 deg tilt limit), scan after scan: the latest
// returns alone give each cell a slope that moves by about 1.9 deg from scan to scan, and
// cells of it flicker over the limit; averaged over 10 scans it holds.
TEST(TerrainPerception, SurfaceFusionSteadiesTheSlopeFromScanToScan) {
  const double slope = std::tan(22 * M_PI / 180);
  const auto truth = grid_from([&](double x, double) { return x > 14 ? slope * (x - 14) : 0.0; });  // a face ahead
  struct Spread {
    double median_std_deg, mean_deg;
    size_t obstacle_flags;  // cells marked over the tilt limit, summed over the late scans
  };
  auto spread = [&](int fusion_scans) {
    PerceptionConfig config = config_for(30);
    config.surface_fusion_scans = fusion_scans;
    TerrainPerception perception(config);
    const auto& map = perception.map();
    // Cells on the face, 1-3.5 m up it, within 3 m of the rover's line. (Higher up, from
    // 17.6 m, the cells read 25-28 deg in the late scans either way: a bias, not noise.)
    std::vector<std::pair<size_t, size_t>> cells;
    for (size_t row = 0; row < map.rows(); ++row) {
      for (size_t col = 0; col < map.cols(); ++col) {
        const Eigen::Vector2d p = map.node_position(col, row);
        if (p.x() > 15 && p.x() < 17.5 && std::abs(p.y() - 15) < 3) cells.emplace_back(row, col);
      }
    }
    std::vector<std::vector<double>> slopes_deg(cells.size());
    Spread result{0, 0, 0};
    for (int i = 0; i <= 30; ++i) {
      EXPECT_TRUE(scan_into(perception, truth, 6 + 0.2 * i, 15, 0).accepted);  // towards the face, 0.2 m a scan
      if (i < 15) continue;
      for (size_t k = 0; k < cells.size(); ++k) {
        // A fit over a partly known window changes with the cells it has, not with what they measure.
        if (!window_known(map, config.traversability, int(cells[k].first), int(cells[k].second))) continue;
        const double s = map.layer(perception::kSlope)(cells[k].first, cells[k].second);
        slopes_deg[k].push_back(s * 180 / M_PI);
        result.obstacle_flags += map.layer(perception::kTraversability)(cells[k].first, cells[k].second) == 0.0f;
      }
    }
    std::vector<double> stds;
    for (const auto& series : slopes_deg) {
      if (series.size() < 8) continue;
      double mean = 0, square = 0;
      for (double v : series) mean += v / series.size();
      for (double v : series) square += (v - mean) * (v - mean) / series.size();
      stds.push_back(std::sqrt(square));
      result.mean_deg += mean;
    }
    EXPECT_GT(stds.size(), 20u) << "cells with a known window in 8 of the late scans";
    if (stds.empty()) return result;
    result.mean_deg /= double(stds.size());
    std::nth_element(stds.begin(), stds.begin() + stds.size() / 2, stds.end());
    result.median_std_deg = stds[stds.size() / 2];
    std::printf("surface_fusion_scans %d: %zu cells of known window, slope %.2f deg, std from scan to scan (median) "
                "%.2f deg, %zu obstacle flags\n",
                fusion_scans, stds.size(), result.mean_deg, result.median_std_deg, result.obstacle_flags);
    return result;
  };
  const Spread latest = spread(1), fused = spread(10);
  EXPECT_GT(latest.median_std_deg, 1.0) << "the noise this mends is there";
  EXPECT_GT(latest.obstacle_flags, 0u);
  EXPECT_LT(fused.median_std_deg, 0.5 * latest.median_std_deg);
  EXPECT_EQ(fused.obstacle_flags, 0u);
  EXPECT_NEAR(fused.mean_deg, 22.0, 1.0) << "steadier, not biased";
}

TEST(TerrainPerception, BadCloudsAreRejectedWithAReason) {
  TerrainPerception perception(config_for(30));
  std::vector<sim::LidarPoint> points(100, sim::LidarPoint{NAN, NAN, NAN, 0});
  auto view = view_of(points);
  auto result = perception.add_scan(view, Eigen::Isometry3d::Identity());
  EXPECT_FALSE(result.accepted);
  EXPECT_EQ(result.warning, "cloud ignored: no finite point");
  view.fields.pop_back();
  view.fields.erase(view.fields.begin() + 2);  // no z
  result = perception.add_scan(view, Eigen::Isometry3d::Identity());
  EXPECT_FALSE(result.accepted);
  EXPECT_EQ(result.warning, "cloud ignored: no 'z' field");
  view = view_of(points);
  view.point_step = 8;  // x, y, z cannot fit
  result = perception.add_scan(view, Eigen::Isometry3d::Identity());
  EXPECT_NE(result.warning.find("does not fit in point_step 8"), std::string::npos) << result.warning;
  view = view_of(points);
  view.data_size = 10;
  EXPECT_NE(perception.add_scan(view, Eigen::Isometry3d::Identity()).warning.find("data holds 10 bytes"),
            std::string::npos);
  EXPECT_EQ(perception.map_version(), 0u) << "nothing was inserted";
}

TEST(TerrainPerception, PriorSeedsUnseenCellsUntilObserved) {
  const auto truth = grid_from([](double x, double) { return 0.05 * x; });
  TerrainPerception perception(config_for(30));
  perception.set_prior(truth);
  const auto& map = perception.map();
  EXPECT_NEAR(map.elevation()(0, map.cols() - 1), 0.05 * map.node_position(map.cols() - 1, 0).x(), 1e-4);
  EXPECT_EQ(map.layer(perception::kObserved)(0, map.cols() - 1), 0.0f);
  EXPECT_FALSE(std::isnan(map.layer(perception::kTraversability)(0, map.cols() - 1))) << "the planner can use it";
  ASSERT_TRUE(scan_into(perception, truth, 15, 15, 0).accepted);
  EXPECT_GT(perception.observed_fraction(), 0.0);
}

TEST(PoseHistory, InterpolatesAndRefusesWhatItNoLongerHolds) {
  perception::PoseHistory history(1.0);
  for (int i = 0; i <= 30; ++i) {
    perception::StampedPose pose;
    pose.time_s = 0.1 * i;
    pose.position = Eigen::Vector3d(0.1 * i, 0, 0);
    pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d::UnitZ()));
    history.add(pose);
  }
  const auto mid = history.at(2.55);
  ASSERT_TRUE(mid);
  EXPECT_NEAR(mid->position.x(), 2.55, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(mid->orientation).angle(), 2.55, 1e-9);  // 0.1 rad per 0.1 s
  EXPECT_FALSE(history.at(0.5)) << "older than the 1 s history";
  EXPECT_FALSE(history.at(3.5)) << "too far past the newest";
  EXPECT_TRUE(history.at(3.05));
  // What a cloud may wait for: too far ahead now, a pose for it may still come; an old one never.
  EXPECT_TRUE(history.is_too_far_ahead(3.5));
  EXPECT_FALSE(history.is_too_far_ahead(3.05));
  EXPECT_FALSE(history.is_too_far_ahead(0.5));
  EXPECT_TRUE(perception::PoseHistory().is_too_far_ahead(0.0)) << "no pose yet";
}

}  // namespace
