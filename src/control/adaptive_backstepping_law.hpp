#pragma once
// Paper 002's adaptive backstepping position law (Ahn, Nam, Jin, IEEE/ASME TMech 19(3) 2014,
// sec. III) evaluated at one instant, the adaptation rates (37) and the boundary conditions
// (39). Pure functions of the state, so tests can evaluate them anywhere.
//
// Model (7)-(9), x = [x1, x2, x3, x4] = [y, y', P_H, P_R] (valves v3/v4 closed, eq. (5)):
//   x34 = (A_H x3 - A_R x4) / m,  d = -F / m,  beta = A_H beta_e / m,  k_A = A_R / A_H,
//   kleak = k_leakage + C_t;   x1' = x2,  x2' = x34 + d,  g(x) x34' = h1(x) w + h2(x)     (22)
// Re-derived from (7): A_H x3'/m = beta/(V01 + A_H x1) (D w + Qv1 - kleak (x3 - x4) - A_H x2)
// and -A_R x4'/m = k_A beta/(V02 - A_R x1) (D w + Qv2 - kleak (x3 - x4) - A_R x2); over the
// common denominator g = (V01 + A_H x1)(V02 - A_R x1), and with k_A A_H = A_R,
//   h1 = beta D (V02 + k_A V01)      (the x1 terms cancel: beta D (k_A A_H - A_R) x1 = 0)
//   h2 = -a4 (x3 - x4) - a5 x2 + a6 x1 + a7 x1 x2 + a8                                   (25)
// with the parameters of (24), all confirmed by expanding (23):
//   a1 = V01 V02, a2 = V02 A_H - V01 A_R, a3 = beta (V02 + k_A V01), a4 = (V02 + k_A V01) kleak
//   beta, a5 = (V02 A_H + k_A V01 A_R) beta, a6 = (Qv2 - Qv1) A_R beta, a7 = beta A_R (A_H - A_R),
//   a8 = beta (V02 Qv1 + k_A V01 Qv2);   g = a1 + a2 x1 - A_H A_R x1^2.
// Fix: the extraction prints g = a1 + a2 x1 - A_H A_R x1 in (25) and g_bar = [1 x1 -A_H A_R x1]
// in (30); both lost the square: g_bar = [1, x1, -A_H A_R x1^2], a_g = [a1, a2, 1] (29)-(31),
// h1_bar = D, a_h1 = a3, h2_bar = [-(x3 - x4), -x2, x1, x1 x2, 1], a_h2 = [a4 .. a8].
//
// Scaling. (22) keeps its form when g, h1 and h2 are all divided by one positive constant; in
// SI, g ~ V01 V02 ~ 1e-7 m^6 and the paper's gains (k3 = 4 against a coefficient g) would make
// the z34 loop's rate k3 / g ~ 1e7 1/s. The estimates here are therefore the parameters of (24)
// divided by g0 = V01 V02 of the nominal model (AbModel::nominal_estimates): g / g0 ~ 1, and k3
// is a rate in 1/s. The paper does not state its units; with this scaling the section IV-B
// gains give closed-loop rates of 4 to 10 1/s. T_g, T_h1, T_h2 act on the scaled estimates.
//
// Step 1 (10)-(16): z1 = x1 - x1d, z1' = x2 - x1d', x2d = x1d' - k1 z1 (12), z2 = x2 - x2d
//   = z1' + k1 z1 (14), V1' = z1 z2 - k1 z1^2.
// Step 2 (17)-(21): z2' = x34 + d - x1d'' + k1 z1' (17); x34d = x1d'' - z1 - k1 z1' - k2 z2 -
// d_hat,
//   k2 = H / delta (18), z34 = x34 - x34d (19), so z2' = z34 - z1 - k2 z2 + (d - d_hat) and
//   V2' = -k1 z1^2 - k2 z2^2 + z2 (z34 + d - d_hat) (21). The paper has d_hat = 0 (d is only
//   bounded, |d| <= H); d_hat is this implementation's optional load compensation (the caller
//   passes -F_measured / m or 0). Without it a constant load leaves the steady error
//   z1 = d / (1 + k1 k2 + k1 / k3) (set every derivative in steps 1-3 to zero), -15 m for
//   10 kN on 50 kg with the IV-B gains in SI: the paper's H = 2.5 cannot be sup |F / m| in SI.
// Step 3 (22)-(33): V3 = g z34^2 / 2 (26), V3' = g' z34^2 / 2 + z34 (h1 w + h2 - g x34d') (27),
//   x34d' = x1d''' - k1 z1'' - z1' - k2 z2' (28), with z1'' = x34 + d_hat - x1d'' and
//   z2' = z1'' + k1 z1' evaluated at d = d_hat (the unknown d - d_hat is left to the robust term;
//   d_hat is held constant over the step). The control (32):
//     w  = (w1 + w2) / (a_h1_hat D)
//     w1 = a_g_hat . g_bar x34d' - (1/2) a_g_hat . g_bar' z34 - a_h2_hat . h2_bar
//     w2 = -z2 - k3 z34 - k4 H sign(z34)
//   Fix: the 1/2 of w1's second term is flattened onto separate lines in the extraction; it is
//   required, since with exact estimates it cancels g' z34^2 / 2 of (27) and V3' = z34 w2.
//   g_bar' = [0, x2, -2 A_H A_R x1 x2] (x1' = x2).
// Adaptation (34)-(37): with a_tilde = a - a_hat and a constant, Va' contains
//   a_g_tilde . (g_bar' z34^2 / 2 - z34 g_bar x34d' - Tg^-1 a_g_hat') and the like (35); zeroing
//   each bracket gives
//     a_g_hat'  = (1/2) Tg z34 (g_bar' z34 - 2 g_bar x34d')
//     a_h1_hat' = Th1 z34 h1_bar w,   a_h2_hat' = Th2 z34 h2_bar                              (37)
//   Fix: the extraction's (37) reads (g_bar z34 - 2 g_bar x34d'); the first g_bar is g_bar' (its
//   dot is lost), as (35) shows. w in a_h1_hat' is the command actually applied (saturated).
// Boundary conditions (39): an estimate below its bound is put back on it with zero rate. In
// discrete time: Euler step, then the component-wise max with the bound (adapt()). With the
// true value above the bound, a_tilde >= 0 on the bound and the zeroed inward-pointing rate u
// < 0 leaves a_tilde Tinv u <= 0 in (35), so (36) still holds.

