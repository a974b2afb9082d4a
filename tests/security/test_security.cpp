// DDS Security between processes: a keystore made the way SROS2 makes one (by the openssl
// command, not by rtgnav) works; on a secured rover, a participant without certificates
// sees nothing and moves nothing, one whose permissions lack /cmd_vel is refused, bad
// enclaves are refused at start; and a capture of the traffic holds no plaintext.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "rtgnav_testing/child_process.hpp"

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using rtgnav_test::ChildProcess;
using Env = std::vector<std::pair<std::string, std::string>>;

namespace {

class Security : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = rtgnav_test::isolate_dds();
    root_ = fs::temp_directory_path() / ("rtgnav_security_" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // The environment of a process in `enclave` of `keystore`, as ROS 2 reads it.
  static Env secured(const fs::path& keystore, const std::string& enclave) {
    return {{"ROS_SECURITY_ENABLE", "true"}, {"ROS_SECURITY_STRATEGY", "Enforce"},
            {"ROS_SECURITY_KEYSTORE", keystore.string()}, {"ROS_SECURITY_ENCLAVE_OVERRIDE", enclave}};
  }

  // A keystore from the mission's policy, made by `rtgnav security generate_artifacts`.
  fs::path mission_keystore() {
    const fs::path keystore = root_ / "mission_keystore";
    ChildProcess generate(RTGNAV_EXE, {"security", "generate_artifacts", "-k", keystore.string(), "-p",
                                       RTGNAV_CONFIG_DIR "/security/policy.xml"});
    EXPECT_EQ(0, generate.wait_for_exit(60s)) << generate.output();
    return keystore;
  }

  // The keystore SROS2 would make, by tests/security/openssl_keystore.sh.
  fs::path openssl_keystore(const std::vector<std::string>& enclaves) {
    const fs::path keystore = root_ / "openssl_keystore";
    std::vector<std::string> args = {RTGNAV_SECURITY_TEST_DIR "/openssl_keystore.sh", keystore.string(),
                                     std::to_string(domain_)};
    args.insert(args.end(), enclaves.begin(), enclaves.end());
    ChildProcess make("/bin/bash", args);
    EXPECT_EQ(0, make.wait_for_exit(60s)) << make.output();
    return keystore;
  }

  // The rover's x from /odom read by an authorised observer (/rtgnav/tools), or NaN.
  static double rover_x(const fs::path& keystore) {
    ChildProcess echo(RTGNAV_EXE, {"topic", "echo", "/odom", "nav_msgs/msg/Odometry", "--once", "--timeout", "10",
                                   "--field", "pose.pose.position.x"},
                      secured(keystore, "/rtgnav/tools"));
    if (echo.wait_for_exit(20s) == 0) return std::stod(echo.output());
    ADD_FAILURE() << "an authorised observer read no /odom:\n" << echo.output();
    return std::nan("");
  }

  int domain_ = 0;
  fs::path root_;
};

TEST_F(Security, AKeystoreMadeAsSros2MakesItSecuresTalkerAndListener) {
  const fs::path keystore = openssl_keystore({"/demo/talker", "/demo/listener"});
  ChildProcess talker(RTGNAV_TALKER_EXE, {"--ros-args", "--enclave", "/demo/talker"}, secured(keystore, ""));
  ChildProcess listener(RTGNAV_LISTENER_EXE, {"--ros-args", "--enclave", "/demo/listener"}, secured(keystore, ""));
  ChildProcess outsider(RTGNAV_LISTENER_EXE, {});  // no certificates at all
  EXPECT_TRUE(rtgnav_test::wait_until([&] { return listener.output().find("I heard: [Hello World") != std::string::npos; },
                                      15s))
      << "talker:\n" << talker.output() << "\nlistener:\n" << listener.output();
  std::this_thread::sleep_for(2s);
  EXPECT_EQ(outsider.output().find("I heard"), std::string::npos) << outsider.output();
}

// Secured participants started at once all match, and all stop on Ctrl-C. Before the
// discovery of a secured participant was received on one socket (rtgnav::Context), 5 of 30
// such rounds here had a listener that never heard the talker (Fast DDS 2.9 matched two
// participants met at once on two receiving threads through one scratch proxy), and a
// listener hung at exit (its participant listener was called after the graph it writes to
// was gone); 0 of 90 rounds after.
TEST_F(Security, SecuredParticipantsStartedTogetherAllMatchAndAllStop) {
  const fs::path keystore = openssl_keystore({"/demo/talker", "/demo/listener"});
  constexpr int kRounds = 8, kListeners = 5;
  for (int round = 0; round < kRounds; ++round) {
    ChildProcess talker(RTGNAV_TALKER_EXE, {}, secured(keystore, "/demo/talker"));
    std::vector<std::unique_ptr<ChildProcess>> listeners;
    for (int i = 0; i < kListeners; ++i) {
      listeners.push_back(std::make_unique<ChildProcess>(RTGNAV_LISTENER_EXE, std::vector<std::string>{},
                                                         secured(keystore, "/demo/listener")));
    }
    auto deaf = [&] {
      return std::count_if(listeners.begin(), listeners.end(),
                           [](const auto& l) { return l->output().find("I heard") == std::string::npos; });
    };
    const bool all_heard = rtgnav_test::wait_until([&] { return deaf() == 0; }, 20s);
    EXPECT_TRUE(all_heard) << "round " << round << ": " << deaf() << " of " << kListeners
                           << " listeners heard nothing in 20 s";
    for (auto& listener : listeners) EXPECT_EQ(0, listener->interrupt(10s)) << "round " << round << ":\n" << listener->output();
    EXPECT_EQ(0, talker.interrupt(10s)) << "round " << round << ":\n" << talker.output();
    if (::testing::Test::HasFailure()) break;
  }
}

TEST_F(Security, OnASecuredRoverOnlyTheControllersEnclaveMovesIt) {
  const fs::path keystore = mission_keystore();
  ChildProcess rover(RTGNAV_EXE, {"launch", RTGNAV_LAUNCH_DIR "/mission_rover_side.launch.yaml", "secure:=true",
                                  "keystore:=" + keystore.string()});
  const double x_start = rover_x(keystore);
  ASSERT_FALSE(std::isnan(x_start)) << rover.output().substr(0, 4000);

  // Without certificates: no secured topic discovered, no /odom read.
  ChildProcess list(RTGNAV_EXE, {"topic", "list", "--spin-time", "5"});
  EXPECT_EQ(0, list.wait_for_exit(20s)) << list.output();
  EXPECT_EQ(list.output().find("/odom"), std::string::npos) << list.output();
  EXPECT_EQ(list.output().find("/cmd_vel"), std::string::npos) << list.output();
  ChildProcess eavesdropper(RTGNAV_EXE, {"topic", "echo", "/odom", "nav_msgs/msg/Odometry", "--once", "--timeout", "8"});
  EXPECT_EQ(1, eavesdropper.wait_for_exit(20s)) << eavesdropper.output();
  EXPECT_EQ(eavesdropper.output().find("pose:"), std::string::npos) << eavesdropper.output();

  // Drive commands from no identity, and from a valid one whose permissions lack /cmd_vel:
  // 5 s at 20 Hz, longer than a secured match takes (2-3 s here), had security let it match.
  const std::vector<std::string> drive = {"topic", "pub", "/cmd_vel", "geometry_msgs/msg/Twist",
                                          "{linear: {x: 0.5}}", "--rate", "20", "--times", "100"};
  ChildProcess unauthenticated(RTGNAV_EXE, drive);
  EXPECT_EQ(0, unauthenticated.wait_for_exit(30s)) << unauthenticated.output();  // it publishes, to no one
  ChildProcess unauthorised(RTGNAV_EXE, drive, secured(keystore, "/rtgnav/power_budget"));
  EXPECT_NE(0, unauthorised.wait_for_exit(20s)) << unauthorised.output();
  EXPECT_NE(unauthorised.output().find("cannot create a DDS writer for '/cmd_vel'"), std::string::npos)
      << unauthorised.output();
  EXPECT_NE(unauthorised.output().find("enclave '/rtgnav/power_budget'"), std::string::npos) << unauthorised.output();
  EXPECT_NEAR(x_start, rover_x(keystore), 1e-6) << "the rover moved on commands it must ignore";

  // The controller's enclave does move it: the check above can fail. It waits for the
  // simulator to match first (the authentication handshake), as a controller would.
  std::vector<std::string> drive_matched = drive;
  drive_matched.insert(drive_matched.end(), {"-w", "1", "--wait-timeout", "30"});
  ChildProcess controller(RTGNAV_EXE, drive_matched, secured(keystore, "/rtgnav/nmpc_tracker"));
  EXPECT_EQ(0, controller.wait_for_exit(60s)) << controller.output();
  EXPECT_GT(rover_x(keystore), x_start + 0.1);
  EXPECT_EQ(rover.interrupt(30s), 0) << rover.output().substr(0, 4000);
}

TEST_F(Security, BadEnclavesAreRefusedAtStartNamingTheFile) {
  const fs::path keystore = openssl_keystore({"/demo/talker", "/demo/other"});
  const fs::path talker_dir = keystore / "enclaves/demo/talker";
  auto start = [&](const std::string& enclave) {
    ChildProcess talker(RTGNAV_TALKER_EXE, {"--ros-args", "--enclave", enclave}, secured(keystore, ""));
    EXPECT_NE(0, talker.wait_for_exit(20s)) << enclave << " started:\n" << talker.output();
    EXPECT_EQ(talker.output().find("Publishing"), std::string::npos) << talker.output();
    return talker.output();
  };
  // Tampered permissions: one topic of the signed grant edited.
  {
    const fs::path permissions = talker_dir / "permissions.p7s";
    std::ifstream in(permissions);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto at = text.find("<topic>rt/*</topic>");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 19, "<topic>rt/a</topic>");
    std::ofstream(permissions, std::ios::trunc) << text;
    const std::string output = start("/demo/talker");
    EXPECT_NE(output.find(permissions.string() + ": its signature does not verify"), std::string::npos) << output;
  }
  // A wrong certificate: another enclave's.
  fs::copy_file(keystore / "enclaves/demo/other/cert.pem", keystore / "enclaves/demo/other/../talker/cert.pem",
                fs::copy_options::overwrite_existing);
  const std::string output = start("/demo/talker");
  EXPECT_NE(output.find((talker_dir / "key.pem").string() + ": not the private key of"), std::string::npos) << output;
  // No enclave at all, in Enforce.
  EXPECT_NE(start("/demo/missing").find("SECURITY ERROR: directory"), std::string::npos);
}

