// Nodes without DDS (intra-process contexts): names, parameters, intra-process delivery,
// QoS matching, callback groups.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <thread>

#include "rtgnav_core/executor.hpp"
#include "rtgnav_core/node.hpp"
#include "std_msgs/msg/int64.hpp"
#include "std_msgs/msg/string.hpp"

using rtgnav::Context;
using rtgnav::ContextOptions;
using rtgnav::Node;
using rtgnav::NodeOptions;

namespace {

std::shared_ptr<Context> intra_context(std::vector<std::string> arguments = {}) {
  ContextOptions options;
  options.enable_dds = false;
  options.arguments = std::move(arguments);
  return Context::make(options);
}

std::string write_temp_file(const std::string& text) {
  char path[] = "/tmp/rtgnav_params_XXXXXX.yaml";
  const int fd = mkstemps(path, 5);
  EXPECT_GE(fd, 0);
  FILE* file = fdopen(fd, "w");
  std::fputs(text.c_str(), file);
  std::fclose(file);
  return path;
}

TEST(NodeNames, ResolvesTopicsAndAppliesRemaps) {
  auto context = intra_context({"--ros-args", "-r", "talker:chatter:=/remapped", "-r", "__ns:=/robot"});
  Node talker("talker", NodeOptions().with_context(context));
  Node other("other", NodeOptions().with_context(context));
  EXPECT_EQ(talker.get_fully_qualified_name(), "/robot/talker");
  EXPECT_EQ(talker.resolve_topic_name("chatter"), "/remapped");  // node-specific rule
  EXPECT_EQ(other.resolve_topic_name("chatter"), "/robot/chatter");
  EXPECT_EQ(talker.resolve_topic_name("~/status"), "/robot/talker/status");
  EXPECT_EQ(talker.resolve_topic_name("/abs"), "/abs");
  EXPECT_EQ(talker.get_logger().get_name(), "robot.talker");
  EXPECT_THROW(talker.resolve_topic_name("bad//name"), rtgnav::NameError);
  EXPECT_THROW(Node("1bad", NodeOptions().with_context(context)), rtgnav::NameError);
}

TEST(NodeNames, NodeArgumentsRenameAndOverrideGlobalOnes) {
  auto context = intra_context({"--ros-args", "-r", "chatter:=/global"});
  Node node("talker", "/ns",
            NodeOptions().with_context(context).with_arguments({"-r", "__node:=speaker", "-r", "chatter:=/local"}));
  EXPECT_EQ(node.get_fully_qualified_name(), "/ns/speaker");
  EXPECT_EQ(node.resolve_topic_name("chatter"), "/local");  // a node's own rules come first
}

TEST(NodeParameters, FilesWildcardsOverridesAndPrecedence) {
  const std::string file = write_temp_file(
      "/**:\n"
      "  ros__parameters:\n"
      "    rate_hz: 5.0\n"
      "    name: everyone\n"
      "/robot/talker:\n"
      "  ros__parameters:\n"
      "    rate_hz: 20.0\n"
      "    limits: {v_max_m_s: 1.5}\n"
      "    ids: [1, 2, 3]\n");
  auto context = intra_context({"--ros-args", "--params-file", file, "-p", "name:=from_cli"});
  Node node("talker", "/robot",
            NodeOptions().with_context(context).append_parameter_override("ids", std::vector<int64_t>{9}));
  EXPECT_DOUBLE_EQ(node.declare_parameter<double>("rate_hz", 1.0), 20.0);  // node key beats /**
  EXPECT_EQ(node.declare_parameter<std::string>("name", "default"), "from_cli");  // -p beats files
  EXPECT_DOUBLE_EQ(node.declare_parameter<double>("limits.v_max_m_s", 0.5), 1.5);
  EXPECT_EQ(node.declare_parameter<std::vector<int64_t>>("ids", {}), std::vector<int64_t>{9});
  EXPECT_EQ(node.declare_parameter<int64_t>("not_in_file", 7), 7);
  EXPECT_FALSE(node.get_parameter_as<bool>("use_sim_time"));

  EXPECT_TRUE(node.parameters().undeclared_overrides().empty());

  Node elsewhere("talker", "/other", NodeOptions().with_context(context));
  EXPECT_DOUBLE_EQ(elsewhere.declare_parameter<double>("rate_hz", 1.0), 5.0);  // only /** matches
  EXPECT_TRUE(elsewhere.parameters().undeclared_overrides().empty());  // /** and node-less -p are for anyone
  std::remove(file.c_str());
}

TEST(NodeParameters, UndeclaredOverridesNameTheTypoAndItsLine) {
  const std::string file = write_temp_file(
      "talker:\n"
      "  ros__parameters:\n"
      "    rate_hz: 20.0\n"
      "    rate_hx: 30.0\n");
  auto context = intra_context({"--ros-args", "--params-file", file, "-p", "talker:volume:=3"});
  Node node("talker", NodeOptions().with_context(context));
  node.declare_parameter<double>("rate_hz", 1.0);
  EXPECT_EQ(node.parameters().undeclared_overrides(),
            (std::vector<std::string>{"rate_hx (from " + file + ":4)", "volume (from -p volume:=3)"}));
  std::remove(file.c_str());
}

TEST(NodeParameters, WrongTypeNamesParameterAndSource) {
  auto context = intra_context({"--ros-args", "-p", "rate_hz:=10"});
  Node node("talker", NodeOptions().with_context(context));
  try {
    node.declare_parameter<double>("rate_hz", 1.0);
    FAIL() << "an integer override of a double parameter must be an error";
  } catch (const rtgnav::ParameterTypeError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("'rate_hz'"), std::string::npos) << message;
    EXPECT_NE(message.find("-p rate_hz:=10"), std::string::npos) << message;
    EXPECT_NE(message.find("10.0"), std::string::npos) << message;
  }
  EXPECT_THROW(node.get_parameter("rate_hz"), rtgnav::ParameterNotDeclaredError);
}

