#include "rtgnav_core/executor.hpp"

#include <algorithm>
#include <thread>

#include "rosgraph_msgs/msg/clock.hpp"

namespace rtgnav {

Executor::~Executor() {
  std::lock_guard<std::mutex> lock(nodes_mutex_);
  for (auto& attached : attached_) {
    attached.node->get_waker()->attach(nullptr);
    attached.node->get_context()->remove_shutdown_callback(attached.shutdown_callback);
    if (attached.time_listener) {
      attached.node->get_clock().sim_time_source()->remove_listener(*attached.time_listener);
    }
  }
}

void Executor::add_node(const std::shared_ptr<Node>& node) {
  Attached attached;
  attached.node = node;
  node->get_waker()->attach([this] { notify(); });
  attached.shutdown_callback = node->get_context()->add_shutdown_callback([this] { notify(); });
  if (node->get_clock().is_sim_time()) {
    // Sim-time timers become due when the clock moves: wake up on every /clock.
    attached.time_listener = node->get_clock().sim_time_source()->add_listener([this] { notify(); });
  }
  {
    std::lock_guard<std::mutex> lock(nodes_mutex_);
    attached_.push_back(std::move(attached));
  }
  notify();
}

void Executor::remove_node(const std::shared_ptr<Node>& node) {
  std::lock_guard<std::mutex> lock(nodes_mutex_);
  for (auto it = attached_.begin(); it != attached_.end(); ++it) {
    if (it->node != node) continue;
    node->get_waker()->attach(nullptr);
    node->get_context()->remove_shutdown_callback(it->shutdown_callback);
    if (it->time_listener) node->get_clock().sim_time_source()->remove_listener(*it->time_listener);
    attached_.erase(it);
    return;
  }
}

std::vector<std::shared_ptr<Node>> Executor::nodes() const {
  std::lock_guard<std::mutex> lock(nodes_mutex_);
  std::vector<std::shared_ptr<Node>> result;
  for (const auto& attached : attached_) result.push_back(attached.node);
  return result;
}

void Executor::notify() {
  {
    std::lock_guard<std::mutex> lock(wait_mutex_);
    ++wake_count_;
  }
  wake_.notify_all();
}

void Executor::cancel() {
  canceled_.store(true);
  notify();
}

bool Executor::should_stop() const {
  if (canceled_.load()) return true;
  std::lock_guard<std::mutex> lock(nodes_mutex_);
  return std::any_of(attached_.begin(), attached_.end(),
                     [](const Attached& a) { return !a.node->get_context()->ok(); });
}

std::shared_ptr<Executable> Executor::take_ready() {
  // Nodes in the order they were added, entities in creation order: the same state always
  // yields the same choice (the discrete-event executor relies on it, its instants keep
  // the order fair). In real time, round robin, as rclcpp's wait set: an entity that ran
  // this round waits until every other ready one has had its turn, so an ever-ready
  // subscription cannot starve a timer created after it (perception's map timer did).
  std::lock_guard<std::mutex> lock(scheduling_mutex_);
  for (int attempt = 0; attempt < 2; ++attempt) {
    for (const auto& node : nodes()) {
      for (auto& executable : node->get_executables()) {
        if (executable->in_execution.load() || !executable->is_ready()) continue;
        if (round_robin_ && executable->last_round == round_) continue;
        if (!executable->callback_group->try_claim()) continue;
        executable->in_execution.store(true);
        executable->last_round = round_;
        return executable;
      }
    }
    if (!round_robin_) break;
    ++round_;  // every ready entity has had its turn this round: the next one begins
  }
  return nullptr;
}

void Executor::run(const std::shared_ptr<Executable>& executable) {
  executable->execute();
  executable->in_execution.store(false);
  executable->callback_group->release();
  notify();  // the group is free again: other threads may have work waiting for it
}

uint64_t Executor::wake_count() {
  std::lock_guard<std::mutex> lock(wait_mutex_);
  return wake_count_;
}

void Executor::wait_for_work(uint64_t seen, std::optional<Duration> max_wait) {
  // Sleep until woken (data, a new entity, /clock, shutdown) or the next wall-clock
  // timer deadline. Sim-time deadlines need no timeout: /clock wakes us.
  std::optional<std::chrono::steady_clock::time_point> until;
  if (max_wait) until = std::chrono::steady_clock::now() + max_wait->to_chrono();
  for (const auto& node : nodes()) {
    for (const auto& executable : node->get_executables()) {
      const auto deadline = executable->next_deadline();
      const Clock* clock = executable->deadline_clock();
      if (!deadline || clock == nullptr || clock->is_sim_time()) continue;
      const auto wait = (*deadline - clock->now()).to_chrono();
      const auto at = std::chrono::steady_clock::now() + std::max(wait, std::chrono::nanoseconds(0));
      if (!until || at < *until) until = at;
    }
  }
  // `seen` was read before the caller looked for work: a wake-up in between is not lost.
  std::unique_lock<std::mutex> lock(wait_mutex_);
  auto woken = [&] { return wake_count_ != seen; };
  if (until) {
    wake_.wait_until(lock, *until, woken);
  } else {
    wake_.wait(lock, woken);
  }
}

void Executor::spin_some() {
  while (!should_stop()) {
    auto executable = take_ready();
    if (!executable) return;
    run(executable);
  }
}

bool Executor::spin_once(Duration timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout.to_chrono();
  while (!should_stop()) {
    const uint64_t seen = wake_count();
    if (auto executable = take_ready()) {
      run(executable);
      return true;
    }
    const auto left = end - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds(0)) return false;
    wait_for_work(seen, Duration(left));
  }
  return false;
}

