#include "topic_command.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <sstream>
#include <thread>

#include "graph_session.hpp"
#include "joined.hpp"
#include "rtgnav_core/executor.hpp"
#include "rtgnav_core/message_yaml.hpp"
#include "rtgnav_core/names.hpp"
#include "rtgnav_core/yaml_text.hpp"

namespace rtgnav_tools {
namespace {

using rtgnav::QoS;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string seconds_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g s", seconds);
  return text;
}

QoS with_overrides(QoS qos, const TopicOptions& options) {
  if (options.qos_reliability == "reliable") qos.reliable();
  if (options.qos_reliability == "best_effort") qos.best_effort();
  if (options.qos_durability == "volatile") qos.durability_volatile();
  if (options.qos_durability == "transient_local") qos.transient_local();
  if (options.qos_depth > 0) qos.keep_last(options.qos_depth);
  return qos;
}

std::string upper(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::toupper(c); });
  return text;
}

// The graph's endpoints on a topic, without this tool's own.
std::vector<rtgnav::EndpointInfo> others_endpoints(rtgnav::GraphCache& graph, const std::string& topic) {
  auto endpoints = graph.endpoints(topic);
  endpoints.erase(std::remove_if(endpoints.begin(), endpoints.end(), [](const auto& e) { return e.local; }),
                  endpoints.end());
  return endpoints;
}

int list(const TopicOptions& options) {
  GraphSession session = open_graph_session(options.spin_time_s);
  for (const auto& [topic, types] : session.context->graph().topic_names_and_types()) {
    if (others_endpoints(session.context->graph(), topic).empty()) continue;
    std::string line = topic;
    if (options.show_types) {
      line += " [" + joined(types) + "]";
    }
    std::printf("%s\n", line.c_str());
  }
  return 0;
}

int info(const TopicOptions& options) {
  const std::string topic = absolute_topic_name(options.topic);
  GraphSession session = open_graph_session(options.spin_time_s);
  std::vector<rtgnav::EndpointInfo> endpoints;
  wait_for([&] { return !(endpoints = others_endpoints(session.context->graph(), topic)).empty(); }, kNamedEntityWait_s);
  if (endpoints.empty()) throw ToolError("unknown topic '" + topic + "': no publisher or subscription on the graph");
  std::set<std::string> types;
  for (const auto& endpoint : endpoints) types.insert(endpoint.type_name);
  std::printf("Type: %s\n", joined(types).c_str());
  for (const bool publishers : {true, false}) {
    const auto count = std::count_if(endpoints.begin(), endpoints.end(),
                                     [&](const auto& e) { return e.is_publisher == publishers; });
    std::printf("%s%s count: %zu\n", options.verbose ? "\n" : "", publishers ? "Publisher" : "Subscription",
                static_cast<size_t>(count));
    if (!options.verbose) continue;
    for (const auto& endpoint : endpoints) {
      if (endpoint.is_publisher != publishers) continue;
      const bool bare = endpoint.node.name.empty();
      std::printf("\nNode name: %s\nNode namespace: %s\nTopic type: %s\nEndpoint type: %s\nGID: %s\n"
                  "QoS profile:\n  Reliability: %s\n  History (Depth): UNKNOWN\n  Durability: %s\n",
                  bare ? kBareDdsNodeName : endpoint.node.name.c_str(),
                  bare ? kBareDdsNodeName : endpoint.node.node_namespace.c_str(), endpoint.type_name.c_str(),
                  publishers ? "PUBLISHER" : "SUBSCRIPTION", rtgnav::to_string(endpoint.gid).c_str(),
                  upper(endpoint.reliability).c_str(), upper(endpoint.durability).c_str());
    }
  }
  return 0;
}

// The topic's type: given, or from the graph (waiting for it up to the timeout, if any).
std::string resolve_type(GraphSession& session, const std::string& topic, const TopicOptions& options) {
  if (!options.type.empty()) return rtgnav::normalize_message_type(options.type);
  const double wait_s = std::max(options.timeout_s, kNamedEntityWait_s);
  const auto found = find_topic_type(session.context->graph(), topic, wait_s);
  if (!found) {
    throw ToolError("topic '" + topic + "' is not on the graph (nothing seen in " +
                    seconds_text(options.spin_time_s + wait_s) + "); give its type to wait for it: rtgnav topic " +
                    options.verb + " " + topic + " pkg/msg/Type");
  }
  return *found;
}

std::vector<std::string> split_field_path(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream stream(path);
  std::string part;
  while (std::getline(stream, part, '.')) parts.push_back(part);
  return parts;
}

