// A short history of the sensor's pose, to place each cloud where the sensor was at the
// cloud's stamp: positions interpolated linearly, orientations by slerp.
#pragma once

#include <Eigen/Geometry>
#include <deque>
#include <optional>

namespace rtgnav::perception {

struct StampedPose {
  double time_s = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

class PoseHistory {
 public:
  explicit PoseHistory(double span_s = 2.0) : span_s_(span_s) {}
  // Poses arrive in time order; older ones beyond the span are forgotten.
  void add(const StampedPose& pose);
  // The pose at time_s: interpolated between neighbours, the newest if time_s is at most
  // `extrapolation_s` past it, nullopt if older than the history or too far ahead.
  std::optional<StampedPose> at(double time_s, double extrapolation_s = 0.1) const;
  bool empty() const { return poses_.empty(); }
  // Whether time_s is further than `extrapolation_s` past the newest pose, or there is none:
  // at() refuses it now, but a pose for it may still come.
  bool is_too_far_ahead(double time_s, double extrapolation_s = 0.1) const {
    return poses_.empty() || time_s - poses_.back().time_s > extrapolation_s;
  }

 private:
  double span_s_;
  std::deque<StampedPose> poses_;
};

}  // namespace rtgnav::perception
