#pragma once
// Paper 003's adaptive NN backstepping law (Chen et al., Actuators 2024, sec. 3), re-derived
// from its model (eqs. (1)-(10)) because the extraction lost the minus signs, fraction bars and
// some subscripts of eqs. (19)-(36). Everything here is in the paper's units (sec. 4 gives bounds
// of 400 on a 200 "sin" force command and a 19.4 kN maximum error: kN): force in kN, mass in
// kN s^2/m (= t), stiffness in kN/m, damping in kN s/m, velocity in m/s; pressures enter the
// NN of step 3 in MPa. adaptive_nn.cpp converts from SI.
//
// Model (eq. (10), single rod, p1 = rodless = sim chamber A, p2 = rod side = chamber B, the
// far end x_R on the piston's axis as in the sim, F_s = K (x_L - x_R) eq. (2)):
//   x1' = K (x2 - x_R')                                    x1 = F_s (load cell)
//   x2' = (x3 - B x2 - x1 - F_f) / m                       x2 = x_L', eq. (1)
//   x3' = psi(u) u - f3                                    x3 = F_P = A1 p1 - A2 p2
//   f3  = beta (A1^2/V1 + A2^2/V2) x2 + beta C_ip (A1/V1 + A2/V2)(p1 - p2)   (+ d1, d2 terms)
//   psi(u) = beta K_v (A1 sqrt(dp1)/V1 + A2 sqrt(dp2)/V2),  dp1 = p_s - p1, dp2 = p2 - p_r for
//   u > 0; dp1 = p1 - p_r, dp2 = p_s - p2 for u < 0 (eqs. (4)-(6): one metering land per chamber,
//   K_v the per-land coefficient of control::ValveModel, m^3/s per V per sqrt(Pa)). The paper's
//   psi folds C_d w sqrt(2/rho) K_sv into one gain; K_v u is the same product with u in volts.
//   V1 = V10 + A1 x_L, V2 = V20 - A2 x_L (eq. (9)).
//
// Backstepping with z1 = x1 - y_d, z2 = x2 - alpha1, z3 = x3 - alpha2 and the BLF terms
// phi_i = z_i / (k_bi^2 - z_i^2) (symmetric_blf.hpp). Each NN_i = W_i^T sigma(V_i^T zbar_i)
// (nn_layer.hpp) absorbs what the known model terms below leave out, and
//   rho_i = |zbar_i W_i^T s_i'|_F^2 + |s_i' V_i^T zbar_i|^2 + 1 + 1/(2 a_i)
// is the robust term of eqs. (19)/(26)/(34): it dominates the NN's higher-order residue d_r
// (eqs. (42)-(44) by Young) and the approximation error delta_i (eq. (38), the 1/(2 a_i)).
//
// Which terms are "known". The paper leaves K x_R' (step 1), the force balance (step 2) and f3
// (step 3) to networks with ONE hidden neuron (section 4's W_hat(0) are scalars): such a network
// is a bounded step of height |W| ~ 1 kN, while K x_R' = 1e5 kN/m * 0.01 m/s = 1000 kN/s, the
// force balance is 200 kN and beta A1^2/V1 x2 ~ 1800 kN/s. No weight motion the laws allow
// (sigma-modification pulls W back to 0) can represent those, and the resulting law would not
// track at all. So we keep the model terms the paper itself writes (eq. (10), Table 2) in the
// laws and let the networks absorb the remainder (friction error, leakage, disturbances, and
// the parts of alpha1', alpha2' not computed), which is the role sec. 2 gives them:
//
//   (19)  alpha1 = x_R' + (-k1 z1 + y_d' + NN1 - phi1 rho1) / K
//   (26)  alpha2 = x1 + B x2 + F_f + m (alpha1'_c - k2 z2 + NN2 - nu1 (k_b2^2 - z2^2) z1
//                  - phi2 rho2),                       nu1 = K / (k_b1^2 - z1^2)
//   (34)  psi(u) u = f3 + alpha2'_c - k3 z3 + NN3 - nu2 (k_b3^2 - z3^2) z2 - phi3 rho3,
//                                                      nu2 = 1 / (m (k_b2^2 - z2^2))
// with alpha1'_c = x_R'' + y_d''/K and alpha2'_c = y_d' the feed-forward parts of the virtual
// laws' derivatives (analytic reference and far-end motion; the measured parts, which need a
// differentiated velocity, are what the paper gives the NNs). Check: with these laws
//   phi1 z1' = -k1 phi1 z1 + nu1 z1 z2 + phi1 (NN1 - N1*) - phi1^2 rho1
//   phi2 z2' = -k2 phi2 z2 - nu1 z1 z2 + nu2 z2 z3 + phi2 (NN2 - N2*) - phi2^2 rho2
//   phi3 z3' = -k3 phi3 z3 - nu2 z2 z3 + phi3 (NN3 - N3*) - phi3^2 rho3
// so the cross terms cancel in V_3' (the nu_i of eqs. (26), (34)), leaving eq. (45)'s form with
// eta_1 = k1 (not K k1: our k1 multiplies z1 in kN/s directly), eta_2 = k2, eta_3 = k3.
// `coupling` (1 = the derivation) scales both nu_i terms. With sec. 4's bounds the exact
// cancellation in step 3, nu2 (k_b3^2 - z3^2) z2 ~ z2 k_b3^2 / (m k_b2^2), is a feedback of
// 2.1e6 kN/s per m/s of velocity error (k_b3 = 400 kN against k_b2 = 0.5 m/s): 7000 times
// the oil column's own k_h = 3e5 kN/m. Through the 80 Hz valve and the 30 Hz velocity estimate
// that limit-cycles at ~70 Hz with the valve rail to rail. Large-load RMSE with k = [100, 300,
// 400]: coupling 1: 5.8 kN, 0.3: 661 N, 0.1: 702 N, 0: 1.3 kN. The BLF proof needs the exact
// cancellation only to make V_3' sign-definite; a fraction of it is damping on z2, which is why 0.1
// beats 0.
//
// NN inputs (sec. 3; section 4's V_hat(0) have 2, 7 and 9 rows for 2, 6 and 8 listed inputs,
// so zbar_2 and zbar_3 carry a trailing bias input 1, Lewis' convention, and zbar_1 none):
//   zbar1 = [x_R', y_d']
//   zbar2 = [x_R, y_d, y_d', x2, x1, F_f, 1]
//   zbar3 = [x_R, y_d, y_d', y_d'', x2, x1, p2, p1, 1]

