// Over DDS, on loopback only: composition with a listener in a second process, two
// processes with the localhost-only XML profile, a bare Fast DDS reader (no rtgnav code)
// decoding rt/chatter and ros_discovery_info, and the graph across processes.
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include <regex>
#include <set>
#include <thread>

#include "rmw_dds_common/msg/ParticipantEntitiesInfoPubSubTypes.h"
#include "rtgnav_core/component.hpp"
#include "rtgnav_core/executor.hpp"
#include "std_msgs/msg/StringPubSubTypes.h"
#include "std_msgs/msg/string.hpp"
#include "std_msgs/msg/u_int32.hpp"
#include "rtgnav_testing/child_process.hpp"
#include "rtgnav_testing/shared_memory_locks.hpp"

using namespace std::chrono_literals;
using rtgnav_test::ChildProcess;
using rtgnav_test::wait_until;

namespace {

class DdsTest : public ::testing::Test {
 protected:
  void SetUp() override { domain_ = rtgnav_test::isolate_dds(); }
  int domain_ = 0;
};

// The numbers N of every "... Hello World: N" line, in order.
std::vector<int> hello_numbers(const std::string& text) {
  std::vector<int> numbers;
  const std::regex pattern("I heard: \\[Hello World: ([0-9]+)\\]");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern); it != std::sregex_iterator(); ++it) {
    numbers.push_back(std::stoi((*it)[1]));
  }
  return numbers;
}

std::shared_ptr<rtgnav::SubscriptionBase> only_subscription(rtgnav::Node& node) {
  for (auto& executable : node.get_executables()) {
    if (auto subscription = std::dynamic_pointer_cast<rtgnav::SubscriptionBase>(executable)) return subscription;
  }
  return nullptr;
}

TEST_F(DdsTest, ComposedTalkerListenerIntraProcessWhileRemoteListenerHearsAll) {
  ChildProcess remote(RTGNAV_LISTENER_EXE, {});
  auto context = rtgnav::Context::make();
  auto observer = std::make_shared<rtgnav::Node>("observer", rtgnav::NodeOptions().with_context(context));
  // Start publishing only once the remote listener's reader is known.
  ASSERT_TRUE(wait_until([&] { return observer->count_subscribers("/chatter") == 1; }))
      << remote.output();

  auto listener = rtgnav::load_component("rtgnav_demo::Listener", rtgnav::NodeOptions().with_context(context));
  auto talker = rtgnav::load_component(
      "rtgnav_demo::Talker",
      rtgnav::NodeOptions().with_context(context).append_parameter_override("period_s", 0.05));
  auto local_subscription = only_subscription(*listener);
  ASSERT_NE(local_subscription, nullptr);
  // The talker's timer fires only once the executor spins: first let its writer match the
  // remote reader, so that the remote listener can hear message 1.
  ASSERT_EQ(talker->get_publishers().size(), 1u);
  ASSERT_TRUE(wait_until([&] { return talker->get_publishers()[0]->get_remote_subscription_count() == 1; }));

  rtgnav::SingleThreadedExecutor executor;
  executor.add_node(talker);
  executor.add_node(listener);
  const uint64_t messages = 20;
  ASSERT_TRUE(executor.spin_until([&] { return local_subscription->intra_process_message_count() >= messages; }, 10s));
  // The remote listener must have heard every message the local one did.
  ASSERT_TRUE(wait_until([&] { return hello_numbers(remote.output()).size() >= messages; }))
      << remote.output();
  EXPECT_EQ(remote.interrupt(), 0) << "SIGINT must shut the listener down cleanly";

  const auto remote_heard = hello_numbers(remote.output());
  std::vector<int> expected(remote_heard.size());
  for (size_t i = 0; i < expected.size(); ++i) expected[i] = static_cast<int>(i + 1);
  EXPECT_EQ(remote_heard, expected) << "each message once, in order, from the first";
  EXPECT_EQ(local_subscription->dds_message_count(), 0u) << "nothing may arrive twice locally";
  EXPECT_EQ(local_subscription->intra_process_message_count(), messages);
  EXPECT_GE(context->dds_samples_written.load(), messages) << "the remote reader needs the DDS path";
}

