#include "rtgnav_core/time_source.hpp"

#include <algorithm>

namespace rtgnav {

void TimeSource::set(Time time) {
  sim_time_ns_.store(time.nanoseconds(), std::memory_order_release);
  received_.store(true, std::memory_order_release);
  std::vector<Listener> listeners;
  {
    std::lock_guard<std::mutex> lock(listeners_mutex_);
    for (const auto& entry : listeners_) listeners.push_back(entry.second);
  }
  for (const auto& listener : listeners) listener();
}

size_t TimeSource::add_listener(Listener listener) {
  std::lock_guard<std::mutex> lock(listeners_mutex_);
  listeners_.emplace_back(next_listener_id_, std::move(listener));
  return next_listener_id_++;
}

void TimeSource::remove_listener(size_t id) {
  std::lock_guard<std::mutex> lock(listeners_mutex_);
  listeners_.erase(std::remove_if(listeners_.begin(), listeners_.end(),
                                  [id](const auto& entry) { return entry.first == id; }),
                   listeners_.end());
}

}  // namespace rtgnav