// Checks a --field path against the definitions before any message arrives.
void check_field_path(rtgnav::MessageDefinitions& definitions, std::string type, const std::vector<std::string>& path) {
  for (const std::string& name : path) {
    const auto& definition = definitions.get(type);
    const auto field = std::find_if(definition.fields.begin(), definition.fields.end(),
                                    [&](const auto& f) { return f.name == name; });
    if (field == definition.fields.end()) {
      throw ToolError("--field: " + type + " has no field '" + name + "' (it has: " +
                      joined(definition.fields, [](const auto& f) { return f.name; }) + ")");
    }
    if (field->type != rtgnav::FieldType::Message && &name != &path.back()) {
      throw ToolError("--field: '" + name + "' is a " + rtgnav::field_type_name(field->type) + ", it has no fields");
    }
    type = field->message_type;
  }
}

// Spins the session's node until done() or the context ends; with a timeout, false when
// it passed first.
bool spin_until(GraphSession& session, const std::function<bool()>& done, double timeout_s) {
  rtgnav::SingleThreadedExecutor executor;
  executor.add_node(session.node);
  const auto start = Clock::now();
  while (session.context->ok() && !done()) {
    if (timeout_s > 0 && seconds_since(start) >= timeout_s) return false;
    executor.spin_once(rtgnav::Duration::from_seconds(0.05));
  }
  return true;
}

int echo(const TopicOptions& options) {
  const std::string topic = absolute_topic_name(options.topic);
  GraphSession session = open_graph_session(options.spin_time_s);
  const std::string type = resolve_type(session, topic, options);
  rtgnav::MessageDefinitions definitions;
  definitions.get(type);  // an unknown type fails here, before subscribing
  const auto field_path = split_field_path(options.field);
  check_field_path(definitions, type, field_path);
  rtgnav::DecodeOptions decode;
  if (!options.full_length) decode.truncate_length = options.truncate_length;
  size_t received = 0;
  auto subscription = session.node->create_generic_subscription(
      topic, type, with_overrides(qos_matching_publishers(session.context->graph(), topic), options),
      [&](std::shared_ptr<const rtgnav::SerializedMessage> message) {
        if (options.once && received > 0) return;
        YAML::Node node;
        try {
          node = rtgnav::decode_message(definitions, type, message->data, decode);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "rtgnav topic echo: dropped a sample: %s\n", e.what());
          return;
        }
        for (const std::string& name : field_path) node.reset(node[name]);
        const std::string text = node.IsScalar() ? node.Scalar() + "\n" : rtgnav::yaml_text(node);
        std::printf("%s---\n", text.c_str());
        std::fflush(stdout);
        ++received;
      });
  const bool in_time = spin_until(session, [&] { return options.once && received > 0; }, options.timeout_s);
  if (!in_time && received == 0) {
    throw ToolError("no message on '" + topic + "' in " + seconds_text(options.timeout_s));
  }
  return 0;
}

std::string format_bytes(double bytes) {
  char text[32];
  if (bytes < 1000) {
    std::snprintf(text, sizeof(text), "%.0f B", bytes);
  } else if (bytes < 1e6) {
    std::snprintf(text, sizeof(text), "%.2f KB", bytes / 1e3);
  } else {
    std::snprintf(text, sizeof(text), "%.2f MB", bytes / 1e6);
  }
  return text;
}

