#pragma once
// Paper 000's backstepping law (Zang et al., Symmetry 2021, sec. 3.2) evaluated at one instant:
// virtual laws alpha_1 (eq. 24), alpha_2 (eq. 35), their derivatives, and the load flow Q_L of
// the control law (eq. 46). A pure function of the state so that tests can evaluate it anywhere.
//
// Model (eq. 5), x = [x1, x2, x3] = [F_L, piston velocity, P_L]:
//   x1' = g1 x2 + f1              g1 = k_f,  f1 = k_f xp_dot
//   x2' = g2 x3 + f2 + d1         g2 = A_p / m_p,  f2 = -(B_p / m_p) x2 - x1 / m_p
//   x3' = g3 Q_L + f3 + d2        g3 = 4 beta_e / V_t,  f3 = -(4 beta_e / V_t)(A_p x2 + C_tl x3)
// d1 is an acceleration (m/s^2) here, as in the paper; the sim's d1 hook is a force (N), so
// d1_model = d1_sim / m_p (see hal/sim/plant.hpp).
//
// Far end. The paper writes F_L = k_f (x_f + x_p): its x_p is measured against the piston's
// axis. Our sim and HAL measure both on one axis, F = k_s (x - x_far) (hal/sim/mechanics), so
// x_p = -x_far and f1 = -k_f xfar_dot, f1' = -k_f xfar_ddot, f1'' = -k_f xfar''' (the analytic
// far-end motion the loop commands, ChannelReference::far_end).
//
// Derivation (the paper's alpha_1_dot, alpha_1_ddot and alpha_2_dot, eqs. (29)-(44), are
// garbled in the extraction; this is exact differentiation of the closed forms). Notation:
// rho = kb'/kb, gamma = kappa1 - rho, xi = z1 / kb, and for a quantity q, q_c is its "certain"
// part (computable from measurements and the estimates d1_hat, d2_hat) and q_u = q - q_c the
// part that carries the estimation error d1_tilde = d1_hat - d1 (eq. 8).
//
//  Step 1. z1 = x1 - y_d. With (kb kappa1 - kb') xi = gamma z1, eq. (24) reads
//    alpha1     = (y_d' - f1 - gamma z1) / g1
//    z1'        = g1 x2 + f1 - y_d'                                   (no disturbance: certain)
//    alpha1'    = (y_d'' - f1' - gamma z1' + rho' z1) / g1,  rho' = kb''/kb - rho^2  (eq. 30)
//  alpha1' contains x2 (through z1') but no disturbance, so it is certain. Differentiating once
//  more, with x2' = g2 x3 + f2 + d1_hat - d1_tilde:
//    z1''_c     = g1 (g2 x3 + f2 + d1_hat) + f1' - y_d'',   z1'' = z1''_c - g1 d1_tilde
//    alpha1''_c = (y_d''' - f1'' - gamma z1''_c + 2 rho' z1' + rho'' z1) / g1
//    alpha1''_u = gamma d1_tilde = (kappa1 - kb'/kb) d1_tilde                       (eq. 33)
//    rho''      = kb'''/kb - 3 rho kb''/kb + 2 rho^3
//  Step 2. z2 = x2 - alpha1; the barrier coupling term of eq. (35) is
//    h          = xi / (kb (1 - xi^2)) = z1 / (kb^2 - z1^2)
//    alpha2     = (-f2 - kappa2 z2 - d1_hat + alpha1' - g1 h) / g2                  (eq. 35)
//    h'         = (z1' (kb^2 + z1^2) - 2 z1 kb kb') / (kb^2 - z1^2)^2                (certain)
//    f2'_c      = -(B_p/m_p)(g2 x3 + f2 + d1_hat) - (g1 x2 + f1) / m_p,  f2'_u = (B_p/m_p) d1_tilde
//    z2'_c      = g2 x3 + f2 + d1_hat - alpha1',                          z2'_u = -d1_tilde
//    d1_hat'    = -d1_tilde / lambda1 (eq. 51): unknown (it needs x2'), so uncertain
//    alpha2'_c  = (-f2'_c - kappa2 z2'_c + alpha1''_c - g1 h') / g2                  (eq. 43)
//    alpha2'_u  = delta d1_tilde,  delta = (kappa1 - kb'/kb + kappa2 + 1/lambda1 - B_p/m_p) / g2
//  (eq. 44; the paper's delta of eq. (53) has the same kappa1 - kb'/kb and kappa2 terms.)
//  Step 3. z3 = x3 - alpha2 and eq. (46):
//    Q_L        = (-f3 - kappa3 z3 - d2_hat + alpha2'_c - g2 z2) / g3
//  which makes V3' = -kappa1 xi^2/(1 - xi^2) - kappa2 z2^2 - kappa3 z3^2 + (terms in d_tilde)
//  (eq. 47). Without the DOs, d1_hat = d2_hat = 0 and the same formulas apply.
//
// Near the barrier (|z1| >= kXiMax kb) h is singular. h is then held at its value at
// |z1| = kXiMax kb (the largest coupling it ever applies), h' = 0, and at_barrier is set; the
// controller latches that as a constraint violation.

#include "rig/signals.hpp"

namespace rig::control {

// The nominal model the law is designed on (paper 000 Table 1 plus the sensor stiffness k_f).
struct TvcrcModel {
  double area_m2 = 1.88e-3;               // A_p
  double total_volume_m3 = 0.38e-3;       // V_t
  double bulk_modulus_Pa = 6.9e8;         // beta_e
  double leakage_m3_per_s_Pa = 0.0;       // C_tl
  double mass_kg = 500.0;                 // m_p
  double viscous_Ns_per_m = 7500.0;       // B_p
  double sensor_stiffness_N_per_m = 5e5;  // k_f

  [[nodiscard]] double g1() const noexcept { return sensor_stiffness_N_per_m; }
  [[nodiscard]] double g2() const noexcept { return area_m2 / mass_kg; }
  [[nodiscard]] double g3() const noexcept { return 4.0 * bulk_modulus_Pa / total_volume_m3; }
};

struct TvcrcGains {
  double kappa1 = 190.0;  // 1/s
  double kappa2 = 100.0;  // 1/s
  double kappa3 = 190.0;  // 1/s
};

// Everything the law reads at one instant.
struct TvcrcLawInput {
  double x1 = 0.0;      // F_L, N
  double x2 = 0.0;      // piston velocity, m/s
  double x3 = 0.0;      // P_L, Pa
  Derivatives yd;       // force reference and its derivatives
  Derivatives far;      // far-end position (our axis) and its derivatives
  Derivatives kb;       // barrier bound and its derivatives
  double d1_hat = 0.0;  // m/s^2
  double d2_hat = 0.0;  // Pa/s
};

struct TvcrcLawTerms {
  double z1 = 0.0, xi = 0.0;
  double alpha1 = 0.0, alpha1_d = 0.0, alpha1_dd_c = 0.0;
  double z2 = 0.0, h = 0.0, h_d = 0.0;
  double alpha2 = 0.0, alpha2_d_c = 0.0;
  double z3 = 0.0;
  double load_flow_m3ps = 0.0;  // Q_L of eq. (46)
  bool at_barrier = false;      // |z1| >= kb: h was clamped
};

// |xi| at which the barrier term is held when the error reaches the bound.
inline constexpr double kXiMax = 0.99;

// RT. The law of eqs. (24), (35), (46) and their derivatives (see the derivation above).
[[nodiscard]] TvcrcLawTerms tvcrc_law(const TvcrcModel& m, const TvcrcGains& k,
                                      const TvcrcLawInput& in) noexcept;

}  // namespace rig::control
