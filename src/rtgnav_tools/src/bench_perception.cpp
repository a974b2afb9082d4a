// rtgnav bench perception: time per scan of the perception pipeline (filter, insert,
// traversability) for a 32 x 1024 LiDAR at 20 m range over generated lunar terrain, at
// 0.1 m and 0.2 m octree resolution, on one thread.
#include "bench_perception.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "rtgnav_perception/terrain_perception.hpp"
#include "rtgnav_sim/lidar.hpp"
#include "rtgnav_terrain/lunar_terrain.hpp"
#include "rtgnav_terrain/surface_pose.hpp"
#include "statistics.hpp"

namespace rtgnav_tools {
namespace {

using namespace rtgnav;

struct Stats {
  double median_ms, p99_ms, mean_ms;
};

Stats stats_of(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v;
  return {percentile(values, 0.5), percentile(values, 0.99), sum / double(values.size())};
}

}  // namespace

int bench_perception(const std::vector<std::string>& args) {
  bool json = false;
  int scans = 40;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--json") {
      json = true;
    } else if (args[i] == "--scans" && i + 1 < args.size()) {
      scans = std::max(1, std::atoi(args[++i].c_str()));
    } else {
      std::fprintf(stderr, "rtgnav bench perception: unknown option '%s' (--json, --scans N)\n", args[i].c_str());
      return 2;
    }
  }
  terrain::LunarTerrainParameters terrain_parameters;  // the scenario defaults: 60 m x 60 m at 0.1 m
  terrain_parameters.keep_clear = {{{10, 30}, 4.0}, {{50, 30}, 4.0}};
  const auto world = terrain::generate_lunar_terrain(terrain_parameters);
  const terrain::SurfaceMapper mapper(world.grid);
  const sim::LidarParameters lidar_parameters;  // 32 x 1024, 20 m
  const sim::Lidar lidar(world.grid, lidar_parameters);

  // The scans: the rover driving from (10, 30) to (50, 30).
  std::vector<std::vector<sim::LidarPoint>> clouds;
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < scans; ++i) {
    const double x = 10 + 40.0 * i / std::max(1, scans - 1), y = 30 + 2 * std::sin(0.3 * i);
    const auto pose = mapper.pose(x, y, 0.0);
    Eigen::Isometry3d sensor = Eigen::Isometry3d::Identity();
    sensor.translate(Eigen::Vector3d(x, y, pose.height_m) + lidar_parameters.mount_height_m * pose.normal);
    sensor.rotate(pose.orientation);
    clouds.push_back(lidar.scan(sensor.translation(), pose.orientation));
    poses.push_back(sensor);
  }
  double points = 0;
  for (const auto& c : clouds) points += double(c.size());
  points /= double(clouds.size());

  // 0.1 m and 0.2 m as configured by default, and 0.2 m with the statistical outlier
  // removal switched on (the costly optional stage), keyed 0.21 in the results.
  std::map<double, std::map<std::string, Stats>> results;
  for (double key : {0.1, 0.2, 0.21}) {
    const double resolution = key > 0.2 ? 0.2 : key;
    perception::PerceptionConfig config;
    config.octree_resolution_m = resolution;
    config.filter.voxel_leaf_m = resolution;  // one return per voxel is all the octree keeps
    config.filter.outlier_removal = key > 0.2;
    perception::TerrainPerception pipeline(config);
    std::map<std::string, std::vector<double>> samples;
    for (size_t i = 0; i < clouds.size(); ++i) {
      perception::PointCloudView view;
      view.data = reinterpret_cast<const uint8_t*>(clouds[i].data());
      view.data_size = clouds[i].size() * sizeof(sim::LidarPoint);
      view.width = uint32_t(clouds[i].size());
      view.height = 1;
      view.point_step = 16;
      view.row_step = 16 * view.width;
      view.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"intensity", 12, 7, 1}};
      const auto result = pipeline.add_scan(view, poses[i]);
      samples["filter"].push_back(result.timings.convert_ms + result.timings.filter_ms);
      samples["outlier_removal"].push_back(result.timings.outlier_ms);
      samples["insert"].push_back(result.timings.insert_ms);
      samples["traversability"].push_back(result.timings.traversability_ms);
      samples["total"].push_back(result.timings.total_ms());
      if (!json) std::fprintf(stderr, "\rresolution %.1f m%s: scan %zu/%zu", resolution, key > 0.2 ? " + outliers" : "",
                              i + 1, clouds.size());
    }
    if (!json) std::fprintf(stderr, "\n");
    for (auto& [stage, values] : samples) results[key][stage] = stats_of(values);
  }

  if (json) {
    std::printf("{\"scans\": %zu, \"points_per_scan\": %.0f", clouds.size(), points);
    for (const auto& [key, stages] : results) {
      const std::string suffix = key > 0.2 ? "0.2m_with_outlier_removal" : (key < 0.15 ? "0.1m" : "0.2m");
      for (const auto& [stage, s] : stages) {
        std::printf(", \"%s_%s_median_ms\": %.3f, \"%s_%s_p99_ms\": %.3f", stage.c_str(), suffix.c_str(), s.median_ms,
                    stage.c_str(), suffix.c_str(), s.p99_ms);
      }
    }
    std::printf("}\n");
  } else {
    std::printf("perception per scan: %zu scans, %.0f points each (32 x 1024 LiDAR, 20 m)\n", clouds.size(), points);
    std::printf("%-18s %-16s %10s %10s %10s\n", "resolution", "stage", "median_ms", "p99_ms", "mean_ms");
    for (const auto& [key, stages] : results) {
      const std::string label = key > 0.2 ? "0.2 m + outliers" : (key < 0.15 ? "0.1 m" : "0.2 m");
      for (const char* stage : {"filter", "outlier_removal", "insert", "traversability", "total"}) {
        const Stats& s = stages.at(stage);
        if (std::string(stage) == "outlier_removal" && key <= 0.2) continue;
        std::printf("%-18s %-16s %10.2f %10.2f %10.2f\n", label.c_str(), stage, s.median_ms, s.p99_ms, s.mean_ms);
      }
    }
  }
  return 0;
}

}  // namespace rtgnav_tools
