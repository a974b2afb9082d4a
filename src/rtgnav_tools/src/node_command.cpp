#include "node_command.hpp"

#include <cstdio>
#include <map>
#include <set>

#include "graph_session.hpp"
#include "joined.hpp"

namespace rtgnav_tools {
namespace {

bool hidden(const rtgnav::NodeName& node) { return !node.name.empty() && node.name.front() == '_'; }

int list(const NodeCommandOptions& options) {
  GraphSession session = open_graph_session(options.spin_time_s);
  std::set<std::string> names;
  for (const auto& node : session.context->graph().node_names()) {
    if (options.all || !hidden(node)) names.insert(node.fully_qualified());
  }
  for (const auto& name : names) std::printf("%s\n", name.c_str());
  return 0;
}

int info(const NodeCommandOptions& options) {
  const std::string wanted = options.node_name.empty() || options.node_name.front() == '/'
                                 ? options.node_name : "/" + options.node_name;
  GraphSession session = open_graph_session(options.spin_time_s);
  rtgnav::GraphCache& graph = session.context->graph();
  std::set<std::string> seen;
  const bool found = wait_for([&] {
    seen.clear();
    bool there = false;
    for (const auto& node : graph.node_names()) {
      there = there || node.fully_qualified() == wanted;
      if (!hidden(node)) seen.insert(node.fully_qualified());
    }
    return there;
  }, kNamedEntityWait_s);
  if (!found) {
    throw ToolError("unknown node '" + wanted + "' (nodes on the graph: " + (seen.empty() ? "none" : joined(seen)) + ")");
  }
  std::map<std::string, std::set<std::string>> subscribers, publishers;  // topic -> types
  for (const auto& [topic, types] : graph.topic_names_and_types()) {
    for (const auto& endpoint : graph.endpoints(topic)) {
      if (endpoint.node.fully_qualified() != wanted || endpoint.node.name.empty()) continue;
      (endpoint.is_publisher ? publishers : subscribers)[topic].insert(endpoint.type_name);
    }
  }
  std::printf("%s\n", wanted.c_str());
  for (const auto* section : {&subscribers, &publishers}) {
    std::printf("  %s:\n", section == &subscribers ? "Subscribers" : "Publishers");
    for (const auto& [topic, types] : *section) {
      std::printf("    %s: %s\n", topic.c_str(), joined(types).c_str());
    }
  }
  std::printf("  Service Servers:\n\n  Service Clients:\n\n  Action Servers:\n\n  Action Clients:\n\n");
  return 0;
}

}  // namespace

int node_command(const NodeCommandOptions& options) {
  try {
    if (options.verb == "list") return list(options);
    if (options.verb == "info") return info(options);
    throw ToolError("unknown verb '" + options.verb + "'");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rtgnav node %s: %s\n", options.verb.c_str(), e.what());
    return 1;
  }
}

}  // namespace rtgnav_tools
