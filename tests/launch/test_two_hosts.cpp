// Two hosts, emulated: two network namespaces joined by a veth pair (a private /30 that
// exists only inside them), the rover's side of mission_two_hosts.launch.yaml in one and the
// ground's in the other, over UDP with the multi-host profile. The mission runs across the
// link; the link is cut for 2 s mid-run — the simulator's deadman stops the rover (it says
// so) — and when it returns the mission resumes and completes. Needs root (CI has it); skipped without.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rtgnav_testing/child_process.hpp"

using namespace std::chrono_literals;
using rtgnav_test::ChildProcess;
namespace fs = std::filesystem;

namespace {

int run(const std::string& command) { return std::system((command + " >/dev/null 2>&1").c_str()); }

// The namespaces, the veth pair and its addresses; all removed again on destruction.
class LinkedNamespaces {
 public:
  LinkedNamespaces() {
    const std::string id = std::to_string(getpid() % 100000);
    rover = "rtgr" + id;
    ground = "rtgg" + id;
    rover_link = "rtgvr" + id;
    ground_link = "rtgvg" + id;
    const std::vector<std::string> setup = {
        "ip netns add " + rover, "ip netns add " + ground,
        "ip link add " + rover_link + " type veth peer name " + ground_link,
        "ip link set " + rover_link + " netns " + rover, "ip link set " + ground_link + " netns " + ground,
        "ip -n " + rover + " addr add " + rover_address + "/30 dev " + rover_link,
        "ip -n " + ground + " addr add " + ground_address + "/30 dev " + ground_link,
        "ip -n " + rover + " link set lo up", "ip -n " + ground + " link set lo up",
        "ip -n " + rover + " link set " + rover_link + " up", "ip -n " + ground + " link set " + ground_link + " up"};
    for (const auto& command : setup) {
      if (run(command) != 0) {
        error = "failed: " + command;
        return;
      }
    }
  }
  ~LinkedNamespaces() {
    run("ip netns del " + rover);  // takes its end of the veth pair, and so the pair, along
    run("ip netns del " + ground);
  }
  bool set_link(bool up) { return run("ip -n " + rover + " link set " + rover_link + (up ? " up" : " down")) == 0; }

  std::string rover, ground, rover_link, ground_link, error;
  const std::string rover_address = "10.213.117.1", ground_address = "10.213.117.2";
};

// config/dds/multi_host.xml with the deployment's edit its comment asks for — one peer per
// host — and UDP only: the namespaces share /dev/shm, and shared memory would bypass the link.
std::string two_host_profile(const LinkedNamespaces& hosts, const fs::path& dir) {
  std::ifstream shipped(RTGNAV_CONFIG_DIR "/dds/multi_host.xml");
  std::stringstream text;
  text << shipped.rdbuf();
  std::string xml = text.str();
  const std::string loopback = "<address>127.0.0.1</address>";
  const size_t peer = xml.find(loopback);
  if (peer == std::string::npos) return "";
  xml.replace(peer, loopback.size(), "<address>" + hosts.rover_address + "</address>");
  const std::string locator_end = "</locator>";
  xml.insert(xml.find(locator_end, peer) + locator_end.size(),
             "<locator><udpv4><address>" + hosts.ground_address + "</address></udpv4></locator>");
  const std::string builtin = "<useBuiltinTransports>true</useBuiltinTransports>";
  const size_t transports = xml.find(builtin);
  if (transports == std::string::npos) return "";
  xml.replace(transports, builtin.size(),
              "<userTransports><transport_id>udp_only</transport_id></userTransports>"
              "<useBuiltinTransports>false</useBuiltinTransports>");
  xml.insert(xml.find("<participant"), "<transport_descriptors><transport_descriptor><transport_id>udp_only</transport_id>"
                                       "<type>UDPv4</type></transport_descriptor></transport_descriptors>");
  const fs::path path = dir / "two_hosts.xml";
  std::ofstream(path) << xml;
  return path.string();
}

ChildProcess in_namespace(const std::string& ns, const std::vector<std::string>& command, const std::string& profile) {
  std::vector<std::string> args = {"netns", "exec", ns};
  args.insert(args.end(), command.begin(), command.end());
  return ChildProcess("/usr/sbin/ip", args, {{"FASTRTPS_DEFAULT_PROFILES_FILE", profile}},
                      {"ROS_LOCALHOST_ONLY", "ROS_AUTOMATIC_DISCOVERY_RANGE"});
}

}  // namespace

