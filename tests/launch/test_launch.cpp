// `rtgnav launch` as a user runs it: processes started with their output labelled, Ctrl-C
// shutting them down last-first, respawn, a required process ending the launch, and launch
// files with errors refused before anything starts.
#include <gtest/gtest.h>

#include <signal.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "rtgnav_testing/child_process.hpp"
#include "rtgnav_testing/shared_memory_locks.hpp"

using namespace std::chrono_literals;
using rtgnav_test::ChildProcess;
using rtgnav_test::wait_until;
namespace fs = std::filesystem;

namespace {

class LaunchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    rtgnav_test::isolate_dds();
    dir_ = fs::temp_directory_path() / ("rtgnav_launch_process_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& text) {
    const fs::path path = dir_ / ("test" + std::to_string(++files_) + ".launch.yaml");
    std::ofstream(path) << text;
    return path.string();
  }

  fs::path dir_;
  int files_ = 0;
};

// The pids a label's "process started with pid [N]" lines name, in order.
std::vector<pid_t> started_pids(const std::string& output, const std::string& label) {
  std::vector<pid_t> pids;
  const std::regex started("\\[INFO\\] \\[" + label + "\\]: process started with pid \\[([0-9]+)\\]");
  for (std::sregex_iterator it(output.begin(), output.end(), started), end; it != end; ++it) {
    pids.push_back(std::stoi((*it)[1]));
  }
  return pids;
}

bool alive(pid_t pid) { return kill(pid, 0) == 0; }

const char* const kTalkerAndContainer = R"yaml(launch:
- arg: {name: period, default: "0.1"}
- node:
    pkg: rtgnav_core
    exec: talker
    param: [{name: period_s, value: $(var period)}]
    remap: [{from: chatter, to: /news}]
    RESPAWN
- node_container:
    pkg: rtgnav_core
    exec: component_container
    name: box
    REQUIRED
    composable_node:
    - {pkg: rtgnav_core, plugin: rtgnav_demo::Listener, name: ear, remap: [{from: chatter, to: /news}]}
)yaml";

std::string launch_text(const std::string& respawn, const std::string& required) {
  std::string text = kTalkerAndContainer;
  text.replace(text.find("RESPAWN"), 7, respawn.empty() ? "args: ''" : respawn);
  text.replace(text.find("REQUIRED"), 8, required.empty() ? "args: ''" : required);
  return text;
}

}  // namespace

TEST_F(LaunchTest, ProcessesRunLabelledAndCtrlCStopsThemLastFirst) {
  ChildProcess launch(RTGNAV_EXE, {"launch", write(launch_text("", ""))});
  ASSERT_TRUE(wait_until([&] { return launch.output().find("[box-2] [INFO]") != std::string::npos &&
                                      launch.output().find("I heard: [Hello World:") != std::string::npos; }, 20s))
      << launch.output();
  EXPECT_TRUE(std::regex_search(launch.output(), std::regex("\\[talker-1\\] \\[INFO\\] \\[[0-9.]+\\] \\[talker\\]: Publishing")))
      << launch.output();
  const auto talker = started_pids(launch.output(), "talker-1"), box = started_pids(launch.output(), "box-2");
  ASSERT_EQ(talker.size(), 1u);
  ASSERT_EQ(box.size(), 1u);
  EXPECT_EQ(launch.interrupt(20s), 0);
  const std::string output = launch.output();
  const size_t box_done = output.find("[box-2]: process has finished cleanly");
  const size_t talker_done = output.find("[talker-1]: process has finished cleanly");
  ASSERT_NE(box_done, std::string::npos) << output;
  ASSERT_NE(talker_done, std::string::npos) << output;
  EXPECT_LT(box_done, talker_done) << "the last started stops first:\n" << output;
  EXPECT_FALSE(alive(talker[0]));
  EXPECT_FALSE(alive(box[0]));
}

TEST_F(LaunchTest, ARespawningProcessComesBackAfterItDies) {
  ChildProcess launch(RTGNAV_EXE, {"launch", write(launch_text("respawn: true\n    respawn_delay: 0.3", ""))});
  ASSERT_TRUE(wait_until([&] { return started_pids(launch.output(), "talker-1").size() == 1; }, 20s)) << launch.output();
  const pid_t first = started_pids(launch.output(), "talker-1")[0];
  kill(first, SIGKILL);
  ASSERT_TRUE(wait_until([&] { return started_pids(launch.output(), "talker-1").size() == 2; }, 10s)) << launch.output();
  EXPECT_NE(launch.output().find("[talker-1]: respawning in"), std::string::npos) << launch.output();
  const pid_t second = started_pids(launch.output(), "talker-1")[1];
  EXPECT_NE(second, first);
  // The new talker is heard again by the container's listener: any of its messages (its
  // first may go out before the two match, and be lost: volatile, as in a clean CI run
  // where the listener heard 2 on).
  const size_t respawned_at = launch.output().find("respawning in");
  EXPECT_TRUE(wait_until([&] { return launch.output().find("I heard: [Hello World: ", respawned_at) != std::string::npos; }, 10s))
      << launch.output();
  EXPECT_EQ(launch.interrupt(20s), 0);
  EXPECT_FALSE(alive(second));
}