TEST(NodeParameters, MalformedFileNamesFileAndLine) {
  const std::string file = write_temp_file("talker:\n  ros__parameters:\n    a: [1, 2\n    b: 3\n");
  auto context = intra_context({"--ros-args", "--params-file", file});
  try {
    Node node("talker", NodeOptions().with_context(context));
    FAIL() << "a malformed parameters file must be an error";
  } catch (const std::exception& error) {
    EXPECT_EQ(std::string(error.what()).rfind(file + ":", 0), 0u) << error.what();
  }
  std::remove(file.c_str());
}

TEST(NodeParameters, SetChecksReadOnlyTypeAndRange) {
  auto context = intra_context();
  Node node("node", NodeOptions().with_context(context));
  rtgnav::ParameterDescriptor read_only;
  read_only.read_only = true;
  node.declare_parameter<int64_t>("fixed", 1, read_only);
  rtgnav::ParameterDescriptor ranged;
  ranged.floating_point_range = rtgnav::FloatingPointRange{0.0, 1.0, 0.0};
  node.declare_parameter<double>("ratio", 0.5, ranged);
  EXPECT_FALSE(node.set_parameter({"fixed", int64_t{2}}).successful);
  EXPECT_FALSE(node.set_parameter({"ratio", 1.5}).successful);
  EXPECT_FALSE(node.set_parameter({"ratio", std::string("x")}).successful);
  EXPECT_TRUE(node.set_parameter({"ratio", 0.25}).successful);
  EXPECT_DOUBLE_EQ(node.get_parameter_as<double>("ratio"), 0.25);
}

