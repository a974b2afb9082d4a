// TrackingReference against the minimum-jerk line in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "rtgnav_nmpc/tracking_reference.hpp"

namespace {

using rtgnav::nmpc::SplineReference;

// Rest to rest from (0, 0) to (5, 0) in 10 s: x(t) = 5 (10 s^3 - 15 s^4 + 6 s^5), s = t / 10.
SplineReference straight_line() {
  rtgnav::planner::BoundaryState<3> from, to;
  to.position = {5.0, 0.0, 0.0};
  return SplineReference(rtgnav::planner::QuinticSpline<3>::minimum_jerk(from, to, {}, {10.0}));
}

double minimum_jerk_x(double t_s) {
  const double s = t_s / 10.0;
  return 5.0 * (10 * s * s * s - 15 * s * s * s * s + 6 * s * s * s * s * s);
}

TEST(TrackingReference, NearestTimeIsWhenTheLinePassesThePointAbeam) {
  const SplineReference reference = straight_line();
  for (double t_s : {2.0, 3.7, 5.0, 8.25}) {
    // 0.4 m to the side of where the reference is at t_s: nearest at t_s, to the 10 ms
    // sampling (no tolerance: the line passes at up to 0.94 m/s, 1 cm in 11 ms).
    const Eigen::Vector2d beside(minimum_jerk_x(t_s), 0.4);
    EXPECT_NEAR(rtgnav::nmpc::nearest_time(reference, beside, 0.0, 10.0, 0.01, 0.0), t_s, 0.01) << t_s;
  }
  // Outside the window: its nearest edge (no tolerance); with 1 cm, the last sample within
  // 1 cm of it: x(3.01) - x(3) = 0.0066 m, x(3.02) - x(3) = 0.0133 m.
  EXPECT_DOUBLE_EQ(rtgnav::nmpc::nearest_time(reference, {minimum_jerk_x(2.0), 0.0}, 3.0, 6.0, 0.01, 0.0), 3.0);
  EXPECT_NEAR(rtgnav::nmpc::nearest_time(reference, {minimum_jerk_x(2.0), 0.0}, 3.0, 6.0), 3.01, 1e-9);
  EXPECT_NEAR(rtgnav::nmpc::nearest_time(reference, {minimum_jerk_x(8.0), 0.0}, 3.0, 6.0), 6.0, 1e-9);
  // At rest at the end after 10 s: every later sample is as near, the last one is taken.
  EXPECT_NEAR(rtgnav::nmpc::nearest_time(reference, {5.0, 0.0}, 8.0, 12.0), 12.0, 1e-9);
  // At the start, the line setting off: within 1 cm of it until x(t) = 0.01 m, at t = 0.6031 s
  // (bisection on the closed form); the last sample within is 0.60 s.
  EXPECT_NEAR(rtgnav::nmpc::nearest_time(reference, {0.0, 0.0}, 0.0, 3.0), 0.60, 1e-9);
  EXPECT_NEAR(rtgnav::nmpc::nearest_time(reference, {0.0, 0.0}, 0.0, 3.0, 0.01, 0.0), 0.0, 1e-9);
}

// Out along x at 1 m/s and back: x(t) = 5 - |t - 5|; it passes beside (1, 0.3) at 1 s and 9 s.
class OutAndBack : public rtgnav::nmpc::TrackingReference {
 public:
  rtgnav::nmpc::ReferencePoint at(double t_s) const override {
    rtgnav::nmpc::ReferencePoint point;
    point.pose = {5.0 - std::abs(t_s - 5.0), 0.0, t_s < 5.0 ? 0.0 : M_PI};
    point.v_m_s = 1.0;
    return point;
  }
  double duration_s() const override { return 10.0; }
};

TEST(TrackingReference, NearestTimeIsTheFirstOfTwoPassesEquallyNearAndAnEmptyWindowItsStart) {
  const OutAndBack reference;
  EXPECT_NEAR(rtgnav::nmpc::nearest_time(reference, {1.0, 0.3}, 0.0, 10.0, 0.01, 0.0), 1.0, 1e-9);
  EXPECT_NEAR(rtgnav::nmpc::nearest_time(reference, {1.0, 0.3}, 5.0, 10.0, 0.01, 0.0), 9.0, 1e-9);
  // 1 cm of tolerance at 0.3 m beside: the run of samples within it ends 0.0787 m on, at 1.07 s.
  EXPECT_NEAR(rtgnav::nmpc::nearest_time(reference, {1.0, 0.3}, 0.0, 10.0), 1.07, 1e-9);
  EXPECT_EQ(rtgnav::nmpc::nearest_time(reference, {1.0, 0.3}, 4.0, 3.0), 4.0);
  EXPECT_EQ(rtgnav::nmpc::nearest_time(reference, {1.0, 0.3}, 0.0, 3.0, 0.0), 0.0);
}

}  // namespace
