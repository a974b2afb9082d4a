#include "rtgnav_nmpc/tracking_reference.hpp"

#include <algorithm>
#include <cmath>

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

}  // namespace rtgnav::nmpc
