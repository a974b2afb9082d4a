// The shipped mission launch files on mission_saddle (mission_small's terrain, the goal on
// the saddle between its hills: see the scenario file), in real time: the graph composed
// in one container and split over five processes, each watched by `rtgnav evaluate` (its
// own process, over DDS), which sends the goal and computes the mission's metrics.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rtgnav_testing/child_process.hpp"

using namespace std::chrono_literals;
using rtgnav_test::ChildProcess;
namespace fs = std::filesystem;

namespace {

using Env = std::vector<std::pair<std::string, std::string>>;

// e_y of a launched real-time run: 0.001-0.108 m seen, and once (2026-12-25, the secured
// composed launch, a 47.6 s detour) 0.248 m.
constexpr double kLateralErrorBound_m = 0.15;

// The evaluator's time series around the largest magnitude in `column` (measured_power_w,
// lateral_error_m): a real-time peak over a bound that only a CI run showed can then be
// read from the log.
void print_samples_around_the_peak(const fs::path& csv, const std::string& column_name) {
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  const size_t at = header.find(column_name);
  if (at == std::string::npos) {
    std::printf("no %s column in %s\n", column_name.c_str(), csv.c_str());
    return;
  }
  const auto column = size_t(std::count(header.begin(), header.begin() + long(at), ','));
  std::vector<std::string> rows;
  size_t peak_row = 0;
  double peak = -1;
  for (std::string row; std::getline(in, row); rows.push_back(row)) {
    std::istringstream fields(row);
    std::string value;
    for (size_t i = 0; i <= column; ++i) std::getline(fields, value, ',');
    const double magnitude = std::abs(std::strtod(value.c_str(), nullptr));
    if (magnitude > peak) peak = magnitude, peak_row = rows.size();
  }
  std::printf("samples around the peak of %s (%.3f), from %s:\n%s\n", column_name.c_str(), peak, csv.c_str(),
              header.c_str());
  for (size_t i = peak_row > 30 ? peak_row - 30 : 0; i < std::min(rows.size(), peak_row + 10); ++i) {
    std::printf("%s\n", rows[i].c_str());
  }
}

// Launches `launch_file` (with `arguments`) and `rtgnav evaluate` (in `evaluate_env`).
YAML::Node run_launched(const std::string& launch_file, const std::vector<std::string>& arguments = {},
                        const Env& evaluate_env = {}) {
  const std::string scenario = RTGNAV_SCENARIO_DIR "/mission_saddle.yaml";
  std::vector<std::string> launch_args = {"launch", RTGNAV_LAUNCH_DIR "/" + launch_file, "scenario:=" + scenario};
  launch_args.insert(launch_args.end(), arguments.begin(), arguments.end());
  ChildProcess launch(RTGNAV_EXE, launch_args);
  const fs::path out = fs::temp_directory_path() / ("rtgnav_mission_launch_" + std::to_string(getpid()));
  fs::remove_all(out);
  ChildProcess evaluate(RTGNAV_EXE, {"evaluate", scenario, "--json", "--graph-wait", "60", "--out", out.string()},
                        evaluate_env);
  const int code = evaluate.wait_for_exit(240s);
  const std::string output = evaluate.output();
  EXPECT_EQ(launch.interrupt(30s), 0) << launch.output().substr(0, 4000);
  EXPECT_TRUE(code == 0 || code == 3) << output;  // 3: ended without the goal (checked by the caller)
  const size_t json = output.find('{');
  if (json == std::string::npos) {
    ADD_FAILURE() << "no metrics from rtgnav evaluate:\n" << output;
    return YAML::Node();
  }
  std::printf("%s: %s\n", launch_file.c_str(), output.substr(json).c_str());  // the measured figures, in the log
  const YAML::Node run = YAML::Load(output.substr(json));
  const bool over_the_cap = run.IsMap() && run["p_tmax_w"].as<double>() > run["power_limit_w"].as<double>();
  const bool off_the_path = run.IsMap() && run["e_y_rms_m"].as<double>() >= kLateralErrorBound_m;
  if (over_the_cap) print_samples_around_the_peak(out / "energy.csv", "measured_power_w");
  if (off_the_path) print_samples_around_the_peak(out / "energy.csv", "lateral_error_m");
  fs::remove_all(out);
  if (run.IsMap() && (!run["reached_goal"].as<bool>() || off_the_path)) {
    // What the components said (their warnings: no plan, late solves): why the run ended so,
    // or left its path.
    const std::string graph = launch.output();
    std::printf("%s ended '%s'; the graph's output:\n%s\n", launch_file.c_str(), run["ending"].as<std::string>().c_str(),
                graph.substr(graph.size() > 30000 ? graph.size() - 30000 : 0).c_str());
  }
  return run;
}

// What a launched real-time run of the energy planner must give, composed or split.
void expect_energy_mission(const YAML::Node& run) {
  ASSERT_TRUE(run.IsMap());
  EXPECT_TRUE(run["reached_goal"].as<bool>());
  const double cap_w = run["power_limit_w"].as<double>();
  // The energy planner's plans, on the true terrain, and the rover itself: within the cap.
  // In real time the launch files keep planner and controller 8 W under it
  // (config/planner_real_time.yaml, config/nmpc_real_time.yaml) for what real time adds:
  // commands a tick or two late on two shared cores, a 10 ms spike where a streamed command
  // steps (with 5 W, about 2 in 100 launched runs went over: 200.8 and 202.3 W). With 8 W,
  // 68 launches here drew 187.7-194.8 W, their plans 185.8-193.3 W (README, "In real time"). Below
  // 0.85 x cap the cap would not bind on the climb.
  EXPECT_LE(run["p_pmax_w"].as<double>(), cap_w);
  EXPECT_GE(run["p_pmax_w"].as<double>(), 0.85 * cap_w);
  EXPECT_LE(run["p_tmax_w"].as<double>(), cap_w);
  EXPECT_LT(run["e_y_rms_m"].as<double>(), kLateralErrorBound_m);
}

// The same mission either way, within what real time leaves to chance (19.7-58.7 s were
// seen in real time on mission_saddle: a detour round the northern hill takes 30-35 s more,
// in 20 of 143 runs with the 8 W of real time; one pair went 20.2 and 56.1 s).
void expect_similar_durations(const YAML::Node& composed, const YAML::Node& split) {
  if (!composed.IsMap() || !split.IsMap()) return;
  const double ratio = split["duration_s"].as<double>() / composed["duration_s"].as<double>();
  EXPECT_GT(ratio, 1.0 / 4.0);
  EXPECT_LT(ratio, 4.0);
}

}  // namespace

