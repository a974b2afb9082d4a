// The discrete-event executor: deterministic, simulated-time runs as fast as the CPU allows.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "rtgnav_core/executor.hpp"
#include "std_msgs/msg/int64.hpp"

namespace {

std::shared_ptr<rtgnav::Context> intra_context() {
  rtgnav::ContextOptions options;
  options.enable_dds = false;
  return rtgnav::Context::make(options);
}

rtgnav::NodeOptions sim_time_options(const std::shared_ptr<rtgnav::Context>& context) {
  return rtgnav::NodeOptions().with_context(context).append_parameter_override("use_sim_time", true);
}

// Two nodes: a 10 Hz node publishing a counter, a 20 Hz node that also subscribes to it.
// Every callback appends "<sim time ns> <what>" to the log.
std::vector<std::string> run_two_node_graph(double sim_seconds, double* wall_seconds) {
  auto context = intra_context();
  std::vector<std::string> log;
  auto slow = std::make_shared<rtgnav::Node>("slow", sim_time_options(context));
  auto fast = std::make_shared<rtgnav::Node>("fast", sim_time_options(context));
  auto publisher = slow->create_publisher<std_msgs::msg::Int64>("count", rtgnav::QoS(10));
  int64_t count = 0;
  auto slow_timer = slow->create_timer(std::chrono::milliseconds(100), [&] {
    log.push_back(std::to_string(slow->now().nanoseconds()) + " slow " + std::to_string(++count));
    std_msgs::msg::Int64 m;
    m.data(count);
    publisher->publish(m);
  });
  auto fast_timer = fast->create_timer(std::chrono::milliseconds(50), [&] {
    log.push_back(std::to_string(fast->now().nanoseconds()) + " fast");
  });
  auto subscription = fast->create_subscription<std_msgs::msg::Int64>(
      "count", rtgnav::QoS(10), [&](const std_msgs::msg::Int64& m) {
        log.push_back(std::to_string(fast->now().nanoseconds()) + " got " + std::to_string(m.data()));
      });
  rtgnav::DiscreteEventExecutor executor(context);
  executor.add_node(slow);
  executor.add_node(fast);
  const auto start = std::chrono::steady_clock::now();
  executor.spin_for(rtgnav::Duration::from_seconds(sim_seconds));
  *wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(executor.now().nanoseconds(), static_cast<int64_t>(sim_seconds * 1e9));
  return log;
}

TEST(DiscreteEventExecutor, SameGraphGivesSameCallbackSequenceFast) {
  double wall_first = 0, wall_second = 0;
  const auto first = run_two_node_graph(60.0, &wall_first);
  const auto second = run_two_node_graph(60.0, &wall_second);
  // 600 slow calls, 1200 fast ones, 600 deliveries.
  ASSERT_EQ(first.size(), 2400u);
  EXPECT_EQ(first, second);
  EXPECT_EQ(first.front(), "50000000 fast");
  std::printf("60 s of simulated time: %.4f s and %.4f s of wall time\n", wall_first, wall_second);
  EXPECT_LT(wall_first, 1.0);
  EXPECT_LT(wall_second, 1.0);
}

TEST(DiscreteEventExecutor, TimersFireAtExactSimulatedTimes) {
  double wall = 0;
  const auto log = run_two_node_graph(0.2, &wall);
  const std::vector<std::string> expected = {
      "50000000 fast", "100000000 slow 1", "100000000 fast", "100000000 got 1",
      "150000000 fast", "200000000 slow 2", "200000000 fast", "200000000 got 2"};
  EXPECT_EQ(log, expected);
}

// The Talker and Listener components in isolation: src/rtgnav_testing/test (the test kit).

}  // namespace
