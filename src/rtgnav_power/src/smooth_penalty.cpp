#include "rtgnav_power/smooth_penalty.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rtgnav::power {

double softplus(double z, double kappa) {
  const double x = kappa * z;
  // ln(1 + e^x) = x + ln(1 + e^-x) for x > 0: e^x never overflows.
  return (x > 0.0 ? x + std::log1p(std::exp(-x)) : std::log1p(std::exp(x))) / kappa;
}

double logistic(double x) {
  if (x >= 0.0) return 1.0 / (1.0 + std::exp(-x));
  const double e = std::exp(x);
  return e / (1.0 + e);
}

Penalty power_limit_penalty(double consumed_w, double limit_w, double weight, double kappa) {
  if (!(kappa > 0.0) || !std::isfinite(kappa)) {
    throw std::invalid_argument("power penalty: sharpness kappa=" + std::to_string(kappa) + " must be > 0");
  }
  if (!(weight >= 0.0) || !std::isfinite(weight)) {
    throw std::invalid_argument("power penalty: weight w_E=" + std::to_string(weight) + " must be >= 0");
  }
  const double z = consumed_w - limit_w;
  if (!std::isfinite(z)) {
    throw std::invalid_argument("power penalty: consumed_w=" + std::to_string(consumed_w) +
                                " and limit_w=" + std::to_string(limit_w) + " must be finite");
  }
  const double sp = softplus(z, kappa);
  return {weight * sp * sp, 2.0 * weight * sp * logistic(kappa * z)};
}

}  // namespace rtgnav::power