#include <Eigen/Core>
#include <limits>

#include "rig/signals.hpp"

namespace rig::control {

using Vec3 = Eigen::Matrix<double, 3, 1>;
using Vec5 = Eigen::Matrix<double, 5, 1>;

// The adapted parameters, scaled by 1/g0: a_g = [a1, a2, 1] / g0, a_h1 = a3 / g0,
// a_h2 = [a4 .. a8] / g0. a_g's third component multiplies the known -A_H A_R x1^2 of g_bar
// and is 1 in (29); scaled, it is 1/g0 (not adapted with the paper's Tg = diag[1, 1e-2, 0]).
struct AbEstimates {
  Vec3 g = Vec3::Zero();
  double h1 = 0.0;
  Vec5 h2 = Vec5::Zero();
};

// The nominal EHA model the initial estimates come from (paper 002 eqs. (1)-(8)).
struct AbModel {
  double area_a_m2 = 1.9635e-3;   // A_H, head side
  double area_b_m2 = 1.3477e-3;   // A_R, rod side (annulus)
  double volume_a_m3 = 3.945e-4;  // V01
  double volume_b_m3 = 3.022e-4;  // V02
  double bulk_modulus_Pa = 7.0e8;
  double mass_kg = 50.0;                       // m (sec. IV-B)
  double leakage_m3_per_s_Pa = 1.9e-12;        // kleak = k_leakage + C_t (8)
  double displacement_m3_per_rad = 1.5915e-6;  // D
  double check_flow_a_m3ps = 0.0;              // Qv1, nominal
  double check_flow_b_m3ps = 0.0;              // Qv2, nominal