TEST_F(DdsTest, TwoProcessesWithTheLocalhostOnlyProfile) {
  // The child gets loopback-only from the XML profile alone, not from the environment.
  ChildProcess talker(RTGNAV_TALKER_EXE, {"--ros-args", "-p", "period_s:=0.05"},
                      {{"FASTRTPS_DEFAULT_PROFILES_FILE", RTGNAV_CONFIG_DIR "/dds/localhost_only.xml"}},
                      {"ROS_LOCALHOST_ONLY", "ROS_AUTOMATIC_DISCOVERY_RANGE"});
  auto context = rtgnav::Context::make();
  auto node = std::make_shared<rtgnav::Node>("probe", rtgnav::NodeOptions().with_context(context));
  std::vector<std::string> heard;
  auto subscription = node->create_subscription<std_msgs::msg::String>(
      "chatter", rtgnav::QoS(10), [&](const std_msgs::msg::String& m) { heard.push_back(m.data()); });
  rtgnav::SingleThreadedExecutor executor;
  executor.add_node(node);
  ASSERT_TRUE(executor.spin_until([&] { return heard.size() >= 5; }, 10s)) << talker.output();
  EXPECT_EQ(subscription->dds_message_count(), heard.size());
  EXPECT_EQ(talker.interrupt(), 0);
}

// RTGNAV_SHARED_MEMORY=0 (issue 12: a process killed while it held a shared-memory port's
// mutex stalled its senders): the talker holds no shared-memory segment and is heard over
// UDP; the same talker without the variable holds one.
TEST_F(DdsTest, ATalkerWithoutSharedMemoryIsHeardOverUdp) {
  ChildProcess without(RTGNAV_TALKER_EXE, {"--ros-args", "-p", "period_s:=0.05"}, {{"RTGNAV_SHARED_MEMORY", "0"}});
  ChildProcess with(RTGNAV_TALKER_EXE,
                    {"--ros-args", "-p", "period_s:=0.05", "-r", "chatter:=chatter_shm", "-r", "__node:=talker_shm"});
  auto context = rtgnav::Context::make();
  EXPECT_TRUE(context->shared_memory());
  auto node = std::make_shared<rtgnav::Node>("probe", rtgnav::NodeOptions().with_context(context));
  std::vector<std::string> heard, heard_shm;
  auto subscription = node->create_subscription<std_msgs::msg::String>(
      "chatter", rtgnav::QoS(10), [&](const std_msgs::msg::String& m) { heard.push_back(m.data()); });
  auto subscription_shm = node->create_subscription<std_msgs::msg::String>(
      "chatter_shm", rtgnav::QoS(10), [&](const std_msgs::msg::String& m) { heard_shm.push_back(m.data()); });
  rtgnav::SingleThreadedExecutor executor;
  executor.add_node(node);
  ASSERT_TRUE(executor.spin_until([&] { return heard.size() >= 5 && heard_shm.size() >= 5; }, 10s))
      << without.output() << with.output();
  EXPECT_EQ(rtgnav_test::segment_locks_held_by(without.pid()), std::set<std::string>{});
  EXPECT_FALSE(rtgnav_test::segment_locks_held_by(with.pid()).empty());
  EXPECT_EQ(without.interrupt(), 0);
  EXPECT_EQ(with.interrupt(), 0);
}

TEST_F(DdsTest, ABadSharedMemorySettingIsRefusedByName) {
  ASSERT_EQ(setenv("RTGNAV_SHARED_MEMORY", "off", 1), 0);
  try {
    rtgnav::Context::make();
    ADD_FAILURE() << "RTGNAV_SHARED_MEMORY=off was accepted";
  } catch (const rtgnav::ContextError& error) {
    EXPECT_NE(std::string(error.what()).find("RTGNAV_SHARED_MEMORY='off' is not 0 or 1"), std::string::npos)
        << error.what();
  }
  ASSERT_EQ(setenv("RTGNAV_SHARED_MEMORY", "0", 1), 0);
  EXPECT_FALSE(rtgnav::Context::make()->shared_memory());
  unsetenv("RTGNAV_SHARED_MEMORY");
}