TEST(TwoHosts, MissionCrossesTheLinkStopsWhenItIsCutAndResumes) {
  if (geteuid() != 0) GTEST_SKIP() << "network namespaces need root";
  const int domain = rtgnav_test::isolate_dds();
  const fs::path dir = fs::temp_directory_path() / ("rtgnav_two_hosts_" + std::to_string(getpid()));
  fs::create_directories(dir);
  LinkedNamespaces hosts;
  ASSERT_TRUE(hosts.error.empty()) << hosts.error;
  const std::string profile = two_host_profile(hosts, dir);
  ASSERT_FALSE(profile.empty()) << "config/dds/multi_host.xml no longer has the expected peer and transport lines";

  // mission_saddle: a 20 s drive (mission_small's terrain, the goal on the saddle).
  const std::string launch_file = RTGNAV_LAUNCH_DIR "/mission_two_hosts.launch.yaml";
  const std::string scenario = RTGNAV_SCENARIO_DIR "/mission_saddle.yaml";
  ChildProcess rover = in_namespace(hosts.rover, {RTGNAV_EXE, "launch", launch_file, "side:=rover", "scenario:=" + scenario},
                                    profile);
  ChildProcess ground = in_namespace(
      hosts.ground, {RTGNAV_EXE, "launch", launch_file, "side:=ground", "scenario:=" + scenario}, profile);
  // The evaluator on the rover's side: it sees the rover throughout, the goal crosses the link.
  ChildProcess evaluate =
      in_namespace(hosts.rover, {RTGNAV_EXE, "evaluate", scenario, "--json", "--out", (dir / "out").string()}, profile);
  // Mid-run: the cut 4 s after the controller took the first trajectory the goal, sent
  // across the link, was planned into.
  ASSERT_TRUE(rtgnav_test::wait_until(
      [&] { return ground.output().find("[nmpc_tracker]: tracking trajectory") != std::string::npos; }, 60s))
      << "domain " << domain << "\nground:\n" << ground.output().substr(0, 3000) << "\nrover:\n"
      << rover.output().substr(0, 3000) << "\nevaluate:\n" << evaluate.output() << "\nrover's UDP sockets:\n"
      << rtgnav_test::output_of("ip netns exec " + hosts.rover + " ss -uapn 2>&1") << "\nground's UDP sockets:\n"
      << rtgnav_test::output_of("ip netns exec " + hosts.ground + " ss -uapn 2>&1");
  std::this_thread::sleep_for(4s);
  ASSERT_TRUE(hosts.set_link(false));
  std::this_thread::sleep_for(2s);
  ASSERT_TRUE(hosts.set_link(true));

  const int code = evaluate.wait_for_exit(240s);
  const std::string output = evaluate.output();
  EXPECT_EQ(ground.interrupt(30s), 0) << ground.output().substr(0, 3000);
  EXPECT_EQ(rover.interrupt(30s), 0) << rover.output().substr(0, 3000);
  ASSERT_EQ(code, 0) << output;
  const YAML::Node metrics = YAML::Load(output.substr(output.find('{')));
  std::printf("two hosts, link cut for 2 s: %s\n", output.substr(output.find('{')).c_str());
  EXPECT_TRUE(metrics["reached_goal"].as<bool>());
  // The cut: no /cmd_vel reached the rover for 2 s, its deadman braked it to a stop after
  // 0.5 s, and the controller's commands took it on again when the link came back.
  const std::string rover_log = rover.output();
  const size_t braking = rover_log.find("[terrain_sim]: deadman: no /cmd_vel for 0.50 s: braking to a stop");
  EXPECT_NE(braking, std::string::npos) << rover_log.substr(0, 3000);
  EXPECT_NE(rover_log.find("[terrain_sim]: /cmd_vel again: following the commands", braking), std::string::npos);
  // When it came back, the planner planned again from the rover's odometry, and the
  // controller took up its reference where the rover was (if the plan was not there
  // first): no race back 1-2 m at v_max onto where the reference ran on to (before that:
  // e_y 0.08-0.12 m, 198.8-203.2 W; docs/nmpc_real_time.md, "After a link cut").
  EXPECT_NE(ground.output().find("[planner]: replanning: odometry again after"), std::string::npos)
      << ground.output().substr(0, 3000);
  const double cap_w = metrics["power_limit_w"].as<double>();
  // Against breakage, not the cap: the resume after the cut adds more than a launch does
  // (with planner and controller 8 W under the cap, 28 runs here 191.4-201.5 W: one over).
  EXPECT_LE(metrics["p_tmax_w"].as<double>(), 1.05 * cap_w);
  EXPECT_LT(metrics["e_y_rms_m"].as<double>(), 0.15);
  fs::remove_all(dir);
}
