#include "rtgnav_core/node.hpp"

#include <algorithm>

#include "rtgnav_core/names.hpp"
#include "rtgnav_core/parameter_file.hpp"

namespace rtgnav {
namespace {

RosArgs parse_node_arguments(const std::vector<std::string>& arguments) {
  std::vector<std::string> argv = {"node"};
  // NodeOptions::arguments may omit the leading --ros-args, as rclcpp allows.
  if (!arguments.empty() && arguments.front() != "--ros-args") argv.push_back("--ros-args");
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  return parse_ros_args(argv);
}

std::vector<RemapRule> combined_rules(const RosArgs& node_arguments, const Context& context,
                                      bool use_global) {
  // rcl: a node's own rules are tried before the process-wide ones.
  std::vector<RemapRule> rules = node_arguments.remap_rules;
  if (use_global) {
    const auto& global = context.global_arguments().remap_rules;
    rules.insert(rules.end(), global.begin(), global.end());
  }
  return rules;
}

NodeName resolve_node_name(const std::string& name, const std::string& node_namespace,
                           const std::vector<RemapRule>& rules) {
  validate_node_name(name);
  NodeName resolved;
  resolved.name = remap_node_name(name, rules);
  validate_node_name(resolved.name);
  resolved.node_namespace = normalize_namespace(remap_namespace(normalize_namespace(node_namespace), name, rules));
  return resolved;
}

// "/ns/talker" -> "ns.talker", as rclcpp names node loggers.
std::string logger_name_for(const NodeName& name) {
  std::string logger = name.fully_qualified().substr(1);
  std::replace(logger.begin(), logger.end(), '/', '.');
  return logger;
}

std::shared_ptr<Context> context_or_default(const NodeOptions& options) {
  return options.context ? options.context : default_context();
}

}  // namespace

Node::Node(const std::string& node_name, const NodeOptions& options) : Node(node_name, "", options) {}

Node::Node(const std::string& node_name, const std::string& node_namespace, const NodeOptions& options)
    : context_(context_or_default(options)),
      node_arguments_(parse_node_arguments(options.arguments)),
      remap_rules_(combined_rules(node_arguments_, *context_, options.use_global_arguments)),
      name_(resolve_node_name(node_name, node_namespace, remap_rules_)),
      use_intra_process_(options.use_intra_process_comms),
      logger_(logger_name_for(name_), context_->logging()),
      parameters_(name_.fully_qualified(),
                  collect_overrides(*context_, node_arguments_, options, name_)),
      clock_(ClockType::RosTime) {
  for (const auto& level : node_arguments_.log_levels) {
    context_->logging()->set_level(level.logger_name.empty() ? logger_.get_name() : level.logger_name,
                                   parse_log_level(level.level));
  }
  if (declare_parameter<bool>("use_sim_time", false)) {
    clock_ = Clock(ClockType::RosTime, context_->time_source());
  }
  context_->graph().add_node(name_);
}

Node::~Node() { context_->graph().remove_node(name_); }

std::map<std::string, NodeParameters::Override> Node::collect_overrides(
    const Context& context, const RosArgs& node_arguments, const NodeOptions& options,
    const NodeName& name) {
  std::map<std::string, NodeParameters::Override> overrides;
  const std::string fqn = name.fully_qualified();
  auto apply = [&](const RosArgs& arguments) {
    for (const auto& path : arguments.params_files) {
      for (const auto& entry : load_parameter_file(path)) {
        if (node_pattern_matches(entry.node_pattern, fqn)) {
          const bool wildcard = entry.node_pattern.find('*') != std::string::npos;
          overrides[entry.name] = {entry.value, path + ":" + std::to_string(entry.line), !wildcard};
        }
      }
    }
    for (const auto& arg : arguments.parameter_overrides) {
      if (!arg.node_name.empty() && arg.node_name != name.name && arg.node_name != fqn) continue;
      const std::string source = "-p " + arg.name + ":=" + arg.yaml_value;
      try {
        overrides[arg.name] = {ParameterValue::from_yaml(arg.yaml_value), source, !arg.node_name.empty()};
      } catch (const std::exception& error) {
        throw ParameterTypeError("bad parameter value in '" + source + "': " + error.what());
      }
    }
  };
  // Lowest to highest precedence, as rclcpp resolves them.
  if (options.use_global_arguments) apply(context.global_arguments());
  apply(node_arguments);
  for (const auto& parameter : options.parameter_overrides) {
    overrides[parameter.name] = {parameter.value, "NodeOptions parameter_overrides"};
  }
  return overrides;
}

std::string Node::resolve_topic_name(const std::string& topic_name) const {
  const std::string expanded = expand_topic_name(topic_name, name_.name, name_.node_namespace);
  return remap_topic_name(expanded, remap_rules_, name_.name, name_.node_namespace);
}

std::shared_ptr<Timer> Node::create_wall_timer(Duration period, std::function<void()> callback,
                                               std::shared_ptr<CallbackGroup> group) {
  auto timer = std::make_shared<Timer>(Clock(ClockType::SteadyTime), period, std::move(callback));
  add_executable(timer, std::move(group));
  return timer;
}

std::shared_ptr<Timer> Node::create_timer(Duration period, std::function<void()> callback,
                                          std::shared_ptr<CallbackGroup> group) {
  auto timer = std::make_shared<Timer>(clock_, period, std::move(callback));
  add_executable(timer, std::move(group));
  return timer;
}

std::shared_ptr<CallbackGroup> Node::create_callback_group(CallbackGroup::Type type) {
  return std::make_shared<CallbackGroup>(type);
}

void Node::add_executable(std::shared_ptr<Executable> executable, std::shared_ptr<CallbackGroup> group) {
  executable->callback_group = group ? std::move(group) : default_group_;
  {
    std::lock_guard<std::mutex> lock(executables_mutex_);
    executables_.push_back(executable);
  }
  waker_->wake();  // an executor already spinning this node picks the new entity up
}

std::vector<std::shared_ptr<Executable>> Node::get_executables() {
  std::lock_guard<std::mutex> lock(executables_mutex_);
  std::vector<std::shared_ptr<Executable>> alive;
  alive.reserve(executables_.size());
  executables_.erase(std::remove_if(executables_.begin(), executables_.end(),
                                    [&alive](const std::weak_ptr<Executable>& weak) {
                                      auto locked = weak.lock();
                                      if (!locked) return true;
                                      alive.push_back(std::move(locked));
                                      return false;
                                    }),
                     executables_.end());
  return alive;
}

std::shared_ptr<GenericPublisher> Node::create_generic_publisher(const std::string& topic_name,
                                                                 const std::string& type_name, const QoS& qos) {
  const std::string resolved = resolve_topic_name(topic_name);
  const std::string dds_type = dds_type_from_ros(type_name);
  auto* topic = context_->topic_for(resolved, dds_type, [&] { return make_serialized_message_type(dds_type); });
  auto publisher = std::make_shared<GenericPublisher>(context_, name_, resolved, dds_type, topic, qos,
                                                      /*use_intra_process=*/false);
  add_publisher(publisher);
  return publisher;
}

std::shared_ptr<Subscription<SerializedMessage>> Node::create_generic_subscription(
    const std::string& topic_name, const std::string& type_name, const QoS& qos,
    std::function<void(std::shared_ptr<const SerializedMessage>)> callback, std::shared_ptr<CallbackGroup> group) {
  const std::string resolved = resolve_topic_name(topic_name);
  const std::string dds_type = dds_type_from_ros(type_name);
  auto* topic = context_->topic_for(resolved, dds_type, [&] { return make_serialized_message_type(dds_type); });
  auto subscription = std::make_shared<Subscription<SerializedMessage>>(
      std::move(callback), context_, name_, resolved, dds_type, topic, qos, /*use_intra_process=*/false, waker_);
  add_executable(subscription, std::move(group));
  return subscription;
}

void Node::add_publisher(const std::shared_ptr<PublisherBase>& publisher) {
  std::lock_guard<std::mutex> lock(executables_mutex_);
  publishers_.push_back(publisher);
}

std::vector<std::shared_ptr<PublisherBase>> Node::get_publishers() {
  std::lock_guard<std::mutex> lock(executables_mutex_);
  std::vector<std::shared_ptr<PublisherBase>> alive;
  for (const auto& weak : publishers_) {
    if (auto publisher = weak.lock()) alive.push_back(std::move(publisher));
  }
  return alive;
}

std::vector<std::shared_ptr<SubscriptionBase>> Node::get_subscriptions() {
  std::vector<std::shared_ptr<SubscriptionBase>> subscriptions;
  for (auto& executable : get_executables()) {
    if (auto subscription = std::dynamic_pointer_cast<SubscriptionBase>(executable)) {
      subscriptions.push_back(std::move(subscription));
    }
  }
  return subscriptions;
}

size_t Node::count_publishers(const std::string& topic_name) const {
  return context_->graph().count_publishers(resolve_topic_name(topic_name));
}

size_t Node::count_subscribers(const std::string& topic_name) const {
  return context_->graph().count_subscribers(resolve_topic_name(topic_name));
}

}  // namespace rtgnav
