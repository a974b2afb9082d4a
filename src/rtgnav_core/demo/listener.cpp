// Listener: prints what arrives on `chatter`, as ROS 2's demo_nodes_cpp::Listener.
#include <memory>

#include "rtgnav_core/component.hpp"
#include "std_msgs/msg/string.hpp"

namespace rtgnav_demo {

class Listener : public rtgnav::Node {
 public:
  explicit Listener(const rtgnav::NodeOptions& options) : Node("listener", options) {
    subscription_ = create_subscription<std_msgs::msg::String>(
        "chatter", rtgnav::QoS(10), [this](std::shared_ptr<const std_msgs::msg::String> message) {
          RTGNAV_INFO(get_logger(), "I heard: [%s]", message->data().c_str());
        });
  }

 private:
  std::shared_ptr<rtgnav::Subscription<std_msgs::msg::String>> subscription_;
};

}  // namespace rtgnav_demo

RTGNAV_REGISTER_COMPONENT(rtgnav_demo::Listener)
