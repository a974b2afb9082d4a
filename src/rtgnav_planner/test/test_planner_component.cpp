// planner in isolation: a map, odometry and a goal in; /trajectory, /plan and the status out.
#include <gtest/gtest.h>

#include "geometry_msgs/msg/pose_stamped.hpp"
#include "nav_msgs/msg/odometry.hpp"
#include "nav_msgs/msg/path.hpp"
#include "rtgnav_msgs/msg/planner_status.hpp"
#include "rtgnav_msgs/msg/power_status.hpp"
#include "rtgnav_msgs/msg/spline_trajectory.hpp"
#include "rtgnav_msgs/msg/terrain_map.hpp"
#include "rtgnav_testing/component_fixture.hpp"

using namespace std::chrono_literals;
using rtgnav_testing::ComponentFixture;

namespace {

// A flat 20 m x 20 m map at 0.2 m, all free but a wall of obstacles at x = 10..10.4 from y = 0 to 12.
rtgnav_msgs::msg::TerrainMap flat_map() {
  rtgnav_msgs::msg::TerrainMap map;
  map.header().frame_id("map");
  map.info().resolution(0.2f);
  map.info().width(100);
  map.info().height(100);
  rtgnav_msgs::msg::TerrainLayer elevation, traversability;
  elevation.name("elevation");
  traversability.name("traversability");
  elevation.data().assign(100 * 100, 0.0f);
  traversability.data().assign(100 * 100, 1.0f);
  for (int row = 0; row < 60; ++row) {
    for (int col = 50; col < 52; ++col) traversability.data()[size_t(row) * 100 + size_t(col)] = 0.0f;
  }
  map.layers().push_back(elevation);
  map.layers().push_back(traversability);
  return map;
}

nav_msgs::msg::Odometry at(double x, double y) {
  nav_msgs::msg::Odometry odom;
  odom.pose().pose().position().x(x);
  odom.pose().pose().position().y(y);
  odom.pose().pose().orientation().w(1.0);
  return odom;
}

geometry_msgs::msg::PoseStamped goal(double x, double y) {
  geometry_msgs::msg::PoseStamped pose;
  pose.header().frame_id("map");
  pose.pose().position().x(x);
  pose.pose().position().y(y);
  pose.pose().orientation().w(1.0);
  return pose;
}

TEST(PlannerComponent, PlansAroundTheWallAndPublishesTrajectoryPathAndStatus) {
  ComponentFixture fixture("rtgnav_planner::PlannerComponent");
  auto& trajectory = fixture.record<rtgnav_msgs::msg::SplineTrajectory>("/trajectory", rtgnav::TransientLocalQoS(1));
  auto& path = fixture.record<nav_msgs::msg::Path>("/plan", rtgnav::TransientLocalQoS(1));
  auto& status = fixture.record<rtgnav_msgs::msg::PlannerStatus>("/planner/status", rtgnav::TransientLocalQoS(1));
  fixture.publish("/terrain/map", flat_map(), rtgnav::TransientLocalQoS(1));
  fixture.publish("/odom", at(4, 4), rtgnav::SensorDataQoS());
  fixture.publish("/goal_pose", goal(16, 4), rtgnav::TransientLocalQoS(1));
  ASSERT_TRUE(trajectory.wait_for(1, 5s));
  const auto& t = *trajectory.last();
  const size_t pieces = t.piece_durations_s().size();
  ASSERT_GT(pieces, 1u);
  EXPECT_EQ(t.coefficients_x().size(), 6 * pieces);
  EXPECT_EQ(t.coefficients_yaw().size(), 6 * pieces);
  EXPECT_DOUBLE_EQ(t.coefficients_x()[0], 4.0) << "piece 0 starts at the rover";
  EXPECT_LE(t.planned_peak_power_w(), t.power_limit_w());
  EXPECT_EQ(t.planner_mode(), rtgnav_msgs::msg::SplineTrajectory_Constants::MODE_ENERGY);
  EXPECT_FALSE(t.planned_power_w().empty());
  ASSERT_TRUE(path.wait_for(1, 1s));
  double highest_y = 0;
  for (const auto& pose : path.last()->poses()) highest_y = std::max(highest_y, pose.pose().position().y());
  EXPECT_GT(highest_y, 12.0) << "around the end of the wall at y = 12";
  ASSERT_TRUE(status.wait_for(1, 1s));
  EXPECT_EQ(status.last()->state(), rtgnav_msgs::msg::PlannerStatus_Constants::STATE_PLANNED);
  EXPECT_EQ(status.last()->trajectory_id(), t.trajectory_id());
}

TEST(PlannerComponent, AGoalInAnObstacleIsAFailureWithItsReasonAndNoTrajectory) {
  ComponentFixture fixture("rtgnav_planner::PlannerComponent");
  auto& trajectory = fixture.record<rtgnav_msgs::msg::SplineTrajectory>("/trajectory", rtgnav::TransientLocalQoS(1));
  auto& status = fixture.record<rtgnav_msgs::msg::PlannerStatus>("/planner/status", rtgnav::TransientLocalQoS(1));
  fixture.publish("/goal_pose", goal(10.1, 4), rtgnav::TransientLocalQoS(1));
  ASSERT_TRUE(status.wait_for(1, 1s));
  EXPECT_EQ(status.last()->state(), rtgnav_msgs::msg::PlannerStatus_Constants::STATE_WAITING);
  EXPECT_EQ(status.last()->reason(), "no terrain map yet");
  fixture.publish("/terrain/map", flat_map(), rtgnav::TransientLocalQoS(1));
  fixture.publish("/odom", at(4, 4), rtgnav::SensorDataQoS());
  ASSERT_TRUE(status.wait_until([](const auto& s) {
    return s.state() == rtgnav_msgs::msg::PlannerStatus_Constants::STATE_FAILED;
  }, 2s));
  EXPECT_NE(status.last()->reason().find("is in an obstacle"), std::string::npos) << status.last()->reason();
  EXPECT_EQ(trajectory.count(), 0u) << "never an empty or stale trajectory";
}

TEST(PlannerComponent, ReplansForANewObstacleAndHoldsWhenPowerBudgetAsks) {
  ComponentFixture fixture("rtgnav_planner::PlannerComponent");
  auto& trajectory = fixture.record<rtgnav_msgs::msg::SplineTrajectory>("/trajectory", rtgnav::TransientLocalQoS(1));
  auto& status = fixture.record<rtgnav_msgs::msg::PlannerStatus>("/planner/status", rtgnav::TransientLocalQoS(1));
  auto open = flat_map();
  for (auto& t : open.layers()[1].data()) t = 1.0f;  // no wall
  fixture.publish("/terrain/map", open, rtgnav::TransientLocalQoS(1));
  fixture.publish("/odom", at(4, 4), rtgnav::SensorDataQoS());
  fixture.publish("/goal_pose", goal(16, 4), rtgnav::TransientLocalQoS(1));
  ASSERT_TRUE(trajectory.wait_for(1, 2s));
  const uint32_t first = trajectory.last()->trajectory_id();
  fixture.advance(1s);  // replans for map changes come at most once a second
  // A boulder appears on the straight line: the corridor is blocked, so it replans.
  auto blocked = open;
  for (int row = 18; row < 23; ++row) {
    for (int col = 48; col < 53; ++col) blocked.layers()[1].data()[size_t(row) * 100 + size_t(col)] = 0.0f;
  }
  fixture.publish("/terrain/map", blocked, rtgnav::TransientLocalQoS(1));
  ASSERT_TRUE(trajectory.wait_for(2, 2s));
  EXPECT_GT(trajectory.last()->trajectory_id(), first);
  // The same map again, a second later: nothing in the new corridor, no replan.
  fixture.advance(1s);
  fixture.publish("/terrain/map", blocked, rtgnav::TransientLocalQoS(1));
  fixture.advance(200ms);
  EXPECT_EQ(trajectory.count(), 2u);

  rtgnav_msgs::msg::PowerStatus power;
  power.hold_requested(true);
  fixture.publish("/power/status", power);
  ASSERT_TRUE(trajectory.wait_for(3, 1s));
  ASSERT_EQ(trajectory.last()->piece_is_wait().size(), 1u);
  EXPECT_TRUE(trajectory.last()->piece_is_wait()[0]);
  EXPECT_EQ(status.last()->state(), rtgnav_msgs::msg::PlannerStatus_Constants::STATE_WAITING);
  power.hold_requested(false);
  fixture.publish("/power/status", power);
  ASSERT_TRUE(trajectory.wait_for(4, 2s));
  EXPECT_FALSE(trajectory.last()->piece_is_wait()[0]) << "released: on to the goal";
  EXPECT_EQ(status.last()->state(), rtgnav_msgs::msg::PlannerStatus_Constants::STATE_PLANNED);
}

}  // namespace
