// planner in isolation: a map, odometry and a goal in; /trajectory, /plan and the status out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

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

// flat_map without its wall: open ground everywhere.
rtgnav_msgs::msg::TerrainMap open_map() {
  auto map = flat_map();
  for (auto& t : map.layers()[1].data()) t = 1.0f;
  return map;
}

// d^order x / dt^order of a published trajectory at t seconds after its start_time.
double x_derivative(const rtgnav_msgs::msg::SplineTrajectory& trajectory, double t, int order) {
  size_t piece = 0;
  while (piece + 1 < trajectory.piece_durations_s().size() && t > trajectory.piece_durations_s()[piece]) {
    t -= trajectory.piece_durations_s()[piece++];
  }
  double value = 0;
  for (int k = order; k < 6; ++k) {
    double factor = 1;
    for (int j = 0; j < order; ++j) factor *= k - j;
    value += factor * trajectory.coefficients_x()[6 * piece + size_t(k)] * std::pow(t, k - order);
  }
  return value;
}

double seconds(const builtin_interfaces::msg::Time& stamp) { return stamp.sec() + 1e-9 * stamp.nanosec(); }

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

// The component on an open map, the rover at (4, 4), a goal at (16, 4): planned once.
struct PlannedOnOpenGround {
  ComponentFixture fixture{"rtgnav_planner::PlannerComponent"};
  rtgnav_testing::Recorder<rtgnav_msgs::msg::SplineTrajectory>& trajectory =
      fixture.record<rtgnav_msgs::msg::SplineTrajectory>("/trajectory", rtgnav::TransientLocalQoS(1));
  rtgnav_testing::Recorder<rtgnav_msgs::msg::PlannerStatus>& status =
      fixture.record<rtgnav_msgs::msg::PlannerStatus>("/planner/status", rtgnav::TransientLocalQoS(1));
  const rtgnav_msgs::msg::TerrainMap open = open_map();
  PlannedOnOpenGround() {
    fixture.publish("/terrain/map", open, rtgnav::TransientLocalQoS(1));
    fixture.publish("/odom", at(4, 4), rtgnav::SensorDataQoS());
    fixture.publish("/goal_pose", goal(16, 4), rtgnav::TransientLocalQoS(1));
  }
};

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

TEST(PlannerComponent, AGoalInAnObstacleIsAFailureWithItsReasonAndIsRetriedOnTheNextMap) {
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
  // The same map again: tried again and failed again, the status published, the warning not.
  const size_t failures = status.count();
  testing::internal::CaptureStderr();
  fixture.publish("/terrain/map", flat_map(), rtgnav::TransientLocalQoS(1));
  ASSERT_TRUE(status.wait_for(failures + 1, 2s));
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_EQ(status.last()->state(), rtgnav_msgs::msg::PlannerStatus_Constants::STATE_FAILED);
  EXPECT_EQ(log.find("no plan:"), std::string::npos) << "said once, at the first failure: " << log;
  // A new map without the obstacle: the failed goal is planned again, without a new goal.
  fixture.publish("/terrain/map", open_map(), rtgnav::TransientLocalQoS(1));
  ASSERT_TRUE(trajectory.wait_for(1, 5s)) << status.last()->reason();
  EXPECT_EQ(status.last()->state(), rtgnav_msgs::msg::PlannerStatus_Constants::STATE_PLANNED);
}

