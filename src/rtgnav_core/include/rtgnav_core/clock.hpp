// Clocks as in rclcpp: system (wall), steady (monotonic) and ROS time, which is system
// time unless the node has use_sim_time, then the Context's simulated time.
#pragma once

#include <memory>

#include "rtgnav_core/time.hpp"
#include "rtgnav_core/time_source.hpp"

namespace rtgnav {

enum class ClockType { SystemTime, SteadyTime, RosTime };

class Clock {
 public:
  explicit Clock(ClockType type = ClockType::SystemTime,
                 std::shared_ptr<TimeSource> sim_time_source = nullptr)
      : type_(type), sim_time_source_(std::move(sim_time_source)) {}

  Time now() const;
  ClockType type() const { return type_; }
  // True for a ROS clock following simulated time.
  bool is_sim_time() const { return type_ == ClockType::RosTime && sim_time_source_ != nullptr; }
  const std::shared_ptr<TimeSource>& sim_time_source() const { return sim_time_source_; }

 private:
  ClockType type_;
  std::shared_ptr<TimeSource> sim_time_source_;  // set: ROS time is sim time
};

}  // namespace rtgnav
