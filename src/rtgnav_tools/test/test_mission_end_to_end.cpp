// The composed mission on a small scenario (20 m over a hill that makes the 200 W cap bind):
// goal reached with the energy planner's rover within the cap, the baseline's plan over it,
// tight tracking, deterministic; and bad scenarios refused before anything runs.
#include <gtest/gtest.h>

#include <fstream>

#include "mission_command.hpp"
#include "mission_evaluator.hpp"
#include "mission_runner.hpp"
#include "planner_map.hpp"
#include "report_command.hpp"

#include <filesystem>

using namespace rtgnav;
using namespace rtgnav_tools;

namespace {

const std::string kScenario = std::string(RTGNAV_SCENARIO_DIR) + "/mission_small.yaml";

MissionMetrics run(planner::PlannerMode mode, const std::string& scenario = kScenario) {
  const ScenarioWorld world = load_scenario_world(scenario);
  const MissionLog log = run_mission(scenario, world, mode, {});
  const terrain::SurfaceMapper truth(world.terrain.grid, rover_footprint(world.power.rover));
  MissionMetrics metrics = evaluate_mission(log, truth, world.power);
  metrics.planner = planner::to_string(mode);
  std::printf("%s: %s\n", planner::to_string(mode), to_json(metrics).c_str());
  return metrics;
}

TEST(MissionEndToEnd, EnergyPlannerReachesTheGoalWithinTheCapAndTheBaselineDoesNot) {
  const MissionMetrics energy = run(planner::PlannerMode::Energy);
  EXPECT_TRUE(energy.reached_goal) << energy.ending;
  // Planned on the perceived map; on the true terrain a plan may come out a little over
  // (200.7 W seen here since the 100 Hz power bias moved the route). The rover, below, may not.
  EXPECT_LE(energy.p_pmax_w, 1.01 * energy.power_limit_w);
  EXPECT_LE(energy.p_tmax_w, energy.power_limit_w) << "the rover itself stays within the cap";
  EXPECT_DOUBLE_EQ(energy.violation_s, 0.0);
  EXPECT_LT(energy.e_y_rms_m, 0.05);
  EXPECT_LT(energy.e_vx_rms_m_s, 0.05);

  // The baseline plans over the cap (whether it reaches the goal is not its point: a forward-
  // only NMPC that overshoots a hill-top goal cannot come back within tolerance).
  const MissionMetrics baseline = run(planner::PlannerMode::Baseline);
  EXPECT_GT(baseline.p_pmax_w, 1.1 * baseline.power_limit_w) << "no power term: plans over the cap";

  // Deterministic: the same run again gives the same metrics (all but the wall-clock ones).
  const MissionMetrics again = run(planner::PlannerMode::Energy);
  EXPECT_EQ(again.reached_goal, energy.reached_goal);
  EXPECT_EQ(again.p_pmax_w, energy.p_pmax_w);
  EXPECT_EQ(again.p_tmax_w, energy.p_tmax_w);
  EXPECT_EQ(again.e_y_rms_m, energy.e_y_rms_m);
  EXPECT_EQ(again.e_vx_rms_m_s, energy.e_vx_rms_m_s);
  EXPECT_EQ(again.duration_s, energy.duration_s);
  EXPECT_EQ(again.energy_wh, energy.energy_wh);
  EXPECT_EQ(again.replans, energy.replans);
  EXPECT_EQ(again.sim_time_s, energy.sim_time_s);
}

// Energy safety (issue 12): the rover draws 60 % more rolling resistance than the model the
// plans are made on, on a small battery in a weak sun; power_budget's hold stops it before
// the reserve, it recharges, and it still reaches the goal with the battery above it all along.
TEST(MissionEndToEnd, TheBatteryStaysAboveItsReserveWhenTheRoverDrawsMoreThanPlanned) {
  const std::string scenario = std::string(RTGNAV_SCENARIO_DIR) + "/low_power_mismatch.yaml";
  const MissionMetrics energy = run(planner::PlannerMode::Energy, scenario);
  EXPECT_TRUE(energy.reached_goal) << energy.ending;
  EXPECT_GE(energy.min_soc, load_scenario_world(scenario).power.battery.reserve);
  EXPECT_GT(energy.hold_s, 0.0) << "the plans alone did not keep it there: power_budget held the rover";
}

// `rtgnav mission --out`'s files for one run drawn as the four plots (looked at by hand:
// titles, axis labels with units, legends); a directory without them is an error.
TEST(MissionEndToEnd, TheReportDrawsTheFourPlotsFromAMissionDirectory) {
  const std::string dir = testing::TempDir() + "rtgnav_report_test";
  std::filesystem::create_directories(dir);
  MissionMetrics m;
  m.planner = "energy";
  m.reached_goal = true;
  m.ending = "reached_goal";
  m.power_limit_w = 200;
  std::ofstream(dir + "/metrics.json") << to_json(m) << "\n";
  std::ofstream series(dir + "/energy.csv");
  series << "t,x,y,yaw,pitch,v_body,x_ref,y_ref,yaw_ref,v_ref,lateral_error_m,speed_error_m_s,planned_power_w,"
            "measured_power_w,cap_w,soc\n";
  for (int i = 0; i < 50; ++i) {
    series << 0.1 * i << ',' << 0.05 * i << ",1,0,0,0.5,0.05,1,0,0.5,0.01,0.0,150,151,200,0.9\n";
  }
  series.close();
  std::ofstream(dir + "/terrain.csv") << "# origin_x 0 origin_y 0 step 0.25 start_x 0 start_y 1 goal_x 2.5 goal_y 1\n"
                                      << "0,0.1,0.2\n0.1,0.2,0.3\n";
  ASSERT_EQ(report_command(dir, RTGNAV_REPORT_SCRIPT), 0);
  for (const char* plot : {"power.png", "paths.png", "tracking.png", "soc.png"}) {
    EXPECT_GT(std::filesystem::file_size(dir + "/" + plot), 10000u) << plot;
  }
  std::filesystem::remove(dir + "/energy.csv");
  EXPECT_NE(report_command(dir, RTGNAV_REPORT_SCRIPT), 0) << "a run's series is missing";
}

// A scenario variant in a temporary file.
std::string variant(const std::string& name, const std::string& from, const std::string& to) {
  std::ifstream in(kScenario);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(MissionEndToEnd, BadScenariosAreRefusedBeforeTheSimulationStarts) {
  MissionCommandOptions options;
  options.json = true;
  testing::internal::CaptureStderr();
  options.scenario = variant("unknown_key.yaml", "  timeout_s: 120.0", "  timeout_s: 120.0\n  time_limit_s: 5.0");
  EXPECT_EQ(mission_command(options), 1);
  options.scenario = testing::TempDir() + "does_not_exist.yaml";
  EXPECT_EQ(mission_command(options), 1);
  options.scenario = variant("goal_off_map.yaml", "goal: {x_m: 24.0", "goal: {x_m: 240.0");
  EXPECT_EQ(mission_command(options), 1);
  options.scenario = variant("nmpc_typo.yaml", "  power_aware: true", "  power_awre: true");
  EXPECT_EQ(mission_command(options), 1);
  // Found by fuzzing (tests/fuzz): each escaped without the file's name, or was undefined.
  options.scenario = variant("tagged_key.yaml", "craters: {count: 0}", "craters: {count: 0, !diameter_m: [2, 4]}");
  EXPECT_EQ(mission_command(options), 1);
  options.scenario = variant("negative_seed.yaml", "seed: 4}", "seed: -4}");
  EXPECT_EQ(mission_command(options), 1);
  options.scenario = variant("stray_comma.yaml", "scenario: {name", ",scenario: {name");
  EXPECT_EQ(mission_command(options), 1);
  const std::string errors = testing::internal::GetCapturedStderr();
  EXPECT_NE(errors.find("tagged_key.yaml:8: key 'terrain.craters' has a key that is not a name"), std::string::npos)
      << errors;
  EXPECT_NE(errors.find("negative_seed.yaml:3: key 'scenario.seed' must be a whole number"), std::string::npos) << errors;
  EXPECT_NE(errors.find("stray_comma.yaml:3: the document cannot be read from its ','"), std::string::npos) << errors;
  EXPECT_NE(errors.find("time_limit_s"), std::string::npos) << errors;
  EXPECT_NE(errors.find("cannot read the scenario file"), std::string::npos) << errors;
  EXPECT_NE(errors.find("mission.goal"), std::string::npos) << errors;
  EXPECT_NE(errors.find("power_awre"), std::string::npos) << errors;
}

}  // namespace
