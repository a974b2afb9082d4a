// Executors, as rclcpp's: they run the callbacks of the nodes added to them.
//   SingleThreadedExecutor   one thread, callbacks one after another
//   MultiThreadedExecutor    N threads; a node's callbacks stay mutually exclusive unless
//                            put in a reentrant callback group
//   DiscreteEventExecutor    for composed sim-time runs: runs every ready callback, then
//                            jumps the simulated clock to the next timer deadline.
//                            Deterministic (same inputs, same callback sequence) and as
//                            fast as the CPU allows.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "rtgnav_core/node.hpp"

namespace rtgnav {

class Executor {
 public:
  // round_robin: each ready entity runs once per round (SingleThreaded, MultiThreaded),
  // otherwise always the first ready one in creation order (DiscreteEvent).
  explicit Executor(bool round_robin = true) : round_robin_(round_robin) {}
  virtual ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  void add_node(const std::shared_ptr<Node>& node);
  void remove_node(const std::shared_ptr<Node>& node);

  // Runs until cancel() or the nodes' context shuts down.
  virtual void spin() = 0;
  // Runs everything ready now, without waiting.
  void spin_some();
  // Waits up to `timeout` for one ready callback and runs it; false if none came.
  bool spin_once(Duration timeout);
  // Spins until the predicate holds (checked after each callback) or the timeout passes.
  bool spin_until(const std::function<bool()>& done, Duration timeout);
  void cancel();
  bool canceled() const { return canceled_.load(); }

 protected:
  std::shared_ptr<Executable> take_ready();
  // Runs ready work, sleeping when there is none, until cancel() or shutdown (one thread).
  void run_until_stopped();
  void run(const std::shared_ptr<Executable>& executable);
  uint64_t wake_count();
  // Sleeps until a wake-up after `seen` (see wake_count()), a wall-clock timer deadline,
  // or max_wait.
  void wait_for_work(uint64_t seen, std::optional<Duration> max_wait);
  bool should_stop() const;
  void notify();
  std::vector<std::shared_ptr<Node>> nodes() const;

 private:
  struct Attached {
    std::shared_ptr<Node> node;
    size_t shutdown_callback = 0;
    std::optional<size_t> time_listener;
  };
  mutable std::mutex nodes_mutex_;
  std::vector<Attached> attached_;
  std::mutex scheduling_mutex_;
  const bool round_robin_;
  uint64_t round_ = 1;  // guarded by scheduling_mutex_
  std::mutex wait_mutex_;
  std::condition_variable wake_;
  uint64_t wake_count_ = 0;
  std::atomic<bool> canceled_{false};
};

class SingleThreadedExecutor : public Executor {
 public:
  void spin() override;
};

class MultiThreadedExecutor : public Executor {
 public:
  explicit MultiThreadedExecutor(size_t thread_count = 0);  // 0: one per core, at least 2
  void spin() override;
  size_t thread_count() const { return thread_count_; }

 private:
  size_t thread_count_;
};

class DiscreteEventExecutor : public Executor {
 public:
  // The nodes must use sim time of `context`; the executor drives that clock and, when
  // publish_clock is set, publishes it on /clock for nodes in other processes.
  explicit DiscreteEventExecutor(std::shared_ptr<Context> context, bool publish_clock = true);
  ~DiscreteEventExecutor() override;

  // Runs until no timer is left, cancel(), or the context shuts down.
  void spin() override;
  // Runs until the simulated clock reaches `end` (callbacks due at `end` included).
  void spin_until_time(Time end);
  void spin_for(Duration duration) { spin_until_time(now() + duration); }
  // One event step: runs every ready callback (true) or, if none is ready, moves the clock
  // to the next timer deadline if it is at most `limit` (true), else to `limit` (false:
  // nothing is left before it; what is due exactly at `limit` has not run yet).
  bool step(Time limit);
  Time now() const { return context_->time_source()->now(); }

 private:
  void run_until_quiescent();
  std::optional<Time> next_sim_deadline();
  void advance_to(Time time);

  std::shared_ptr<Context> context_;
  std::shared_ptr<Node> clock_node_;
  std::shared_ptr<PublisherBase> clock_publisher_;
  std::function<void(Time)> publish_clock_;
};

// Convenience, as rclcpp::spin(node).
void spin(const std::shared_ptr<Node>& node);
void spin_some(const std::shared_ptr<Node>& node);

}  // namespace rtgnav