// Load (issue 12): 10,000 messages written as fast as publish() returns, on a reliable
// keep-all topic between two processes, all arrive, each once and in order. It failed 4 of
// 13 runs while Fast DDS shared the writer's pool with the reader (data sharing, now off)
// and 3 of 25 while a write refused on a full history was lost (now retried: publisher.cpp).
TEST_F(DdsTest, TenThousandReliableKeepAllMessagesAllArriveInOrder) {
  constexpr uint32_t kCount = 10000;
  auto context = rtgnav::Context::make();
  auto node = std::make_shared<rtgnav::Node>("flood_reader", rtgnav::NodeOptions().with_context(context));
  std::vector<uint32_t> heard;
  heard.reserve(kCount);
  auto subscription = node->create_subscription<std_msgs::msg::UInt32>(
      "flood", rtgnav::QoS(1).reliable().keep_all(), [&](const std_msgs::msg::UInt32& m) { heard.push_back(m.data()); });
  ChildProcess publisher(RTGNAV_FLOOD_PUBLISHER_EXE, {std::to_string(kCount)});
  rtgnav::SingleThreadedExecutor executor;
  executor.add_node(node);
  executor.spin_until([&] { return heard.size() >= kCount; }, 90s);
  EXPECT_EQ(publisher.wait_for_exit(60s), 0) << publisher.output();
  executor.spin_until([] { return false; }, 200ms);  // anything past the count would show
  ASSERT_EQ(heard.size(), size_t(kCount)) << publisher.output();
  size_t out_of_order = 0;
  for (uint32_t i = 0; i < kCount; ++i) out_of_order += heard[i] != i + 1;
  EXPECT_EQ(out_of_order, 0u) << "first: " << heard.front() << ", last: " << heard.back();
  std::printf("%s\n", publisher.output().c_str());  // the publishing time, in the log
}

// Keep last N between two participants: a burst the reader's executor has not yet taken
// leaves the newest N in its history, and the gap in the writer's sequence numbers is
// counted as dropped (issue 12: a point-cloud flood must be bounded and reported).
TEST_F(DdsTest, AKeepLastReaderKeepsTheNewestAndCountsTheDropped) {
  auto writer_context = rtgnav::Context::make();
  auto reader_context = rtgnav::Context::make();
  auto writer = std::make_shared<rtgnav::Node>("burst_writer", rtgnav::NodeOptions().with_context(writer_context));
  auto reader = std::make_shared<rtgnav::Node>("burst_reader", rtgnav::NodeOptions().with_context(reader_context));
  auto publisher = writer->create_publisher<std_msgs::msg::UInt32>("burst", rtgnav::QoS(5));
  std::vector<uint32_t> heard;
  auto subscription = reader->create_subscription<std_msgs::msg::UInt32>(
      "burst", rtgnav::QoS(5), [&](const std_msgs::msg::UInt32& m) { heard.push_back(m.data()); });
  ASSERT_TRUE(wait_until([&] { return publisher->get_subscription_count() == 1; }));
  rtgnav::SingleThreadedExecutor executor;
  executor.add_node(reader);
  std_msgs::msg::UInt32 m;
  m.data(1);
  publisher->publish(m);
  ASSERT_TRUE(executor.spin_until([&] { return heard.size() == 1; }, 10s));
  for (uint32_t i = 2; i <= 21; ++i) {
    m.data(i);
    publisher->publish(m);
  }
  std::this_thread::sleep_for(500ms);  // reliable on loopback: all 20 reach the history
  executor.spin_some();
  EXPECT_EQ(heard, (std::vector<uint32_t>{1, 17, 18, 19, 20, 21}));
  EXPECT_EQ(subscription->dropped_message_count(), 15u);
  EXPECT_EQ(subscription->dds_message_count(), 6u);
}

// A reader with no rtgnav code: plain Fast DDS and the generated types.
TEST_F(DdsTest, BareFastDdsReaderDecodesChatterAndDiscoveryInfo) {
  ChildProcess talker(RTGNAV_TALKER_EXE, {"--ros-args", "-p", "period_s:=0.05"});
  namespace fdds = eprosima::fastdds::dds;
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos = factory->get_default_participant_qos();
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports = {std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(), udp};
  fdds::DomainParticipant* participant = factory->create_participant(domain_, qos);
  ASSERT_NE(participant, nullptr);
  fdds::TypeSupport string_type(new std_msgs::msg::StringPubSubType());
  fdds::TypeSupport info_type(new rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType());
  ASSERT_EQ(string_type.get_type_name(), "std_msgs::msg::dds_::String_");
  string_type.register_type(participant);
  info_type.register_type(participant);
  auto* subscriber = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  auto* chatter_topic = participant->create_topic("rt/chatter", "std_msgs::msg::dds_::String_", fdds::TOPIC_QOS_DEFAULT);
  auto* info_topic = participant->create_topic(
      "ros_discovery_info", "rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_", fdds::TOPIC_QOS_DEFAULT);
  fdds::DataReaderQos chatter_qos = fdds::DATAREADER_QOS_DEFAULT;
  chatter_qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  fdds::DataReaderQos info_qos = fdds::DATAREADER_QOS_DEFAULT;
  info_qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  info_qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  auto* chatter_reader = subscriber->create_datareader(chatter_topic, chatter_qos);
  auto* info_reader = subscriber->create_datareader(info_topic, info_qos);

  std::vector<std::string> messages;
  std::set<std::string> node_names;
  size_t talker_writers = 0;  // in the latest sample: the node comes first, its writer in a later update
  const bool got_both = wait_until([&] {
    std_msgs::msg::String message;
    rmw_dds_common::msg::ParticipantEntitiesInfo info;
    fdds::SampleInfo sample;
    while (chatter_reader->take_next_sample(&message, &sample) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (sample.valid_data) messages.push_back(message.data());
    }
    while (info_reader->take_next_sample(&info, &sample) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!sample.valid_data) continue;
      for (const auto& node : info.node_entities_info_seq()) {
        node_names.insert(node.node_namespace().to_string() + "|" + node.node_name().to_string());
        if (node.node_name().to_string() == "talker") talker_writers = node.writer_gid_seq().size();
      }
    }
    return messages.size() >= 3 && node_names.count("/|talker") && talker_writers == 1;
  });
  EXPECT_TRUE(got_both) << talker.output();
  EXPECT_EQ(talker_writers, 1u) << "the talker's one writer";
  ASSERT_FALSE(messages.empty());
  EXPECT_EQ(messages.front().rfind("Hello World: ", 0), 0u);
  participant->delete_contained_entities();
  factory->delete_participant(participant);
}

