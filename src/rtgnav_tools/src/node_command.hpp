// rtgnav node list|info: ros2 node's verbs over every participant that publishes
// ros_discovery_info (rtgnav's contexts, ROS 2's rmw), laid out as ros2 prints them.
#pragma once

#include <string>

namespace rtgnav_tools {

struct NodeCommandOptions {
  std::string verb;       // list | info
  std::string node_name;  // info: "/ns/name" (or "name" in "/")
  bool all = false;       // list: also hidden nodes (names starting with '_')
  double spin_time_s = 1.0;
};

// 0 on success; 1 for an unknown node (the message lists the nodes seen).
int node_command(const NodeCommandOptions& options);

}  // namespace rtgnav_tools
