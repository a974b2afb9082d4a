// nmpc_tracker in isolation: fake /trajectory and /odom in; /cmd_vel and ~/status out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "geometry_msgs/msg/twist.hpp"
#include "nav_msgs/msg/odometry.hpp"
#include "rtgnav_msgs/msg/power_sample.hpp"
#include "rtgnav_msgs/msg/power_status.hpp"
#include "rtgnav_msgs/msg/spline_trajectory.hpp"
#include "rtgnav_msgs/msg/tracking_status.hpp"
#include "rtgnav_nmpc/nmpc_controller.hpp"
#include "rtgnav_planner/trajectory_message.hpp"
#include "rtgnav_power/motion_power.hpp"
#include "rtgnav_power/power_config.hpp"
#include "rtgnav_testing/component_fixture.hpp"

using namespace std::chrono_literals;
using rtgnav_testing::ComponentFixture;
namespace Tracking = rtgnav_msgs::msg::TrackingStatus_Constants;

namespace {

// The component's behaviour, not its speed: the solve's wall-clock deadline (25 ms in
// config/nmpc.yaml) out of the way, so a slow machine or a sanitizer build (3x slower)
// tests the same thing. The deadline's fallback is tested in the controller's own tests.
rtgnav_testing::FixtureOptions untimed() {
  rtgnav_testing::FixtureOptions options;
  options.parameters.emplace_back("deadline_s", 1.0);
  return options;
}

// untimed() with one parameter more.
template <typename Value>
rtgnav_testing::FixtureOptions untimed_with(const char* name, Value value) {
  rtgnav_testing::FixtureOptions options = untimed();
  options.parameters.emplace_back(name, value);
  return options;
}

// Rest to rest from (0, 0) to (5, 0) in 10 s, starting at `start`.
rtgnav_msgs::msg::SplineTrajectory straight(rtgnav::Time start, uint32_t id) {
  rtgnav::planner::BoundaryState<3> from, to;
  to.position = {5.0, 0.0, 0.0};
  const auto spline = rtgnav::planner::QuinticSpline<3>::minimum_jerk(from, to, {}, {10.0});
  rtgnav_msgs::msg::SplineTrajectory message;
  message.header().frame_id("map");
  message.start_time(start.to_msg());
  message.trajectory_id(id);
  rtgnav::planner::append_pieces(message, spline, {false});
  return message;
}

nav_msgs::msg::Odometry at(double x, double y) {
  nav_msgs::msg::Odometry odom;
  odom.header().frame_id("map");
  odom.pose().pose().position().x(x);
  odom.pose().pose().position().y(y);
  odom.pose().pose().orientation().w(1.0);
  return odom;
}

TEST(NmpcTrackerComponent, HoldsStillWithoutATrajectoryThenTracksOneFromItsStart) {
  ComponentFixture fixture("rtgnav_nmpc::NmpcTrackerComponent", untimed());
  auto& cmd = fixture.record<geometry_msgs::msg::Twist>("/cmd_vel");
  auto& status = fixture.record<rtgnav_msgs::msg::TrackingStatus>("/nmpc_tracker/status");
  fixture.advance(500ms);
  ASSERT_TRUE(cmd.wait_for(5, 1s));
  for (const auto& twist : cmd.all()) EXPECT_EQ(twist->linear().x(), 0.0) << "no trajectory: still";
  EXPECT_EQ(status.last()->source(), Tracking::SOURCE_IDLE);

  fixture.publish("/odom", at(0, 0), rtgnav::SensorDataQoS());
  fixture.publish("/trajectory", straight(fixture.now(), 3), rtgnav::TransientLocalQoS(1));
  const size_t before = cmd.count();
  fixture.advance(1s);
  ASSERT_TRUE(cmd.wait_for(before + 15, 1s));
  // From rest, within the rate limit (0.5 m/s^2 at 20 Hz), and forward along the line.
  double previous = 0;
  for (size_t i = before; i < cmd.count(); ++i) {
    const double v = cmd.all()[i]->linear().x();
    EXPECT_LE(std::abs(v - previous), 0.5 * 0.05 + 1e-9) << "no jump at command " << i;
    previous = v;
  }
  EXPECT_GT(previous, 0.01);
  EXPECT_EQ(status.last()->source(), Tracking::SOURCE_SOLVED) << status.last()->warning();
  EXPECT_EQ(status.last()->trajectory_id(), 3u);
  EXPECT_EQ(status.last()->mode(), Tracking::MODE_PAPER);
  EXPECT_GT(status.last()->iterations(), 0);
}

// A replan that starts later on (the planner's lookahead): the current trajectory is
// tracked until then, not the new one's start at rest.
TEST(NmpcTrackerComponent, ATrajectoryThatStartsLaterTakesOverAtItsStart) {
  ComponentFixture fixture("rtgnav_nmpc::NmpcTrackerComponent", untimed());
  auto& status = fixture.record<rtgnav_msgs::msg::TrackingStatus>("/nmpc_tracker/status");
  fixture.publish("/odom", at(0, 0), rtgnav::SensorDataQoS());
  fixture.publish("/trajectory", straight(fixture.now(), 1), rtgnav::TransientLocalQoS(1));
  fixture.advance(1s);
  ASSERT_TRUE(status.wait_until([](const auto& s) { return s.trajectory_id() == 1; }, 1s));
  const rtgnav::Time later = fixture.now() + rtgnav::Duration::from_seconds(1.0);
  fixture.publish("/trajectory", straight(later, 2), rtgnav::TransientLocalQoS(1));
  fixture.advance(900ms);
  ASSERT_TRUE(status.wait_until([&](const auto& s) { return rtgnav::Time(s.header().stamp()) >= later - rtgnav::Duration::from_seconds(0.15); }, 1s));
  EXPECT_EQ(status.last()->trajectory_id(), 1u) << "before its start: the current one";
  EXPECT_EQ(status.last()->source(), Tracking::SOURCE_SOLVED) << status.last()->warning();
  EXPECT_GT(status.last()->commanded_speed_m_s(), 0.01) << "driving on, not stopped at the new start";
  fixture.advance(200ms);
  ASSERT_TRUE(status.wait_until([](const auto& s) { return s.trajectory_id() == 2; }, 1s)) << "from its start: the new one";
}

TEST(NmpcTrackerComponent, BadOdometryAndBadTrajectoriesStopTheRoverWithAWarning) {
  ComponentFixture fixture("rtgnav_nmpc::NmpcTrackerComponent", untimed());
  auto& cmd = fixture.record<geometry_msgs::msg::Twist>("/cmd_vel");
  auto& status = fixture.record<rtgnav_msgs::msg::TrackingStatus>("/nmpc_tracker/status");
  fixture.publish("/odom", at(0, 0), rtgnav::SensorDataQoS());
  fixture.publish("/trajectory", straight(fixture.now(), 1), rtgnav::TransientLocalQoS(1));
  fixture.advance(1s);
  ASSERT_TRUE(status.wait_until([](const auto& s) { return s.source() == Tracking::SOURCE_SOLVED; }, 1s));

  fixture.publish("/odom", at(NAN, 0), rtgnav::SensorDataQoS());
  fixture.advance(200ms);
  ASSERT_TRUE(status.wait_until([](const auto& s) { return s.source() == Tracking::SOURCE_SAFE_STOP; }, 1s));
  EXPECT_NE(status.last()->warning().find("odometry"), std::string::npos) << status.last()->warning();
  EXPECT_EQ(cmd.last()->linear().x(), 0.0);

  fixture.publish("/odom", at(0, 0), rtgnav::SensorDataQoS());
  // Each refused with a warning naming it and why, and a zero command.
  auto expect_refused = [&](const rtgnav_msgs::msg::SplineTrajectory& message, const std::string& why) {
    fixture.publish("/trajectory", message, rtgnav::TransientLocalQoS(1));
    fixture.advance(200ms);
    const std::string refused = "refused trajectory " + std::to_string(message.trajectory_id());
    ASSERT_TRUE(status.wait_until([&](const auto& s) { return s.warning().find(refused) != std::string::npos; }, 1s))
        << refused;
    EXPECT_NE(status.last()->warning().find(why), std::string::npos) << status.last()->warning();
    EXPECT_EQ(status.last()->source(), Tracking::SOURCE_SAFE_STOP);
    EXPECT_EQ(cmd.last()->linear().x(), 0.0);
  };
  expect_refused(straight(fixture.now() - rtgnav::Duration::from_seconds(100), 2), "ended");  // over before it arrived
  auto empty = straight(fixture.now(), 4);
  empty.piece_durations_s().clear();
  expect_refused(empty, "no pieces");
  auto truncated = straight(fixture.now(), 5);
  truncated.coefficients_y().pop_back();
  expect_refused(truncated, "coefficients");
  auto not_finite = straight(fixture.now(), 6);  // issue 12: a path with NaN
  not_finite.coefficients_x()[1] = NAN;
  expect_refused(not_finite, "non-finite coefficient");
}

// power_budget killed (issue 12): its last cap stands only power_status_timeout_s (1 s);
// then the configured nominal cap, said in the status and the log, until it is back.
TEST(NmpcTrackerComponent, FallsBackToTheNominalCapWhenPowerStatusStops) {
  auto options = untimed();
  options.parameters.emplace_back("mode", std::string("power_aware"));
  ComponentFixture fixture("rtgnav_nmpc::NmpcTrackerComponent", options);
  auto& status = fixture.record<rtgnav_msgs::msg::TrackingStatus>("/nmpc_tracker/status");
  rtgnav_msgs::msg::PowerStatus power;
  power.limit_w(150.0);
  for (int i = 0; i < 5; ++i) {
    fixture.publish("/power/status", power, rtgnav::QoS(10));
    fixture.advance(100ms);
  }
  ASSERT_TRUE(status.last());
  EXPECT_DOUBLE_EQ(status.last()->power_limit_w(), 150.0);
  EXPECT_FALSE(status.last()->nominal_power_fallback());
  fixture.advance(500ms);  // 0.6 s since the last: within the timeout
  EXPECT_DOUBLE_EQ(status.last()->power_limit_w(), 150.0);
  fixture.advance(600ms);
  EXPECT_DOUBLE_EQ(status.last()->power_limit_w(), 200.0) << "the paper's rover's nominal cap";
  EXPECT_TRUE(status.last()->nominal_power_fallback());
  fixture.publish("/power/status", power, rtgnav::QoS(10));
  fixture.advance(50ms);
  EXPECT_DOUBLE_EQ(status.last()->power_limit_w(), 150.0) << "back";
  EXPECT_FALSE(status.last()->nominal_power_fallback());
}

// The power-aware bias learns from each /power/measured sample against the motion over its
// tick: the mean of the tick's two odometry speeds and the change of those means. The first
// pairing sets the bias to measured minus the model at that state; later ones move it by
// 1 - exp(-gap / power_bias_time_constant_s); a sample without odometry of its own instant
// teaches nothing, and one that comes before its odometry waits for it.
TEST(NmpcTrackerComponent, PowerAwareBiasPairsEachPowerSampleWithTheMotionOfItsTick) {
  auto options = untimed();
  options.parameters.emplace_back("mode", std::string("power_aware"));
  ComponentFixture fixture("rtgnav_nmpc::NmpcTrackerComponent", options);
  auto& status = fixture.record<rtgnav_msgs::msg::TrackingStatus>("/nmpc_tracker/status");
  auto odometry = [&](double v_m_s, std::optional<rtgnav::Time> stamp = std::nullopt) {
    nav_msgs::msg::Odometry odom = at(0, 0);
    odom.header().stamp(stamp.value_or(fixture.now()).to_msg());
    odom.twist().twist().linear().x(v_m_s);
    return odom;
  };
  auto power = [](rtgnav::Time sampled, double consumed_w) {
    rtgnav_msgs::msg::PowerSample message;
    message.header().stamp(sampled.to_msg());
    message.consumed_w(consumed_w);
    return message;
  };
  for (int i = 0; i < 2; ++i) {
    fixture.publish("/odom", odometry(0.5), rtgnav::SensorDataQoS());
    fixture.advance(10ms);
  }
  const rtgnav::Time steady = fixture.now();  // its tick: 0.5 m/s throughout, not accelerating
  fixture.publish("/odom", odometry(0.5), rtgnav::SensorDataQoS());
  fixture.advance(5ms);
  // 400 W at an instant without odometry: were it paired with any state, the filter would
  // mix it into the bias below.
  fixture.publish("/power/measured", power(fixture.now(), 400.0), rtgnav::SensorDataQoS());
  fixture.advance(5ms);
  fixture.publish("/odom", odometry(0.7), rtgnav::SensorDataQoS());  // mean 0.6 m/s, 10 m/s^2: a very different state
  fixture.advance(10ms);
  fixture.publish("/power/measured", power(steady, 180.0), rtgnav::SensorDataQoS());
  fixture.advance(50ms);
  ASSERT_TRUE(status.last());
  const rtgnav::power::PowerConfig rover;  // the component's default: the paper's rover
  auto model_w = [&](double v_m_s, double a_m_s2) {
    rtgnav::power::MotionState state;
    state.xdot_m_s = v_m_s;
    state.xddot_m_s2 = a_m_s2;
    return rtgnav::power::motion_power(rover.rover, state, rover.options).consumed.value_w;
  };
  const double first_bias_w = 180.0 - model_w(0.5, 0.0);
  EXPECT_NEAR(status.last()->power_bias_w(), first_bias_w, 1e-9);

  // A sample ahead of its tick's odometry (another topic over DDS), then the odometry.
  const rtgnav::Time later = fixture.now();  // 70 ms after `steady`, 60 ms after the last odometry (0.7 m/s)
  fixture.publish("/power/measured", power(later, 190.0), rtgnav::SensorDataQoS());
  fixture.advance(1ms);
  fixture.publish("/odom", odometry(0.7, later), rtgnav::SensorDataQoS());  // its tick: mean 0.7 m/s
  fixture.advance(50ms);
  // The mean speeds 0.6 and 0.7 m/s belong to their ticks' midpoints: (10 + 60) / 2 ms apart.
  const double later_sample_w = 190.0 - model_w(0.7, (0.7 - 0.6) / 0.035);
  const double weight = 1 - std::exp(-0.070 / rtgnav::nmpc::ControllerConfig().power_bias_time_constant_s);
  EXPECT_NEAR(status.last()->power_bias_w(), first_bias_w + weight * (later_sample_w - first_bias_w), 1e-9);
}

// Odometry says the wheels are still below the last command (fresh, at 100 Hz): each solve
// starts from their speed, so no command asks more than a_max dt above it; from its own
// last commands (the lag allowance out of the way) the controller ramps on past them.
TEST(NmpcTrackerComponent, SolvesFromTheWheelsSpeedWhileTheyLagItsCommands) {
  auto commands_with_the_wheels_held = [](double lag_threshold_m_s) {
    ComponentFixture fixture("rtgnav_nmpc::NmpcTrackerComponent", untimed_with("speed_lag_threshold_m_s", lag_threshold_m_s));
    auto& cmd = fixture.record<geometry_msgs::msg::Twist>("/cmd_vel");
    // The rover 1 m behind the trajectory's start: the controller wants to speed up.
    fixture.publish("/trajectory", straight(fixture.now(), 4), rtgnav::TransientLocalQoS(1));
    for (int tick = 0; tick < 50; ++tick) {
      nav_msgs::msg::Odometry odom = at(-1, 0);
      odom.header().stamp(fixture.now().to_msg());  // wheels at 0 m/s, whatever was commanded
      fixture.publish("/odom", odom, rtgnav::SensorDataQoS());
      fixture.advance(10ms);
    }
    EXPECT_TRUE(cmd.wait_for(8, 1s));
    double fastest = 0;
    for (const auto& twist : cmd.all()) fastest = std::max(fastest, twist->linear().x());
    return fastest;
  };
  const double a_dt = 0.5 * 0.05;  // the paper's rover at 20 Hz
  const double from_the_wheels = commands_with_the_wheels_held(5e-4);
  EXPECT_GT(from_the_wheels, 0.5 * a_dt) << "it does ask to speed up";
  EXPECT_LE(from_the_wheels, a_dt + 1e-6);  // the controller's own bound check
  EXPECT_GT(commands_with_the_wheels_held(1e9), 3 * a_dt);
}

// straight()'s line in closed form: x(t) = 5 (10 s^3 - 15 s^4 + 6 s^5) and its speed
// v(t) = 5/10 (30 s^2 - 60 s^3 + 30 s^4), s = t / 10.
double line_x(double t_s) {
  const double s = t_s / 10;
  return 5 * s * s * s * (10 - 15 * s + 6 * s * s);
}
double line_v(double t_s) {
  const double s = t_s / 10;
  return 0.5 * 30 * s * s * (1 - s) * (1 - s);
}
// Its speed where a reference resumed for a rover standing at x(t_s) may ask: the line's
// from t_s to where it is 1 cm on (nearest_time's tolerance), x found by bisection.
double line_v_resumed_from(double t_s) {
  double before = t_s, after = 10.0;
  while (after - before > 1e-9) {
    const double mid = 0.5 * (before + after);
    (line_x(mid) > line_x(t_s) + 0.01 ? after : before) = mid;
  }
  return line_v(before);
}

// Odometry on straight()'s line at `x_m`, stamped now.
void publish_odometry(ComponentFixture& fixture, double x_m, double v_m_s) {
  nav_msgs::msg::Odometry odom = at(x_m, 0);
  odom.header().stamp(fixture.now().to_msg());
  odom.twist().twist().linear().x(v_m_s);
  fixture.publish("/odom", odom, rtgnav::SensorDataQoS());
}

// The reference speed of the first solved step after `after` (the status' command less its
// speed error) and when it was.
std::pair<double, rtgnav::Time> reference_speed_of_the_first_step_after(
    rtgnav_testing::Recorder<rtgnav_msgs::msg::TrackingStatus>& status, rtgnav::Time after) {
  EXPECT_TRUE(status.wait_until([&](const auto& s) { return rtgnav::Time(s.header().stamp()) > after; }, 1s));
  for (const auto& s : status.all()) {
    const rtgnav::Time stamp(s->header().stamp());
    if (stamp > after && s->source() == Tracking::SOURCE_SOLVED) {
      return {s->commanded_speed_m_s() - s->speed_error_m_s(), stamp};
    }
  }
  ADD_FAILURE() << "no solved step after " << after.seconds() << " s";
  return {std::nan(""), after};
}

// A link cut: odometry along the straight line's first 2 s, then none for 1 s (the rover,
// on its own, stopped by the simulator's deadman 0.2 s further on). When it comes again,
// the reference resumes where the rover is on it: the first step asks the line's speed at
// 2.2 s (to 1 cm on: nearest_time's tolerance), not at 3 s on.
TEST(NmpcTrackerComponent, AfterAnOdometryGapTheReferenceResumesWhereTheRoverIs) {
  auto reference_speed_after_the_gap = [](double odometry_gap_s) {
    ComponentFixture fixture("rtgnav_nmpc::NmpcTrackerComponent", untimed_with("odometry_gap_s", odometry_gap_s));
    auto& status = fixture.record<rtgnav_msgs::msg::TrackingStatus>("/nmpc_tracker/status");
    const rtgnav::Time start = fixture.now();
    fixture.publish("/trajectory", straight(start, 6), rtgnav::TransientLocalQoS(1));
    for (int tick = 0; tick < 200; ++tick) {
      const double t_s = (fixture.now() - start).seconds();
      publish_odometry(fixture, line_x(t_s), line_v(t_s));
      fixture.advance(10ms);
    }
    fixture.advance(1s);  // the cut
    const rtgnav::Time resumed = fixture.now();
    for (int tick = 0; tick < 10; ++tick) {
      publish_odometry(fixture, line_x(2.2), 0.0);
      fixture.advance(10ms);
    }
    const auto [v_m_s, stamp] = reference_speed_of_the_first_step_after(status, resumed);
    return std::make_pair(v_m_s, (stamp - start).seconds());
  };
  const double resumed_v = reference_speed_after_the_gap(0.5).first;
  EXPECT_GE(resumed_v, line_v(2.2) - 1e-9) << "v(3 s) = " << line_v(3.0);
  EXPECT_LE(resumed_v, line_v_resumed_from(2.2)) << "v(3 s) = " << line_v(3.0);
  const auto [ran_on_v, ran_on_s] = reference_speed_after_the_gap(10.0);  // no gap that long: ran on
  EXPECT_NEAR(ran_on_v, line_v(ran_on_s), 1e-6) << "v(2.2 s) = " << line_v(2.2);
}

// A trajectory that began 3 s ago with the rover standing 1 s into it: taken up from there,
// the first step asking the line's speed at 1 s, not at 3 s, when it is this controller's
// first (respawned: the planner's transient-local one, the deadman having stopped the
// rover) or began more than odometry_gap_s ago; tracked from 3 s in otherwise.
TEST(NmpcTrackerComponent, ATrajectoryThatBeganLongAgoIsTakenUpWhereTheRoverIs) {
  auto reference_speed_on_taking_it = [](double odometry_gap_s, bool after_another) {
    ComponentFixture fixture("rtgnav_nmpc::NmpcTrackerComponent", untimed_with("odometry_gap_s", odometry_gap_s));
    auto& status = fixture.record<rtgnav_msgs::msg::TrackingStatus>("/nmpc_tracker/status");
    if (after_another) {
      publish_odometry(fixture, 0.0, 0.0);
      fixture.publish("/trajectory", straight(fixture.now(), 6), rtgnav::TransientLocalQoS(1));
      fixture.advance(100ms);
      EXPECT_TRUE(status.wait_until([](const auto& s) { return s.trajectory_id() == 6; }, 1s));
    }
    const rtgnav::Time taken = fixture.now(), start = taken - rtgnav::Duration::from_seconds(3.0);
    fixture.publish("/trajectory", straight(start, 7), rtgnav::TransientLocalQoS(1));
    for (int tick = 0; tick < 10; ++tick) {
      publish_odometry(fixture, line_x(1.0), 0.0);
      fixture.advance(10ms);
    }
    EXPECT_TRUE(status.wait_until([](const auto& s) { return s.trajectory_id() == 7; }, 1s));
    const auto [v_m_s, stamp] = reference_speed_of_the_first_step_after(status, taken);
    return std::make_pair(v_m_s, (stamp - start).seconds());
  };
  for (const auto [odometry_gap_s, after_another] : {std::make_pair(10.0, false), std::make_pair(0.5, true)}) {
    const double v = reference_speed_on_taking_it(odometry_gap_s, after_another).first;
    EXPECT_GE(v, line_v(1.0) - 1e-9) << "v(3 s) = " << line_v(3.0) << "; after another: " << after_another;
    EXPECT_LE(v, line_v_resumed_from(1.0)) << "v(3 s) = " << line_v(3.0) << "; after another: " << after_another;
  }
  const auto [ran_on_v, ran_on_s] = reference_speed_on_taking_it(10.0, true);  // neither
  EXPECT_NEAR(ran_on_v, line_v(ran_on_s), 1e-6) << "v(1 s) = " << line_v(1.0);
  EXPECT_GT(ran_on_s, 3.0);
}

// After a resume the reference runs on at the rover's pace until the rover is up to its
// speed: taken up 2.5 s into a trajectory that began 3 s ago, the rover standing, it waits
// there (the speed asked stays v(2.5 s)); with the rover at half the reference's speed it
// moves on at about half the clock's rate, 0.2-0.25 s of reference time in 0.5 s (on the
// clock it would be 3.5 s in by then).
TEST(NmpcTrackerComponent, AfterAResumeTheReferenceWaitsForTheRoverToComeUpToSpeed) {
  ComponentFixture fixture("rtgnav_nmpc::NmpcTrackerComponent", untimed());
  auto& status = fixture.record<rtgnav_msgs::msg::TrackingStatus>("/nmpc_tracker/status");
  const rtgnav::Time taken = fixture.now();
  fixture.publish("/trajectory", straight(taken - rtgnav::Duration::from_seconds(3.0), 8),
                  rtgnav::TransientLocalQoS(1));
  auto reference_speeds_while = [&](double v_m_s) {
    const rtgnav::Time from = fixture.now();
    double x_m = line_x(2.5);
    for (int tick = 0; tick < 50; ++tick) {
      publish_odometry(fixture, x_m += v_m_s * 0.01, v_m_s);
      fixture.advance(10ms);
    }
    const rtgnav::Time last_step = fixture.now() - rtgnav::Duration::from_seconds(0.05);
    EXPECT_TRUE(status.wait_until([&](const auto& s) { return rtgnav::Time(s.header().stamp()) >= last_step; }, 1s));
    std::vector<double> speeds;
    for (const auto& s : status.all()) {
      if (rtgnav::Time(s->header().stamp()) > from && s->source() == Tracking::SOURCE_SOLVED) {
        speeds.push_back(s->commanded_speed_m_s() - s->speed_error_m_s());
      }
    }
    return speeds;
  };
  const std::vector<double> standing = reference_speeds_while(0.0);
  ASSERT_GE(standing.size(), 8u);
  for (double v : standing) {
    EXPECT_EQ(v, standing.front()) << "waiting";
    EXPECT_GE(v, line_v(2.5) - 1e-9);
    EXPECT_LE(v, line_v_resumed_from(2.5));
  }
  const std::vector<double> at_half_speed = reference_speeds_while(0.5 * line_v(2.5));
  ASSERT_GE(at_half_speed.size(), 8u);
  EXPECT_GT(at_half_speed.back(), line_v(2.5 + 0.2));
  EXPECT_LT(at_half_speed.back(), line_v(2.5 + 0.25)) << "v(3.5 s) = " << line_v(3.5);
}

// A replan that continues the trajectory (it starts ahead on it, later) is timed as the
// planner timed the one before, so it is put back as far as a resume put that one back:
// taken up 0.5 s back, with the rover at once at the reference's speed (no wait), a replan
// that starts 0.3 s on takes over 0.8 s on, not at its own start.
TEST(NmpcTrackerComponent, AReplanStartingLaterIsPutBackAsFarAsTheResumePutTheTrajectoryBack) {
  ComponentFixture fixture("rtgnav_nmpc::NmpcTrackerComponent", untimed());
  auto& status = fixture.record<rtgnav_msgs::msg::TrackingStatus>("/nmpc_tracker/status");
  fixture.publish("/trajectory", straight(fixture.now() - rtgnav::Duration::from_seconds(3.0), 8),
                  rtgnav::TransientLocalQoS(1));
  double x_m = line_x(2.5);
  const double v_m_s = line_v_resumed_from(2.5) + 0.03;  // up to the reference's speed
  auto drive = [&](std::chrono::milliseconds duration) {
    for (int tick = 0; tick < duration.count() / 10; ++tick) {
      publish_odometry(fixture, x_m += v_m_s * 0.01, v_m_s);
      fixture.advance(10ms);
    }
    const rtgnav::Time last_step = fixture.now() - rtgnav::Duration::from_seconds(0.05);
    EXPECT_TRUE(status.wait_until([&](const auto& s) { return rtgnav::Time(s.header().stamp()) >= last_step; }, 1s));
    return status.last()->trajectory_id();
  };
  drive(100ms);
  const rtgnav::Time taken = fixture.now();
  fixture.publish("/trajectory", straight(taken + rtgnav::Duration::from_seconds(0.3), 9),
                  rtgnav::TransientLocalQoS(1));
  EXPECT_EQ(drive(600ms), 8u) << "0.3 s past the replan's own start: not yet";
  EXPECT_EQ(drive(500ms), 9u) << "0.5 s later: taken over";
}

// With command_rate_hz, /cmd_vel comes at that rate from each step's plan: at a control step
// its own command (the plan's input at the step's end, command_lead_s = one step on), and
// between steps the plan's speed 50 ms on, a ramp from one step's command to the next.
TEST(NmpcTrackerComponent, StreamsCommandsFromEachStepsPlanBetweenSteps) {
  auto options = untimed();
  options.parameters.emplace_back("command_rate_hz", 100.0);
  options.parameters.emplace_back("command_lead_s", 0.05);  // one step on: a step's command is its own input
  ComponentFixture fixture("rtgnav_nmpc::NmpcTrackerComponent", options);
  auto& cmd = fixture.record<geometry_msgs::msg::Twist>("/cmd_vel");
  auto& status = fixture.record<rtgnav_msgs::msg::TrackingStatus>("/nmpc_tracker/status");
  fixture.publish("/odom", at(0, 0), rtgnav::SensorDataQoS());
  fixture.publish("/trajectory", straight(fixture.now(), 5), rtgnav::TransientLocalQoS(1));
  fixture.advance(2s);
  ASSERT_TRUE(status.wait_for(40, 1s));
  ASSERT_TRUE(cmd.wait_for(5 * 40, 1s)) << cmd.count() << " commands";
  EXPECT_EQ(status.last()->source(), Tracking::SOURCE_SOLVED) << status.last()->warning();
  std::vector<double> speeds;
  for (const auto& twist : cmd.all()) speeds.push_back(twist->linear().x());
  // Each step's own command is in the stream, the next step's five commands on. The four
  // between come from the first step's plan, on towards its next input: each moves on from
  // the one before (speeding up from rest, not holding), within the rate limit (0.5 m/s^2
  // over 10 ms, within the controller's own tolerance). A new plan may turn away from the
  // last one's next input: no rate limit across a step's own command.
  size_t found = 0, moving_on = 0, within_rate = 0;
  for (size_t i = 1; i < status.count(); ++i) {
    const double a = status.all()[i - 1]->commanded_speed_m_s(), b = status.all()[i]->commanded_speed_m_s();
    const auto at_a = std::find(speeds.begin(), speeds.end(), a), at_b = std::find(speeds.begin(), speeds.end(), b);
    if (at_a == speeds.end() || at_b == speeds.end() || at_b - at_a != 5) continue;
    ++found;
    for (auto it = at_a + 1; it != at_b; ++it) {
      moving_on += *it > *(it - 1);
      within_rate += *it - *(it - 1) <= 0.5 * 0.01 + 1e-6;
    }
  }
  EXPECT_GE(found, status.count() - 3) << "the steps' commands, five apart in the stream";
  EXPECT_EQ(moving_on, 4 * found);
  EXPECT_EQ(within_rate, 4 * found);
  EXPECT_GT(speeds.back(), 0.1) << "under way";
}

TEST(NmpcTrackerComponent, RefusesAStreamSlowerThanItsControlSteps) {
  try {
    ComponentFixture fixture("rtgnav_nmpc::NmpcTrackerComponent", untimed_with("command_rate_hz", 10.0));
    ADD_FAILURE() << "accepted command_rate_hz 10 with control_rate_hz 20";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("command_rate_hz"), std::string::npos) << error.what();
  }
}

TEST(NmpcTrackerComponent, RefusesAnUnknownLinearSolverByName) {
  try {
    ComponentFixture fixture("rtgnav_nmpc::NmpcTrackerComponent", untimed_with("linear_solver", std::string("ma57")));
    ADD_FAILURE() << "accepted linear_solver ma57";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("linear_solver 'ma57'"), std::string::npos) << error.what();
  }
}

}  // namespace
