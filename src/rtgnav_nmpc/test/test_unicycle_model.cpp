// The NMPC's prediction model against closed forms and its derivatives against central
// differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rtgnav_nmpc/unicycle_model.hpp"

using namespace rtgnav::nmpc;

namespace {

TEST(UnicycleModel, MatchesTheArcAndTheLineInClosedForm) {
  // A quarter circle of radius 1 from the origin heading +x ends at (1, 1) heading +y.
  const auto quarter = unicycle_step({0, 0, 0}, 1.0, 1.0, M_PI / 2);
  EXPECT_NEAR(quarter.next.x(), 1.0, 1e-12);
  EXPECT_NEAR(quarter.next.y(), 1.0, 1e-12);
  EXPECT_NEAR(quarter.next.z(), M_PI / 2, 1e-12);
  // Straight: 0.5 m/s for 2 s heading 30 deg.
  const auto line = unicycle_step({1, 2, M_PI / 6}, 0.5, 0.0, 2.0);
  EXPECT_NEAR(line.next.x(), 1 + std::cos(M_PI / 6), 1e-15);
  EXPECT_NEAR(line.next.y(), 2 + std::sin(M_PI / 6), 1e-15);
  // Small turn rates: the series and the closed form agree across the switch at 0.5.
  // (The closed form's reference loses digits to cancellation for tiny theta: from 1e-3.)
  for (double theta : {1e-3, 0.4999999, 0.5000001, 2.0}) {
    const double R = 0.7 / (theta / 0.1);  // v = 0.7, dt = 0.1, omega = theta / dt
    const auto step = unicycle_step({0, 0, 0.3}, 0.7, theta / 0.1, 0.1);
    EXPECT_NEAR(step.next.x(), R * (std::sin(0.3 + theta) - std::sin(0.3)), 1e-12) << theta;
    EXPECT_NEAR(step.next.y(), -R * (std::cos(0.3 + theta) - std::cos(0.3)), 1e-12) << theta;
  }
  for (double theta : {1e-9, 1e-6}) {  // nearly straight: the line, to first order in theta
    const auto step = unicycle_step({0, 0, 0.3}, 0.7, theta / 0.1, 0.1);
    EXPECT_NEAR(step.next.x(), 0.07 * std::cos(0.3 + theta / 2), 1e-13) << theta;
    EXPECT_NEAR(step.next.y(), 0.07 * std::sin(0.3 + theta / 2), 1e-13) << theta;
  }
  const Chord below = chord(0.5 - 1e-12), above = chord(0.5 + 1e-12);
  EXPECT_LT(std::abs(below.w - above.w), 1e-11);
  EXPECT_LT(std::abs(below.dw - above.dw), 1e-10);
  EXPECT_LT(std::abs(below.ddw - above.ddw), 1e-9);
}

TEST(UnicycleModel, DerivativesMatchCentralDifferences) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI), speed(-0.2, 1.0), rate(-1.0, 1.0);
  const double dt = 0.05, h = 1e-6;
  for (int trial = 0; trial < 200; ++trial) {
    // Include turn rates at zero and where dt * omega crosses the series boundary.
    const double omega = trial == 0 ? 0.0 : trial == 1 ? 0.5 / dt : rate(random) * (trial % 2 ? 1.0 : 20.0);
    const Eigen::Vector3d args(yaw(random), speed(random), omega);  // psi, v, omega
    auto next_xy = [&](const Eigen::Vector3d& a) {
      return Eigen::Vector2d(unicycle_step({0.3, -0.2, a[0]}, a[1], a[2], dt, false).next.head<2>());
    };
    auto jacobian = [&](const Eigen::Vector3d& a) { return unicycle_step({0.3, -0.2, a[0]}, a[1], a[2], dt).jacobian; };
    const UnicycleStep step = unicycle_step({0.3, -0.2, args[0]}, args[1], args[2], dt);
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d plus = args, minus = args;
      plus[j] += h;
      minus[j] -= h;
      const Eigen::Vector2d d = (next_xy(plus) - next_xy(minus)) / (2 * h);
      EXPECT_NEAR(step.jacobian(0, j), d.x(), 1e-8) << "trial " << trial << " d/d" << j;
      EXPECT_NEAR(step.jacobian(1, j), d.y(), 1e-8) << "trial " << trial << " d/d" << j;
      const Eigen::Matrix<double, 2, 3> dJ = (jacobian(plus) - jacobian(minus)) / (2 * h);
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(step.hessian[0](i, j), dJ(0, i), 1e-7) << "trial " << trial;
        EXPECT_NEAR(step.hessian[1](i, j), dJ(1, i), 1e-7) << "trial " << trial;
      }
    }
  }
}

}  // namespace
