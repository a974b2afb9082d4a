// The simulated time of one Context: set from /clock (or by the discrete-event executor)
// and read by the ROS clocks of the Context's nodes that have use_sim_time.
#pragma once

#include <atomic>
#include <functional>

#include "rtgnav_core/callback_list.hpp"
#include "rtgnav_core/time.hpp"

namespace rtgnav {

class TimeSource {
 public:
  Time now() const { return Time(sim_time_ns_.load(std::memory_order_acquire)); }
  bool has_received_time() const { return received_.load(std::memory_order_acquire); }

  // Sets the time and tells every listener (executors waiting on sim-time timers).
  void set(Time time);

  // When the discrete-event executor drives the clock, /clock messages are ignored.
  void set_driven_by_executor(bool driven) { driven_by_executor_ = driven; }
  bool driven_by_executor() const { return driven_by_executor_; }

  using Listener = std::function<void()>;
  size_t add_listener(Listener listener) { return listeners_.add(std::move(listener)); }
  // Once it returns, that listener is not running and will not run again.
  void remove_listener(size_t id) { listeners_.remove(id); }

 private:
  std::atomic<int64_t> sim_time_ns_{0};
  std::atomic<bool> received_{false};
  std::atomic<bool> driven_by_executor_{false};
  CallbackList listeners_;
};

}  // namespace rtgnav