TEST(IntraProcess, SameObjectReachesEverySubscriptionWithoutSerialization) {
  ContextOptions options;  // DDS on: the point is that it is not used
  options.domain_id = 1 + static_cast<int>(getpid() % 200);
  options.discovery_range = rtgnav::DiscoveryRange::Localhost;
  auto context = Context::make(options);
  auto node = std::make_shared<Node>("node", NodeOptions().with_context(context));
  std::vector<const void*> seen;
  auto sub_a = node->create_subscription<std_msgs::msg::String>(
      "chatter", rtgnav::QoS(10), [&](std::shared_ptr<const std_msgs::msg::String> m) { seen.push_back(m.get()); });
  auto sub_b = node->create_subscription<std_msgs::msg::String>(
      "chatter", rtgnav::QoS(10), [&](std::shared_ptr<const std_msgs::msg::String> m) { seen.push_back(m.get()); });
  auto publisher = node->create_publisher<std_msgs::msg::String>("chatter", rtgnav::QoS(10));
  auto message = std::make_shared<std_msgs::msg::String>();
  message->data("hello");
  publisher->publish(std::shared_ptr<const std_msgs::msg::String>(message));
  rtgnav::SingleThreadedExecutor executor;
  executor.add_node(node);
  executor.spin_some();
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0], message.get());
  EXPECT_EQ(seen[1], message.get());
  EXPECT_EQ(context->dds_samples_written.load(), 0u);
  EXPECT_EQ(sub_a->intra_process_message_count(), 1u);
  EXPECT_EQ(sub_a->dds_message_count(), 0u);
}

// Keep last N intra-process: a burst the executor has not yet taken leaves the newest N,
// and the ones it pushed out are counted (issue 12: a flood must be bounded and reported).
TEST(IntraProcess, AKeepLastQueueKeepsTheNewestAndCountsTheDropped) {
  auto context = intra_context();
  auto node = std::make_shared<Node>("node", NodeOptions().with_context(context));
  auto publisher = node->create_publisher<std_msgs::msg::Int64>("burst", rtgnav::QoS(5));
  std::vector<int64_t> heard;
  auto subscription = node->create_subscription<std_msgs::msg::Int64>(
      "burst", rtgnav::QoS(5), [&](const std_msgs::msg::Int64& m) { heard.push_back(m.data()); });
  for (int64_t i = 1; i <= 20; ++i) {
    std_msgs::msg::Int64 m;
    m.data(i);
    publisher->publish(m);
  }
  rtgnav::SingleThreadedExecutor executor;
  executor.add_node(node);
  executor.spin_some();
  EXPECT_EQ(heard, (std::vector<int64_t>{16, 17, 18, 19, 20}));
  EXPECT_EQ(subscription->dropped_message_count(), 15u);
}

TEST(IntraProcess, TransientLocalReachesLateJoinersAndQosMustMatch) {
  auto context = intra_context();
  auto node = std::make_shared<Node>("node", NodeOptions().with_context(context));
  auto map_publisher = node->create_publisher<std_msgs::msg::Int64>("map", rtgnav::TransientLocalQoS(1));
  for (int64_t i = 1; i <= 3; ++i) {
    std_msgs::msg::Int64 m;
    m.data(i);
    map_publisher->publish(m);
  }
  std::vector<int64_t> late, volatile_late;
  auto late_sub = node->create_subscription<std_msgs::msg::Int64>(
      "map", rtgnav::TransientLocalQoS(1), [&](const std_msgs::msg::Int64& m) { late.push_back(m.data()); });
  auto volatile_sub = node->create_subscription<std_msgs::msg::Int64>(
      "map", rtgnav::QoS(10), [&](const std_msgs::msg::Int64& m) { volatile_late.push_back(m.data()); });

  auto best_effort = node->create_publisher<std_msgs::msg::Int64>("scan", rtgnav::SensorDataQoS());
  int reliable_got = 0, best_effort_got = 0;
  auto reliable_sub = node->create_subscription<std_msgs::msg::Int64>(
      "scan", rtgnav::QoS(10), [&](const std_msgs::msg::Int64&) { ++reliable_got; });
  auto sensor_sub = node->create_subscription<std_msgs::msg::Int64>(
      "scan", rtgnav::SensorDataQoS(), [&](const std_msgs::msg::Int64&) { ++best_effort_got; });
  best_effort->publish(std_msgs::msg::Int64());

  rtgnav::SingleThreadedExecutor executor;
  executor.add_node(node);
  executor.spin_some();
  EXPECT_EQ(late, std::vector<int64_t>{3});  // keep last 1
  EXPECT_TRUE(volatile_late.empty());
  EXPECT_EQ(reliable_got, 0);  // reliable reader, best-effort writer: no match, as in DDS
  EXPECT_EQ(best_effort_got, 1);
  EXPECT_EQ(best_effort->get_subscription_count(), 1u);
}

