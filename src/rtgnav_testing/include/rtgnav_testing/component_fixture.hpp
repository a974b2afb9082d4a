// A test kit for components in isolation. One ComponentFixture starts one component (by
// class name from the component registry, or by type) in a private Context, feeds it fake
// inputs, records its outputs and — on simulated time, the default — moves the clock
// itself: timers fire deterministically and no test sleeps.
//
//   rtgnav_testing::ComponentFixture fixture("my_pkg::Echo", {.parameters = {{"delay_s", 0.2}}});
//   auto& out = fixture.record<std_msgs::msg::String>("out");
//   fixture.publish_every<std_msgs::msg::String>("in", 100ms, {a, b, c});
//   ASSERT_TRUE(out.wait_for(3, 1s));      // 1 s of simulated time at most
//   EXPECT_EQ(out.last()->data(), "c");
//
// Failures say why: a recorder whose QoS cannot match the component's publisher says so,
// and a timeout lists every topic the component publishes and subscribes, with types,
// QoS and message counts.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rtgnav_core/component.hpp"
#include "rtgnav_core/executor.hpp"

namespace rtgnav_testing {

struct FixtureOptions {
  std::vector<rtgnav::Parameter> parameters;  // parameter overrides for the component
  std::vector<std::string> arguments;         // its --ros-args: "-r", "in:=/other", ...
  bool use_sim_time = true;   // the fixture drives the clock (discrete-event executor)
  bool use_dds = false;       // false: intra-process only; true: DDS on a domain of its own
  std::optional<int> domain_id;  // with use_dds; default: one no other fixture of this process uses
};

class ComponentFixture;

// Everything one topic delivered to the test, in order.
template <typename T>
class Recorder {
 public:
  Recorder(ComponentFixture& fixture, std::string topic, rtgnav::QoS qos)
      : fixture_(fixture), topic_(std::move(topic)), qos_(qos) {}

  size_t count() const { return messages_.size(); }
  const std::vector<std::shared_ptr<const T>>& all() const { return messages_; }
  std::shared_ptr<const T> last() const { return messages_.empty() ? nullptr : messages_.back(); }
  // When each message arrived, on the fixture's clock.
  const std::vector<rtgnav::Time>& times() const { return times_; }
  const std::string& topic() const { return topic_; }

  // Runs the component until `count` messages are recorded, for at most `timeout`
  // (simulated time on sim time, else wall time).
  ::testing::AssertionResult wait_for(size_t count, rtgnav::Duration timeout);
  // Runs the component until a recorded message satisfies `predicate`.
  ::testing::AssertionResult wait_until(const std::function<bool(const T&)>& predicate,
                                        rtgnav::Duration timeout);

  // Why this recorder cannot hear the component's publishers of its topic (QoS rules of
  // DDS), or empty when it can.
  std::string qos_mismatch() const;

  void on_message(std::shared_ptr<const T> message, rtgnav::Time time) {
    messages_.push_back(std::move(message));
    times_.push_back(time);
  }
  std::shared_ptr<rtgnav::Subscription<T>> subscription;

 private:
  ComponentFixture& fixture_;
  std::string topic_;
  rtgnav::QoS qos_;
  std::vector<std::shared_ptr<const T>> messages_;
  std::vector<rtgnav::Time> times_;
};

class ComponentFixture {
 public:
  using Factory = std::function<std::shared_ptr<rtgnav::Node>(const rtgnav::NodeOptions&)>;

  // The component by class name, from the registry the container uses.
  explicit ComponentFixture(const std::string& class_name, FixtureOptions options = {});
  // The component from a factory, e.g. of_type<MyComponent>().
  ComponentFixture(const std::string& label, Factory factory, FixtureOptions options);
  template <typename Component>
  static std::unique_ptr<ComponentFixture> of_type(FixtureOptions options = {}) {
    return std::make_unique<ComponentFixture>(
        "component", [](const rtgnav::NodeOptions& o) { return std::make_shared<Component>(o); },
        std::move(options));
  }
  ~ComponentFixture();
  ComponentFixture(const ComponentFixture&) = delete;
  ComponentFixture& operator=(const ComponentFixture&) = delete;

  rtgnav::Node& component() { return *component_; }
  template <typename Component>
  Component& component_as() { return dynamic_cast<Component&>(*component_); }
  const std::shared_ptr<rtgnav::Context>& context() const { return context_; }
  rtgnav::Time now() const { return driver_->now(); }

  // One fake input, now.
  template <typename T>
  void publish(const std::string& topic, const T& message, const rtgnav::QoS& qos = rtgnav::QoS(10)) {
    publisher_for<T>(topic, qos)->publish(message);
  }
  // A scripted stream: messages[i] at now + (i + 1) * period.
  template <typename T>
  void publish_every(const std::string& topic, rtgnav::Duration period, std::vector<T> messages,
                     const rtgnav::QoS& qos = rtgnav::QoS(10)) {
    auto shared = std::make_shared<std::vector<T>>(std::move(messages));
    publish_every<T>(topic, period,
                     [shared](size_t i) { return i < shared->size() ? std::optional<T>((*shared)[i]) : std::nullopt; },
                     qos);
  }
  // A scripted stream from a generator: generator(i) at now + (i + 1) * period, until it
  // returns nullopt.
  template <typename T>
  void publish_every(const std::string& topic, rtgnav::Duration period,
                     std::function<std::optional<T>(size_t)> generator,
                     const rtgnav::QoS& qos = rtgnav::QoS(10)) {
    auto publisher = publisher_for<T>(topic, qos);
    auto index = std::make_shared<size_t>(0);
    auto timer = std::make_shared<std::shared_ptr<rtgnav::Timer>>();
    // Weak: the timer holds this callback, so a strong capture of it would be a cycle that
    // keeps the timer, the publisher and the whole Context alive (LeakSanitizer found it).
    std::weak_ptr<std::shared_ptr<rtgnav::Timer>> weak_timer = timer;
    *timer = driver_->create_timer(period, [publisher, generator, index, weak_timer] {
      auto message = generator((*index)++);
      if (message) {
        publisher->publish(*message);
      } else if (const auto held = weak_timer.lock()) {
        (*held)->cancel();
      }
    });
    keep_alive_.push_back(timer);
  }

