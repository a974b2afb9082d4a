// The shipped mission launch files on mission_small, in real time: the graph composed in
// one container and split over five processes, each watched by `rtgnav evaluate` (its own
// process, over DDS), which sends the goal and computes the mission's metrics.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "rtgnav_testing/child_process.hpp"

using namespace std::chrono_literals;
using rtgnav_test::ChildProcess;

namespace {

YAML::Node run_launched(const std::string& launch_file) {
  ChildProcess launch(RTGNAV_EXE, {"launch", RTGNAV_LAUNCH_DIR "/" + launch_file});
  ChildProcess evaluate(RTGNAV_EXE, {"evaluate", RTGNAV_SCENARIO_DIR "/mission_small.yaml", "--json", "--graph-wait", "60"});
  const int code = evaluate.wait_for_exit(240s);
  const std::string output = evaluate.output();
  EXPECT_EQ(launch.interrupt(30s), 0) << launch.output().substr(0, 4000);
  EXPECT_EQ(code, 0) << output;
  const size_t json = output.find('{');
  if (json == std::string::npos) {
    ADD_FAILURE() << "no metrics from rtgnav evaluate:\n" << output;
    return YAML::Node();
  }
  std::printf("%s: %s\n", launch_file.c_str(), output.substr(json).c_str());  // the measured figures, in the log
  return YAML::Load(output.substr(json));
}

}  // namespace

TEST(MissionLaunch, ComposedAndSplitBothReachTheGoalWithPlansWithinTheCap) {
  rtgnav_test::isolate_dds();
  const YAML::Node composed = run_launched("mission_composed.launch.yaml");
  const YAML::Node split = run_launched("mission_split.launch.yaml");
  ASSERT_TRUE(composed.IsMap() && split.IsMap());
  for (const YAML::Node* run : {&composed, &split}) {
    EXPECT_TRUE((*run)["reached_goal"].as<bool>());
    const double cap_w = (*run)["power_limit_w"].as<double>();
    // The energy planner's plans, on the true terrain: they are made on the perceived map,
    // 1 W under the cap; in real time that map lags the rover more than in a composed
    // mission, and 177.7-201.7 W were seen here (README). Within 1.5 % of the cap, and
    // near it: the cap binds on mission_small's hill.
    EXPECT_LE((*run)["p_pmax_w"].as<double>(), 1.015 * cap_w);
    EXPECT_GE((*run)["p_pmax_w"].as<double>(), 0.85 * cap_w);
    // The rover itself: in real time on two cores control steps come late and the rover
    // draws 205-240 W at peaks (README, "Launch files"): only a bound against breakage.
    EXPECT_LE((*run)["p_tmax_w"].as<double>(), 1.3 * cap_w);
    EXPECT_LT((*run)["e_y_rms_m"].as<double>(), 0.15);  // 0.003-0.108 m seen in real time
  }
  // The same mission either way, within what real time leaves to chance (durations of
  // 30-80 s were seen for either).
  const double ratio = split["duration_s"].as<double>() / composed["duration_s"].as<double>();
  EXPECT_GT(ratio, 1.0 / 3.0);
  EXPECT_LT(ratio, 3.0);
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
