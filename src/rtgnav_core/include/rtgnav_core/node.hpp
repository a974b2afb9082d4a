// Node, as rclcpp::Node: a name in a namespace, with publishers, subscriptions, timers,
// parameters, a logger and a clock, in a Context. Topic names resolve exactly as in
// ROS 2 (relative, absolute, "~", substitutions, then remap rules from --ros-args).
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <type_traits>
#include <vector>

#include "rtgnav_core/clock.hpp"
#include "rtgnav_core/context.hpp"
#include "rtgnav_core/executable.hpp"
#include "rtgnav_core/graph.hpp"
#include "rtgnav_core/logger.hpp"
#include "rtgnav_core/node_parameters.hpp"
#include "rtgnav_core/publisher.hpp"
#include "rtgnav_core/qos.hpp"
#include "rtgnav_core/serialized_message.hpp"
#include "rtgnav_core/subscription.hpp"
#include "rtgnav_core/timer.hpp"
#include "rtgnav_core/type_support.hpp"

namespace rtgnav {

struct NodeOptions {
  std::shared_ptr<Context> context;        // null: default_context()
  std::vector<std::string> arguments;      // this node's own --ros-args (-r, -p, --params-file)
  std::vector<Parameter> parameter_overrides;  // highest precedence, as in rclcpp
  bool use_global_arguments = true;        // also apply the Context's --ros-args
  bool use_intra_process_comms = true;

  NodeOptions& with_context(std::shared_ptr<Context> c) { context = std::move(c); return *this; }
  NodeOptions& with_arguments(std::vector<std::string> a) { arguments = std::move(a); return *this; }
  NodeOptions& append_parameter_override(const std::string& name, ParameterValue value) {
    parameter_overrides.push_back({name, std::move(value)});
    return *this;
  }
  NodeOptions& with_intra_process_comms(bool on) { use_intra_process_comms = on; return *this; }
};

class Node : public std::enable_shared_from_this<Node> {
 public:
  explicit Node(const std::string& node_name, const NodeOptions& options = {});
  Node(const std::string& node_name, const std::string& node_namespace,
       const NodeOptions& options = {});
  virtual ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  const std::string& get_name() const { return name_.name; }
  const std::string& get_namespace() const { return name_.node_namespace; }
  std::string get_fully_qualified_name() const { return name_.fully_qualified(); }
  const Logger& get_logger() const { return logger_; }
  const Clock& get_clock() const { return clock_; }
  Time now() const { return clock_.now(); }
  const std::shared_ptr<Context>& get_context() const { return context_; }

  // "chatter" -> "/ns/chatter" after remapping; throws NameError for an invalid name.
  std::string resolve_topic_name(const std::string& topic_name) const;

  template <typename T>
  std::shared_ptr<Publisher<T>> create_publisher(const std::string& topic_name, const QoS& qos) {
    static_assert(has_type_support<T>::value,
                  "include the message's \"<pkg>/msg/<name>.hpp\" header (it declares its type support)");
    const std::string resolved = resolve_topic_name(topic_name);
    auto* topic = context_->topic_for<T>(resolved);
    auto publisher = std::make_shared<Publisher<T>>(context_, name_, resolved,
                                                    MessageTypeSupport<T>::dds_type_name(), topic,
                                                    qos, use_intra_process_);
    add_publisher(publisher);
    return publisher;
  }

  // callback: void(std::shared_ptr<const T>) or void(const T&).
  template <typename T, typename Callback>
  std::shared_ptr<Subscription<T>> create_subscription(
      const std::string& topic_name, const QoS& qos, Callback&& callback,
      std::shared_ptr<CallbackGroup> group = nullptr) {
    static_assert(has_type_support<T>::value,
                  "include the message's \"<pkg>/msg/<name>.hpp\" header (it declares its type support)");
    const std::string resolved = resolve_topic_name(topic_name);
    auto* topic = context_->topic_for<T>(resolved);
    typename Subscription<T>::Callback wrapped;
    if constexpr (std::is_invocable_v<Callback, std::shared_ptr<const T>>) {
      wrapped = std::forward<Callback>(callback);
    } else {
      static_assert(std::is_invocable_v<Callback, const T&>,
                    "subscription callback must take std::shared_ptr<const T> or const T&");
      wrapped = [cb = std::forward<Callback>(callback)](std::shared_ptr<const T> m) { cb(*m); };
    }
    auto subscription = std::make_shared<Subscription<T>>(
        std::move(wrapped), context_, name_, resolved, MessageTypeSupport<T>::dds_type_name(), topic,
        qos, use_intra_process_, waker_);
    add_executable(subscription, std::move(group));
    return subscription;
  }

