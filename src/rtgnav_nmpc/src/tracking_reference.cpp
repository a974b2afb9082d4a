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
  if (!(to_s > from_s) || !(step_s > 0)) return from_s;  // empty (or NaN) window
  const int samples = int(std::ceil((to_s - from_s) / step_s));
  std::vector<std::pair<double, double>> distances;  // (t, m)
  size_t nearest = 0;
  for (int i = 0; i <= samples; ++i) {
    const double t = std::min(from_s + i * step_s, to_s);
    distances.emplace_back(t, (reference.at(t).pose.head<2>() - position_m).norm());
    if (distances.back().second < distances[nearest].second) nearest = distances.size() - 1;
  }
  size_t last = nearest;
  while (last + 1 < distances.size() && distances[last + 1].second <= distances[nearest].second + tolerance_m) ++last;
  return distances[last].first;
}

}  // namespace rtgnav::nmpc
