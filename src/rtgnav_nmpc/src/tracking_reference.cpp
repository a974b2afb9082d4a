#include "rtgnav_nmpc/tracking_reference.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace rtgnav::nmpc {

ReferencePoint SplineReference::at(double t_s) const {
  ReferencePoint point;
  const double t = std::clamp(t_s, 0.0, spline_.duration());
  point.pose = spline_.position(t);
  if (t_s < 0.0 || t_s >= spline_.duration()) return point;  // at rest before and after
  const Eigen::Vector3d velocity = spline_.velocity(t);
  point.v_m_s = std::hypot(velocity.x(), velocity.y());  // forward driving: the planner keeps yaw along the motion
  point.omega_rad_s = velocity.z();
  return point;
}

double nearest_time(const TrackingReference& reference, const Eigen::Vector2d& position_m, double from_s, double to_s,
                    double step_s, double tolerance_m) {
  const int samples = std::max(0, int(std::ceil((to_s - from_s) / step_s)));
  std::vector<std::pair<double, double>> distances;  // (t, m)
  double nearest_m = INFINITY;
  for (int i = 0; i <= samples; ++i) {
    const double t = std::min(from_s + i * step_s, to_s);
    distances.emplace_back(t, (reference.at(t).pose.head<2>() - position_m).norm());
    nearest_m = std::min(nearest_m, distances.back().second);
  }
  for (auto it = distances.rbegin(); it != distances.rend(); ++it) {
    if (it->second <= nearest_m + tolerance_m) return it->first;
  }
  return from_s;  // NaN distances throughout
}

}  // namespace rtgnav::nmpc
