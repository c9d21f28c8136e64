#pragma once
// Paper 001's design model of the load simulator's force loop, shared by aprise and arc/flc.
//
// Eqs. (1)-(4), with x1 = T the sensor force [N], u the valve input [V], y the motion of the
// loading actuator forced by the aircraft actuator [m], g = k_i K_q the flow gain [m^3/(s V)]:
//   theta1 x1' = u - theta2 x1 - theta3 y' - theta4 y'' - d                               (5)
//   theta1 = V_t / (4 A beta_e g)   [V s/N]     theta2 = K_t / (g A)             [V/N]
//   theta3 = K_t B / (g A) + A / g  [V/(m/s)]   theta4 = V_t B / (4 A beta_e g) [V/(m/s^2)]
// Written along the desired trajectory (eq. 6/11), every parameter multiplies a known signal of
// the trajectory only: the regressor
//   varphi = [x1d', x1d, yd', yd'']                                                     (16)
// and its derivative varphi' = [x1d'', x1d', yd'', yd'''] (the integral-form adaptation (18)
// needs it), built from r.target (x1d = T_d) and r.far_end (y_d = the prescribed far-end
// motion, analytic). Sign convention: the far end moves along the piston's axis and the sensor
// force is k (x_p - x_far) (config/rigs/paper001.yaml), so far-end motion +x unloads the
// specimen exactly as the paper's +y' draws flow A y' out of the load pressure in eq. (2):
// theta3 > 0 with y = far_end.
//
// Units. The paper's u is volts and its force newtons, the same as rigd's valve_V and force_N,
// so its gains and bounds carry over unscaled. On config/rigs/paper001.yaml: g = 4.13e-5
// m^3/(s V) at P_L = 0 (K_v = 3.167e-4 / (10 sqrt(3.5e6)), times sqrt(11.9e6 / 2)), hence
// theta1 = 7e-5 / (4 * 9.0478e-4 * 7e8 * 4.13e-5) = 6.7e-7, theta3 ~ A / g = 21.9,
// theta4 ~ theta1 * 1000 Ns/m = 6.7e-4, theta2 = (1e-13 + K_c) / (g A) ~ 3e-6: all inside the
// paper's bounds [0, 0, 10, 0] .. [2e-6, 4e-5, 52, 0.01]. The square-root valve law (g falls to
// 27 % at 10 kN against 12 MPa), the 30 kg load's inertia (theta1 m y''') and friction are
// not in (5): they are d, which only aprise's Fourier terms and RISE feedback address.

#include <Eigen/Core>

#include "rig/config.hpp"
#include "rig/signals.hpp"

namespace rig::control {

using Theta = Eigen::Vector4d;

[[nodiscard]] inline Theta varphi(const ChannelReference& r) noexcept {
  return {r.target.d1, r.target.value, r.far_end.d1, r.far_end.d2};
}
[[nodiscard]] inline Theta varphi_dot(const ChannelReference& r) noexcept {
  return {r.target.d2, r.target.d1, r.far_end.d2, r.far_end.d3};
}

// sgn with sgn(0) = 0 (see aprise.hpp on eq. (17)).
[[nodiscard]] inline double sgn(double x) noexcept {
  return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

// Reads a list of 4 numbers under `key` (theta1..theta4), with a default.
Theta read_theta(config::Reader& r, std::string_view key, config::Range range,
                 const Theta& fallback);

}  // namespace rig::control
