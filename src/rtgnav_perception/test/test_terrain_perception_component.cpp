// terrain_perception in isolation: simulated PointCloud2 and odometry in, /terrain/map and
// /terrain/traversability asserted; a bad cloud is survived.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

#include "nav_msgs/msg/occupancy_grid.hpp"
#include "nav_msgs/msg/odometry.hpp"
#include "rtgnav_msgs/msg/terrain_map.hpp"
#include "rtgnav_sim/lidar.hpp"
#include "rtgnav_sim/point_cloud_message.hpp"
#include "rtgnav_terrain/surface_pose.hpp"
#include "rtgnav_terrain/terrain_map_message.hpp"
#include "rtgnav_core/component.hpp"
#include "rtgnav_core/executor.hpp"
#include "rtgnav_testing/child_process.hpp"
#include "rtgnav_testing/component_fixture.hpp"
#include "sensor_msgs/msg/point_cloud2.hpp"
#include "std_msgs/msg/string.hpp"

using namespace std::chrono_literals;
using rtgnav_testing::ComponentFixture;

namespace {

constexpr const char* kComponent = "rtgnav_perception::TerrainPerceptionComponent";

struct Recording {
  nav_msgs::msg::Odometry odom;
  sensor_msgs::msg::PointCloud2 cloud;
};

// What terrain_sim would publish at (x, y, psi) over a 0.1 m/m ramp in x.
Recording record_scan(double x, double y, double psi, rtgnav::Time stamp, int horizontal_samples = 256) {
  rtgnav::terrain::TerrainGrid truth = rtgnav::terrain::TerrainGrid::covering({0, 0}, {30, 30}, 0.05);
  for (size_t row = 0; row < truth.rows(); ++row) {
    for (size_t col = 0; col < truth.cols(); ++col) truth.height_at_node(col, row) = float(0.1 * truth.node_position(col, row).x());
  }
  const auto pose = rtgnav::terrain::SurfaceMapper(truth).pose(x, y, psi);
  const Eigen::Vector3d position(x, y, pose.height_m);
  rtgnav::sim::LidarParameters lidar;
  lidar.horizontal_samples = horizontal_samples;
  const auto points = rtgnav::sim::Lidar(truth, lidar).scan(position + pose.normal, pose.orientation);
  Recording r;
  r.odom.header().stamp(stamp.to_msg());
  r.odom.pose().pose().position().x(x);
  r.odom.pose().pose().position().y(y);
  r.odom.pose().pose().position().z(pose.height_m);
  r.odom.pose().pose().orientation().x(pose.orientation.x());
  r.odom.pose().pose().orientation().y(pose.orientation.y());
  r.odom.pose().pose().orientation().z(pose.orientation.z());
  r.odom.pose().pose().orientation().w(pose.orientation.w());
  r.cloud.header().stamp(stamp.to_msg());
  rtgnav::sim::fill_point_cloud(r.cloud, points);
  return r;
}

TEST(TerrainPerceptionComponent, BuildsTheTerrainMapFromCloudsAndOdometry) {
  ComponentFixture fixture(kComponent, {.parameters = {{"map.size_m", std::vector<double>{30.0, 30.0}}}});
  auto& map = fixture.record<rtgnav_msgs::msg::TerrainMap>("/terrain/map", rtgnav::TransientLocalQoS(1));
  auto& grid = fixture.record<nav_msgs::msg::OccupancyGrid>("/terrain/traversability", rtgnav::TransientLocalQoS(1));
  const Recording scan = record_scan(15, 15, 0, fixture.now());
  fixture.publish("/odom", scan.odom, rtgnav::SensorDataQoS());
  fixture.publish("/points", scan.cloud, rtgnav::SensorDataQoS());
  ASSERT_TRUE(map.wait_until([](const rtgnav_msgs::msg::TerrainMap& m) { return m.map_version() >= 1; }, 2s));
  const auto& m = *map.last();
  ASSERT_EQ(m.layers().size(), 8u);
  EXPECT_EQ(m.layers()[0].name(), "elevation");
  EXPECT_EQ(m.info().width(), 150u);
  EXPECT_FLOAT_EQ(m.info().resolution(), 0.2f);
  EXPECT_GT(m.observed_fraction(), 0.05f);
  // The cell at (17.1, 15.1): centre of column 85, row 75; the ramp is 0.1 x there.
  const size_t index = 75 * m.info().width() + 85;
  EXPECT_NEAR(m.layers()[0].data()[index], 0.1 * 17.1, 0.2);
  EXPECT_NEAR(m.layers()[1].data()[index], std::atan(0.1), 0.02) << "slope layer";
  // The OctoMap on request.
  const std::string path = "/tmp/rtgnav_octree_" + std::to_string(getpid()) + ".bt";
  std_msgs::msg::String request;
  request.data(path);
  fixture.publish("~/save_octree", request, rtgnav::QoS(1));
  fixture.advance(100ms);
  std::ifstream saved(path);
  std::string first_line;
  std::getline(saved, first_line);
  EXPECT_EQ(first_line, "# Octomap OcTree binary file");
  std::remove(path.c_str());
  ASSERT_TRUE(grid.wait_for(1, 1s));
  const auto& occupancy = *grid.last();
  EXPECT_EQ(occupancy.data().size(), 150u * 150u);
  EXPECT_EQ(occupancy.data()[0], -1) << "a corner never seen is unknown";
  EXPECT_GE(occupancy.data()[index], 0);
  EXPECT_LE(occupancy.data()[index], 30) << "a gentle ramp is cheap";
}

// A cloud that comes before the odometry of its instant (as queued clouds do when perception
// falls behind) waits for it instead of being skipped.
TEST(TerrainPerceptionComponent, ACloudAheadOfTheOdometryWaitsForIt) {
  ComponentFixture fixture(kComponent, {.parameters = {{"map.size_m", std::vector<double>{30.0, 30.0}}}});
  auto& map = fixture.record<rtgnav_msgs::msg::TerrainMap>("/terrain/map", rtgnav::TransientLocalQoS(1));
  Recording scan = record_scan(15, 15, 0, fixture.now());
  fixture.publish("/odom", scan.odom, rtgnav::SensorDataQoS());
  fixture.advance(500ms);
  scan.cloud.header().stamp(fixture.now().to_msg());  // 0.5 s past the only pose: too far to extrapolate
  fixture.publish("/points", scan.cloud, rtgnav::SensorDataQoS());
  EXPECT_FALSE(map.wait_until([](const rtgnav_msgs::msg::TerrainMap& m) { return m.map_version() >= 1; }, 1s))
      << "no pose for the cloud yet: nothing inserted";
  scan.odom.header().stamp(scan.cloud.header().stamp());
  fixture.publish("/odom", scan.odom, rtgnav::SensorDataQoS());
  ASSERT_TRUE(map.wait_until([](const rtgnav_msgs::msg::TerrainMap& m) { return m.map_version() >= 1; }, 2s))
      << "the odometry of its instant came: the waiting cloud inserted";
  EXPECT_GT(map.last()->observed_fraction(), 0.05f);
}

TEST(TerrainPerceptionComponent, SurvivesBadCloudsAndKeepsPublishing) {
  ComponentFixture fixture(kComponent, {.parameters = {{"map.size_m", std::vector<double>{30.0, 30.0}}}});
  auto& map = fixture.record<rtgnav_msgs::msg::TerrainMap>("/terrain/map", rtgnav::TransientLocalQoS(1));
  const Recording scan = record_scan(15, 15, 0, rtgnav::Time(0));
  // Odometry for 3 s at 10 Hz: the 2 s pose history then starts at about 1 s.
  fixture.publish_every<nav_msgs::msg::Odometry>("/odom", 100ms, std::function<std::optional<nav_msgs::msg::Odometry>(size_t)>(
      [&](size_t i) {
        if (i >= 30) return std::optional<nav_msgs::msg::Odometry>();
        nav_msgs::msg::Odometry odom = scan.odom;
        odom.header().stamp(fixture.now().to_msg());
        return std::optional<nav_msgs::msg::Odometry>(odom);
      }), rtgnav::SensorDataQoS());
  fixture.advance(3s);
  sensor_msgs::msg::PointCloud2 no_z = scan.cloud;
  no_z.fields().erase(no_z.fields().begin() + 2);
  no_z.header().stamp(fixture.now().to_msg());
  fixture.publish("/points", no_z, rtgnav::SensorDataQoS());
  fixture.publish("/points", scan.cloud, rtgnav::SensorDataQoS());  // stamped 0 s: older than the history
  fixture.advance(1s);
  EXPECT_EQ(fixture.received_by_component("/points"), 2u);
  EXPECT_EQ(map.count(), 0u) << "nothing was inserted: no map of unknown cells to replace a subscriber's last one";
  // A good scan after the bad ones, stamped within the pose history: mapped, and published at 2 Hz.
  sensor_msgs::msg::PointCloud2 good = scan.cloud;
  good.header().stamp((rtgnav::Time(0) + rtgnav::Duration::from_seconds(2.5)).to_msg());
  fixture.publish("/points", good, rtgnav::SensorDataQoS());
  ASSERT_TRUE(map.wait_for(1, 1s));
  EXPECT_EQ(map.last()->map_version(), 1u);
  const size_t before = map.count();
  fixture.advance(2s);
  EXPECT_GE(map.count(), before + 3) << "still publishing at 2 Hz";
}

TEST(TerrainPerceptionComponent, RefusesASurfaceFusionOutOfRangeByName) {
  rtgnav_test::isolate_dds();
  for (int64_t scans : {int64_t(0), int64_t(101), int64_t(1) << 40}) {
    try {
      rtgnav::load_component(kComponent, rtgnav::NodeOptions().append_parameter_override("surface_fusion_scans", scans));
      ADD_FAILURE() << "surface_fusion_scans " << scans << " was taken";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("surface_fusion_scans"), std::string::npos) << e.what();
    }
  }
}

