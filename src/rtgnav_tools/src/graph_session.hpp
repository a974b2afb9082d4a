// What `rtgnav topic` and `rtgnav node` share: a participant on the ROS graph (domain and
// discovery range from the environment, as ROS 2), a hidden node of its own, and the
// discovery wait the ros2 CLI calls --spin-time.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rtgnav_core/node.hpp"

namespace rtgnav_tools {

// A user's mistake (unknown topic, node or type; YAML that does not fit): printed, exit 1.
struct ToolError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct GraphSession {
  std::shared_ptr<rtgnav::Context> context;
  std::shared_ptr<rtgnav::Node> node;  // "_rtgnav_cli_<pid>": hidden, as ros2's CLI nodes
};

// Joins the graph and waits for discovery: spin_time_s, then until the graph has been
// still for 0.5 s (3 s more at most).
GraphSession open_graph_session(double spin_time_s);

// Polls condition() every 50 ms until it holds (true) or timeout_s passes (false).
bool wait_for(const std::function<bool()>& condition, double timeout_s);

// What a named topic or node gets on top of the discovery wait: it may be a moment behind
// the rest of the graph.
constexpr double kNamedEntityWait_s = 3.0;

// "chatter" -> "/chatter"; an invalid name is a ToolError.
std::string absolute_topic_name(const std::string& name);

// The topic's type from the graph, waiting up to wait_s for it to appear; a topic with
// several types is an error naming them.
std::optional<std::string> find_topic_type(rtgnav::GraphCache& graph, const std::string& topic, double wait_s);

// The QoS that matches every publisher seen on the topic (as ros2 topic echo chooses):
// reliable if all are, transient local if all are; best effort with none seen yet.
rtgnav::QoS qos_matching_publishers(rtgnav::GraphCache& graph, const std::string& topic);

// ros2's name for endpoints that no ros_discovery_info claims.
inline const char* const kBareDdsNodeName = "_CREATED_BY_BARE_DDS_APP_";

}  // namespace rtgnav_tools