TEST(Executors, DefaultGroupIsMutuallyExclusiveReentrantGroupIsNot) {
  auto context = intra_context();
  auto node = std::make_shared<Node>("node", NodeOptions().with_context(context));
  auto run_two_timers = [&](std::shared_ptr<rtgnav::CallbackGroup> group) {
    std::atomic<int> running{0}, max_running{0}, calls{0};
    auto body = [&] {
      const int now_running = ++running;
      int seen = max_running.load();
      while (now_running > seen && !max_running.compare_exchange_weak(seen, now_running)) {}
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      --running;
      ++calls;
    };
    auto a = node->create_wall_timer(std::chrono::milliseconds(1), body, group);
    auto b = node->create_wall_timer(std::chrono::milliseconds(1), body, group);
    rtgnav::MultiThreadedExecutor executor(4);
    executor.add_node(node);
    std::thread spinner([&] { executor.spin(); });
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    executor.cancel();
    spinner.join();
    EXPECT_GT(calls.load(), 4);
    return max_running.load();
  };
  EXPECT_EQ(run_two_timers(nullptr), 1);
  EXPECT_EQ(run_two_timers(node->create_callback_group(rtgnav::CallbackGroup::Type::Reentrant)), 2);
}

// rclcpp's scheduling: a subscription takes one message per turn and every ready entity
// has its turn before any runs again. Two subscriptions that feed themselves (always a
// message waiting) alternate; before, the first drained its queue, refills included, and
// the second waited for it to run dry.
TEST(Executors, EverReadySubscriptionsTakeTurnsOneMessageEach) {
  auto context = intra_context();
  auto node = std::make_shared<Node>("node", NodeOptions().with_context(context));
  std::string order;
  auto self_feeding = [&](const std::string& topic, char tag) {
    auto publisher = node->create_publisher<std_msgs::msg::Int64>(topic, rtgnav::QoS(10));
    auto subscription = node->create_subscription<std_msgs::msg::Int64>(
        topic, rtgnav::QoS(10), [&order, publisher, tag](const std_msgs::msg::Int64& m) {
          order.push_back(tag);
          if (m.data() < 20) {
            std_msgs::msg::Int64 next;
            next.data(m.data() + 1);
            publisher->publish(next);
          }
        });
    publisher->publish(std_msgs::msg::Int64());
    return subscription;
  };
  auto a = self_feeding("a", 'a');
  auto b = self_feeding("b", 'b');
  rtgnav::SingleThreadedExecutor executor;
  executor.add_node(node);
  executor.spin_some();
  std::string alternating;
  for (int i = 0; i < 21; ++i) alternating += "ab";
  EXPECT_EQ(order, alternating);
}

// A timer that is always due (1 ns period) created first must not starve one created after
// it: in a 50 Hz flood, perception's map timer did (no map for 5 s).
TEST(Executors, AnAlwaysReadyEntityDoesNotStarveOneCreatedAfterIt) {
  auto context = intra_context();
  auto node = std::make_shared<Node>("node", NodeOptions().with_context(context));
  int busy_calls = 0, timer_calls = 0;
  auto busy = node->create_wall_timer(std::chrono::nanoseconds(1), [&] { ++busy_calls; });
  auto timer = node->create_wall_timer(std::chrono::milliseconds(5), [&] { ++timer_calls; });
  rtgnav::SingleThreadedExecutor executor;
  executor.add_node(node);
  EXPECT_TRUE(executor.spin_until([&] { return timer_calls >= 3; }, rtgnav::Duration::from_seconds(5.0)));
  EXPECT_GT(busy_calls, timer_calls);
}

TEST(Executors, ContextShutdownStopsSpin) {
  auto context = intra_context();
  auto node = std::make_shared<Node>("node", NodeOptions().with_context(context));
  rtgnav::SingleThreadedExecutor executor;
  executor.add_node(node);
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    context->shutdown("test");
  });
  executor.spin();  // returns only because of the shutdown
  stopper.join();
  EXPECT_FALSE(context->ok());
  EXPECT_EQ(context->shutdown_reason(), "test");
}

}  // namespace
