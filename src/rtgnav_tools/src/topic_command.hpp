// rtgnav topic list|info|echo|hz|bw|pub: ros2 topic's verbs, output laid out as ros2's,
// for every type with an installed .msg definition (all of interfaces/), on any
// participant of the domain — rtgnav's, ROS 2's, or a bare DDS one.
#pragma once

#include <cstddef>
#include <limits>
#include <string>

namespace rtgnav_tools {

struct TopicOptions {
  std::string verb;       // list | info | echo | hz | bw | pub
  std::string topic;
  std::string type;       // echo, hz, bw: optional (from the graph); pub: required
  std::string values;     // pub: the message as YAML ("{data: hi}")
  bool show_types = false;   // list -t
  bool verbose = false;      // info -v
  bool once = false;         // echo, pub
  std::string field;         // echo: print only this field ("pose.position")
  size_t truncate_length = 128;  // echo: longer arrays and strings are cut, as ros2's default
  bool full_length = false;      // echo: never cut
  double timeout_s = 0;      // echo, hz, bw: error if no message comes in this long (0: wait)
  double duration_s = 0;     // hz, bw: stop after this long (0: until Ctrl-C)
  size_t window = 10000;     // hz: arrival times kept; bw uses the last 100
  double rate_hz = 1.0;      // pub
  size_t times = 0;          // pub: stop after this many (0: until Ctrl-C; --once: 1)
  size_t wait_matching = 0;  // pub: subscriptions to wait for first (--once: 1)
  double wait_timeout_s = 5.0;   // pub: longest wait for them
  std::string qos_reliability;   // "" : the verb's default; reliable | best_effort
  std::string qos_durability;    // "" : the verb's default; volatile | transient_local
  size_t qos_depth = 0;          // 0 : the verb's default
  double spin_time_s = 1.0;  // discovery wait before looking at the graph
};

// 0 on success; 1 on a user's mistake or when nothing came before the timeout (the
// message says which), printed to stderr.
int topic_command(const TopicOptions& options);

}  // namespace rtgnav_tools