TEST(TerrainPerceptionComponent, SeedsTheMapFromAPriorOnItsTopicAndRefusesAMalformedOne) {
  ComponentFixture fixture(kComponent, {.parameters = {{"map.size_m", std::vector<double>{30.0, 30.0}},
                                                       {"prior.topic", std::string("/terrain/prior")}}});
  auto& map = fixture.record<rtgnav_msgs::msg::TerrainMap>("/terrain/map", rtgnav::TransientLocalQoS(1));
  // A 1 m DEM of a 0.2 m/m ramp in y, as the simulator's sim.publish_prior_map sends it.
  rtgnav::terrain::TerrainGrid prior = rtgnav::terrain::TerrainGrid::covering({0, 0}, {30, 30}, 1.0);
  for (size_t row = 0; row < prior.rows(); ++row) {
    for (size_t col = 0; col < prior.cols(); ++col) prior.height_at_node(col, row) = float(0.2 * prior.node_position(col, row).y());
  }
  rtgnav_msgs::msg::TerrainMap malformed = rtgnav::terrain::terrain_map_message(prior, {{"elevation", "m"}}, fixture.now().to_msg());
  malformed.layers()[0].data().pop_back();
  fixture.publish("/terrain/prior", malformed, rtgnav::TransientLocalQoS(1));
  fixture.advance(100ms);
  EXPECT_EQ(fixture.received_by_component("/terrain/prior"), 1u);
  fixture.publish("/terrain/prior", rtgnav::terrain::terrain_map_message(prior, {{"elevation", "m"}}, fixture.now().to_msg()),
                  rtgnav::TransientLocalQoS(1));
  ASSERT_TRUE(map.wait_until([](const rtgnav_msgs::msg::TerrainMap& m) { return m.map_version() >= 1; }, 2s));
  const auto grid = rtgnav::terrain::grid_from_message(*map.last());
  for (const double y : {3.1, 14.9, 25.3}) EXPECT_NEAR(grid.height(12.0, y), 0.2 * y, 1e-3) << "y = " << y;
  EXPECT_FLOAT_EQ(map.last()->observed_fraction(), 0.0f) << "a prior is not an observation";
}

}  // namespace

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define RTGNAV_SANITIZER_ALLOCATOR 1
// The heap the sanitizer's allocator counts as in use (GCC installs no header for it).
extern "C" size_t __sanitizer_get_current_allocated_bytes();
#endif

