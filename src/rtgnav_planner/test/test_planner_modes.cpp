// The three modes on one route: only energy is both within the cap and fast.
#include <gtest/gtest.h>

#include <cmath>

#include "rtgnav_planner/planner.hpp"

using namespace rtgnav;

namespace {

TEST(PlannerModes, OnlyEnergyIsWithinTheCapAndFast) {
  // Flat for 10 m, then a 10 deg climb: the cap binds on the climb only.
  terrain::TerrainGrid map = terrain::TerrainGrid::covering({0, 0}, {40, 20}, 0.1);
  map.add_layer("traversability", 1.0f);
  const double slope = std::tan(10 * M_PI / 180);
  for (size_t row = 0; row < map.rows(); ++row) {
    for (size_t col = 0; col < map.cols(); ++col) {
      map.height_at_node(col, row) = float(slope * std::max(0.0, map.node_position(col, row).x() - 15.0));
    }
  }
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
}

TEST(PlannerModes, WaitsToRechargeWhenTheBatteryCannotCoverTheClimb) {
  // A 10 deg climb; P_avail only 150 W, the battery may add 60 W, but holds 0.5 Wh and
  // starts at its 20 % reserve: the climb above 150 W must be paid for by waiting first.
  terrain::TerrainGrid map = terrain::TerrainGrid::covering({0, 0}, {40, 20}, 0.1);
  map.add_layer("traversability", 1.0f);
  const double slope = std::tan(10 * M_PI / 180);
  for (size_t row = 0; row < map.rows(); ++row) {
    for (size_t col = 0; col < map.cols(); ++col) {
      map.height_at_node(col, row) = float(slope * std::max(0.0, map.node_position(col, row).x() - 10.0));
    }
  }
  const terrain::SurfaceMapper terrain(map);
  power::PowerConfig power;
  power.sources.limit_w = 150.0;
  power.battery.capacity_wh = 0.5;
  power.battery.soc0 = 0.21;
  power.battery.reserve = 0.2;
  power.battery.max_discharge_w = 60.0;
  planner::PlanRequest request;
  request.start_pose = {4, 10, 0};
  request.goal_pose = {30, 10, 0};
  const auto plan = planner::plan_trajectory(map, terrain, power, request, planner::PlannerMode::Energy);
  std::printf("wait %.1f s, peak %.1f W of %.1f W, min soc %.3f\n", plan.wait_s, plan.planned_peak_w,
              plan.power_limit_w, plan.min_soc);
  EXPECT_GT(plan.planned_peak_w, 150.0) << "the battery's allowance is used";
  EXPECT_LE(plan.planned_peak_w, 210.0);
  EXPECT_GT(plan.wait_s, 0.0);
  EXPECT_GE(plan.min_soc, 0.2) << "above the reserve all the way";

  power.sources.limit_w = 95.0;  // below the 100 W base load: standing still drains it
  power.battery.max_discharge_w = 115.0;
  try {
    planner::plan_trajectory(map, terrain, power, request, planner::PlannerMode::Energy);
    FAIL() << "waiting cannot help";
  } catch (const planner::PlanningError& error) {
    EXPECT_NE(std::string(error.what()).find("waiting cannot recharge it"), std::string::npos) << error.what();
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
