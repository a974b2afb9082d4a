#include "rtgnav_core/timer.hpp"

#include <stdexcept>

namespace rtgnav {

Timer::Timer(Clock clock, Duration period, std::function<void()> callback)
    : clock_(std::move(clock)), period_(period), callback_(std::move(callback)) {
  if (period_.nanoseconds() <= 0) throw std::invalid_argument("timer period must be positive");
  next_deadline_ = clock_.now() + period_;
}

bool Timer::is_ready() {
  std::lock_guard<std::mutex> lock(mutex_);
  return !canceled_ && clock_.now() >= next_deadline_;
}

void Timer::execute() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const Time now = clock_.now();
    if (canceled_ || now < next_deadline_) return;
    next_deadline_ = next_deadline_ + period_;
    if (next_deadline_ <= now) {
      // Fell behind (a long callback, a jump in time): skip the missed calls.
      const int64_t behind = (now - next_deadline_).nanoseconds();
      next_deadline_ = next_deadline_ + Duration((behind / period_.nanoseconds() + 1) * period_.nanoseconds());
    }
  }
  callback_();
}

std::optional<Time> Timer::next_deadline() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (canceled_) return std::nullopt;
  return next_deadline_;
}

void Timer::cancel() {
  std::lock_guard<std::mutex> lock(mutex_);
  canceled_ = true;
}

bool Timer::is_canceled() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return canceled_;
}

void Timer::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  canceled_ = false;
  next_deadline_ = clock_.now() + period_;
}

}  // namespace rtgnav
