// What an executor runs: subscriptions and timers, each in a callback group.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>

#include "rtgnav_core/time.hpp"

namespace rtgnav {

// Callbacks of a mutually exclusive group never run at the same time (the default
// group of every node); a reentrant group's callbacks may run in parallel in a
// multi-threaded executor.
class CallbackGroup {
 public:
  enum class Type { MutuallyExclusive, Reentrant };
  explicit CallbackGroup(Type type = Type::MutuallyExclusive) : type_(type) {}
  Type type() const { return type_; }
  // Executors claim the group before running one of its callbacks.
  bool try_claim() {
    if (type_ == Type::Reentrant) return true;
    bool expected = false;
    return busy_.compare_exchange_strong(expected, true);
  }
  void release() {
    if (type_ == Type::MutuallyExclusive) busy_.store(false);
  }

 private:
  Type type_;
  std::atomic<bool> busy_{false};
};

// Wakes the executor a node is added to when one of the node's entities becomes ready.
class Waker {
 public:
  void attach(std::function<void()> wake) {
    std::lock_guard<std::mutex> lock(mutex_);
    wake_ = std::move(wake);
  }
  void wake() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (wake_) wake_();
  }

 private:
  std::mutex mutex_;
  std::function<void()> wake_;
};

class Clock;

class Executable {
 public:
  virtual ~Executable() = default;
  // Has work now (data to take; for timers: due on their clock).
  virtual bool is_ready() = 0;
  // Runs the next pending callback (a subscription: one message). One thread at a time.
  virtual void execute() = 0;
  // Timers: when they are next due, and on which clock. Others: nullopt.
  virtual std::optional<Time> next_deadline() const { return std::nullopt; }
  virtual const Clock* deadline_clock() const { return nullptr; }

  std::shared_ptr<CallbackGroup> callback_group;
  std::atomic<bool> in_execution{false};
  uint64_t last_round = 0;  // the executor's round it last ran in (Executor::take_ready)
};

}  // namespace rtgnav