TEST_F(DdsTest, GraphSeesNodesTopicsAndTypesOfOtherProcesses) {
  ChildProcess talker(RTGNAV_TALKER_EXE, {"--ros-args", "-r", "__ns:=/rover", "-r", "__node:=speaker"});
  auto context = rtgnav::Context::make();
  auto node = std::make_shared<rtgnav::Node>("inspector", rtgnav::NodeOptions().with_context(context));
  const rtgnav::NodeName speaker{"/rover", "speaker"};
  ASSERT_TRUE(wait_until([&] {
    const auto names = node->get_node_names();
    return std::find(names.begin(), names.end(), speaker) != names.end() &&
           node->count_publishers("/rover/chatter") == 1;
  })) << talker.output();
  const auto topics = context->graph().topic_names_and_types();
  ASSERT_TRUE(topics.count("/rover/chatter"));
  EXPECT_EQ(topics.at("/rover/chatter"), std::set<std::string>{"std_msgs/msg/String"});
  const auto endpoints = context->graph().endpoints("/rover/chatter");
  ASSERT_EQ(endpoints.size(), 1u);
  EXPECT_EQ(endpoints[0].node, speaker);
  EXPECT_TRUE(endpoints[0].is_publisher);
  EXPECT_EQ(endpoints[0].reliability, "reliable");
  const auto names = node->get_node_names();
  EXPECT_NE(std::find(names.begin(), names.end(), rtgnav::NodeName{"/", "inspector"}), names.end());

  EXPECT_EQ(talker.interrupt(), 0);
  // The talker's participant leaves: its node and endpoints leave the graph.
  EXPECT_TRUE(wait_until([&] {
    const auto now = node->get_node_names();
    return std::find(now.begin(), now.end(), speaker) == now.end() &&
           node->count_publishers("/rover/chatter") == 0;
  }));
}

// The container loads both demo components by class name from the component index and
// runs them on the discrete-event executor for 3 s of simulated time.
TEST_F(DdsTest, ContainerLoadsComponentsByClassName) {
  ChildProcess container(RTGNAV_CONTAINER_EXE, {"--executor", "discrete-event", "--sim-duration", "3.5",
                                                "rtgnav_demo::Talker", "rtgnav_demo::Listener:ear"});
  ASSERT_TRUE(wait_until([&] { return container.output().find("I heard: [Hello World: 3]") != std::string::npos; }))
      << container.output();
  const std::string output = container.output();
  EXPECT_NE(output.find("loaded rtgnav_demo::Listener as /ear"), std::string::npos) << output;
  EXPECT_NE(output.find("[ear]: I heard: [Hello World: 1]"), std::string::npos) << output;
  EXPECT_EQ(output.find("Hello World: 4"), std::string::npos) << "3.5 s of sim time: three messages";

  ChildProcess unknown(RTGNAV_CONTAINER_EXE, {"no_such::Component"});
  ASSERT_TRUE(wait_until([&] { return unknown.output().find("FATAL") != std::string::npos; }));
  EXPECT_NE(unknown.output().find("component 'no_such::Component' not found"), std::string::npos)
      << unknown.output();
  EXPECT_NE(unknown.output().find("rtgnav_demo::Talker"), std::string::npos) << "lists known classes";
}

}  // namespace