// hz and bw: subscribe, record each sample's arrival and size, report once a second.
int rate_or_bandwidth(const TopicOptions& options, bool bandwidth) {
  const std::string topic = absolute_topic_name(options.topic);
  GraphSession session = open_graph_session(options.spin_time_s);
  const std::string type = resolve_type(session, topic, options);
  rtgnav::MessageDefinitions().get(type);
  struct Arrival {
    double time_s;
    size_t bytes;
  };
  std::deque<Arrival> arrivals;
  const size_t window = bandwidth ? 100 : std::max<size_t>(options.window, 2);
  size_t total = 0, reported_at = 0;
  const auto start = Clock::now();
  auto subscription = session.node->create_generic_subscription(
      topic, type, with_overrides(qos_matching_publishers(session.context->graph(), topic), options),
      [&](std::shared_ptr<const rtgnav::SerializedMessage> message) {
        arrivals.push_back({seconds_since(start), message->data.size()});
        if (arrivals.size() > window) arrivals.pop_front();
        ++total;
      });
  if (bandwidth) std::printf("Subscribed to [%s]\n", topic.c_str());
  auto report = [&] {
    if (total == reported_at) {
      std::printf("no new messages\n");
    } else if (bandwidth && arrivals.size() >= 2) {
      // Over the window's span: the bytes that arrived after its first sample.
      double sum = 0, smallest = 1e300, largest = 0;
      double all = 0;
      for (size_t i = 0; i < arrivals.size(); ++i) {
        const auto bytes = static_cast<double>(arrivals[i].bytes);
        if (i > 0) sum += bytes;
        all += bytes;
        smallest = std::min(smallest, bytes);
        largest = std::max(largest, bytes);
      }
      const double span_s = std::max(arrivals.back().time_s - arrivals.front().time_s, 1e-9);
      std::printf("%s/s from %zu messages\n\tMessage size mean: %s min: %s max: %s\n", format_bytes(sum / span_s).c_str(),
                  arrivals.size(), format_bytes(all / static_cast<double>(arrivals.size())).c_str(),
                  format_bytes(smallest).c_str(), format_bytes(largest).c_str());
    } else if (arrivals.size() >= 2) {
      std::vector<double> gaps;
      for (size_t i = 1; i < arrivals.size(); ++i) gaps.push_back(arrivals[i].time_s - arrivals[i - 1].time_s);
      double mean = 0;
      for (double g : gaps) mean += g;
      mean /= static_cast<double>(gaps.size());
      double variance = 0;
      for (double g : gaps) variance += (g - mean) * (g - mean);
      const double std_dev = std::sqrt(variance / static_cast<double>(gaps.size()));
      std::printf("average rate: %.3f\n\tmin: %.3fs max: %.3fs std dev: %.5fs window: %zu\n", 1.0 / mean,
                  *std::min_element(gaps.begin(), gaps.end()), *std::max_element(gaps.begin(), gaps.end()),
                  std_dev, arrivals.size());
    }
    std::fflush(stdout);
    reported_at = total;
  };
  auto timer = session.node->create_wall_timer(std::chrono::seconds(1), report);
  const bool ended_in_time = spin_until(
      session, [&] { return options.duration_s > 0 && seconds_since(start) >= options.duration_s; },
      options.timeout_s > 0 && options.duration_s == 0 ? options.timeout_s : 0);
  if (total == 0 && (options.duration_s > 0 || !ended_in_time)) {
    throw ToolError("no message on '" + topic + "' in " +
                    seconds_text(options.duration_s > 0 ? options.duration_s : options.timeout_s));
  }
  return 0;
}

int pub(const TopicOptions& options) {
  const std::string topic = absolute_topic_name(options.topic);
  const std::string type = rtgnav::normalize_message_type(options.type);
  rtgnav::MessageDefinitions definitions;
  YAML::Node values;
  try {
    values = rtgnav::load_yaml_document(options.values.empty() ? "{}" : options.values);
  } catch (const YAML::Exception& e) {
    throw ToolError("the message is not YAML: " + std::string(e.what()));
  }
  // Refused before any DDS traffic when it does not fit the type.
  const rtgnav::SerializedMessage message{rtgnav::encode_message(definitions, type, values)};
  GraphSession session = open_graph_session(options.spin_time_s);
  // Reliable and transient local: it reaches volatile and transient-local subscriptions,
  // and one that joins after a --once publish still gets it.
  QoS qos(1);
  qos.transient_local();
  auto publisher = session.node->create_generic_publisher(topic, type, with_overrides(qos, options));
  const size_t subscriptions = options.wait_matching > 0 ? options.wait_matching : options.once ? 1 : 0;
  if (subscriptions > 0) {
    std::printf("Waiting for at least %zu matching subscription(s)...\n", subscriptions);
    std::fflush(stdout);
    if (!wait_for([&] { return !session.context->ok() || publisher->get_subscription_count() >= subscriptions; },
                  options.wait_timeout_s)) {
      std::fprintf(stderr, "rtgnav topic pub: %zu of %zu subscriptions matched in %.1f s; publishing anyway\n",
                   publisher->get_subscription_count(), subscriptions, options.wait_timeout_s);
    }
  }
  YAML::Emitter flow;
  flow << YAML::Flow << values;
  std::printf("publisher: beginning loop\n");
  const size_t times = options.once ? 1 : options.times;
  const auto period = std::chrono::duration<double>(1.0 / std::max(options.rate_hz, 1e-3));
  auto next = Clock::now();
  for (size_t count = 1; session.context->ok(); ++count) {
    publisher->publish(message);
    std::printf("publishing #%zu: %s %s\n\n", count, type.c_str(), flow.c_str());
    std::fflush(stdout);
    if (times > 0 && count >= times) break;
    next += std::chrono::duration_cast<Clock::duration>(period);
    while (session.context->ok() && Clock::now() < next) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  // A reliable sample is delivered once acknowledged: do not exit before.
  publisher->wait_for_acknowledgments(5.0);
  return 0;
}

}  // namespace

int topic_command(const TopicOptions& options) {
  try {
    if (options.verb == "list") return list(options);
    if (options.verb == "info") return info(options);
    if (options.verb == "echo") return echo(options);
    if (options.verb == "hz") return rate_or_bandwidth(options, false);
    if (options.verb == "bw") return rate_or_bandwidth(options, true);
    if (options.verb == "pub") return pub(options);
    throw ToolError("unknown verb '" + options.verb + "'");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rtgnav topic %s: %s\n", options.verb.c_str(), e.what());
    return 1;
  }
}

}  // namespace rtgnav_tools