// Issue 12's malformed data: a goal with an invalid quaternion or a NaN position is
// refused with its reason, and the goal before it stays the one planned to.
TEST(PlannerComponent, AGoalWithAnInvalidQuaternionOrPositionIsRejectedAndTheLastGoalStands) {
  PlannedOnOpenGround planned;
  ASSERT_TRUE(planned.trajectory.wait_for(1, 5s));
  auto zero_quaternion = goal(8, 8);
  zero_quaternion.pose().orientation().w(0.0);
  planned.fixture.publish("/goal_pose", zero_quaternion, rtgnav::TransientLocalQoS(1));
  ASSERT_TRUE(planned.status.wait_until([](const auto& s) {
    return s.state() == rtgnav_msgs::msg::PlannerStatus_Constants::STATE_FAILED;
  }, 2s));
  EXPECT_NE(planned.status.last()->reason().find("goal rejected: its orientation"), std::string::npos)
      << planned.status.last()->reason();
  EXPECT_NE(planned.status.last()->reason().find("is not a unit quaternion"), std::string::npos);
  auto nan_position = goal(std::nan(""), 8);
  planned.fixture.publish("/goal_pose", nan_position, rtgnav::TransientLocalQoS(1));
  ASSERT_TRUE(planned.status.wait_until([](const auto& s) {
    return s.reason().find("is not finite") != std::string::npos;
  }, 2s)) << planned.status.last()->reason();
  planned.fixture.advance(300ms);
  EXPECT_EQ(planned.trajectory.count(), 1u) << "no trajectory to a rejected goal";
  // A valid goal after the rejected ones is planned to.
  planned.fixture.publish("/odom", at(4, 4.5), rtgnav::SensorDataQoS());
  planned.fixture.publish("/goal_pose", goal(12, 4), rtgnav::TransientLocalQoS(1));
  ASSERT_TRUE(planned.trajectory.wait_for(2, 5s));
  const auto& last = *planned.trajectory.last();
  double t_end = 0;
  for (double d : last.piece_durations_s()) t_end += d;
  EXPECT_NEAR(x_derivative(last, t_end, 0), 12.0, 1e-3);
}

TEST(PlannerComponent, AMalformedMapIsAFailureAndTheLastGoodMapStays) {
  PlannedOnOpenGround planned;
  auto& [fixture, trajectory, status, open] = planned;
  ASSERT_TRUE(trajectory.wait_for(1, 2s));
  auto truncated = open;
  truncated.layers()[1].data().pop_back();
  fixture.publish("/terrain/map", truncated, rtgnav::TransientLocalQoS(1));
  ASSERT_TRUE(status.wait_until([](const auto& s) {
    return s.state() == rtgnav_msgs::msg::PlannerStatus_Constants::STATE_FAILED;
  }, 2s));
  EXPECT_NE(status.last()->reason().find("bad terrain map"), std::string::npos) << status.last()->reason();
  // A new goal is planned on the good map that came first.
  fixture.publish("/goal_pose", goal(16, 6), rtgnav::TransientLocalQoS(1));
  ASSERT_TRUE(trajectory.wait_for(2, 2s));
  EXPECT_EQ(status.last()->state(), rtgnav_msgs::msg::PlannerStatus_Constants::STATE_PLANNED);
}

