// rtgnav against Eclipse Cyclone DDS: the composed mission graph (launched), and
// cyclone_probe — a C program on Cyclone with idlc-generated types — which must decode
// rt/odom and rt/power/status correctly and send a rt/goal_pose the planner acts on.
#include <gtest/gtest.h>

#include <regex>

#include "rtgnav_testing/child_process.hpp"

using namespace std::chrono_literals;
using rtgnav_test::ChildProcess;
using rtgnav_test::wait_until;

TEST(CycloneInterop, ACycloneProgramReadsOdometryAndPowerAndItsGoalDrivesThePlanner) {
  rtgnav_test::isolate_dds();
  ChildProcess launch(RTGNAV_EXE, {"launch", RTGNAV_LAUNCH_DIR "/mission_composed.launch.yaml"});
  // Cyclone on loopback only, as ROS_LOCALHOST_ONLY keeps rtgnav: unicast discovery to
  // 127.0.0.1, no multicast.
  const std::string cyclone_config =
      "<CycloneDDS><Domain><General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
      "<AllowMulticast>false</AllowMulticast></General><Discovery><Peers><Peer address=\"127.0.0.1\"/></Peers>"
      "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>"
      "</Discovery></Domain></CycloneDDS>";
  ChildProcess probe(CYCLONE_PROBE_EXE, {"24.0", "8.0"}, {{"CYCLONEDDS_URI", cyclone_config}});
  ASSERT_EQ(probe.wait_for_exit(120s), 0) << probe.output() << "\n--- rtgnav:\n" << launch.output().substr(0, 3000);
  const std::string out = probe.output();
  std::printf("%s", out.c_str());
  std::smatch odom;
  ASSERT_TRUE(std::regex_search(out, odom, std::regex("odom: frame_id map child_frame_id base_link stamp [0-9]+\\.[0-9]+ "
                                                      "x ([-0-9.]+) y ([-0-9.]+) z ([-0-9.]+) qw ([-0-9.]+)")))
      << out;
  // mission_small's start: (4, 8), yaw 0; the rover has not moved before the goal.
  EXPECT_NEAR(std::stod(odom[1]), 4.0, 0.05);
  EXPECT_NEAR(std::stod(odom[2]), 8.0, 0.05);
  EXPECT_GT(std::abs(std::stod(odom[4])), 0.9) << "a unit quaternion, about yaw 0";
  // mission_small's power: 110 W RTG + 90 W solar, cap 200 W; base load 100 W at rest.
  EXPECT_TRUE(std::regex_search(out, std::regex("power_status: state 0 available_w 200.0 limit_w 200.0 consumed_w 100.0")))
      << out;
  EXPECT_NE(out.find("goal_pose: sent (24.00, 8.00)"), std::string::npos) << out;
  // The planner took the goal from Cyclone and planned to it.
  EXPECT_TRUE(wait_until([&] { return launch.output().find("[planner]: planned") != std::string::npos; }, 30s))
      << launch.output().substr(0, 4000);
  EXPECT_EQ(launch.interrupt(30s), 0);
}