bool Executor::spin_until(const std::function<bool()>& done, Duration timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout.to_chrono();
  while (!done()) {
    const auto left = end - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds(0) || should_stop()) return done();
    spin_once(Duration(left));
  }
  return true;
}

void Executor::run_until_stopped() {
  while (!should_stop()) {
    const uint64_t seen = wake_count();
    if (auto executable = take_ready()) {
      run(executable);
    } else {
      wait_for_work(seen, std::nullopt);
    }
  }
}

void SingleThreadedExecutor::spin() { run_until_stopped(); }

MultiThreadedExecutor::MultiThreadedExecutor(size_t thread_count)
    : thread_count_(thread_count != 0 ? thread_count
                                      : std::max<size_t>(2, std::thread::hardware_concurrency())) {}

void MultiThreadedExecutor::spin() {
  auto worker = [this] { run_until_stopped(); };
  std::vector<std::thread> threads;
  for (size_t i = 1; i < thread_count_; ++i) threads.emplace_back(worker);
  worker();
  for (auto& thread : threads) thread.join();
}

DiscreteEventExecutor::DiscreteEventExecutor(std::shared_ptr<Context> context, bool publish_clock)
    : Executor(false), context_(std::move(context)) {
  context_->time_source()->set_driven_by_executor(true);
  if (publish_clock && context_->dds_enabled()) {
    clock_node_ = std::make_shared<Node>("discrete_event_clock", NodeOptions().with_context(context_));
    auto publisher = clock_node_->create_publisher<rosgraph_msgs::msg::Clock>("/clock", QoS(1));
    clock_publisher_ = publisher;
    publish_clock_ = [publisher](Time time) {
      rosgraph_msgs::msg::Clock clock;
      clock.clock(time.to_msg());
      publisher->publish(clock);
    };
  }
}

DiscreteEventExecutor::~DiscreteEventExecutor() { context_->time_source()->set_driven_by_executor(false); }

void DiscreteEventExecutor::run_until_quiescent() {
  while (!should_stop()) {
    auto executable = take_ready();
    if (!executable) return;
    run(executable);
  }
}

std::optional<Time> DiscreteEventExecutor::next_sim_deadline() {
  std::optional<Time> next;
  for (const auto& node : nodes()) {
    for (const auto& executable : node->get_executables()) {
      const Clock* clock = executable->deadline_clock();
      if (clock == nullptr || !clock->is_sim_time()) continue;
      const auto deadline = executable->next_deadline();
      if (deadline && (!next || *deadline < *next)) next = deadline;
    }
  }
  return next;
}

void DiscreteEventExecutor::advance_to(Time time) {
  context_->time_source()->set(time);
  if (publish_clock_) publish_clock_(time);
}

void DiscreteEventExecutor::spin() {
  while (!should_stop()) {
    run_until_quiescent();
    const auto next = next_sim_deadline();
    if (!next) return;
    advance_to(std::max(*next, now()));
  }
}

bool DiscreteEventExecutor::step(Time limit) {
  if (auto executable = take_ready()) {
    run(executable);
    run_until_quiescent();
    return true;
  }
  const auto next = next_sim_deadline();
  if (!next || *next > limit) {
    if (now() < limit) advance_to(limit);
    return false;
  }
  advance_to(std::max(*next, now()));
  return true;
}

void DiscreteEventExecutor::spin_until_time(Time end) {
  while (!should_stop() && step(end)) {}
  run_until_quiescent();  // what is due exactly at `end`
}

void spin(const std::shared_ptr<Node>& node) {
  SingleThreadedExecutor executor;
  executor.add_node(node);
  executor.spin();
}

void spin_some(const std::shared_ptr<Node>& node) {
  SingleThreadedExecutor executor;
  executor.add_node(node);
  executor.spin_some();
}

}  // namespace rtgnav