TEST(PlannerComponent, ReplansForANewObstacleAndHoldsWhenPowerBudgetAsks) {
  PlannedOnOpenGround planned;
  auto& [fixture, trajectory, status, open] = planned;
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
  {
    // Continuous in velocity and acceleration: the replan starts from the old trajectory's
    // state at the replan time (the rover, still reported at the start, is within 1 m).
    const auto old_trajectory = trajectory.all()[0], replanned = trajectory.all()[1];
    const double elapsed_s = seconds(replanned->start_time()) - seconds(old_trajectory->start_time());
    ASSERT_GT(elapsed_s, 0.9);
    const double old_speed = x_derivative(*old_trajectory, elapsed_s, 1);
    ASSERT_GT(old_speed, 0.1) << "the old trajectory is under way at the replan time";
    EXPECT_NEAR(x_derivative(*replanned, 0, 1), old_speed, 0.05);
    EXPECT_NEAR(x_derivative(*replanned, 0, 2), x_derivative(*old_trajectory, elapsed_s, 2), 0.05);
  }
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

// The energy budget starts from the battery power_budget reports, not from the
// configuration's soc0: with 150 W available, driving the flat (about 160 W) drains a
// 0.5 Wh battery, which covers a 12 m drive when full but not at 21 % over its 20 % reserve.
TEST(PlannerComponent, TheEnergyBudgetStartsFromTheBatteryPowerBudgetReports) {
  const std::string config_path = testing::TempDir() + "planner_small_battery.yaml";
  std::ofstream(config_path) << "power:\n  limit_w: 150.0\n"
                                "  battery: {capacity_wh: 0.5, soc0: 1.0, reserve: 0.2, max_discharge_w: 60.0}\n";
  ComponentFixture fixture("rtgnav_planner::PlannerComponent", {.parameters = {{"power_config_file", config_path}}});
  auto& trajectory = fixture.record<rtgnav_msgs::msg::SplineTrajectory>("/trajectory", rtgnav::TransientLocalQoS(1));
  fixture.publish("/terrain/map", open_map(), rtgnav::TransientLocalQoS(1));
  fixture.publish("/odom", at(4, 4), rtgnav::SensorDataQoS());
  fixture.publish("/goal_pose", goal(16, 4), rtgnav::TransientLocalQoS(1));
  ASSERT_TRUE(trajectory.wait_for(1, 2s));
  const auto waits = [](const rtgnav_msgs::msg::SplineTrajectory& t) {
    return std::count(t.piece_is_wait().begin(), t.piece_is_wait().end(), true);
  };
  EXPECT_EQ(waits(*trajectory.last()), 0) << "a full battery covers the drive";

  rtgnav_msgs::msg::PowerStatus power;
  power.battery_capacity_wh(0.5);
  power.battery_soc(0.21);
  fixture.publish("/power/status", power);
  fixture.advance(100ms);
  fixture.publish("/goal_pose", goal(16, 5), rtgnav::TransientLocalQoS(1));
  ASSERT_TRUE(trajectory.wait_for(2, 2s));
  EXPECT_EQ(waits(*trajectory.last()), 1) << "at 21 %: it waits to recharge first";

  // power_budget gone quiet (issue 12): the planner says what it plans on, on its 1 s
  // watch or at the next plan, whichever comes first (this plan, from the moving rover on
  // that low battery, is refused: no stop before the reserve), and says it once.
  testing::internal::CaptureStderr();
  fixture.advance(1500ms);
  fixture.publish("/goal_pose", goal(16, 4), rtgnav::TransientLocalQoS(1));
  fixture.advance(2s);
  const std::string log = testing::internal::GetCapturedStderr();
  const std::string warning = "planning on the configured nominal cap 210.0 W and the last reported charge 21.0 %";
  EXPECT_NE(log.find(warning), std::string::npos) << log;
  EXPECT_EQ(log.find(warning), log.rfind(warning)) << "once per silence: " << log;
  std::remove(config_path.c_str());
}

// A replan from the rover's odometry starts at the odometry's instant, not at the time it
// is published: the rover drives on while the planner plans.
TEST(PlannerComponent, AReplanFromOdometryStartsAtTheOdometrysStamp) {
  PlannedOnOpenGround planned;
  auto& [fixture, trajectory, status, open] = planned;
  ASSERT_TRUE(trajectory.wait_for(1, 2s));
  fixture.advance(2s);
  auto strayed = at(6, 6.5);  // 2.5 m beside the straight trajectory: past replan_tracking_error_m
  const rtgnav::Time measured = fixture.now() - rtgnav::Duration::from_seconds(0.3);
  strayed.header().stamp(measured.to_msg());
  fixture.publish("/odom", strayed, rtgnav::SensorDataQoS());
  ASSERT_TRUE(trajectory.wait_for(2, 2s));
  const auto& replanned = *trajectory.last();
  EXPECT_NEAR(seconds(replanned.start_time()), seconds(measured.to_msg()), 1e-6);
  EXPECT_NEAR(replanned.coefficients_x()[0], 6.0, 1e-6) << "from the rover";
  EXPECT_NEAR(replanned.coefficients_y()[0], 6.5, 1e-6);
}

// A link cut: odometry on the trajectory, then none for more than replan_odometry_gap_s
// (0.5 s): the rover was on its own, and the planner replans from the odometry when it
// comes again (0.2 m beside the trajectory and standing: within replan_tracking_error_m, so
// a replan ahead on the trajectory would start on it, moving). A shorter gap is no reason.
TEST(PlannerComponent, OdometryAgainAfterAGapIsAReplanFromIt) {
  for (const double gap_s : {0.3, 0.8}) {
    PlannedOnOpenGround planned;
    auto& [fixture, trajectory, status, open] = planned;
    ASSERT_TRUE(trajectory.wait_for(1, 2s));
    const auto first = *trajectory.last();
    auto beside_the_trajectory = [&](double y_m) {
      auto odom = at(x_derivative(first, (fixture.now() - rtgnav::Time(first.start_time())).seconds(), 0), y_m);
      odom.header().stamp(fixture.now().to_msg());
      return odom;
    };
    fixture.advance(2s);
    fixture.publish("/odom", beside_the_trajectory(4.0), rtgnav::SensorDataQoS());
    fixture.advance(std::chrono::milliseconds(int(gap_s * 1000)));
    const auto resumed = beside_the_trajectory(4.2);
    fixture.publish("/odom", resumed, rtgnav::SensorDataQoS());
    fixture.advance(100ms);
    if (gap_s < 0.5) {
      EXPECT_FALSE(trajectory.wait_for(2, 500ms)) << "a gap of " << gap_s << " s";
      continue;
    }
    ASSERT_TRUE(trajectory.wait_for(2, 2s)) << "a gap of " << gap_s << " s";
    const auto& replanned = *trajectory.last();
    EXPECT_NEAR(seconds(replanned.start_time()), seconds(resumed.header().stamp()), 1e-6);
    EXPECT_NEAR(replanned.coefficients_x()[0], resumed.pose().pose().position().x(), 1e-6) << "from the odometry";
    EXPECT_NEAR(replanned.coefficients_y()[0], 4.2, 1e-6) << "from the odometry, not on the trajectory";
    EXPECT_NEAR(replanned.coefficients_x()[1], 0.0, 1e-9) << "standing, as the odometry says";
  }
}

// perception gone quiet (issue 12): the planner plans on the last map it has, warns once
// after map_stale_after_s (3 s) and says so in the status of each plan, until a map comes.
TEST(PlannerComponent, PlansOnTheLastMapWhenMapsStopAndSaysItIsStale) {
  PlannedOnOpenGround planned;
  auto& [fixture, trajectory, status, open] = planned;
  ASSERT_TRUE(trajectory.wait_for(1, 2s));
  EXPECT_EQ(status.last()->reason(), "") << "a fresh map";
  testing::internal::CaptureStderr();
  fixture.advance(4s);
  fixture.publish("/goal_pose", goal(16, 6), rtgnav::TransientLocalQoS(1));
  ASSERT_TRUE(trajectory.wait_for(2, 2s)) << "planned on the last map";
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_NE(log.find("no /terrain/map for"), std::string::npos) << log;
  EXPECT_NE(log.find("(perception down?): planning on the last map"), std::string::npos) << log;
  EXPECT_EQ(status.last()->state(), rtgnav_msgs::msg::PlannerStatus_Constants::STATE_PLANNED);
  EXPECT_EQ(status.last()->reason().rfind("on a stale map: no /terrain/map for 4.", 0), 0u) << status.last()->reason();

  fixture.publish("/terrain/map", open, rtgnav::TransientLocalQoS(1));
  fixture.advance(100ms);
  fixture.publish("/goal_pose", goal(16, 4), rtgnav::TransientLocalQoS(1));
  ASSERT_TRUE(trajectory.wait_for(3, 2s));
  EXPECT_EQ(status.last()->reason(), "") << "the map is fresh again";
}

// A new map with unknown (NaN) heights under the trajectory: the check of the trajectory on
// it fails, which is a reason to replan, not to end the component (a respawned perception's
// first map did that to the planner: an exception out of its callback, issue 12).
TEST(PlannerComponent, AMapWithUnknownHeightsUnderTheTrajectoryIsAReplanNotACrash) {
  PlannedOnOpenGround planned;
  auto& [fixture, trajectory, status, open] = planned;
  ASSERT_TRUE(trajectory.wait_for(1, 2s));
  fixture.advance(1100ms);  // past replan_min_interval_s
  auto unknown = open;
  for (size_t row = 15; row <= 25; ++row) {  // y = 3..5 m, across the route along y = 4
    for (size_t col = 40; col <= 60; ++col) unknown.layers()[0].data()[row * 100 + col] = std::nanf("");
  }
  const size_t statuses = status.count();
  testing::internal::CaptureStderr();
  fixture.publish("/terrain/map", unknown, rtgnav::TransientLocalQoS(1));
  EXPECT_NO_THROW(fixture.advance(200ms));
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_NE(log.find("replanning: the trajectory cannot be checked on the new map"), std::string::npos) << log;
  EXPECT_GT(status.count(), statuses) << "the replan said how it went";
}

}  // namespace