// tcpdump on the loopback of a network namespace of its own, while a talker publishes to a
// listener over UDP (no shared memory: it would bypass the capture).
std::string capture_talk(const fs::path& dir, const Env& talker_env, const Env& listener_env,
                         const std::vector<std::string>& talker_args, const std::vector<std::string>& listener_args) {
  const fs::path profile = dir / "udp_loopback.xml";
  std::ofstream(profile) << R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"><profiles>
  <transport_descriptors><transport_descriptor><transport_id>udp</transport_id><type>UDPv4</type>
    <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList></transport_descriptor></transport_descriptors>
  <participant profile_name="udp_loopback" is_default_profile="true"><rtps>
    <userTransports><transport_id>udp</transport_id></userTransports>
    <useBuiltinTransports>false</useBuiltinTransports></rtps></participant>
</profiles></dds>)";
  auto exports = [](const Env& env) {
    std::string text;
    for (const auto& [name, value] : env) text += name + "='" + value + "' ";
    return text;
  };
  auto words = [](const std::vector<std::string>& args) {
    std::string text;
    for (const auto& arg : args) text += " '" + arg + "'";
    return text;
  };
  const fs::path pcap = dir / "capture.pcap";
  const std::string script =
      "set -e; ip link set lo up; unset ROS_LOCALHOST_ONLY ROS_AUTOMATIC_DISCOVERY_RANGE;"
      "export FASTRTPS_DEFAULT_PROFILES_FILE='" + profile.string() + "';"
      "tcpdump -i lo -U -n -w '" + pcap.string() + "' udp 2>/dev/null & capture=$!; sleep 1;"
      "env " + exports(listener_env) + "timeout 6 '" RTGNAV_LISTENER_EXE "'" + words(listener_args) + " & listener=$!;"
      "env " + exports(talker_env) + "timeout 5 '" RTGNAV_TALKER_EXE "'" + words(talker_args) + " || true;"
      "wait $listener || true; sleep 0.5; kill -INT $capture; wait $capture || true";
  ChildProcess run("/usr/bin/unshare", {"--net", "/bin/bash", "-c", script});
  EXPECT_EQ(0, run.wait_for_exit(60s)) << run.output();
  // The listener heard the talker: the capture holds a conversation, secured or not.
  EXPECT_NE(run.output().find("I heard: [Hello World"), std::string::npos) << run.output();
  std::ifstream in(pcap, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST_F(Security, TheTrafficOfASecuredRunHoldsNoPlaintext) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root: a network namespace and tcpdump";
  ASSERT_TRUE(fs::exists("/usr/bin/tcpdump") || fs::exists("/usr/sbin/tcpdump")) << "tcpdump is installed by test.sh";
  const fs::path keystore = openssl_keystore({"/demo/talker", "/demo/listener"});
  const std::string plain = capture_talk(root_, {}, {}, {}, {});
  const std::string secure = capture_talk(root_, secured(keystore, "/demo/talker"), secured(keystore, "/demo/listener"),
                                          {}, {});
  // Both captures hold the conversation; only the unsecured one holds its words.
  EXPECT_GT(plain.size(), 2000u);
  EXPECT_GT(secure.size(), 2000u);
  EXPECT_NE(plain.find("Hello World: 2"), std::string::npos) << "the unsecured capture must show the plaintext";
  EXPECT_EQ(secure.find("Hello World"), std::string::npos) << "plaintext in the secured run's traffic";
  EXPECT_EQ(secure.find("rt/chatter"), std::string::npos) << "topic names in the secured run's discovery";
  std::printf("captured: unsecured %zu bytes, secured %zu bytes\n", plain.size(), secure.size());
}

}  // namespace
