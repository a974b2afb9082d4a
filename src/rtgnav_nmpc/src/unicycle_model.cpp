#include "rtgnav_nmpc/unicycle_model.hpp"

#include <cmath>

namespace rtgnav::nmpc {

Chord chord(double theta) {
  using namespace std::complex_literals;
  Chord c;
  if (std::abs(theta) < 0.5) {
    // w = sum_n (i theta)^n / (n+1)!; 18 terms leave < 1e-16 for |theta| < 0.5.
    std::complex<double> i_power = 1.0;  // i^n
    double factorial = 1.0;              // (n+1)!
    double power[20] = {1.0};            // theta^n (std::pow here was the NMPC's top cost)
    for (int n = 1; n < 20; ++n) power[n] = power[n - 1] * theta;
    for (int n = 0; n < 18; ++n) {
      factorial *= double(n + 1);
      const std::complex<double> a = i_power / factorial;  // coefficient of theta^n
      c.w += a * power[n];
      if (n >= 1) c.dw += a * double(n) * power[n - 1];
      if (n >= 2) c.ddw += a * double(n * (n - 1)) * power[n - 2];
      i_power *= 1i;
    }
    return c;
  }
  const std::complex<double> e = std::exp(1i * theta);
  c.w = (e - 1.0) / (1i * theta);
  c.dw = (e - c.w) / theta;
  c.ddw = (1i * e - 2.0 * c.dw) / theta;
  return c;
}

UnicycleStep unicycle_step(const Eigen::Vector3d& pose, double v, double omega, double dt, bool with_derivatives) {
  using namespace std::complex_literals;
  const Chord c = chord(omega * dt);
  const std::complex<double> heading = std::exp(1i * pose.z());
  const std::complex<double> D = v * dt * heading * c.w;
  UnicycleStep step;
  step.next = {pose.x() + D.real(), pose.y() + D.imag(), pose.z() + omega * dt};
  if (!with_derivatives) return step;
  const std::complex<double> D_v = dt * heading * c.w, D_w = v * dt * dt * heading * c.dw;
  const std::complex<double> first[3] = {1i * D, D_v, D_w};
  const std::complex<double> D_vw = dt * dt * heading * c.dw, D_ww = v * dt * dt * dt * heading * c.ddw;
  // Symmetric second derivatives in (psi, v, omega).
  const std::complex<double> second[3][3] = {{-D, 1i * D_v, 1i * D_w}, {1i * D_v, 0.0, D_vw}, {1i * D_w, D_vw, D_ww}};
  for (int j = 0; j < 3; ++j) {
    step.jacobian(0, j) = first[j].real();
    step.jacobian(1, j) = first[j].imag();
    for (int k = 0; k < 3; ++k) {
      step.hessian[0](j, k) = second[j][k].real();
      step.hessian[1](j, k) = second[j][k].imag();
    }
  }
  return step;
}

}  // namespace rtgnav::nmpc