  // Endpoints for a type known only by name ("pkg/msg/Name"), carrying serialized bytes
  // (rclcpp's generic publisher and subscription). They always go over DDS, never
  // intra-process, and a process cannot use one type both generated and generic.
  std::shared_ptr<GenericPublisher> create_generic_publisher(const std::string& topic_name,
                                                             const std::string& type_name, const QoS& qos);
  std::shared_ptr<Subscription<SerializedMessage>> create_generic_subscription(
      const std::string& topic_name, const std::string& type_name, const QoS& qos,
      std::function<void(std::shared_ptr<const SerializedMessage>)> callback,
      std::shared_ptr<CallbackGroup> group = nullptr);

  // A timer on the steady clock (wall time, whatever use_sim_time says).
  std::shared_ptr<Timer> create_wall_timer(Duration period, std::function<void()> callback,
                                           std::shared_ptr<CallbackGroup> group = nullptr);
  // A timer on the node's clock: simulated time when use_sim_time is true.
  std::shared_ptr<Timer> create_timer(Duration period, std::function<void()> callback,
                                      std::shared_ptr<CallbackGroup> group = nullptr);
  std::shared_ptr<CallbackGroup> create_callback_group(CallbackGroup::Type type);
  const std::shared_ptr<CallbackGroup>& get_default_callback_group() const { return default_group_; }

  // Parameters (see NodeParameters for the errors each throws).
  template <typename T>
  T declare_parameter(const std::string& name, const T& default_value,
                      const ParameterDescriptor& descriptor = {}) {
    return parameters_.declare(name, ParameterValue(default_value), descriptor)
        .template get<stored_parameter_type_t<T>>();
  }
  ParameterValue declare_parameter(const std::string& name, const ParameterValue& default_value,
                                   const ParameterDescriptor& descriptor = {}) {
    return parameters_.declare(name, default_value, descriptor);
  }
  bool has_parameter(const std::string& name) const { return parameters_.has(name); }
  ParameterValue get_parameter(const std::string& name) const { return parameters_.get(name); }
  template <typename T>
  T get_parameter_as(const std::string& name) const {
    return parameters_.get(name).template get<T>();
  }
  SetParametersResult set_parameter(const Parameter& parameter) { return parameters_.set(parameter); }
  NodeParameters& parameters() { return parameters_; }

  // Graph queries over every process on the domain.
  std::vector<NodeName> get_node_names() const { return context_->graph().node_names(); }
  size_t count_publishers(const std::string& topic_name) const;
  size_t count_subscribers(const std::string& topic_name) const;

  // For executors: the node's live subscriptions and timers, in creation order.
  std::vector<std::shared_ptr<Executable>> get_executables();
  // For introspection (test kit, tools): the node's live publishers and subscriptions.
  std::vector<std::shared_ptr<PublisherBase>> get_publishers();
  std::vector<std::shared_ptr<SubscriptionBase>> get_subscriptions();
  const std::shared_ptr<Waker>& get_waker() const { return waker_; }

 private:
  // declare_parameter<int>(…) and <const char*> store int64 / std::string.
  template <typename T>
  using stored_parameter_type_t = std::conditional_t<
      std::is_same_v<T, int>, int64_t,
      std::conditional_t<std::is_convertible_v<T, std::string> && !std::is_same_v<T, bool>,
                         std::string, T>>;

  void add_executable(std::shared_ptr<Executable> executable, std::shared_ptr<CallbackGroup> group);
  void add_publisher(const std::shared_ptr<PublisherBase>& publisher);
  static std::map<std::string, NodeParameters::Override> collect_overrides(
      const Context& context, const RosArgs& node_arguments, const NodeOptions& options,
      const NodeName& name);

  std::shared_ptr<Context> context_;
  RosArgs node_arguments_;
  std::vector<RemapRule> remap_rules_;  // node's own first, then the Context's
  NodeName name_;
  bool use_intra_process_;
  Logger logger_;
  NodeParameters parameters_;
  Clock clock_;
  std::shared_ptr<Waker> waker_ = std::make_shared<Waker>();
  std::shared_ptr<CallbackGroup> default_group_ = std::make_shared<CallbackGroup>();
  std::mutex executables_mutex_;
  std::vector<std::weak_ptr<Executable>> executables_;
  std::vector<std::weak_ptr<PublisherBase>> publishers_;
};

}  // namespace rtgnav
