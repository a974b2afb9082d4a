// The three modes on one route: only energy is both within the cap and fast.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rtgnav_planner/planner.hpp"

using namespace rtgnav;

namespace {

struct Wait {
  Eigen::Vector3d position;
  double start_s, duration_s;
};

// The plan's waits; checks each is at rest and met at rest by the drive on either side.
std::vector<Wait> waits_of(const planner::Plan& plan) {
  std::vector<Wait> waits;
  EXPECT_EQ(plan.piece_is_wait.size(), plan.trajectory.pieces());
  double t = 0, driving_s = 0;
  for (size_t i = 0; i < plan.trajectory.pieces() && i < plan.piece_is_wait.size(); ++i) {
    const double duration = plan.trajectory.durations()[i];
    if (plan.piece_is_wait[i]) {
      const Eigen::Vector3d where = plan.trajectory.position(t);
      for (double s : {t - 1e-9, t + 0.5 * duration, t + duration + 1e-9}) {
        EXPECT_LT(plan.trajectory.velocity(s).norm(), 1e-6) << "t = " << s;
        EXPECT_LT(plan.trajectory.acceleration(s).norm(), 1e-6) << "t = " << s;
        EXPECT_LT((plan.trajectory.position(s) - where).norm(), 1e-6) << "t = " << s;
      }
      std::printf("waits %.1f s at x = %.2f m from t = %.1f s\n", duration, where.x(), t);
      waits.push_back({where, t, duration});
    } else {
      driving_s += duration;
    }
    t += duration;
  }
  double total_s = 0;
  for (const Wait& wait : waits) total_s += wait.duration_s;
  EXPECT_NEAR(total_s, plan.wait_s, 1e-9);
  EXPECT_NEAR(plan.duration_s, driving_s, 1e-9) << "duration_s is the driving pieces' time";
  return waits;
}

// A 20 m wide plain, length_m long, with a 10 deg climb along x from climb_from_m to
// climb_to_m (level again after it).
terrain::TerrainGrid climb(double length_m, double climb_from_m, double climb_to_m = 1e9) {
  terrain::TerrainGrid map = terrain::TerrainGrid::covering({0, 0}, {length_m, 20}, 0.1);
  map.add_layer("traversability", 1.0f);
  const double slope = std::tan(10 * M_PI / 180);
  for (size_t row = 0; row < map.rows(); ++row) {
    for (size_t col = 0; col < map.cols(); ++col) {
      const double x = map.node_position(col, row).x();
      map.height_at_node(col, row) = float(slope * std::clamp(x - climb_from_m, 0.0, climb_to_m - climb_from_m));
    }
  }
  return map;
}

// The paper's rover on sources giving limit_w and a 0.5 Wh battery (20 % reserve) that may
// add 60 W, starting at soc0.
power::PowerConfig small_battery(double limit_w, double soc0) {
  power::PowerConfig power;
  power.sources.limit_w = limit_w;
  power.battery.capacity_wh = 0.5;
  power.battery.soc0 = soc0;
  power.battery.reserve = 0.2;
  power.battery.max_discharge_w = 60.0;
  return power;
}

TEST(PlannerModes, OnlyEnergyIsWithinTheCapAndFast) {
  // Flat for 10 m, then a 10 deg climb: the cap binds on the climb only.
  const terrain::TerrainGrid map = climb(40, 15);
  const terrain::SurfaceMapper terrain(map);
  const power::PowerConfig power;
  planner::PlanRequest request;
  request.start_pose = {4, 10, 0};
  request.goal_pose = {34, 10, 0};
  std::map<planner::PlannerMode, planner::Plan> plans;
  for (auto mode : {planner::PlannerMode::Energy, planner::PlannerMode::Baseline, planner::PlannerMode::SpeedCap}) {
    plans[mode] = planner::plan_trajectory(map, terrain, power, request, mode);
    const auto& p = plans[mode];
    std::printf("%-8s peak %.2f W, duration %.2f s (T_lb %.2f s, ratio %.3f), %.1f ms, %d rounds\n",
                planner::to_string(mode), p.planned_peak_w, p.duration_s, p.lower_bound_s,
                p.duration_s / p.lower_bound_s, p.planning_time_ms, p.exactness_rounds);
  }
  const auto& energy = plans[planner::PlannerMode::Energy];
  const auto& baseline = plans[planner::PlannerMode::Baseline];
  const auto& speedcap = plans[planner::PlannerMode::SpeedCap];
  EXPECT_LE(energy.planned_peak_w, 200.0);
  EXPECT_GE(energy.planned_peak_w, 198.0);
  EXPECT_GT(baseline.planned_peak_w, 200.0) << "no power term: over the cap on the climb";
  EXPECT_LE(speedcap.planned_peak_w, 200.0) << "the naive safe planner is safe";
  EXPECT_LT(energy.duration_s, speedcap.duration_s) << "... but slower than the energy planner";
  EXPECT_GE(energy.duration_s, energy.lower_bound_s * 0.999);
  EXPECT_NEAR(energy.length_m, 30.0, 0.5);
  // The kinematic limits hold densely too (the hinges aim limit_margin inside them).
  for (const auto& [mode, plan] : plans) {
    double fastest = 0;
    for (const auto& s : planner::evaluate_trajectory(plan.trajectory, terrain, power).samples) {
      fastest = std::max(fastest, s.v_body_m_s);
    }
    EXPECT_LE(fastest, power.rover.limits.v_max_m_s) << planner::to_string(mode);
  }
}

TEST(PlannerModes, WaitsToRechargeWhenTheBatteryCannotCoverTheClimb) {
  // A 10 deg climb from x = 10 m; P_avail only 150 W, the battery may add 60 W, but holds
  // 0.5 Wh and starts at its 20 % reserve: the climb above 150 W must be paid for by
  // waiting. Driving the flat already takes ~160 W, so the charge falls from the start:
  // the wait is there.
  const terrain::TerrainGrid map = climb(40, 10);
  const terrain::SurfaceMapper terrain(map);
  power::PowerConfig power = small_battery(150.0, 0.21);
  planner::PlanRequest request;
  request.start_pose = {4, 10, 0};
  request.goal_pose = {30, 10, 0};
  const auto plan = planner::plan_trajectory(map, terrain, power, request, planner::PlannerMode::Energy);
  std::printf("wait %.1f s, peak %.1f W of %.1f W, min soc %.3f\n", plan.wait_s, plan.planned_peak_w,
              plan.power_limit_w, plan.min_soc);
  EXPECT_GT(plan.planned_peak_w, 150.0) << "the battery's allowance is used";
  EXPECT_LE(plan.planned_peak_w, 210.0);
  EXPECT_GE(plan.min_soc, 0.2) << "above the reserve all the way";
  auto waits = waits_of(plan);  // at the start: the charge falls from there
  ASSERT_EQ(waits.size(), 1u);
  EXPECT_GT(waits[0].duration_s, 0.0);
  EXPECT_EQ(waits[0].start_s, 0.0);

  // With 170 W the flat charges the battery: the wait belongs at the foot of the climb,
  // within one waypoint spacing (3 m) of it.
  power.sources.limit_w = 170.0;
  const auto later = planner::plan_trajectory(map, terrain, power, request, planner::PlannerMode::Energy);
  EXPECT_GE(later.min_soc, 0.2);
  EXPECT_LE(later.planned_peak_w, later.power_limit_w);
  waits = waits_of(later);
  ASSERT_EQ(waits.size(), 1u);
  EXPECT_GT(waits[0].position.x(), 10.0 - 3.5);
  EXPECT_LE(waits[0].position.x(), 10.0 + 0.5);

  power.sources.limit_w = 95.0;  // below the 100 W base load: standing still drains it
  power.battery.max_discharge_w = 115.0;
  try {
    planner::plan_trajectory(map, terrain, power, request, planner::PlannerMode::Energy);
    FAIL() << "waiting cannot help";
  } catch (const planner::PlanningError& error) {
    EXPECT_NE(std::string(error.what()).find("waiting cannot recharge it"), std::string::npos) << error.what();
  }
}

// A route whose flat stretch already drains the battery (P_avail 115 W is less than
// driving takes) and whose climb needs more: the battery starts full, so waiting at the
// start cannot help — the plan must stop on the way, before the climb, and recharge there.
TEST(PlannerModes, StopsToRechargeOnTheWayWhenTheBatteryStartsFull) {
  const double climb_from_m = 24.0;
  const terrain::TerrainGrid map = climb(45, climb_from_m, 30.0);
  const terrain::SurfaceMapper terrain(map);
  const power::PowerConfig power = small_battery(115.0, 1.0);
  planner::PlanRequest request;
  request.start_pose = {4, 10, 0};
  request.goal_pose = {36, 10, 0};
  const auto plan = planner::plan_trajectory(map, terrain, power, request, planner::PlannerMode::Energy);
  std::printf("wait %.1f s, peak %.1f W of %.1f W, min soc %.3f, %zu pieces\n", plan.wait_s, plan.planned_peak_w,
              plan.power_limit_w, plan.min_soc, plan.trajectory.pieces());
  EXPECT_GE(plan.min_soc, 0.2) << "above the reserve all the way";
  EXPECT_LE(plan.planned_peak_w, plan.power_limit_w);
  const auto waits = waits_of(plan);
  ASSERT_FALSE(waits.empty());
  EXPECT_GT(waits.front().start_s, 0.0) << "full at the start: waiting there stores nothing";
  for (const Wait& wait : waits) {
    EXPECT_GT(wait.position.x(), request.start_pose.x() + 1.0) << "on the way";
    EXPECT_LE(wait.position.x(), climb_from_m + 0.5) << "before the climb";
  }
}

TEST(PlannerModes, BadRequestsNameTheCause) {
  terrain::TerrainGrid map = terrain::TerrainGrid::covering({0, 0}, {20, 20}, 0.2);
  map.add_layer("traversability", 1.0f);
  const terrain::SurfaceMapper terrain(map);
  power::PowerConfig power;
  planner::PlanRequest request;
  request.start_pose = {2, 2, 0};
  request.goal_pose = {30, 2, 0};
  EXPECT_THROW(planner::plan_trajectory(map, terrain, power, request, planner::PlannerMode::Energy),
               planner::PlanningError);
  power.sources.limit_w = 90.0;
  request.goal_pose = {10, 2, 0};
  try {
    planner::plan_trajectory(map, terrain, power, request, planner::PlannerMode::Energy);
    FAIL();
  } catch (const planner::PlanningError& error) {
    EXPECT_NE(std::string(error.what()).find("below the base load"), std::string::npos) << error.what();
  }
  EXPECT_THROW(planner::parse_planner_mode("fast"), std::invalid_argument);
}

}  // namespace
