// What the NMPC tracks: a trajectory in time, as reference poses X_ref = (x, y, psi) and
// inputs U_ref = (v = sqrt(xdot^2 + ydot^2), omega = psidot) (paper IV).
#pragma once

#include <Eigen/Core>

#include "rtgnav_planner/quintic_spline.hpp"

namespace rtgnav::nmpc {

struct ReferencePoint {
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();  // x, y, psi (unwrapped as the source has it)
  double v_m_s = 0, omega_rad_s = 0;               // projected speed and yaw rate
};

class TrackingReference {
 public:
  virtual ~TrackingReference() = default;
  // t from the reference's start; before 0 the start, after duration_s() at rest at the end.
  virtual ReferencePoint at(double t_s) const = 0;
  virtual double duration_s() const = 0;
};

// A planner trajectory (rtgnav_planner's QuinticSpline<3>, waits included).
class SplineReference : public TrackingReference {
 public:
  explicit SplineReference(planner::QuinticSpline<3> spline) : spline_(std::move(spline)) {}
  ReferencePoint at(double t_s) const override;
  double duration_s() const override { return spline_.duration(); }

 private:
  planner::QuinticSpline<3> spline_;
};

// The time in [from_s, to_s] at which the reference passes nearest `position_m` (x, y),
// sampled every step_s: the nearest sample, or the last one after it in the run of samples
// within tolerance_m of it (the end of a wait; a rover at the start of a trajectory that is
// only setting off): where a rover that was on its own for a while is on its reference. A
// later pass near the same place (a loop) is not taken. from_s for an empty window.
double nearest_time(const TrackingReference& reference, const Eigen::Vector2d& position_m, double from_s, double to_s,
                    double step_s = 0.01, double tolerance_m = 0.01);

}  // namespace rtgnav::nmpc
