// Talker: publishes "Hello World: N" on `chatter`, as ROS 2's demo_nodes_cpp::Talker.
#include <memory>
#include <string>

#include "rtgnav_core/component.hpp"
#include "std_msgs/msg/string.hpp"

namespace rtgnav_demo {

class Talker : public rtgnav::Node {
 public:
  explicit Talker(const rtgnav::NodeOptions& options) : Node("talker", options) {
    const double period_s = declare_parameter<double>("period_s", 1.0);
    publisher_ = create_publisher<std_msgs::msg::String>("chatter", rtgnav::QoS(10));
    timer_ = create_timer(rtgnav::Duration::from_seconds(period_s), [this] { publish(); });
  }

 private:
  void publish() {
    auto message = std::make_unique<std_msgs::msg::String>();
    message->data("Hello World: " + std::to_string(++count_));
    RTGNAV_INFO(get_logger(), "Publishing: '%s'", message->data().c_str());
    publisher_->publish(std::move(message));
  }

  size_t count_ = 0;
  std::shared_ptr<rtgnav::Publisher<std_msgs::msg::String>> publisher_;
  std::shared_ptr<rtgnav::Timer> timer_;
};

}  // namespace rtgnav_demo

RTGNAV_REGISTER_COMPONENT(rtgnav_demo::Talker)
