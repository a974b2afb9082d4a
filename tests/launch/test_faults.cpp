// Component faults during a launched split mission (issue 12): one component's process
// killed with SIGKILL while the rover drives, the launcher respawning it after the launch's
// respawn_delay, the mission watched by `rtgnav evaluate` and the rover read here from
// /odom and /power/status. Each test asserts what the rest of the graph does meanwhile and
// that the goal is reached with the plans within the cap.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "geometry_msgs/msg/twist.hpp"
#include "nav_msgs/msg/odometry.hpp"
#include "rtgnav_core/executor.hpp"
#include "rtgnav_core/node.hpp"
#include "rtgnav_msgs/msg/power_status.hpp"
#include "rtgnav_testing/child_process.hpp"
#include "rtgnav_testing/shared_memory_locks.hpp"

using namespace std::chrono_literals;
using rtgnav_test::ChildProcess;

namespace {

const std::string kScenario = RTGNAV_SCENARIO_DIR "/mission_saddle.yaml";

// The pid of the last start of `name` in the launcher's output ("[INFO] [nmpc_tracker-5]:
// process started with pid [1234]"), or 0.
pid_t last_pid_of(const std::string& launch_output, const std::string& name) {
  const std::string marker = "[INFO] [" + name + "-";
  pid_t pid = 0;
  for (size_t at = launch_output.find(marker); at != std::string::npos; at = launch_output.find(marker, at + 1)) {
    const size_t line_end = launch_output.find('\n', at);
    const std::string line = launch_output.substr(at, line_end - at);
    const size_t pid_at = line.find("process started with pid [");
    if (pid_at != std::string::npos) pid = std::stoi(line.substr(pid_at + 26));
  }
  return pid;
}

// The lines of `text` that hold a warning or an error, at most the last 200.
std::string warnings_of(const std::string& text) {
  std::vector<std::string> lines;
  for (size_t begin = 0; begin < text.size();) {
    const size_t end = std::min(text.find('\n', begin), text.size());
    const std::string line = text.substr(begin, end - begin);
    if (line.find("[WARN]") != std::string::npos || line.find("[ERROR]") != std::string::npos) lines.push_back(line);
    begin = end + 1;
  }
  std::string out;
  for (size_t i = lines.size() > 200 ? lines.size() - 200 : 0; i < lines.size(); ++i) out += lines[i] + "\n";
  return out;
}

size_t count_of(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The line of `text` from `from` on that holds `what` and `who` (a component's output is
// prefixed "[planner-4] "), or "".
std::string line_with(const std::string& text, size_t from, const std::string& who, const std::string& what) {
  for (size_t at = text.find(what, from); at != std::string::npos; at = text.find(what, at + 1)) {
    const size_t begin = text.rfind('\n', at) == std::string::npos ? 0 : text.rfind('\n', at) + 1;
    const std::string line = text.substr(begin, text.find('\n', at) - begin);
    if (line.rfind("[" + who + "-", 0) == 0) return line;
  }
  return "";
}

// For a respawn that stays silent: where each thread of the process waits (gdb), the UDP
// sockets of the launch's processes, the shared-memory files of Fast DDS, and the graph as a
// new participant sees it (is the respawned node there, with its endpoints?). A silent
// planner of 2026-12-22 had taken a fresh participant id (7, its old 1 avoided), not the
// dead one's ports, and idled in its executor.
std::string diagnosis_of(pid_t pid, const std::string& node = "") {
  std::string text = "\nthe respawned process's threads:\n" +
         rtgnav_test::output_of("gdb -p " + std::to_string(pid) + " -batch -ex 'thread apply all bt' 2>&1 | grep -v '^\\[New LWP'") +
         "\nUDP sockets:\n" + rtgnav_test::output_of("ss -uapn 2>&1") + "\n/dev/shm:\n" + rtgnav_test::output_of("ls -la /dev/shm 2>&1");
  if (!node.empty()) {
    text += "\nthe graph seen by a new participant:\n" + rtgnav_test::output_of(std::string(RTGNAV_EXE) + " node --spin-time 2 list 2>&1") +
            rtgnav_test::output_of(std::string(RTGNAV_EXE) + " node --spin-time 2 info /" + node + " 2>&1");
  }
  return text;
}

// Each thread's kernel wait of a process, read from /proc without stopping it.
std::string waits_of(pid_t pid) {
  return rtgnav_test::output_of("for t in /proc/" + std::to_string(pid) +
                                "/task/*; do echo \"$(basename $t) $(cat $t/comm) $(cat $t/wchan) syscall $(cat $t/syscall)\"; done 2>&1");
}

// A split mission on mission_saddle.yaml launched with `launch_args`, the goal sent by
// `rtgnav evaluate`, and a probe node on /odom, /cmd_vel and /power/status.
class LaunchedMission {
 public:
  explicit LaunchedMission(const std::vector<std::string>& launch_args)
      : launch_(RTGNAV_EXE, arguments(launch_args)),
        evaluate_(RTGNAV_EXE, evaluate_arguments()) {
    auto context = rtgnav::Context::make();
    node_ = std::make_shared<rtgnav::Node>("fault_probe", rtgnav::NodeOptions().with_context(context));
    odometry_ = node_->create_subscription<nav_msgs::msg::Odometry>(
        "/odom", rtgnav::SensorDataQoS(), [this](const nav_msgs::msg::Odometry& odom) {
          speed_m_s_ = odom.twist().twist().linear().x();
          last_odometry_ = std::chrono::steady_clock::now();
        });
    command_ = node_->create_subscription<geometry_msgs::msg::Twist>(
        "/cmd_vel", rtgnav::QoS(10), [this](const geometry_msgs::msg::Twist&) { last_command_ = std::chrono::steady_clock::now(); });
    stall_watch_ = node_->create_wall_timer(rtgnav::Duration::from_seconds(0.05), [this] { watch_for_a_stall(); });
    power_ = node_->create_subscription<rtgnav_msgs::msg::PowerStatus>(
        "/power/status", rtgnav::QoS(10), [this](const rtgnav_msgs::msg::PowerStatus& status) {
          if (status.battery_capacity_wh() > 0) battery_soc_ = status.battery_soc();
          energy_consumed_wh_ = status.energy_consumed_wh();
          ++power_statuses_;
        });
    executor_.add_node(node_);
  }

  std::string output() const { return launch_.output(); }
  // The launcher's output when the mission ended, before its shutdown (which stops the
  // controller first: the deadman brakes then too).
  const std::string& output_at_end() const { return output_at_end_; }
  std::string head() const { return launch_.output().substr(0, 6000); }
  double speed_m_s() const { return speed_m_s_; }
  double battery_soc() const { return battery_soc_; }
  double energy_consumed_wh() const { return energy_consumed_wh_; }
  size_t power_statuses() const { return power_statuses_; }

  // Under way on the first trajectory (0.4 m/s), within 120 s.
  bool wait_under_way() {
    return executor_.spin_until([&] { return speed_m_s_ > 0.4; }, 120s);
  }

  // SIGKILL to the running instance of `name`; its pid, 0 when there was none. Lines are
  // looked for after the launcher's output up to the kill.
  pid_t kill_component(const std::string& name) {
    const pid_t pid = last_pid_of(launch_.output(), name);
    killed_at_ = launch_.output().size();
    killed_name_ = name;
    if (pid > 0) killed_segment_locks_ = rtgnav_test::segment_locks_held_by(pid);
    if (pid > 0 && ::kill(pid, SIGKILL) != 0) return 0;
    return pid;
  }

  // After a kill of anything but the controller: a second without /cmd_vel (20 Hz) or /odom
  // (50 Hz) here is a stall (the simulator's deadman has braked by then). Once per run,
  // while it lasts, this prints where the simulator's and the controller's threads wait:
  // the perception-kill stall of README "Faults", whose cause is not known.
  void watch_for_stalls() { watching_for_stalls_ = true; }

  void spin_for(std::chrono::milliseconds duration) {
    executor_.spin_until([] { return false; }, duration);
  }

  // Where the launcher's output says it started `name` again after the kill (its new pid),
  // once it does within `timeout`; npos otherwise.
  size_t wait_for_respawn(const std::string& name, pid_t killed, std::chrono::milliseconds timeout) {
    size_t at = std::string::npos;
    executor_.spin_until([&] {
      const std::string out = launch_.output();
      const pid_t pid = last_pid_of(out, name);
      if (pid == 0 || pid == killed) return false;
      at = out.find("process started with pid [" + std::to_string(pid) + "]");
      return true;
    }, timeout);
    return at;
  }

  // The line `who` printed after `from` (the kill by default) that holds `what`, once it
  // comes within `timeout`; "" otherwise.
  std::string wait_for_line(const std::string& who, const std::string& what, std::chrono::milliseconds timeout,
                            size_t from = std::string::npos) {
    if (from == std::string::npos) from = killed_at_;
    std::string line;
    executor_.spin_until([&] { return !(line = line_with(launch_.output(), from, who, what)).empty(); }, timeout);
    return line;
  }

  template <typename Condition>
  bool spin_until(Condition condition, std::chrono::milliseconds timeout) {
    return executor_.spin_until(condition, timeout);
  }

  // Waits for the mission's end and checks it: goal reached, the plans' peak and the rover's
  // within the cap.
  YAML::Node expect_goal_reached_within_the_cap() {
    const int code = evaluate_.wait_for_exit(240s);
    const std::string result = evaluate_.output();
    const std::string graph = output_at_end_ = launch_.output();
    EXPECT_EQ(launch_.interrupt(30s), 0);
    if (!kept_output_dir().empty()) std::ofstream(kept_output_dir() + "/graph.log") << launch_.output();
    EXPECT_EQ(code, 0) << result << "\nthe graph's output:\n" << graph.substr(graph.size() > 30000 ? graph.size() - 30000 : 0);
    if (code != 0 || result.find('{') == std::string::npos) return YAML::Node();
    const YAML::Node run = YAML::Load(result.substr(result.find('{')));
    std::printf("%s\n", result.substr(result.find('{')).c_str());
    EXPECT_TRUE(run["reached_goal"].as<bool>());
    EXPECT_EQ(count_of(graph, "process has died"), 1u) << "the one killed, no other (a component that cannot start "
                                                         "respawns and dies again)\n" << graph.substr(0, 6000);
    const double cap_w = run["power_limit_w"].as<double>();
    EXPECT_LE(run["p_pmax_w"].as<double>(), cap_w);
    // With planner and controller 8 W under the cap, 578 runs here drew at most 199.6 W but
    // one (200.37 W), their peaks mostly away from the kill and the respawn (README, "Faults").
    // Over it, the graph's warnings (late or failed solves, the deadman) tell the fault's
    // part from the real-time regime's.
    EXPECT_LE(run["p_tmax_w"].as<double>(), cap_w) << "the graph's warnings:\n" << warnings_of(graph);
    // The killed process had no shared memory to leave locked: the split launch runs every
    // process over UDP only (RTGNAV_SHARED_MEMORY=0 in its side files).
    EXPECT_TRUE(killed_segment_locks_.empty()) << killed_name_ << " had a segment in /dev/shm";
    return run;
  }

 private:
  // RTGNAV_FAULTS_OUT=DIR keeps each run's series and plots (`rtgnav evaluate --out`) and
  // the graph's output (graph.log) in DIR/<test name>, to look at a respawn's power
  // transient or a plan's detour.
  static std::string kept_output_dir() {
    const char* out = std::getenv("RTGNAV_FAULTS_OUT");
    return out == nullptr ? "" : std::string(out) + "/" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
  }
  static std::vector<std::string> evaluate_arguments() {
    std::vector<std::string> args = {"evaluate", kScenario, "--json", "--graph-wait", "60"};
    if (!kept_output_dir().empty()) args.insert(args.end(), {"--out", kept_output_dir()});
    return args;
  }
  static std::vector<std::string> arguments(const std::vector<std::string>& launch_args) {
    rtgnav_test::isolate_dds();  // before the first child starts
    std::vector<std::string> args = {"launch", RTGNAV_LAUNCH_DIR "/mission_split.launch.yaml", "scenario:=" + kScenario};
    args.insert(args.end(), launch_args.begin(), launch_args.end());
    return args;
  }

  void watch_for_a_stall() {
    if (!watching_for_stalls_ || killed_at_ == 0 || stall_reported_) return;
    const auto now = std::chrono::steady_clock::now();
    const double command_gap_s = std::chrono::duration<double>(now - last_command_).count();
    const double odometry_gap_s = std::chrono::duration<double>(now - last_odometry_).count();
    if (command_gap_s < 1.0 && odometry_gap_s < 1.0) return;
    stall_reported_ = true;
    const std::string out = launch_.output();
    const pid_t simulator = last_pid_of(out, "terrain_sim"), controller = last_pid_of(out, "nmpc_tracker");
    std::printf("STALL after the kill: no /cmd_vel for %.2f s, no /odom for %.2f s\nterrain_sim's waits:\n%s\n"
                "nmpc_tracker's waits:\n%s\nterrain_sim:%s\nnmpc_tracker:%s\n",
                command_gap_s, odometry_gap_s, waits_of(simulator).c_str(), waits_of(controller).c_str(),
                diagnosis_of(simulator).c_str(), diagnosis_of(controller).c_str());
    std::fflush(stdout);
  }

  ChildProcess launch_, evaluate_;
  std::shared_ptr<rtgnav::Node> node_;
  std::shared_ptr<rtgnav::Subscription<nav_msgs::msg::Odometry>> odometry_;
  std::shared_ptr<rtgnav::Subscription<geometry_msgs::msg::Twist>> command_;
  std::shared_ptr<rtgnav::Timer> stall_watch_;
  std::chrono::steady_clock::time_point last_odometry_ = std::chrono::steady_clock::now(),
                                        last_command_ = std::chrono::steady_clock::now();
  bool watching_for_stalls_ = false, stall_reported_ = false;
  std::shared_ptr<rtgnav::Subscription<rtgnav_msgs::msg::PowerStatus>> power_;
  rtgnav::SingleThreadedExecutor executor_;
  double speed_m_s_ = 0, battery_soc_ = -1, energy_consumed_wh_ = 0;
  size_t power_statuses_ = 0;
  size_t killed_at_ = 0;
  std::set<std::string> killed_segment_locks_;
  std::string killed_name_;
  std::string output_at_end_;
};

}  // namespace

// The controller killed: no /cmd_vel, so the simulator's deadman brakes the rover (no
// command for sim.command_timeout_s = 0.5 s, then a_max = 0.5 m/s²); the controller
// respawned 2 s later takes the transient-local trajectory again and the rover goes on.
TEST(Faults, AKilledControllerIsStoppedByTheDeadmanAndItsRespawnReachesTheGoal) {
  LaunchedMission mission({"respawn_delay:=2.0"});
  ASSERT_TRUE(mission.wait_under_way()) << mission.head();
  const double v_killed_m_s = mission.speed_m_s();
  const pid_t controller = mission.kill_component("nmpc_tracker");
  ASSERT_GT(controller, 0) << mission.head();

  // Stopped by the deadman: its timeout, braking at a_max from the speed at the kill, and
  // 0.5 s for the processes' scheduling and /odom's 20 Hz; all before the respawn.
  const double stop_within_s = 0.5 + v_killed_m_s / 0.5 + 0.5;
  mission.spin_for(std::chrono::milliseconds(int(1000 * stop_within_s)));
  EXPECT_LT(std::abs(mission.speed_m_s()), 0.05)
      << "killed at " << v_killed_m_s << " m/s, still " << mission.speed_m_s() << " m/s after " << stop_within_s << " s";
  EXPECT_NE(mission.wait_for_line("terrain_sim", "deadman: no /cmd_vel", 2s), "") << mission.output();

  // Respawned: it tracks a trajectory again, and the mission goes on to its goal.
  const size_t respawned = mission.wait_for_respawn("nmpc_tracker", controller, 10s);
  ASSERT_NE(respawned, std::string::npos) << mission.output();
  const bool tracking = mission.wait_for_line("nmpc_tracker", "tracking trajectory", 15s, respawned) != "";
  EXPECT_TRUE(tracking) << mission.output() << diagnosis_of(last_pid_of(mission.output(), "nmpc_tracker"), "nmpc_tracker");
  mission.expect_goal_reached_within_the_cap();
  EXPECT_EQ(count_of(mission.output_at_end(), "deadman: no /cmd_vel"), 1u) << "the deadman braked once: at the kill";
}

// Perception killed: no /terrain/map; the planner says it plans on the last map (stale
// after map_stale_after_s = 3 s) and the rover drives on; perception respawned 6 s later
// rebuilds its map on the simulator's transient-local prior and new scans.
TEST(Faults, AKilledPerceptionLeavesThePlannerOnTheLastMapUntilItsRespawnMapsAgain) {
  LaunchedMission mission({"respawn_delay:=6.0"});
  ASSERT_TRUE(mission.wait_under_way()) << mission.head();
  mission.watch_for_stalls();
  const pid_t perception = mission.kill_component("terrain_perception");
  ASSERT_GT(perception, 0) << mission.head();

  EXPECT_NE(mission.wait_for_line("planner", "no /terrain/map for", 5s), "") << mission.output();
  EXPECT_GT(mission.speed_m_s(), 0.2) << "the rover drives on while the map is stale";
  EXPECT_NE(mission.wait_for_respawn("terrain_perception", perception, 10s), std::string::npos) << mission.output();
  const bool mapped = mission.wait_for_line("planner", "/terrain/map is back", 15s) != "";
  EXPECT_TRUE(mapped) << mission.output() << diagnosis_of(last_pid_of(mission.output(), "terrain_perception"), "terrain_perception");
  mission.expect_goal_reached_within_the_cap();
  EXPECT_EQ(line_with(mission.output_at_end(), 0, "terrain_sim", "deadman: no /cmd_vel"), "") << "the controller never stopped";
}

// The planner killed: the controller goes on on the trajectory it has (no deadman, the
// rover keeps driving); the planner respawned takes the last goal from the transient-local
// /goal_pose and the transient-local map, plans from the rover's state, and the mission
// completes.
TEST(Faults, AKilledPlannerLeavesTheControllerOnItsTrajectoryAndItsRespawnTakesTheGoalAgain) {
  LaunchedMission mission({"respawn_delay:=1.0"});
  ASSERT_TRUE(mission.wait_under_way()) << mission.head();
  mission.watch_for_stalls();
  const pid_t planner = mission.kill_component("planner");
  ASSERT_GT(planner, 0) << mission.head();

  mission.spin_for(1s);
  EXPECT_GT(mission.speed_m_s(), 0.2) << "the controller drives on on its trajectory";
  const size_t respawned = mission.wait_for_respawn("planner", planner, 10s);
  ASSERT_NE(respawned, std::string::npos) << mission.output();
  EXPECT_NE(mission.wait_for_line("planner", "planned", 20s, respawned), "")
      << "the respawned planner took the goal again\n" << mission.output()
      << diagnosis_of(last_pid_of(mission.output(), "planner"), "planner");
  mission.expect_goal_reached_within_the_cap();
  EXPECT_EQ(line_with(mission.output_at_end(), 0, "terrain_sim", "deadman: no /cmd_vel"), "") << "the controller never stopped";
}

// power_budget killed: no /power/status; after 1 s the controller and the planner fall back
// to the configured nominal cap and say so; respawned 3 s later with its books file, it
// goes on from the battery it left instead of the configuration's soc0.
TEST(Faults, AKilledPowerBudgetLeavesTheNominalCapAndItsRespawnResumesTheBooks) {
  const std::string books = "/tmp/rtgnav_fault_books_" + std::to_string(getpid()) + ".yaml";
  std::remove(books.c_str());
  LaunchedMission mission({"respawn_delay:=3.0", "power_books:=" + books});
  ASSERT_TRUE(mission.wait_under_way()) << mission.head();
  mission.watch_for_stalls();
  mission.spin_for(1500ms);  // the books saved at least once (books_save_period_s = 1 s)
  const double soc_before = mission.battery_soc(), consumed_before_wh = mission.energy_consumed_wh();
  ASSERT_GT(soc_before, 0) << "a /power/status with the battery came";
  ASSERT_GT(consumed_before_wh, 0);
  const pid_t power_budget = mission.kill_component("power_budget");
  ASSERT_GT(power_budget, 0) << mission.head();
  const size_t statuses_at_kill = mission.power_statuses();

  EXPECT_NE(mission.wait_for_line("nmpc_tracker", "tracking on the configured nominal cap", 3s), "") << mission.output();
  EXPECT_NE(mission.wait_for_line("planner", "no /power/status for", 3s), "") << mission.output();
  const std::string resumed = mission.wait_for_line("power_budget", "resumed the books of", 15s);
  ASSERT_NE(resumed, "") << mission.output();
  // "resumed the books of FILE: battery at 89.9 % at t = 4.20 s, 3.55 s before this sample":
  // the charge of just before the kill, the books' last sample within a save period of it.
  // (On mission_saddle the sources cover the drive and the charge stays at soc0's 90 %, so
  // the charge alone would not tell resumed books from fresh ones: the gap and the energy
  // total below do.)
  const double soc_resumed = std::stod(resumed.substr(resumed.find("battery at ") + 11)) / 100;
  const double gap_s = std::stod(resumed.substr(resumed.find(" s, ") + 4));
  EXPECT_NEAR(soc_resumed, soc_before, 0.002) << resumed;
  EXPECT_GT(gap_s, 3.0) << "the respawn delay lies between the books and the first sample: " << resumed;
  EXPECT_LT(gap_s, 3.0 + 1.0 + 5.0) << "a save period and the respawn's start-up at most: " << resumed;
  // The running totals go on: a power_budget started afresh would count from 0 Wh.
  ASSERT_TRUE(mission.spin_until([&] { return mission.power_statuses() > statuses_at_kill + 3; }, 5s));
  EXPECT_GE(mission.energy_consumed_wh(), consumed_before_wh);
  EXPECT_NE(mission.wait_for_line("nmpc_tracker", "/power/status is back", 5s), "") << mission.output();
  mission.expect_goal_reached_within_the_cap();
  std::remove(books.c_str());
}