  // Records what the component publishes on `topic` (resolved as the component would).
  template <typename T>
  Recorder<T>& record(const std::string& topic, const rtgnav::QoS& qos = rtgnav::QoS(10)) {
    const std::string resolved = resolve(topic);
    auto recorder = std::make_shared<Recorder<T>>(*this, resolved, qos);
    Recorder<T>* raw = recorder.get();
    recorder->subscription = driver_->create_subscription<T>(
        resolved, qos, [this, raw](std::shared_ptr<const T> m) { raw->on_message(std::move(m), now()); });
    recorded_topics_[resolved] = [raw] { return raw->count(); };
    keep_alive_.push_back(recorder);
    return *raw;
  }

  // Runs the component for exactly `duration` of simulated time (or spins that long on wall time).
  void advance(rtgnav::Duration duration);
  // Runs until `done` holds, for at most `timeout`; true if it holds.
  bool spin_until(const std::function<bool()>& done, rtgnav::Duration timeout);

  // The component's topics: what it publishes and subscribes, types, QoS, message counts,
  // and what the test fed and recorded.
  std::string describe();
  uint64_t received_by_component(const std::string& topic);
  uint64_t published_by_component(const std::string& topic);
  // The component's publishers of `topic` that a reader with `qos` cannot match, and why.
  std::string qos_mismatch(const std::string& topic, const rtgnav::QoS& reader_qos);

 private:
  void start(const Factory& factory);
  std::string resolve(const std::string& topic) const { return component_->resolve_topic_name(topic); }
  // Fails the test when the component's subscription could not hear this QoS.
  void check_input_qos(const std::string& topic, const rtgnav::QoS& qos);

  template <typename T>
  std::shared_ptr<rtgnav::Publisher<T>> publisher_for(const std::string& topic, const rtgnav::QoS& qos) {
    const std::string resolved = resolve(topic);
    auto& slot = input_publishers_[resolved];
    if (!slot) {
      check_input_qos(resolved, qos);
      slot = driver_->create_publisher<T>(resolved, qos);
    }
    return std::static_pointer_cast<rtgnav::Publisher<T>>(slot);
  }

  std::string label_;
  FixtureOptions options_;
  std::shared_ptr<rtgnav::Context> context_;
  std::shared_ptr<rtgnav::Node> driver_;     // the test's own node: inputs and recorders
  std::shared_ptr<rtgnav::Node> component_;
  std::unique_ptr<rtgnav::DiscreteEventExecutor> sim_executor_;
  std::unique_ptr<rtgnav::SingleThreadedExecutor> wall_executor_;
  std::map<std::string, std::shared_ptr<rtgnav::PublisherBase>> input_publishers_;
  std::map<std::string, std::function<size_t()>> recorded_topics_;
  std::vector<std::shared_ptr<void>> keep_alive_;
};

template <typename T>
::testing::AssertionResult Recorder<T>::wait_for(size_t count, rtgnav::Duration timeout) {
  if (fixture_.spin_until([&] { return messages_.size() >= count; }, timeout)) {
    return ::testing::AssertionSuccess();
  }
  auto failure = ::testing::AssertionFailure()
                 << "waited " << timeout.seconds() << " s for " << count << " message(s) on "
                 << topic_ << ", got " << messages_.size() << "\n";
  const std::string mismatch = qos_mismatch();
  if (!mismatch.empty()) failure << "QoS mismatch: " << mismatch << "\n";
  return failure << fixture_.describe();
}

template <typename T>
::testing::AssertionResult Recorder<T>::wait_until(const std::function<bool(const T&)>& predicate,
                                                   rtgnav::Duration timeout) {
  size_t checked = 0;
  auto satisfied = [&] {
    for (; checked < messages_.size(); ++checked) {
      if (predicate(*messages_[checked])) return true;
    }
    return false;
  };
  if (fixture_.spin_until(satisfied, timeout)) return ::testing::AssertionSuccess();
  auto failure = ::testing::AssertionFailure()
                 << "waited " << timeout.seconds() << " s for a message on " << topic_
                 << " that satisfies the predicate; none of " << messages_.size() << " did\n";
  const std::string mismatch = qos_mismatch();
  if (!mismatch.empty()) failure << "QoS mismatch: " << mismatch << "\n";
  return failure << fixture_.describe();
}

template <typename T>
std::string Recorder<T>::qos_mismatch() const {
  return fixture_.qos_mismatch(topic_, qos_);
}

}  // namespace rtgnav_testing
