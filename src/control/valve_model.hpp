#pragma once
// The nominal servovalve model the model-based controllers invert: a symmetric, critically lapped
// four-land valve on a symmetric cylinder. Each land passes q = K_v u sqrt(dp) (paper 004 eqs.
// (26)-(29) with zero laps), u the valve input in volts. With p_a + p_b = p_S + p_R (symmetric
// cylinder, matched lands) both chamber flows equal the load flow
//
//   Q_L = K_v u sqrt((p_S - p_R - sgn(u) P_L) / 2),       P_L = p_a - p_b,
//
// the sign-dependent square-root law of papers 000 and 001. K_v follows from the rated flow Q_r
// at the rated total valve drop dp_r (two lands in series, no load) at the rated input U_r:
// Q_r = K_v U_r sqrt(dp_r / 2).

#include "rig/config.hpp"

namespace rig::control {

struct ValveModel {
  double rated_V = 10.0;
  double kv = 0.0;  // m^3/s per V per sqrt(Pa), per land
  double supply_Pa = 0.0;
  double return_Pa = 0.0;

  // RT. Load flow at input u [V] against load pressure P_L [Pa], m^3/s.
  [[nodiscard]] double load_flow(double u_V, double load_Pa) const noexcept;
  // RT. The input that gives load flow q [m^3/s] against P_L: the exact inverse of load_flow
  // while the valve can deliver it. Where the drop across the metering lands vanishes (P_L
  // at or beyond p_S - p_R in the direction of q) no input can: the result is then the largest
  // input in that direction, +/- limit_V, and callers saturate to limit_V anyway.
  [[nodiscard]] double command_for_load_flow(double q_m3ps, double load_Pa,
                                             double limit_V) const noexcept;
  // RT. dQ_L/du at P_L for the given flow direction: the local flow gain, m^3/s per V.
  [[nodiscard]] double flow_gain(double direction, double load_Pa) const noexcept;
};

// Reads {rated_V: 10, rated_flow_L_per_min, rated_drop_Pa, supply_Pa, return_Pa: 1e5}.
ValveModel read_valve_model(config::Reader& r);

}  // namespace rig::control
