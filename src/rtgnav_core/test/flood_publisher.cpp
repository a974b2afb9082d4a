// Test helper (not installed): publishes COUNT std_msgs/UInt32 on /flood, 1..COUNT, reliable
// and keep-all, as fast as publish() returns once a reader in another process matched, then
// waits until every matched reader acknowledged them. Exit 0: all written and acknowledged.
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "rtgnav_core/node.hpp"
#include "std_msgs/msg/u_int32.hpp"

int main(int argc, char** argv) {
  const uint32_t count = argc > 1 ? uint32_t(std::stoul(argv[1])) : 10000;
  auto context = rtgnav::Context::make();
  auto node = std::make_shared<rtgnav::Node>("flood_publisher", rtgnav::NodeOptions().with_context(context));
  auto publisher = node->create_publisher<std_msgs::msg::UInt32>("flood", rtgnav::QoS(1).reliable().keep_all());
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (publisher->get_remote_subscription_count() == 0) {
    if (std::chrono::steady_clock::now() > give_up) {
      std::fprintf(stderr, "flood_publisher: no reader matched /flood in 30 s\n");
      return 2;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const auto started = std::chrono::steady_clock::now();
  std_msgs::msg::UInt32 message;
  for (uint32_t i = 1; i <= count; ++i) {
    message.data(i);
    publisher->publish(message);
  }
  const double publish_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const bool acknowledged = publisher->wait_for_acknowledgments(60.0);
  const uint64_t written = context->dds_samples_written.load();
  std::printf("flood_publisher: %u published in %.3f s, %llu written to DDS, %s\n", count, publish_s,
              static_cast<unsigned long long>(written), acknowledged ? "all acknowledged" : "NOT all acknowledged in 60 s");
  return acknowledged && written == count ? 0 : 1;
}
