// Timers on a clock: wall timers on the steady clock, node timers on the node's ROS clock
// (simulated time with use_sim_time). Each call is due one period after the last deadline;
// a wall timer that fell behind skips the calls it missed instead of bursting.
#pragma once

#include <functional>
#include <memory>
#include <mutex>

#include "rtgnav_core/clock.hpp"
#include "rtgnav_core/executable.hpp"

namespace rtgnav {

class Timer : public Executable {
 public:
  Timer(Clock clock, Duration period, std::function<void()> callback);

  bool is_ready() override;
  void execute() override;
  std::optional<Time> next_deadline() const override;
  const Clock* deadline_clock() const override { return &clock_; }

  void cancel();
  bool is_canceled() const;
  void reset();  // next call one period from now
  Duration period() const { return period_; }

 private:
  Clock clock_;
  Duration period_;
  std::function<void()> callback_;
  mutable std::mutex mutex_;
  Time next_deadline_;
  bool canceled_ = false;
};

}  // namespace rtgnav
