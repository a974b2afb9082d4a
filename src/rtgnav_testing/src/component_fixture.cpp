#include "rtgnav_testing/component_fixture.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <sstream>

namespace rtgnav_testing {
namespace {

// Fixtures of one process get distinct domains; processes differ by pid.
int next_domain_id() {
  static std::atomic<int> count{0};
  return 1 + static_cast<int>((getpid() % 57) * 4 + count++) % 232;
}

std::string qos_text(const rtgnav::QoS& qos) { return "[" + qos.to_string() + "]"; }

}  // namespace

ComponentFixture::ComponentFixture(const std::string& class_name, FixtureOptions options)
    : label_(class_name), options_(std::move(options)) {
  start([class_name](const rtgnav::NodeOptions& node_options) {
    return rtgnav::load_component(class_name, node_options);
  });
}

ComponentFixture::ComponentFixture(const std::string& label, Factory factory, FixtureOptions options)
    : label_(label), options_(std::move(options)) {
  start(factory);
}

void ComponentFixture::start(const Factory& factory) {
  rtgnav::ContextOptions context_options;
  context_options.enable_dds = options_.use_dds;
  context_options.discovery_range = rtgnav::DiscoveryRange::Localhost;  // tests never leave the host
  context_options.domain_id = options_.domain_id ? *options_.domain_id : next_domain_id();
  context_ = rtgnav::Context::make(context_options);

  rtgnav::NodeOptions driver_options;
  driver_options.with_context(context_).append_parameter_override("use_sim_time", options_.use_sim_time);
  driver_ = std::make_shared<rtgnav::Node>("rtgnav_test_driver", driver_options);

  rtgnav::NodeOptions component_options;
  component_options.with_context(context_).with_arguments(options_.arguments);
  component_options.parameter_overrides = options_.parameters;
  component_options.append_parameter_override("use_sim_time", options_.use_sim_time);
  component_ = factory(component_options);

  if (options_.use_sim_time) {
    sim_executor_ = std::make_unique<rtgnav::DiscreteEventExecutor>(context_, /*publish_clock=*/false);
    sim_executor_->add_node(component_);
    sim_executor_->add_node(driver_);
  } else {
    wall_executor_ = std::make_unique<rtgnav::SingleThreadedExecutor>();
    wall_executor_->add_node(component_);
    wall_executor_->add_node(driver_);
  }
}

ComponentFixture::~ComponentFixture() {
  // Executors first (they hold the nodes), then what the test made, then the component.
  sim_executor_.reset();
  wall_executor_.reset();
  keep_alive_.clear();
  input_publishers_.clear();
  component_.reset();
  driver_.reset();
}

void ComponentFixture::advance(rtgnav::Duration duration) {
  if (sim_executor_) {
    sim_executor_->spin_for(duration);
  } else {
    wall_executor_->spin_until([] { return false; }, duration);
  }
}

bool ComponentFixture::spin_until(const std::function<bool()>& done, rtgnav::Duration timeout) {
  if (!sim_executor_) return wall_executor_->spin_until(done, timeout);
  const rtgnav::Time end = now() + timeout;
  // Each step runs every callback that is ready, then moves to the next deadline: the
  // condition is checked after each, so the clock stops at the first moment it holds.
  while (!done()) {
    const bool more = sim_executor_->step(end);
    if (done()) return true;
    if (!more) {
      sim_executor_->spin_for(rtgnav::Duration(0));  // callbacks due exactly at `end`
      return done();
    }
  }
  return true;
}

std::string ComponentFixture::qos_mismatch(const std::string& topic, const rtgnav::QoS& reader_qos) {
  std::string reasons;
  for (const auto& publisher : component_->get_publishers()) {
    if (publisher->get_topic_name() != topic) continue;
    const std::string why = rtgnav::QoS::incompatibility(publisher->get_qos(), reader_qos);
    if (why.empty()) continue;
    reasons += (reasons.empty() ? "" : "; ") + why + " (the recorder on " + topic + " asks " +
               qos_text(reader_qos) + ", the component publishes " + qos_text(publisher->get_qos()) + ")";
  }
  return reasons;
}

void ComponentFixture::check_input_qos(const std::string& topic, const rtgnav::QoS& qos) {
  for (const auto& subscription : component_->get_subscriptions()) {
    if (subscription->get_topic_name() != topic) continue;
    const std::string why = rtgnav::QoS::incompatibility(qos, subscription->get_qos());
    if (!why.empty()) {
      ADD_FAILURE() << "QoS mismatch: the component will not hear the test's input on " << topic << ": "
                    << why << " (the test publishes " << qos_text(qos) << ", the component subscribes "
                    << qos_text(subscription->get_qos()) << ")";
    }
  }
}

uint64_t ComponentFixture::received_by_component(const std::string& topic) {
  const std::string resolved = resolve(topic);
  uint64_t total = 0;
  for (const auto& subscription : component_->get_subscriptions()) {
    if (subscription->get_topic_name() == resolved) {
      total += subscription->intra_process_message_count() + subscription->dds_message_count();
    }
  }
  return total;
}

uint64_t ComponentFixture::published_by_component(const std::string& topic) {
  const std::string resolved = resolve(topic);
  uint64_t total = 0;
  for (const auto& publisher : component_->get_publishers()) {
    if (publisher->get_topic_name() == resolved) total += publisher->published_count();
  }
  return total;
}

std::string ComponentFixture::describe() {
  std::ostringstream out;
  out << "component " << component_->get_fully_qualified_name() << " (" << label_ << ") at "
      << (options_.use_sim_time ? "simulated" : "wall") << " time " << now().seconds() << " s\n";
  out << "  publishes:\n";
  const auto publishers = component_->get_publishers();
  if (publishers.empty()) out << "    (nothing)\n";
  for (const auto& publisher : publishers) {
    const auto recorded = recorded_topics_.find(publisher->get_topic_name());
    out << "    " << publisher->get_topic_name() << "  " << publisher->get_type_name() << "  "
        << qos_text(publisher->get_qos()) << "  " << publisher->published_count() << " published";
    if (recorded != recorded_topics_.end()) out << ", " << recorded->second() << " recorded";
    out << "\n";
  }
  out << "  subscribes:\n";
  const auto subscriptions = component_->get_subscriptions();
  if (subscriptions.empty()) out << "    (nothing)\n";
  for (const auto& subscription : subscriptions) {
    out << "    " << subscription->get_topic_name() << "  " << subscription->get_type_name() << "  "
        << qos_text(subscription->get_qos()) << "  "
        << subscription->intra_process_message_count() + subscription->dds_message_count() << " received";
    const auto input = input_publishers_.find(subscription->get_topic_name());
    if (input != input_publishers_.end()) out << ", " << input->second->published_count() << " fed by the test";
    out << "\n";
  }
  for (const auto& recorded : recorded_topics_) {
    bool published = false;
    for (const auto& publisher : publishers) published |= publisher->get_topic_name() == recorded.first;
    if (!published) out << "  recorded but not published by the component: " << recorded.first << "\n";
  }
  return out.str();
}

}  // namespace rtgnav_testing
