// `rtgnav topic` and `rtgnav node` as a user runs them, each a process of its own, against
// other processes on loopback DDS: rtgnav_core's talker and listener, a bare Fast DDS
// participant (no ros_discovery_info), and a composed mission.
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include <sched.h>

#include <regex>

#include "rtgnav_core/message_yaml.hpp"
#include "rtgnav_testing/child_process.hpp"
#include "std_msgs/msg/StringPubSubTypes.h"

using namespace std::chrono_literals;
using rtgnav_test::ChildProcess;

namespace {

struct ToolRun {
  int exit_code;
  std::string output;
};

// One `rtgnav ARGS...` to its end.
ToolRun run_rtgnav(const std::vector<std::string>& args, std::chrono::milliseconds timeout = 30s) {
  ChildProcess tool(RTGNAV_EXE, args);
  const int code = tool.wait_for_exit(timeout);
  return {code, tool.output()};
}

// The first YAML document of an echo (the text before its "---").
std::string first_document(const std::string& output) { return output.substr(0, output.find("---\n")); }

class GraphToolsTest : public ::testing::Test {
 protected:
  void SetUp() override { rtgnav_test::isolate_dds(); }
};

}  // namespace

TEST_F(GraphToolsTest, ListInfoEchoHzAndBwSeeATalker) {
  ChildProcess talker(RTGNAV_TALKER_EXE, {"--ros-args", "-p", "period_s:=0.1"});
  const ToolRun list = run_rtgnav({"topic", "list", "-t", "--spin-time", "1.5"});
  EXPECT_EQ(list.exit_code, 0) << list.output;
  EXPECT_NE(list.output.find("/chatter [std_msgs/msg/String]"), std::string::npos) << list.output;

  const ToolRun nodes = run_rtgnav({"node", "list"});
  EXPECT_NE(nodes.output.find("/talker\n"), std::string::npos) << nodes.output;
  EXPECT_EQ(nodes.output.find("_rtgnav_cli_"), std::string::npos) << "hidden nodes are listed: " << nodes.output;
  const ToolRun node_info = run_rtgnav({"node", "info", "/talker"});
  EXPECT_TRUE(std::regex_search(node_info.output, std::regex("Publishers:\n    /chatter: std_msgs/msg/String\n")))
      << node_info.output;

  const ToolRun info = run_rtgnav({"topic", "info", "/chatter", "-v"});
  EXPECT_NE(info.output.find("Type: std_msgs/msg/String"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("Publisher count: 1"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("Node name: talker\nNode namespace: /\n"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("Reliability: RELIABLE"), std::string::npos) << info.output;

  const ToolRun echo = run_rtgnav({"topic", "echo", "/chatter", "--once", "--timeout", "10"});
  EXPECT_EQ(echo.exit_code, 0) << echo.output;
  EXPECT_TRUE(std::regex_match(first_document(echo.output), std::regex("data: 'Hello World: [0-9]+'\n"))) << echo.output;
  const ToolRun field = run_rtgnav({"topic", "echo", "chatter", "--once", "--field", "data", "--timeout", "10"});
  EXPECT_TRUE(std::regex_match(first_document(field.output), std::regex("Hello World: [0-9]+\n"))) << field.output;

  const ToolRun hz = run_rtgnav({"topic", "hz", "/chatter", "--duration", "3"});
  std::smatch rate;
  ASSERT_TRUE(std::regex_search(hz.output, rate, std::regex("average rate: ([0-9.]+)"))) << hz.output;
  EXPECT_NEAR(std::stod(rate[1]), 10.0, 2.0) << hz.output;  // a 0.1 s wall timer
  const ToolRun bw = run_rtgnav({"topic", "bw", "/chatter", "--duration", "2.5"});
  // "Hello World: N": a 4-byte header, a 4-byte length and 15-17 characters with the NUL,
  // as received (24-28 B seen here).
  EXPECT_TRUE(std::regex_search(bw.output, std::regex("from [0-9]+ messages\n\tMessage size mean: 2[3-8] B"))) << bw.output;
  EXPECT_EQ(talker.interrupt(), 0);
}

// A new participant's first discovery exchange races its own start-up: Fast DDS 2.9
// announces it before attaching its receivers, so a peer on the same core, answering
// within 0.2 ms, can be dropped, and answers again only at its next periodic
// announcement. With Fast DDS's default period (3 s) `topic list` missed the talker in 7
// of 16 runs with both on one core; rtgnav's participants announce every 0.5 s, within
// the tools' 1 s window.
TEST_F(GraphToolsTest, TopicListSeesATalkerOnTheSameCoreEveryTime) {
  cpu_set_t before, one_core;
  ASSERT_EQ(sched_getaffinity(0, sizeof before, &before), 0);
  CPU_ZERO(&one_core);
  CPU_SET(0, &one_core);
  ASSERT_EQ(sched_setaffinity(0, sizeof one_core, &one_core), 0);  // the children inherit it
  {
    ChildProcess talker(RTGNAV_TALKER_EXE, {"--ros-args", "-p", "period_s:=0.1"});
    ASSERT_TRUE(rtgnav_test::wait_until([&] { return talker.output().find("Publishing") != std::string::npos; }, 10s))
        << talker.output();
    int missed = 0;
    for (int run = 0; run < 8; ++run) {
      const ToolRun list = run_rtgnav({"topic", "list"});
      if (list.output.find("/chatter\n") == std::string::npos) {
        ++missed;
        std::printf("run %d: no /chatter in\n%s", run, list.output.c_str());
      }
    }
    EXPECT_EQ(missed, 0) << "of 8 runs";
  }
  ASSERT_EQ(sched_setaffinity(0, sizeof before, &before), 0);
}

TEST_F(GraphToolsTest, PubReachesAListenerAndBadInputIsAClearError) {
  ChildProcess listener(RTGNAV_LISTENER_EXE, {});
  const ToolRun pub = run_rtgnav({"topic", "pub", "/chatter", "std_msgs/msg/String", "{data: sent by the tool}", "--once"});
  EXPECT_EQ(pub.exit_code, 0) << pub.output;
  EXPECT_TRUE(rtgnav_test::wait_until([&] { return listener.output().find("I heard: [sent by the tool]") != std::string::npos; }, 5s))
      << listener.output();
  EXPECT_EQ(listener.interrupt(), 0);

  struct Case {
    std::vector<std::string> args;
    std::string error;
  };
  const std::vector<Case> cases = {
      {{"topic", "pub", "/chatter", "std_msgs/msg/String", "{dta: x}"}, "std_msgs/msg/String has no field 'dta'"},
      {{"topic", "pub", "/chatter", "std_msgs/msg/Strin", "{data: x}"}, "no definition of 'std_msgs/msg/Strin'"},
      {{"topic", "pub", "/chatter", "std_msgs/msg/String", "{data: [1, 2}"}, "the message is not YAML"},
      {{"topic", "pub", "/chatter", "geometry_msgs/msg/Twist", "{linear: {x: fast}}"}, "linear.x: 'fast' is not a float64"},
      {{"topic", "echo", "/no_such_topic", "--spin-time", "0.5"}, "topic '/no_such_topic' is not on the graph"},
      {{"topic", "echo", "/x", "not_a_type"}, "'not_a_type' is not a message type"},
      {{"topic", "info", "/no_such_topic", "--spin-time", "0.5"}, "unknown topic '/no_such_topic'"},
      {{"node", "info", "/nobody", "--spin-time", "0.5"}, "unknown node '/nobody'"},
      {{"topic", "echo", "/chatter", "std_msgs/msg/String", "--field", "date", "--spin-time", "0.2"},
       "std_msgs/msg/String has no field 'date' (it has: data)"}};
  for (const Case& c : cases) {
    const ToolRun run = run_rtgnav(c.args);
    EXPECT_EQ(run.exit_code, 1) << run.output;
    EXPECT_NE(run.output.find(c.error), std::string::npos) << "wanted '" << c.error << "' in:\n" << run.output;
  }
}

TEST_F(GraphToolsTest, ABareDdsParticipantsTopicIsListedWithoutANode) {
  namespace fdds = eprosima::fastdds::dds;
  fdds::DomainParticipantQos qos;
  qos.transport().use_builtin_transports = false;  // loopback only, as ROS_LOCALHOST_ONLY
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back("127.0.0.1");
  qos.transport().user_transports.push_back(udp);
  qos.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* participant = factory->create_participant(std::stoi(std::getenv("ROS_DOMAIN_ID")), qos);
  ASSERT_NE(participant, nullptr);
  fdds::TypeSupport type(new std_msgs::msg::StringPubSubType());
  type.register_type(participant);
  auto* topic = participant->create_topic("rt/bare_chatter", type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  auto* publisher = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  auto* writer = publisher->create_datawriter(topic, fdds::DATAWRITER_QOS_DEFAULT);
  ASSERT_NE(writer, nullptr);

  const ToolRun list = run_rtgnav({"topic", "list", "-t"});
  EXPECT_NE(list.output.find("/bare_chatter [std_msgs/msg/String]"), std::string::npos) << list.output;
  const ToolRun info = run_rtgnav({"topic", "info", "/bare_chatter", "-v"});
  EXPECT_NE(info.output.find("Node name: _CREATED_BY_BARE_DDS_APP_"), std::string::npos) << info.output;

  publisher->delete_datawriter(writer);
  participant->delete_publisher(publisher);
  participant->delete_topic(topic);
  factory->delete_participant(participant);
}

TEST_F(GraphToolsTest, AMissionsTopicsNodesAndMessagesAsRos2ToolsWouldSeeThem) {
  ChildProcess mission(RTGNAV_EXE, {"mission", RTGNAV_SCENARIO_DIR "/mission_small.yaml", "--dds", "--real-time-factor", "1"});
  const ToolRun list = run_rtgnav({"topic", "list", "-t", "--spin-time", "3"});
  // DESIGN.md's data flow, each topic with its type.
  for (const char* expected :
       {"/clock [rosgraph_msgs/msg/Clock]", "/points [sensor_msgs/msg/PointCloud2]", "/odom [nav_msgs/msg/Odometry]",
        "/terrain/map [rtgnav_msgs/msg/TerrainMap]", "/terrain/traversability [nav_msgs/msg/OccupancyGrid]",
        "/goal_pose [geometry_msgs/msg/PoseStamped]", "/trajectory [rtgnav_msgs/msg/SplineTrajectory]",
        "/plan [nav_msgs/msg/Path]", "/cmd_vel [geometry_msgs/msg/Twist]", "/power/measured [rtgnav_msgs/msg/PowerSample]",
        "/power/status [rtgnav_msgs/msg/PowerStatus]"}) {
    EXPECT_NE(list.output.find(std::string(expected) + "\n"), std::string::npos) << expected << " not in:\n" << list.output;
  }
  const ToolRun nodes = run_rtgnav({"node", "list"});
  for (const char* expected : {"/terrain_sim\n", "/terrain_perception\n", "/planner\n", "/nmpc_tracker\n", "/power_budget\n"}) {
    EXPECT_NE(nodes.output.find(expected), std::string::npos) << expected << " not in:\n" << nodes.output;
  }
  // An odometry message as echoed parses back (through the type's definition) to itself.
  const ToolRun echo = run_rtgnav({"topic", "echo", "/odom", "--once", "--timeout", "20"});
  ASSERT_EQ(echo.exit_code, 0) << echo.output;
  const std::string text = first_document(echo.output);
  rtgnav::MessageDefinitions definitions;
  const auto bytes = rtgnav::encode_message(definitions, "nav_msgs/msg/Odometry", YAML::Load(text));
  EXPECT_EQ(rtgnav::yaml_text(rtgnav::decode_message(definitions, "nav_msgs/msg/Odometry", bytes)), text);
  EXPECT_NE(text.find("child_frame_id: base_link"), std::string::npos) << text;
  EXPECT_EQ(YAML::Load(text)["pose"]["covariance"].size(), 36u);
}

TEST_F(GraphToolsTest, TopicPubDrivesThePlannerOfALaunchedGraph) {
  ChildProcess launch(RTGNAV_EXE, {"launch", RTGNAV_LAUNCH_DIR "/mission_composed.launch.yaml"});
  const ToolRun pub = run_rtgnav({"topic", "pub", "/goal_pose", "geometry_msgs/msg/PoseStamped",
                                  "{header: {frame_id: map}, pose: {position: {x: 24.0, y: 8.0}, orientation: {w: 1.0}}}",
                                  "--once", "--wait-timeout", "30"});
  EXPECT_EQ(pub.exit_code, 0) << pub.output;
  EXPECT_EQ(pub.output.find("publishing anyway"), std::string::npos) << "the planner was not seen: " << pub.output;
  EXPECT_TRUE(rtgnav_test::wait_until(
      [&] { return launch.output().find("[planner]: planned") != std::string::npos; }, 30s))
      << launch.output().substr(0, 4000);
  EXPECT_EQ(launch.interrupt(30s), 0);
}
