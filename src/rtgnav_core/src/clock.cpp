#include "rtgnav_core/clock.hpp"

namespace rtgnav {

Time Clock::now() const {
  if (is_sim_time()) return sim_time_source_->now();
  if (type_ == ClockType::SteadyTime) {
    return Time(std::chrono::duration_cast<std::chrono::nanoseconds>(
                    std::chrono::steady_clock::now().time_since_epoch())
                    .count());
  }
  return Time(std::chrono::duration_cast<std::chrono::nanoseconds>(
                  std::chrono::system_clock::now().time_since_epoch())
                  .count());
}

}  // namespace rtgnav
