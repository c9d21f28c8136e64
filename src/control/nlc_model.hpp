#pragma once
// Paper 004's reduced actuator model (Section 3.1, Appendix A), shared by `nlc` and `lsfi`: the
// load-pressure state equation (8) with f_pL, g_pL of eqs. (9)-(10) and, for a symmetric
// actuator, the pressure-force dynamics (11) with f_F = A_p f_pL (12), g_F = A_p g_pL (13).
//
// Chamber mapping. Paper 004 names the chambers b (bottom, grows with x_p: V_b + A_b x_p) and
// t (top: V_t - A_t x_p), with q_b into b for positive current and F_p = A_b p_b - A_t p_t
// (eq. 30). rigd's sim and signals name them A (grows with x: V_a0 + A_a x, filled P -> A for a
// positive command) and B. So b = A, t = B: p_L = p_b - p_t = pressure_a - pressure_b
// (ChannelSample::load_pressure_Pa) and F_p = A_p p_L. The internal leakage q_i = C_L (p_t - p_b)
// into b (eq. 25) is the sim's C_L (p_a - p_b) from A to B.
//
// Re-derivation of eqs. (6)-(10) (the extraction garbles them). With matched critically centred
// lands (C_v,i = C_v) and q_b = q_t, p_b + p_t = p_S + p_R, so p_b = (p_S + p_R + p_L)/2 and
// p_t = (p_S + p_R - p_L)/2 (eq. 7's "+ p_L" is a lost minus). For i > 0 eq. (2) gives
// q_b = C_v i sqrt(p_S - p_b) = C_v i sqrt((p_S - p_R - p_L)/2), for i < 0 q_b = C_v i
// sqrt((p_S - p_R + p_L)/2): q_b = q_t = C_v i sqrt((p_S - p_R)/2) sqrt(1 - sgn(i) p_L/(p_S -
// p_R)). Subtracting eq. (24) from eq. (23):
//   dp_L/dt = beta/V_b(x) (q_b - A_b v - C_L p_L) + beta/V_t(x) (q_t - A_t v - C_L p_L)
//           = f_pL + g_pL i,
//   f_pL = -beta v (A_b/V_b(x) + A_t/V_t(x)) - beta C_L p_L (1/V_b(x) + 1/V_t(x))     (9)
//   g_pL = beta C_v sqrt((p_S - p_R)/2) sqrt(1 - sgn(i) p_L/(p_S - p_R)) (1/V_b(x) + 1/V_t(x)) (10)
// with V_b(x) = V_b + A_p x, V_t(x) = V_t - A_p x.
//
// Units: the paper's input is the net coil current in mA and C_v is per mA (Table 1: 2.75
// cm^3/(s mA MPa^0.5)). rigd commands valve_V with +/-rated_V = full rated input, so one volt is
// rated_current_mA / rated_V milliamps and C_v [m^3/(s V sqrt(Pa))] = C_v,paper * 1e-6 / 1e3 *
// rated_current_mA / rated_V. The paper gives no rated current; rated_current_mA = 62 makes
// Table 1's C_v reproduce the valve's 19 L/min at 6.9 MPa rating (Q = C_v I_r sqrt(dp_r/2):
// 2.75 * 62.0 * sqrt(3.45) = 316.7 cm^3/s), i.e. the sim valve of config/rigs/paper004.yaml.

#include "control/valve_model.hpp"
#include "rig/config.hpp"

namespace rig::control {

struct NlcModel {
  double area_m2 = 0.0;              // A_p = A_b = A_t
  double volume_b_m3 = 0.0;          // V_b at x = 0 (our chamber A)
  double volume_t_m3 = 0.0;          // V_t at x = 0 (our chamber B)
  double bulk_modulus_Pa = 0.0;      // beta_e
  double leakage_m3_per_s_Pa = 0.0;  // C_L
  ValveModel valve;                  // C_v per volt, p_S, p_R; rated_V = the command's full scale
  double volts_per_mA = 0.0;         // rated_V / rated_current_mA

  // RT. 1/V_b(x) + 1/V_t(x), each volume floored at kMinVolumeFraction of its x = 0 value so a
  // position beyond the stroke (noise, a bad sensor) cannot divide by zero or flip a sign.
  [[nodiscard]] double inverse_volume_sum(double x_m) const noexcept;
  // RT. f_F of eq. (12), N/s, at x, v and p_L (Pa).
  [[nodiscard]] double f_force(double x_m, double v_mps, double load_Pa) const noexcept;
  // RT. g_F of eq. (13), N/s per V, for a net command of sign `direction` (+1, -1; 0 takes
  // the mean of both, i.e. p_L's influence drops out). 0 where the drop across the metering
  // lands vanishes (|p_L| >= p_S - p_R against the flow): no command can move the force there.
  [[nodiscard]] double g_force(double x_m, double load_Pa, double direction) const noexcept;

  static constexpr double kMinVolumeFraction = 0.05;
};

// Reads area_m2, volume_b_m3, volume_t_m3, bulk_modulus_Pa, leakage_m3_per_s_Pa,
// valve_coefficient_cm3_per_s_mA_sqrtMPa, rated_current_mA, rated_V (10), supply_Pa,
// return_Pa from the controller's map (no done(): the caller reads its own keys too).
NlcModel read_nlc_model(config::Reader& r);

}  // namespace rig::control
