// The NMPC's prediction model: a unicycle in the projected frame, input (v, omega) held
// over each step dt and integrated exactly (no Euler error at any control rate):
//   x' + i y' = x + i y + v dt e^{i psi} w(omega dt),   psi' = psi + omega dt,
//   w(theta) = (e^{i theta} - 1) / (i theta)   (the chord of the arc; w(0) = 1).
// The displacement D = v dt e^{i psi} w(omega dt) has closed-form derivatives in
// (psi, v, omega):  D_psi = i D,  D_v = dt e^{i psi} w,  D_omega = v dt^2 e^{i psi} w',
//   D_psipsi = -D,  D_psiv = i D_v,  D_psiomega = i D_omega,  D_vv = 0,
//   D_vomega = dt^2 e^{i psi} w',  D_omegaomega = v dt^3 e^{i psi} w''.
// x and y enter linearly; psi' is linear in psi and omega.
#pragma once

#include <Eigen/Core>
#include <array>
#include <complex>

namespace rtgnav::nmpc {

// w(theta) and its first two derivatives (a series near 0, closed forms beyond).
struct Chord {
  std::complex<double> w, dw, ddw;
};
Chord chord(double theta);

struct UnicycleStep {
  Eigen::Vector3d next = Eigen::Vector3d::Zero();                      // (x, y, psi) after dt
  Eigen::Matrix<double, 2, 3> jacobian = Eigen::Matrix<double, 2, 3>::Zero();  // d(x', y') / d(psi, v, omega)
  std::array<Eigen::Matrix3d, 2> hessian{Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero()};  // of x', y' in (psi, v, omega)
};

// One step from pose (x, y, psi); derivatives only if asked.
UnicycleStep unicycle_step(const Eigen::Vector3d& pose, double v_m_s, double omega_rad_s, double dt_s,
                           bool with_derivatives = true);

}  // namespace rtgnav::nmpc
