#include "rtgnav_perception/pose_history.hpp"

#include <algorithm>

namespace rtgnav::perception {

void PoseHistory::add(const StampedPose& pose) {
  if (!poses_.empty() && pose.time_s <= poses_.back().time_s) return;  // out of order: keep the history monotone
  poses_.push_back(pose);
  while (poses_.size() > 2 && poses_.front().time_s < pose.time_s - span_s_) poses_.pop_front();
}

std::optional<StampedPose> PoseHistory::at(double time_s, double extrapolation_s) const {
  if (is_too_far_ahead(time_s, extrapolation_s) || time_s < poses_.front().time_s) return std::nullopt;
  if (time_s >= poses_.back().time_s) return poses_.back();
  const auto after = std::upper_bound(poses_.begin(), poses_.end(), time_s,
                                      [](double t, const StampedPose& p) { return t < p.time_s; });
  const auto before = std::prev(after);
  const double fraction = (time_s - before->time_s) / (after->time_s - before->time_s);
  StampedPose pose;
  pose.time_s = time_s;
  pose.position = before->position + fraction * (after->position - before->position);
  pose.orientation = before->orientation.slerp(fraction, after->orientation);
  return pose;
}

}  // namespace rtgnav::perception