#include <array>

#include "control/nn_layer.hpp"
#include "control/symmetric_blf.hpp"
#include "control/valve_model.hpp"
#include "rig/signals.hpp"

namespace rig::control {

using Nn1 = NnLayer<2, 1>;
using Nn2 = NnLayer<7, 1>;
using Nn3 = NnLayer<9, 1>;

struct AdaptiveNnModel {     // paper units (see above)
  double area_a_m2 = 0.0;    // A1, rodless (sim chamber A)
  double area_b_m2 = 0.0;    // A2, rod side
  double volume_a_m3 = 0.0;  // V10
  double volume_b_m3 = 0.0;  // V20
  double bulk_modulus_Pa = 0.0;
  double leakage_m3_per_s_Pa = 0.0;
  double mass = 0.0;       // kN s^2/m
  double viscous = 0.0;    // kN s/m
  double stiffness = 0.0;  // kN/m
  double coulomb = 0.0;    // kN, nominal friction F_f = coulomb tanh(x2 / smoothing)
  double smoothing_mps = 1e-3;
  double force_unit_N = 1000.0;   // N per paper force unit
  double pressure_unit_Pa = 1e6;  // Pa per NN pressure input unit
  double coupling = 1.0;          // scale on the nu_i cross-term cancellations (see above)
};

struct AdaptiveNnStepGains {
  double k = 1.0;           // k_i
  double o = 0.0;           // o_i, W leak
  double gamma = 0.0;       // gamma_i, V leak
  double a = 1.0;           // a_i, Young's constant of eq. (38)
  double f_gain = 1.0;      // F_i = f_gain I
  double gamma_gain = 1.0;  // Gamma_i = gamma_gain I
};

struct AdaptiveNnNets {
  Nn1 nn1;
  Nn2 nn2;
  Nn3 nn3;
  [[nodiscard]] bool finite() const noexcept {
    return nn1.finite() && nn2.finite() && nn3.finite();
  }
};

struct AdaptiveNnLawInput {             // paper units
  double x1 = 0.0, x2 = 0.0, x3 = 0.0;  // F_s [kN], x_L' [m/s], F_P [kN]
  double position_m = 0.0;              // x_L
  double p1_Pa = 0.0, p2_Pa = 0.0;      // rodless, rod side
  Derivatives yd;                       // force reference [kN, kN/s, ...]
  Derivatives far;                      // x_R [m, m/s, ...]
  double kb1 = 1.0, kb2 = 1.0, kb3 = 1.0;
};

struct AdaptiveNnLawTerms {
  double z1 = 0.0, z2 = 0.0, z3 = 0.0;
  double phi1 = 0.0, phi2 = 0.0, phi3 = 0.0;
  double alpha1 = 0.0, alpha2 = 0.0;
  double nn1 = 0.0, nn2 = 0.0, nn3 = 0.0;
  double friction = 0.0;  // F_f [kN]
  double f3 = 0.0;
  double rate_demand = 0.0;  // psi(u) u [kN/s]
  double psi = 0.0;          // kN/(s V) in the direction of rate_demand
  double u_V = 0.0;          // before the output limit
  bool at_barrier = false;   // some |z_i| >= k_bi
  Nn1::Input zbar1;
  Nn2::Input zbar2;
  Nn3::Input zbar3;
  Nn1::Rates rates1;
  Nn2::Rates rates2;
  Nn3::Rates rates3;
};

// RT. The law above at one state; pure (the nets are read, not changed).
[[nodiscard]] AdaptiveNnLawTerms adaptive_nn_law(const AdaptiveNnModel& m, const ValveModel& valve,
                                                 const std::array<AdaptiveNnStepGains, 3>& g,
                                                 const AdaptiveNnNets& nets,
                                                 const AdaptiveNnLawInput& in) noexcept;

// psi(u) of the model above for the sign of u, kN/(s V); a drop that vanished counts as 1 kPa.
[[nodiscard]] double adaptive_nn_psi(const AdaptiveNnModel& m, const ValveModel& valve,
                                     double direction, double position_m, double p1_Pa,
                                     double p2_Pa) noexcept;

}  // namespace rig::control
