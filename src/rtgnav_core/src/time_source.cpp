#include "rtgnav_core/time_source.hpp"

namespace rtgnav {

void TimeSource::set(Time time) {
  sim_time_ns_.store(time.nanoseconds(), std::memory_order_release);
  received_.store(true, std::memory_order_release);
  listeners_.call_all();
}

}  // namespace rtgnav
