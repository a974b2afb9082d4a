// The softplus power-limit penalty: finite everywhere, z > 0 exactly above the cap,
// derivative against central differences.
#include <gtest/gtest.h>

#include <cmath>

#include "rtgnav_power/smooth_penalty.hpp"

namespace {

TEST(SmoothPenalty, FiniteAtExtremesForSharpKappa) {
  for (double kappa : {0.01, 1.0, 10.0, 100.0}) {
    for (double z : {-50.0, 0.0, 50.0, 1000.0}) {
      const auto p = rtgnav::power::power_limit_penalty(200.0 + z, 200.0, 2.0, kappa);
      EXPECT_TRUE(std::isfinite(p.value)) << "z=" << z << " kappa=" << kappa;
      EXPECT_TRUE(std::isfinite(p.derivative)) << "z=" << z << " kappa=" << kappa;
      EXPECT_GE(p.value, 0.0);
      EXPECT_GE(p.derivative, 0.0);
    }
  }
  // Far above the cap SP(z) -> z: J = w z^2, dJ/dz = 2 w z.
  const auto far = rtgnav::power::power_limit_penalty(1200.0, 200.0, 2.0, 100.0);
  EXPECT_NEAR(far.value, 2.0 * 1000.0 * 1000.0, 1e-6);
  EXPECT_NEAR(far.derivative, 4.0 * 1000.0, 1e-9);
  // Far below it the penalty vanishes without underflow trouble.
  EXPECT_LT(rtgnav::power::power_limit_penalty(150.0, 200.0, 2.0, 100.0).value, 1e-300);
  // At the cap: SP(0) = ln 2 / kappa, sigma(0) = 1/2.
  const auto at = rtgnav::power::power_limit_penalty(200.0, 200.0, 1.0, 4.0);
  EXPECT_NEAR(at.value, std::pow(std::log(2.0) / 4.0, 2), 1e-15);
  EXPECT_NEAR(at.derivative, 2.0 * (std::log(2.0) / 4.0) * 0.5, 1e-15);
}

TEST(SmoothPenalty, DerivativeMatchesCentralDifferences) {
  for (double kappa : {0.1, 1.0, 5.0}) {
    for (double z = -5.0; z <= 5.0; z += 0.37) {
      const double h = 1e-6;
      const auto p = rtgnav::power::power_limit_penalty(200.0 + z, 200.0, 3.0, kappa);
      const double numeric = (rtgnav::power::power_limit_penalty(200.0 + z + h, 200.0, 3.0, kappa).value -
                              rtgnav::power::power_limit_penalty(200.0 + z - h, 200.0, 3.0, kappa).value) /
                             (2 * h);
      EXPECT_LT(std::abs(p.derivative - numeric) / std::max(1.0, std::abs(numeric)), 1e-6)
          << "z=" << z << " kappa=" << kappa;
    }
  }
}

TEST(SmoothPenalty, BadArgumentsAreErrors) {
  EXPECT_THROW(rtgnav::power::power_limit_penalty(NAN, 200.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(rtgnav::power::power_limit_penalty(100.0, 200.0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(rtgnav::power::power_limit_penalty(100.0, 200.0, -1.0, 1.0), std::invalid_argument);
}

}  // namespace
