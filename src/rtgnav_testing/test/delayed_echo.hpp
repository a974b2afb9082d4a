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
          // The timer reaches itself weakly: it holds this callback, so a strong capture of
          // it would keep both alive for ever (LeakSanitizer). pending_ holds it until it fires.
          auto self = std::make_shared<std::weak_ptr<rtgnav::Timer>>();
          auto timer = create_timer(delay_, [this, message, self] {
            publisher_->publish(message);
            if (const auto fired = self->lock()) {
              fired->cancel();
              pending_.erase(std::find(pending_.begin(), pending_.end(), fired));
            }
          });
          *self = timer;
          pending_.push_back(timer);
        });
  }

 private:
  rtgnav::Duration delay_;
  std::shared_ptr<rtgnav::Publisher<std_msgs::msg::String>> publisher_;
  std::shared_ptr<rtgnav::Subscription<std_msgs::msg::String>> subscription_;
  std::vector<std::shared_ptr<rtgnav::Timer>> pending_;
};

}  // namespace rtgnav_testing_demo
