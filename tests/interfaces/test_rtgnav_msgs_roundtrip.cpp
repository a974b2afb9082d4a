// Each rtgnav_msgs type with every field set survives serialize -> deserialize intact.
#include <gtest/gtest.h>

#include <cmath>

#include "cdr_bytes.hpp"
#include "rtgnav_msgs/msg/MissionStatusPubSubTypes.h"
#include "rtgnav_msgs/msg/PowerForecastPubSubTypes.h"
#include "rtgnav_msgs/msg/PowerSamplePubSubTypes.h"
#include "rtgnav_msgs/msg/PowerStatusPubSubTypes.h"
#include "rtgnav_msgs/msg/SplineTrajectoryPubSubTypes.h"
#include "rtgnav_msgs/msg/TerrainMapPubSubTypes.h"
#include "rtgnav_msgs/msg/TrackingStatusPubSubTypes.h"

using rtgnav_tests::Bytes;
using rtgnav_tests::deserialize;
using rtgnav_tests::serialize;

namespace {

template <typename PubSubType, typename Message>
void expect_round_trip(const Message& message) {
  const Bytes bytes = serialize<PubSubType>(message);
  EXPECT_EQ((deserialize<PubSubType, Message>(bytes)), message);
}

std_msgs::msg::Header header(const char* frame) {
  std_msgs::msg::Header h;
  h.stamp().sec(42);
  h.stamp().nanosec(7);
  h.frame_id(frame);
  return h;
}

TEST(RtgnavMsgs, PowerSample) {
  rtgnav_msgs::msg::PowerSample m;
  m.header(header("base_link"));
  m.consumed_w(187.5);
  m.base_w(100.0);
  m.motion_w(87.5);
  m.linear_w(60.25);
  m.rotational_w(-1.5);
  m.resistance_w(28.75);
  m.available_w(200.0);
  m.rtg_w(110.0);
  m.solar_w(90.0);
  expect_round_trip<rtgnav_msgs::msg::PowerSamplePubSubType>(m);
}

TEST(RtgnavMsgs, PowerStatus) {
  rtgnav_msgs::msg::PowerStatus m;
  m.header(header("base_link"));
  m.state(rtgnav_msgs::msg::PowerStatus_Constants::STATE_LOW_BATTERY);
  m.available_w(200.0);
  m.limit_w(200.0);
  m.consumed_w(150.0);
  m.margin_w(50.0);
  m.base_w(100.0);
  m.motion_budget_w(100.0);
  m.peak_consumed_w(199.0);
  m.planned_consumed_w(148.5);
  m.planned_error_w(1.5);
  m.over_limit(false);
  m.hold_requested(true);
  m.nominal_fallback(true);
  m.battery_soc(0.21);
  m.battery_reserve_soc(0.2);
  m.battery_energy_wh(105.0);
  m.battery_capacity_wh(500.0);
  m.energy_consumed_wh(12.5);
  m.energy_available_wh(20.0);
  m.time_over_limit_s(0.25);
  m.violation_count(3);
  expect_round_trip<rtgnav_msgs::msg::PowerStatusPubSubType>(m);
}

TEST(RtgnavMsgs, PowerForecast) {
  rtgnav_msgs::msg::PowerForecast m;
  m.header(header("base_link"));
  m.start_time().sec(3);
  m.period_s(1.0);
  m.available_w({200.0, 199.5, 0.0});
  m.limit_w({210.0, 209.5, 10.0});
  expect_round_trip<rtgnav_msgs::msg::PowerForecastPubSubType>(m);
}

TEST(RtgnavMsgs, SplineTrajectory) {
  rtgnav_msgs::msg::SplineTrajectory m;
  m.header(header("map"));
  m.start_time().sec(100);
  m.start_time().nanosec(250000000);
  m.trajectory_id(9);
  m.planner_mode(rtgnav_msgs::msg::SplineTrajectory_Constants::MODE_ENERGY);
  m.piece_durations_s({2.0, 3.5});
  for (int k = 0; k < 12; ++k) {
    m.coefficients_x().push_back(0.5 * k);
    m.coefficients_y().push_back(-0.25 * k);
    m.coefficients_yaw().push_back(0.125 * k);
  }
  m.piece_is_wait({false, true});
  m.power_sample_period_s(0.01);
  m.planned_power_w({100.0, 150.0, 198.9});
  m.power_limit_w(200.0);
  m.planned_peak_power_w(198.9);
  m.planned_energy_wh(0.15);
  m.planning_time_s(0.08);
  expect_round_trip<rtgnav_msgs::msg::SplineTrajectoryPubSubType>(m);
}

TEST(RtgnavMsgs, TrackingStatus) {
  rtgnav_msgs::msg::TrackingStatus m;
  m.header(header("map"));
  m.trajectory_id(7);
  m.mode(rtgnav_msgs::msg::TrackingStatus_Constants::MODE_POWER_AWARE);
  m.source(rtgnav_msgs::msg::TrackingStatus_Constants::SOURCE_FALLBACK);
  m.warning("solve failed");
  m.cross_track_error_m(-0.02);
  m.speed_error_m_s(0.01);
  m.solve_time_s(0.003);
  m.iterations(6);
  m.solver_status(-1);
  m.commanded_speed_m_s(0.8);
  m.commanded_yaw_rate_rad_s(-0.1);
  m.power_bias_w(2.5);
  expect_round_trip<rtgnav_msgs::msg::TrackingStatusPubSubType>(m);
}

TEST(RtgnavMsgs, TerrainMap) {
  rtgnav_msgs::msg::TerrainMap m;
  m.header(header("map"));
  m.info().resolution(0.2f);
  m.info().width(3);
  m.info().height(2);
  m.info().origin().position().x(-1.0);
  m.info().origin().position().y(2.0);
  for (const char* name : {"elevation", "traversability"}) {
    rtgnav_msgs::msg::TerrainLayer layer;
    layer.name(name);
    layer.unit(std::string(name) == "elevation" ? "m" : "1");
    layer.data({0.0f, 0.5f, 1.0f, 1.5f, 2.0f, NAN});
    m.layers().push_back(layer);
  }
  m.map_version(5);
  m.observed_fraction(0.75f);
  // NaN != NaN: compare the round trip field by field where the layers hold one.
  const Bytes bytes = serialize<rtgnav_msgs::msg::TerrainMapPubSubType>(m);
  const auto decoded =
      deserialize<rtgnav_msgs::msg::TerrainMapPubSubType, rtgnav_msgs::msg::TerrainMap>(bytes);
  ASSERT_EQ(decoded.layers().size(), 2u);
  EXPECT_EQ(decoded.layers()[1].name(), "traversability");
  EXPECT_TRUE(std::isnan(decoded.layers()[1].data()[5]));
  EXPECT_EQ(decoded.layers()[0].data()[4], 2.0f);
  EXPECT_EQ(decoded.info(), m.info());
  EXPECT_EQ(decoded.map_version(), 5u);
  EXPECT_EQ(serialize<rtgnav_msgs::msg::TerrainMapPubSubType>(decoded), bytes);

  for (auto& layer : m.layers()) layer.data().back() = -3.0f;
  expect_round_trip<rtgnav_msgs::msg::TerrainMapPubSubType>(m);
}

TEST(RtgnavMsgs, MissionStatus) {
  rtgnav_msgs::msg::MissionStatus m;
  m.header(header("map"));
  m.state(rtgnav_msgs::msg::MissionStatus_Constants::STATE_DRIVING);
  m.scenario("crater_field");
  m.message("replanning around a boulder");
  m.elapsed_s(61.5);
  m.distance_to_goal_m(12.25);
  m.distance_travelled_m(40.0);
  m.consumed_w(180.0);
  m.available_w(200.0);
  m.battery_soc(0.85);
  m.replan_count(4);
  expect_round_trip<rtgnav_msgs::msg::MissionStatusPubSubType>(m);
}

}  // namespace