namespace {

// Resident memory of this process [MiB], from /proc/self/status.
double resident_mib() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      double kib = 0;
      status >> kib;
      return kib / 1024.0;
    }
    status.ignore(1 << 12, '\n');
  }
  return NAN;
}

// What the flood test holds flat [MiB]: resident memory; under AddressSanitizer or
// ThreadSanitizer the heap in use by their allocator's count, since there resident memory
// grows with what the runtime keeps beside the heap (ASan's quarantine of freed blocks,
// TSan's shadow memory, probably) with the queue bounded all the same.
double memory_in_use_mib() {
#ifdef RTGNAV_SANITIZER_ALLOCATOR
  return double(__sanitizer_get_current_allocated_bytes()) / (1024.0 * 1024.0);
#else
  return resident_mib();
#endif
}

std::shared_ptr<rtgnav::SubscriptionBase> subscription_to(rtgnav::Node& node, const std::string& topic) {
  for (auto& subscription : node.get_subscriptions()) {
    if (subscription->get_topic_name() == topic) return subscription;
  }
  return nullptr;
}

}  // namespace

// Load (issue 12): 32 x 1024 clouds at 50 Hz for 10 s over DDS from another participant,
// into perception running in real time with a 0.05 m octree, which inserts one in well over
// 20 ms (about 85 ms here; at 0.1 m it kept up with this scan once the insertion went on bit
// grids, 500 of 500 taken, as at 0.2 m before). Its queue keeps the newest 5
// (points_queue_depth): memory stays flat, every cloud is either taken or counted as
// dropped, and the map still grows and is published meanwhile.
// Under ThreadSanitizer a 0.1 m octree, which it slows past the flood's rate all the same:
// at 0.05 m it inserted no cloud by the flood's halfway point.
#ifdef __SANITIZE_THREAD__
constexpr double kFloodOctreeResolutionM = 0.1;
#else
constexpr double kFloodOctreeResolutionM = 0.05;
#endif
TEST(TerrainPerceptionComponent, AFiftyHertzFloodOfCloudsKeepsMemoryBoundedAndCountsWhatItDrops) {
  rtgnav_test::isolate_dds();
  auto perception_context = rtgnav::Context::make();
  auto sensor_context = rtgnav::Context::make();
  auto perception = rtgnav::load_component(
      kComponent, rtgnav::NodeOptions().with_context(perception_context)
                      .append_parameter_override("map.size_m", std::vector<double>{30.0, 30.0})
                      .append_parameter_override("octree_resolution_m", kFloodOctreeResolutionM)
                      .append_parameter_override("filter.voxel_leaf_m", kFloodOctreeResolutionM));
  auto sensor = std::make_shared<rtgnav::Node>("flood_sensor", rtgnav::NodeOptions().with_context(sensor_context));
  auto points = sensor->create_publisher<sensor_msgs::msg::PointCloud2>("/points", rtgnav::SensorDataQoS());
  auto odom = sensor->create_publisher<nav_msgs::msg::Odometry>("/odom", rtgnav::SensorDataQoS());
  ASSERT_TRUE(rtgnav_test::wait_until(
      [&] { return points->get_subscription_count() == 1 && odom->get_subscription_count() == 1; }));
  std::vector<uint32_t> maps;  // map versions seen
  std::mutex maps_mutex;
  auto map_reader = sensor->create_subscription<rtgnav_msgs::msg::TerrainMap>(
      "/terrain/map", rtgnav::TransientLocalQoS(1), [&](const rtgnav_msgs::msg::TerrainMap& m) {
        std::lock_guard<std::mutex> lock(maps_mutex);
        maps.push_back(m.map_version());
      });
  rtgnav::SingleThreadedExecutor perception_executor, sensor_executor;
  perception_executor.add_node(perception);
  sensor_executor.add_node(sensor);
  std::thread perception_thread([&] { perception_executor.spin(); });
  std::thread sensor_thread([&] { sensor_executor.spin(); });

  Recording scan = record_scan(15, 15, 0, rtgnav::Time(0), 1024);
  constexpr int kClouds = 500;  // 10 s at 50 Hz
  // From 2 s in, once a map is out: the scan's octree built (under AddressSanitizer the first
  // insertion ends after 2 s; sampled at 2 s, the octree's 19 MiB would count as growth).
  double memory_from_mib = NAN;
  uint32_t version_at_half = 0;  // the last map seen halfway through the flood
  auto tick = std::chrono::steady_clock::now();
  for (int i = 0; i < kClouds; ++i) {
    if (i == kClouds / 2) {
      std::lock_guard<std::mutex> lock(maps_mutex);
      if (!maps.empty()) version_at_half = maps.back();
    }
    const auto stamp = sensor->now().to_msg();
    scan.odom.header().stamp(stamp);
    scan.cloud.header().stamp(stamp);
    odom->publish(scan.odom);
    points->publish(scan.cloud);
    if (i >= 100 && std::isnan(memory_from_mib)) {
      std::lock_guard<std::mutex> lock(maps_mutex);
      if (!maps.empty()) memory_from_mib = memory_in_use_mib();
    }
    tick += 20ms;
    std::this_thread::sleep_until(tick);
  }
  // The last queued clouds are taken (0.5 s each under AddressSanitizer at 0.1 m: 1 s left 9
  // in the reader there, neither taken nor yet counted as dropped; 0.05 m takes longer).
  const auto cloud_subscription = subscription_to(*perception, "/points");
  ASSERT_NE(cloud_subscription, nullptr);
  rtgnav_test::wait_until([&] {
    return cloud_subscription->dds_message_count() + cloud_subscription->dropped_message_count() >= uint64_t(kClouds - 5);
  }, std::chrono::seconds(30));
  const double memory_end_mib = memory_in_use_mib();
  perception_executor.cancel();
  sensor_executor.cancel();
  perception_thread.join();
  sensor_thread.join();

  const uint64_t taken = cloud_subscription->dds_message_count(), dropped = cloud_subscription->dropped_message_count();
  std::printf("%d clouds of %zu bytes published: %llu taken, %llu dropped; %s %.1f MiB from 2 s in and a map, "
              "%.1f MiB at the end\n",
              kClouds, scan.cloud.data().size(), static_cast<unsigned long long>(taken),
              static_cast<unsigned long long>(dropped),
#ifdef RTGNAV_SANITIZER_ALLOCATOR
              "heap in use",
#else
              "resident",
#endif
              memory_from_mib, memory_end_mib);
  EXPECT_GT(dropped, 0u) << "a 50 Hz flood is more than this octree can take";
  EXPECT_GE(taken, 2u) << "the flood is taken from, not only dropped";
  // Every cloud taken or counted; the ones a best-effort link lost before the first taken
  // one would not be (none expected on loopback).
  EXPECT_LE(taken + dropped, uint64_t(kClouds));
  EXPECT_GE(taken + dropped, uint64_t(kClouds - 5));
  EXPECT_FALSE(std::isnan(memory_from_mib)) << "no map from 2 s in to the flood's end";
  EXPECT_LT(memory_end_mib - memory_from_mib, 50.0) << "a queue of 5 clouds: memory stays flat";
  std::lock_guard<std::mutex> lock(maps_mutex);
  ASSERT_FALSE(maps.empty());
  std::printf("map version %u halfway, %u at the end\n", unsigned(version_at_half), unsigned(maps.back()));
  // Growth, not a speed: each inserted cloud is one map version, and under AddressSanitizer
  // an insertion is several times slower (118 in the 10 s here without it).
  EXPECT_GT(version_at_half, 0u) << "maps published while the flood keeps perception busy";
  EXPECT_GT(maps.back(), version_at_half) << "the map still grows from the clouds it takes in the flood's second half";
}