// A process killed leaves Fast DDS's shared memory in /dev/shm. Participants that read from
// it remove its segment themselves (Fast DDS's watchdog: 2.2-4.2 s after a killed perception's
// death in a launched mission); one no one read from, as this lone talker's, stays for good
// but for the launcher, which sweeps 3 s after a death (dead_shared_memory.hpp).
TEST_F(LaunchTest, TheSharedMemoryAKilledProcessLeftIsRemoved) {
  ChildProcess launch(RTGNAV_EXE, {"launch", write(R"yaml(launch:
- node:
    pkg: rtgnav_core
    exec: talker
    param: [{name: period_s, value: 0.1}]
    respawn: true
    respawn_delay: 1.0
)yaml")});
  ASSERT_TRUE(wait_until([&] { return started_pids(launch.output(), "talker-1").size() == 1; }, 20s)) << launch.output();
  const pid_t talker = started_pids(launch.output(), "talker-1")[0];
  std::set<std::string> segment_locks;
  ASSERT_TRUE(wait_until([&] { return !(segment_locks = rtgnav_test::segment_locks_held_by(talker)).empty(); }, 10s))
      << launch.output();
  kill(talker, SIGKILL);
  // The sweep after the death (the launch's first may have removed what an earlier run left).
  EXPECT_TRUE(wait_until([&] {
    const std::string out = launch.output();
    const size_t died = out.find("[talker-1]: process has died");
    return died != std::string::npos && out.find("that dead participants left in /dev/shm", died) != std::string::npos;
  }, 10s)) << launch.output();
  for (const std::string& lock : segment_locks) {
    EXPECT_FALSE(fs::exists("/dev/shm/" + lock)) << lock;
    EXPECT_FALSE(fs::exists("/dev/shm/" + lock.substr(0, lock.size() - 3))) << lock;
  }
  ASSERT_EQ(started_pids(launch.output(), "talker-1").size(), 2u) << launch.output();
  const std::set<std::string> respawned_locks = rtgnav_test::segment_locks_held_by(started_pids(launch.output(), "talker-1")[1]);
  EXPECT_FALSE(respawned_locks.empty()) << "the respawned talker's own segment";
  for (const std::string& lock : respawned_locks) EXPECT_TRUE(fs::exists("/dev/shm/" + lock.substr(0, lock.size() - 3))) << lock;
  EXPECT_EQ(launch.interrupt(20s), 0);
}

TEST_F(LaunchTest, ARequiredProcessDyingEndsTheLaunchWithAnError) {
  ChildProcess launch(RTGNAV_EXE, {"launch", write(launch_text("", "on_exit: shutdown"))});
  // Both up (their Ctrl-C handlers installed) before the container is killed.
  ASSERT_TRUE(wait_until([&] { return launch.output().find("I heard: [Hello World:") != std::string::npos; }, 20s))
      << launch.output();
  const pid_t talker = started_pids(launch.output(), "talker-1").at(0);
  kill(started_pids(launch.output(), "box-2")[0], SIGKILL);
  EXPECT_EQ(launch.wait_for_exit(20s), 1) << launch.output();
  EXPECT_NE(launch.output().find("required process box-2 ended: shutting down"), std::string::npos) << launch.output();
  EXPECT_NE(launch.output().find("[talker-1]: process has finished cleanly"), std::string::npos) << launch.output();
  EXPECT_FALSE(alive(talker));
}

TEST_F(LaunchTest, LaunchFileErrorsStartNothing) {
  struct Case {
    std::string text, error;
    std::vector<std::string> args;
  };
  const std::vector<Case> cases = {
      {"launch:\n- node: {pkg: rtgnav_core, exec: talker}\n- lifecycle_node: {pkg: rtgnav_core, exec: listener}\n",
       ":3: unknown tag 'lifecycle_node'", {}},
      {"launch:\n- node: {pkg: rtgnav_core, exec: talker}\n- arg: {name: scenario}\n",
       ":3: argument 'scenario' is required (it has no default): give it as scenario:=VALUE", {}},
      {"launch:\n- node: {pkg: rtgnav_core, exec: talker}\n- node_container:\n    pkg: rtgnav_core\n"
       "    exec: component_container\n    name: c\n    composable_node: [{pkg: rtgnav_core, plugin: rtgnav_demo::Nobody}]\n",
       ":7: unknown plugin 'rtgnav_demo::Nobody'", {}},
      {"launch:\n- node: {pkg: rtgnav_core, exec: talker}\n", "launch argument 'period' is not name:=value", {"period"}},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"launch", write(c.text)};
    args.insert(args.end(), c.args.begin(), c.args.end());
    ChildProcess launch(RTGNAV_EXE, args);
    EXPECT_EQ(launch.wait_for_exit(20s), 2) << launch.output();
    EXPECT_NE(launch.output().find(c.error), std::string::npos) << "wanted '" << c.error << "' in:\n" << launch.output();
    EXPECT_EQ(launch.output().find("process started"), std::string::npos) << launch.output();
  }
}
