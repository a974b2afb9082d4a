// Time and Duration in integer nanoseconds, as rclcpp::Time / rclcpp::Duration.
#pragma once

#include <chrono>
#include <cstdint>

#include "builtin_interfaces/msg/time.hpp"

namespace rtgnav {

class Duration {
 public:
  constexpr Duration() = default;
  constexpr explicit Duration(int64_t nanoseconds) : nanoseconds_(nanoseconds) {}
  template <typename Rep, typename Period>
  constexpr Duration(std::chrono::duration<Rep, Period> d)  // NOLINT: implicit like rclcpp
      : nanoseconds_(std::chrono::duration_cast<std::chrono::nanoseconds>(d).count()) {}
  static Duration from_seconds(double seconds) {
    return Duration(static_cast<int64_t>(seconds * 1e9 + (seconds >= 0 ? 0.5 : -0.5)));
  }

  constexpr int64_t nanoseconds() const { return nanoseconds_; }
  constexpr double seconds() const { return static_cast<double>(nanoseconds_) * 1e-9; }
  std::chrono::nanoseconds to_chrono() const { return std::chrono::nanoseconds(nanoseconds_); }

  constexpr Duration operator+(Duration o) const { return Duration(nanoseconds_ + o.nanoseconds_); }
  constexpr Duration operator-(Duration o) const { return Duration(nanoseconds_ - o.nanoseconds_); }
  constexpr bool operator<(Duration o) const { return nanoseconds_ < o.nanoseconds_; }
  constexpr bool operator<=(Duration o) const { return nanoseconds_ <= o.nanoseconds_; }
  constexpr bool operator>(Duration o) const { return nanoseconds_ > o.nanoseconds_; }
  constexpr bool operator==(Duration o) const { return nanoseconds_ == o.nanoseconds_; }

 private:
  int64_t nanoseconds_ = 0;
};

class Time {
 public:
  constexpr Time() = default;
  constexpr explicit Time(int64_t nanoseconds) : nanoseconds_(nanoseconds) {}
  Time(const builtin_interfaces::msg::Time& stamp)  // NOLINT: implicit like rclcpp
      : nanoseconds_(static_cast<int64_t>(stamp.sec()) * 1000000000LL + stamp.nanosec()) {}

  constexpr int64_t nanoseconds() const { return nanoseconds_; }
  constexpr double seconds() const { return static_cast<double>(nanoseconds_) * 1e-9; }
  builtin_interfaces::msg::Time to_msg() const {
    builtin_interfaces::msg::Time stamp;
    int64_t sec = nanoseconds_ / 1000000000LL;
    int64_t nsec = nanoseconds_ % 1000000000LL;
    if (nsec < 0) { sec -= 1; nsec += 1000000000LL; }
    stamp.sec(static_cast<int32_t>(sec));
    stamp.nanosec(static_cast<uint32_t>(nsec));
    return stamp;
  }

  constexpr Time operator+(Duration d) const { return Time(nanoseconds_ + d.nanoseconds()); }
  constexpr Time operator-(Duration d) const { return Time(nanoseconds_ - d.nanoseconds()); }
  constexpr Duration operator-(Time o) const { return Duration(nanoseconds_ - o.nanoseconds_); }
  constexpr bool operator<(Time o) const { return nanoseconds_ < o.nanoseconds_; }
  constexpr bool operator<=(Time o) const { return nanoseconds_ <= o.nanoseconds_; }
  constexpr bool operator>(Time o) const { return nanoseconds_ > o.nanoseconds_; }
  constexpr bool operator>=(Time o) const { return nanoseconds_ >= o.nanoseconds_; }
  constexpr bool operator==(Time o) const { return nanoseconds_ == o.nanoseconds_; }
  constexpr bool operator!=(Time o) const { return nanoseconds_ != o.nanoseconds_; }

 private:
  int64_t nanoseconds_ = 0;
};

}  // namespace rtgnav
