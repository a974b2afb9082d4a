// The mission evaluator on synthetic logs with known answers.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>

#include "mission_evaluator.hpp"
#include "rtgnav_planner/trajectory_evaluation.hpp"

using namespace rtgnav;
using namespace rtgnav_tools;

namespace {

TEST(MissionEvaluator, KnownOffsetsPowerAndPlansGiveTheirMetrics) {
  terrain::TerrainGrid flat = terrain::TerrainGrid::covering({0, 0}, {40, 10}, 0.1);
  const terrain::SurfaceMapper truth(flat);
  const power::PowerConfig power;  // cap 200 W
  planner::BoundaryState<3> from, to;
  from.position = {2, 5, 0};
  to.position = {22, 5, 0};
  MissionLog log;
  log.trajectories.push_back({1.0, 1.0, 1, planner::QuinticSpline<3>::minimum_jerk(from, to, {}, {25.0})});
  // The rover drives the reference exactly, 0.1 m to its left: e_y = 0.1, e_vx = 0.
  for (double t = 1.0; t <= 26.0 + 1e-9; t += 0.02) {
    const auto& spline = log.trajectories[0].spline;
    const Eigen::Vector3d p = spline.position(t - 1.0), v = spline.velocity(t - 1.0);
    log.odometry.push_back({t, {p.x(), p.y() + 0.1, p.z()}, 0.0, std::hypot(v.x(), v.y())});
  }
  // Measured: 100 W, 210 W from t = 10 to 12 s (2 s over the cap), then 150 W.
  for (double t = 0; t <= 26.0 + 1e-9; t += 0.1) {
    log.power.push_back({t, t < 10.0 - 1e-9 ? 100.0 : t < 12.0 - 1e-9 ? 210.0 : 150.0});
  }
  // A hold asked at 10 s, released at 20 s: 10 s held.
  log.battery = {{0.0, 0.9, 200, false}, {10.0, 0.85, 200, true}, {20.0, 0.87, 200, false}};
  log.plans = {{1.0, true, 0.1, ""}, {2.0, false, 0.0, "no path"}, {3.0, true, 0.3, ""}};
  log.ending = MissionEnding::ReachedGoal;
  log.goal_time_s = 26.0;
  log.wall_time_s = 2.0;

  const MissionMetrics m = evaluate_mission(log, truth, power);
  EXPECT_TRUE(m.reached_goal);
  EXPECT_NEAR(m.e_y_rms_m, 0.1, 1e-9);
  EXPECT_NEAR(m.e_vx_rms_m_s, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(m.p_tmax_w, 210.0);
  EXPECT_NEAR(m.violation_s, 2.0, 1e-9);
  // Trapezoid: 100 W for 9.9 s, ramps of 0.1 s, 210 W for 1.9 s, 150 W for 14 s.
  const double expected_wh = (100 * 9.9 + 0.05 * (100 + 210) + 210 * 1.9 + 0.05 * (210 + 150) + 150 * 14.0) / 3600;
  EXPECT_NEAR(m.energy_wh, expected_wh, 1e-9);
  EXPECT_DOUBLE_EQ(m.min_soc, 0.85);
  EXPECT_NEAR(m.hold_s, 10.0, 1e-12);
  EXPECT_NEAR(m.plan_time_ms, 200.0, 1e-9) << "the mean of the plans made";
  EXPECT_EQ(m.replans, 0);
  EXPECT_NEAR(m.duration_s, 25.0, 1e-9);
  const auto dense = planner::evaluate_trajectory(log.trajectories[0].spline, truth, power, 100.0, 1.0);
  EXPECT_NEAR(m.p_pmax_w, dense.profile.peak_consumed_w, 1e-9);
  EXPECT_GT(m.p_pmax_w, 100.0);
  EXPECT_NE(to_json(m).find("\"e_y_rms_m\": 0.1000"), std::string::npos) << to_json(m);
}

TEST(MissionEvaluator, PeakPowerCountsOnlyWhileATrajectoryIsTracked) {
  terrain::TerrainGrid flat = terrain::TerrainGrid::covering({0, 0}, {40, 10}, 0.1);
  const terrain::SurfaceMapper truth(flat);
  const power::PowerConfig power;
  planner::BoundaryState<3> from, to;
  from.position = {2, 5, 0};
  to.position = {22, 5, 0};
  MissionLog log;
  // A fast plan (10 s for 20 m: well over the cap mid-way) replaced after 1 s by a slow one.
  log.trajectories.push_back({0.0, 0.0, 1, planner::QuinticSpline<3>::minimum_jerk(from, to, {}, {10.0})});
  log.trajectories.push_back({1.0, 1.0, 2, planner::QuinticSpline<3>::minimum_jerk(from, to, {}, {60.0})});
  log.goal_time_s = 61.0;
  const MissionMetrics m = evaluate_mission(log, truth, power);
  const auto fast = planner::evaluate_trajectory(log.trajectories[0].spline, truth, power);
  const auto slow = planner::evaluate_trajectory(log.trajectories[1].spline, truth, power);
  ASSERT_GT(fast.profile.peak_consumed_w, 200.0);
  double fast_first_second_w = 0;  // what the rover tracked of the fast plan
  for (const auto& sample : fast.samples) {
    if (sample.t_s <= 1.0 + 1e-9) fast_first_second_w = std::max(fast_first_second_w, sample.p_cons_w);
  }
  // Both windows count: the fast plan's first second (it draws more then than the slow
  // plan ever does) and all of the slow one; not the fast plan's later peak.
  ASSERT_GT(fast_first_second_w, slow.profile.peak_consumed_w);
  EXPECT_NEAR(m.p_pmax_w, std::max(fast_first_second_w, slow.profile.peak_consumed_w), 1e-9);
  EXPECT_LT(m.p_pmax_w, fast.profile.peak_consumed_w) << "the fast plan's peak came after it was replaced";
  EXPECT_EQ(m.replans, 1);
}

}  // namespace