TEST(MissionLaunch, ComposedAndSplitBothReachTheGoalWithinTheCap) {
  rtgnav_test::isolate_dds();
  const YAML::Node composed = run_launched("mission_composed.launch.yaml");
  const YAML::Node split = run_launched("mission_split.launch.yaml");
  expect_energy_mission(composed);
  expect_energy_mission(split);
  expect_similar_durations(composed, split);
}

// secure:=true: every process in its enclave of config/security/policy.xml, Enforce; the
// evaluator in /rtgnav/evaluate.
TEST(MissionLaunch, SecuredComposedAndSplitRunsCompleteNormally) {
  rtgnav_test::isolate_dds();
  const std::string keystore = "/tmp/rtgnav_mission_keystore_" + std::to_string(getpid());
  ChildProcess generate(RTGNAV_EXE, {"security", "generate_artifacts", "-k", keystore, "-p",
                                     RTGNAV_CONFIG_DIR "/security/policy.xml"});
  ASSERT_EQ(0, generate.wait_for_exit(60s)) << generate.output();
  const Env evaluator = {{"ROS_SECURITY_ENABLE", "true"}, {"ROS_SECURITY_STRATEGY", "Enforce"},
                         {"ROS_SECURITY_KEYSTORE", keystore}, {"ROS_SECURITY_ENCLAVE_OVERRIDE", "/rtgnav/evaluate"}};
  const std::vector<std::string> secure = {"secure:=true", "keystore:=" + keystore};
  const YAML::Node composed = run_launched("mission_composed.launch.yaml", secure, evaluator);
  // No rerun: the secured split launch whose rover never moved (3 of about 25) was a Fast
  // DDS 2.9 race, avoided since (README, "DDS Security").
  const YAML::Node split = run_launched("mission_split.launch.yaml", secure, evaluator);
  expect_energy_mission(composed);
  expect_energy_mission(split);
  expect_similar_durations(composed, split);
  std::filesystem::remove_all(keystore);
}

TEST(MissionLaunch, EvaluateGivesUpWhenTheGraphGoesAway) {
  rtgnav_test::isolate_dds();
  ChildProcess launch(RTGNAV_EXE, {"launch", RTGNAV_LAUNCH_DIR "/mission_composed.launch.yaml"});
  ChildProcess evaluate(RTGNAV_EXE, {"evaluate", RTGNAV_SCENARIO_DIR "/mission_small.yaml", "--json", "--graph-wait", "5"});
  ASSERT_TRUE(rtgnav_test::wait_until([&] { return launch.output().find("[planner]: planned") != std::string::npos; }, 60s))
      << launch.output().substr(0, 3000);
  EXPECT_EQ(launch.interrupt(30s), 0);
  EXPECT_EQ(evaluate.wait_for_exit(30s), 1) << "nothing may hang on a graph that is gone";
  EXPECT_NE(evaluate.output().find("the graph's /clock stopped at"), std::string::npos) << evaluate.output();
}