  // The eight parameters a1..a8 of (24), in SI (a1 in m^6 ...).
  [[nodiscard]] Eigen::Matrix<double, 8, 1> alpha() const noexcept;
  // g0 = V01 V02 (see the scaling note above).
  [[nodiscard]] double g0() const noexcept { return volume_a_m3 * volume_b_m3; }
  // The estimates at the nominal parameters: alpha() / g0 arranged as (29).
  [[nodiscard]] AbEstimates nominal_estimates() const noexcept;
};

enum class SignShape : unsigned char { sign, sat, tanh };

// RT. sign(z), or its smoothing over a boundary layer of half-width `width`: sat(z / width)
// (linear inside the layer, exact sign outside) or tanh(z / width). width > 0 for sat/tanh.
[[nodiscard]] double smooth_sign(double z, SignShape shape, double width) noexcept;

struct AbGains {
  double k1 = 10.0;    // 1/s (IV-B)
  double k3 = 4.0;     // 1/s on the scaled g (IV-B)
  double k4 = 5.0;     // (IV-B)
  double H = 2.5;      // sup |d - d_hat|, m/s^2 (IV-B gives 2.5 without a unit)
  double delta = 0.4;  // acceptable bound of |z2|, m/s (IV-B); k2 = H / delta
  SignShape sign_shape = SignShape::sat;
  double sign_width = 1.0;  // m/s^2, boundary layer of the smoothed sign(z34)
  // Adaptation gains, diagonal (IV-B): Tg = diag[1, 1e-2, 0], Th1 = 0.1,
  // Th2 = diag[0, 10, 1e-3, 1e-4, 1e-3].
  Vec3 Tg{1.0, 1e-2, 0.0};
  double Th1 = 0.1;
  Vec5 Th2{0.0, 10.0, 1e-3, 1e-4, 1e-3};

  [[nodiscard]] double k2() const noexcept { return H / delta; }
};

// Lower bounds of (38)-(39); -inf leaves a component unbounded.
struct AbBounds {
  Vec3 g_min = Vec3::Constant(-std::numeric_limits<double>::infinity());
  double h1_min = 0.0;
};

struct AbLawInput {
  double x1 = 0.0;     // position, m
  double x2 = 0.0;     // velocity, m/s
  double x3 = 0.0;     // P_H, Pa
  double x4 = 0.0;     // P_R, Pa
  Derivatives x1d;     // reference position and its first three derivatives
  double d_hat = 0.0;  // m/s^2, the known part of d = -F/m (0 in the paper)
};

struct AbLawTerms {
  double z1 = 0.0, z1_d = 0.0, x2d = 0.0, z2 = 0.0;
  double x34 = 0.0, x34d = 0.0, z34 = 0.0;
  double z1_dd = 0.0, z2_d = 0.0, x34d_d = 0.0;
  Vec3 g_bar = Vec3::Zero(), g_bar_d = Vec3::Zero();
  Vec5 h2_bar = Vec5::Zero();
  double g_hat = 0.0;  // a_g_hat . g_bar
  double omega1 = 0.0, omega2 = 0.0;
  double omega_radps = 0.0;  // (w1 + w2) / (a_h1_hat D), unsaturated
};

// RT. Steps 1-3 and the control (32) at the given state and estimates.
[[nodiscard]] AbLawTerms adaptive_backstepping_law(const AbModel& m, const AbGains& k,
                                                   const AbEstimates& est,
                                                   const AbLawInput& in) noexcept;

// RT. The rates (37) at the law's terms and the applied command.
[[nodiscard]] AbEstimates adaptation_rates(const AbModel& m, const AbGains& k, const AbLawTerms& t,
                                           double omega_applied) noexcept;

// RT. One Euler step of (37) over dt, then the boundary conditions (39).
[[nodiscard]] AbEstimates adapt(const AbEstimates& est, const AbEstimates& rates, double dt,
                                const AbBounds& bounds) noexcept;

}  // namespace rig::control
