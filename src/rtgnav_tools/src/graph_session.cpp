#include "graph_session.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "joined.hpp"
#include "rtgnav_core/names.hpp"

namespace rtgnav_tools {

GraphSession open_graph_session(double spin_time_s) {
  rtgnav::ContextOptions options;
  options.install_signal_handlers = true;  // Ctrl-C ends echo, hz, bw and pub cleanly
  GraphSession session;
  session.context = rtgnav::Context::make(options);
  rtgnav::NodeOptions node_options;
  node_options.context = session.context;
  node_options.use_global_arguments = false;
  session.node = std::make_shared<rtgnav::Node>("_rtgnav_cli_" + std::to_string(getpid()), node_options);
  // At least spin_time_s, then on while discovery still brings news (a participant's
  // endpoints and its ros_discovery_info come in over a second or so), 3 s more at most.
  using Clock = std::chrono::steady_clock;
  auto last_change = std::make_shared<std::atomic<int64_t>>(Clock::now().time_since_epoch().count());
  const size_t callback = session.context->graph().add_change_callback(
      [last_change] { last_change->store(Clock::now().time_since_epoch().count()); });
  const auto start = Clock::now();
  const auto at_least = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(spin_time_s));
  const auto at_most = at_least + std::chrono::seconds(3);
  const auto quiet = std::chrono::milliseconds(500);
  while (Clock::now() < at_most) {
    const auto changed = Clock::time_point(Clock::duration(last_change->load()));
    if (Clock::now() >= at_least && Clock::now() - changed >= quiet) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  session.context->graph().remove_change_callback(callback);
  return session;
}

std::string absolute_topic_name(const std::string& name) {
  const std::string absolute = name.empty() || name.front() == '/' ? name : "/" + name;
  try {
    rtgnav::validate_full_topic_name(absolute);
  } catch (const rtgnav::NameError& e) {
    throw ToolError(e.what());
  }
  return absolute;
}

bool wait_for(const std::function<bool()>& condition, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!condition()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return true;
}

std::optional<std::string> find_topic_type(rtgnav::GraphCache& graph, const std::string& topic, double wait_s) {
  std::set<std::string> types;
  wait_for([&] {
    const auto topics = graph.topic_names_and_types();
    const auto found = topics.find(topic);
    if (found != topics.end()) types = found->second;
    return !types.empty();
  }, wait_s);
  if (types.empty()) return std::nullopt;
  if (types.size() > 1) {
    throw ToolError("topic '" + topic + "' has more than one type (" + joined(types) + "): give the one to use");
  }
  return *types.begin();
}

rtgnav::QoS qos_matching_publishers(rtgnav::GraphCache& graph, const std::string& topic) {
  bool any = false, all_reliable = true, all_transient_local = true;
  for (const auto& endpoint : graph.endpoints(topic)) {
    if (!endpoint.is_publisher || endpoint.local) continue;
    any = true;
    all_reliable = all_reliable && endpoint.reliability == "reliable";
    all_transient_local = all_transient_local && endpoint.durability == "transient_local";
  }
  rtgnav::QoS qos(10);
  if (!any || !all_reliable) qos.best_effort();
  if (any && all_transient_local) qos.transient_local();
  return qos;
}

}  // namespace rtgnav_tools
