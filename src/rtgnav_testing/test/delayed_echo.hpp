// A component for the kit to test itself on: republishes each message of `in` on `out`
// after `delay_s` of its clock (simulated time under the fixture).
#pragma once

#include <memory>
#include <vector>

#include "rtgnav_core/node.hpp"
#include "std_msgs/msg/string.hpp"

namespace rtgnav_testing_demo {

class DelayedEcho : public rtgnav::Node {
 public:
  explicit DelayedEcho(const rtgnav::NodeOptions& options) : Node("delayed_echo", options) {
    delay_ = rtgnav::Duration::from_seconds(declare_parameter<double>("delay_s", 0.25));
    const bool best_effort = declare_parameter<bool>("best_effort_output", false);
    rtgnav::QoS output_qos(10);
    if (best_effort) output_qos.best_effort();
    publisher_ = create_publisher<std_msgs::msg::String>("out", output_qos);
    subscription_ = create_subscription<std_msgs::msg::String>(
        "in", rtgnav::QoS(10), [this](std::shared_ptr<const std_msgs::msg::String> message) {
          // A one-shot timer per message: the echo leaves exactly delay_s later.
          auto timer = std::make_shared<std::shared_ptr<rtgnav::Timer>>();
          *timer = create_timer(delay_, [this, message, timer] {
            publisher_->publish(message);
            (*timer)->cancel();
            pending_.erase(std::find(pending_.begin(), pending_.end(), *timer));
          });
          pending_.push_back(*timer);
        });
  }

 private:
  rtgnav::Duration delay_;
  std::shared_ptr<rtgnav::Publisher<std_msgs::msg::String>> publisher_;
  std::shared_ptr<rtgnav::Subscription<std_msgs::msg::String>> subscription_;
  std::vector<std::shared_ptr<rtgnav::Timer>> pending_;
};

}  // namespace rtgnav_testing_demo
