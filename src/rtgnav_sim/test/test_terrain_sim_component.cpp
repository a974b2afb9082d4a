// terrain_sim in isolation: fake /cmd_vel in, /odom, /power/measured and /points asserted.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "geometry_msgs/msg/twist.hpp"
#include "nav_msgs/msg/odometry.hpp"
#include "rtgnav_msgs/msg/power_sample.hpp"
#include "rtgnav_msgs/msg/terrain_map.hpp"
#include "rtgnav_power/motion_power.hpp"
#include "rtgnav_terrain/heightmap_io.hpp"
#include "rtgnav_terrain/terrain_map_message.hpp"
#include "rtgnav_testing/component_fixture.hpp"
#include "sensor_msgs/msg/point_cloud2.hpp"

using namespace std::chrono_literals;
using rtgnav_testing::ComponentFixture;
using rtgnav_testing::FixtureOptions;

namespace {

constexpr const char* kComponent = "rtgnav_sim::TerrainSimComponent";

// A flat 20 m field, no mismatch, a small LiDAR: everything predictable.
FixtureOptions flat_field(std::vector<rtgnav::Parameter> extra = {}) {
  FixtureOptions options;
  options.parameters = {{"terrain.size_m", std::vector<double>{20.0, 20.0}},
                        {"terrain.resolution_m", 0.2},
                        {"terrain.hills.count", int64_t{0}},
                        {"terrain.craters.count", int64_t{0}},
                        {"terrain.rocks.count", int64_t{0}},
                        {"terrain.roughness.amplitude_m", 0.0},
                        {"mission.start.x_m", 5.0},
                        {"mission.start.y_m", 5.0},
                        {"mission.goal.x_m", 15.0},
                        {"mission.goal.y_m", 15.0},
                        {"sim.mismatch.resistance_pct", 0.0},
                        {"sim.lidar.channels", int64_t{4}},
                        {"sim.lidar.horizontal_samples", int64_t{64}}};
  options.parameters.insert(options.parameters.end(), extra.begin(), extra.end());
  return options;
}

geometry_msgs::msg::Twist twist(double v, double omega) {
  geometry_msgs::msg::Twist t;
  t.linear().x(v);
  t.angular().z(omega);
  return t;
}

TEST(TerrainSimComponent, FollowsCmdVelAndStopsOnTheDeadman) {
  ComponentFixture fixture(kComponent, flat_field());
  auto& odom = fixture.record<nav_msgs::msg::Odometry>("/odom");
  auto& power = fixture.record<rtgnav_msgs::msg::PowerSample>("/power/measured");
  // 0.5 m/s for 3 s (60 commands at 20 Hz), then silence.
  fixture.publish_every<geometry_msgs::msg::Twist>("/cmd_vel", 50ms, std::vector<geometry_msgs::msg::Twist>(60, twist(0.5, 0.0)));
  fixture.advance(3s);
  const auto moving = *odom.last();
  EXPECT_NEAR(moving.twist().twist().linear().x(), 0.5, 1e-9) << "reached after 1 s at 0.5 m/s^2";
  // 1 s ramp (0.25 m) then 2 s at 0.5 m/s (1 m), less the first 50 ms without a command.
  EXPECT_NEAR(moving.pose().pose().position().x(), 5.0 + 1.25, 0.03);
  EXPECT_NEAR(moving.pose().pose().position().y(), 5.0, 1e-9);
  EXPECT_NEAR(moving.pose().pose().position().z(), 0.0, 1e-9);
  // Constant speed on flat ground: P_cons = P_base + (C0 + C1 v + C2 v^2) v = 100 + 23.625 W.
  EXPECT_NEAR(power.last()->consumed_w(), 123.625, 1e-9);
  rtgnav::power::MotionState state;
  state.xdot_m_s = 0.5;
  EXPECT_DOUBLE_EQ(power.last()->consumed_w(), rtgnav::power::motion_power({}, state).consumed.value_w);
  EXPECT_DOUBLE_EQ(power.last()->available_w(), 200.0);

  fixture.advance(3s);  // the deadman: no command for 0.5 s, then 1 s of braking
  EXPECT_DOUBLE_EQ(odom.last()->twist().twist().linear().x(), 0.0);
  EXPECT_DOUBLE_EQ(power.last()->consumed_w(), 100.0) << "standing still costs the base load";
}

TEST(TerrainSimComponent, PublishesADecodablePointCloud) {
  ComponentFixture fixture(kComponent, flat_field());
  auto& points = fixture.record<sensor_msgs::msg::PointCloud2>("/points", rtgnav::QoS(5));
  ASSERT_TRUE(points.wait_for(1, 1s));
  const auto& cloud = *points.last();
  ASSERT_EQ(cloud.fields().size(), 4u);
  const char* names[] = {"x", "y", "z", "intensity"};
  for (uint32_t i = 0; i < 4; ++i) {
    EXPECT_EQ(cloud.fields()[i].name(), names[i]);
    EXPECT_EQ(cloud.fields()[i].offset(), 4 * i);
    EXPECT_EQ(cloud.fields()[i].datatype(), sensor_msgs::msg::PointField_Constants::FLOAT32);
  }
  EXPECT_EQ(cloud.point_step(), 16u);
  EXPECT_EQ(cloud.row_step(), 16u * cloud.width());
  EXPECT_EQ(cloud.data().size(), size_t(cloud.row_step()) * cloud.height());
  // Channels at -25, -11.7, 1.7, 15 deg: the lower two hit the plane 1 m below the sensor.
  EXPECT_EQ(cloud.width(), 2u * 64u);
  for (uint32_t i = 0; i < cloud.width(); ++i) {
    float z;
    std::memcpy(&z, cloud.data().data() + i * cloud.point_step() + cloud.fields()[2].offset(), sizeof z);
    ASSERT_NEAR(z, -1.0f, 1e-3f);
  }
}

TEST(TerrainSimComponent, BadParametersAreErrorsNamingTheKey) {
  try {
    ComponentFixture fixture(kComponent, flat_field({{"mission.start.x_m", 50.0}}));
    FAIL() << "a start off the map must be an error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("mission.start"), std::string::npos) << error.what();
  }
  try {
    ComponentFixture fixture(kComponent, flat_field({{"terrain.resolution_m", -0.1}}));
    FAIL() << "a negative resolution must be an error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("terrain.resolution_m"), std::string::npos) << error.what();
  }
}

TEST(TerrainSimComponent, StartOnABoulderAndUnreadableHeightmapsAreErrors) {
  // A heightmap with a 0.5 m boulder where the rover would start.
  rtgnav::terrain::TerrainGrid grid = rtgnav::terrain::TerrainGrid::covering({0, 0}, {20, 20}, 0.2);
  for (size_t row = 0; row < grid.rows(); ++row) {
    for (size_t col = 0; col < grid.cols(); ++col) {
      if ((grid.node_position(col, row) - Eigen::Vector2d(5, 5)).norm() < 0.4) grid.height_at_node(col, row) = 0.5f;
    }
  }
  const std::string path = "/tmp/rtgnav_sim_boulder_" + std::to_string(getpid()) + ".pgm";
  rtgnav::terrain::save_heightmap(grid, path, {1.0, 0.0});
  try {
    ComponentFixture fixture(kComponent, flat_field({{"terrain.heightmap.file", path},
                                                     {"terrain.heightmap.height_scale_m", 1.0}}));
    FAIL() << "a start on a boulder must be an error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("on a boulder or step"), std::string::npos) << error.what();
  }
  // The same map loads and runs with the start moved off the boulder.
  ComponentFixture moved(kComponent, flat_field({{"terrain.heightmap.file", path},
                                                 {"terrain.heightmap.height_scale_m", 1.0},
                                                 {"mission.start.x_m", 12.0}}));
  auto& odom = moved.record<nav_msgs::msg::Odometry>("/odom");
  ASSERT_TRUE(odom.wait_for(1, 1s));
  EXPECT_NEAR(odom.last()->pose().pose().position().x(), 12.0, 1e-9);
  std::remove(path.c_str());
  try {
    ComponentFixture missing(kComponent, flat_field({{"terrain.heightmap.file", std::string("/nonexistent/map.pgm")}}));
    FAIL() << "an unreadable heightmap must be an error";
  } catch (const rtgnav::terrain::HeightmapError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/map.pgm"), std::string::npos) << error.what();
  }
}

TEST(TerrainSimComponent, ReadsAScenarioFileAndRejectsItsTypos) {
  const std::string path = "/tmp/rtgnav_sim_scenario_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(path) << "scenario: {name: test, seed: 7}\n"
                         "terrain:\n"
                         "  size_m: [20, 20]\n"
                         "  resolution_m: 0.2\n"
                         "  hills: {count: 0}\n  craters: {count: 0}\n  rocks: {count: 0}\n"
                         "  roughness: {amplitude_m: 0.0}\n"
                         "  heightmap: null\n"
                         "rover: {mass_kg: 150.0}\n"
                         "power: {base_w: 90.0}\n"
                         "mission:\n  start: {x_m: 8.0, y_m: 9.0, yaw_rad: 0.0}\n  goal: {x_m: 15.0, y_m: 15.0}\n"
                         "sim: {mismatch: {resistance_pct: 0.0}, lidar: {channels: 2, horizontal_samples: 8}}\n";
  ComponentFixture fixture(kComponent, {.parameters = {{"scenario_file", path}}});
  auto& odom = fixture.record<nav_msgs::msg::Odometry>("/odom");
  auto& power = fixture.record<rtgnav_msgs::msg::PowerSample>("/power/measured");
  ASSERT_TRUE(odom.wait_for(1, 1s));
  EXPECT_DOUBLE_EQ(odom.last()->pose().pose().position().x(), 8.0);
  EXPECT_DOUBLE_EQ(odom.last()->pose().pose().position().y(), 9.0);
  ASSERT_TRUE(power.wait_for(1, 1s));
  EXPECT_DOUBLE_EQ(power.last()->consumed_w(), 90.0) << "the scenario's power: section";
  EXPECT_EQ(fixture.component().get_parameter_as<int64_t>("scenario.seed"), 7);

  std::ofstream(path) << "terrain:\n  size_m: [20, 20]\n  hils: {count: 2}\n";
  try {
    ComponentFixture typo(kComponent, {.parameters = {{"scenario_file", path}}});
    FAIL() << "an unknown key must be an error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(path + ":3: unknown key 'terrain.hils.count'"), std::string::npos)
        << error.what();
  }
  std::remove(path.c_str());
}

TEST(TerrainSimComponent, SendsTheCoarsePriorDemWhenAsked) {
  // A heightmap ramp, 0.1 m per m in x: the prior must sample it every 2 m.
  rtgnav::terrain::TerrainGrid ramp = rtgnav::terrain::TerrainGrid::covering({0, 0}, {20, 20}, 0.2);
  for (size_t row = 0; row < ramp.rows(); ++row) {
    for (size_t col = 0; col < ramp.cols(); ++col) ramp.height_at_node(col, row) = float(0.1 * ramp.node_position(col, row).x());
  }
  const std::string path = "/tmp/rtgnav_sim_ramp_" + std::to_string(getpid()) + ".pgm";
  rtgnav::terrain::save_heightmap(ramp, path, {2.0, 0.0});
  ComponentFixture fixture(kComponent, flat_field({{"terrain.heightmap.file", path},
                                                   {"terrain.heightmap.height_scale_m", 2.0},
                                                   {"sim.publish_prior_map", true},
                                                   {"mission.prior_map_resolution_m", 2.0}}));
  std::remove(path.c_str());
  auto& prior = fixture.record<rtgnav_msgs::msg::TerrainMap>("/terrain/prior", rtgnav::TransientLocalQoS(1));
  ASSERT_TRUE(prior.wait_for(1, 100ms));
  const auto grid = rtgnav::terrain::grid_from_message(*prior.last());
  EXPECT_DOUBLE_EQ(grid.resolution_m(), 2.0);
  EXPECT_EQ(grid.cols(), 11u);  // 20 m every 2 m
  ASSERT_EQ(prior.last()->layers().size(), 1u);
  for (size_t col = 0; col < grid.cols(); ++col) {
    // 8-bit PGM: 2 m / 255 steps, so within 4 mm of the ramp.
    EXPECT_NEAR(grid.height_at_node(col, 5), 0.1 * grid.node_position(col, 5).x(), 0.005) << "column " << col;
  }
}

}  // namespace
