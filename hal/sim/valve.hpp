#pragma once
// Four-land servovalve: second-order spool dynamics and the orifice flows of paper 004,
// Appendix A, eqs. (26)-(29), with lap u1..u4 and a null offset.

#include <array>

#include "rig/config.hpp"

namespace rig::sim {

struct ValveParams {
  double rated_V = 10.0;        // input giving full rated spool stroke
  double bandwidth_Hz = 120.0;  // spool natural frequency (the -3 dB point for damping 1/sqrt 2)
  double damping = 0.7;
  // Flow coefficient of each land, m^3/s per sqrt(Pa) at full opening (spool fraction 1):
  // Q_i = K_i * opening_i * sqrt(dp_i). Ports as eq. (26)-(27): 1 S->A, 2 A->R, 3 B->R, 4 S->B.
  std::array<double, 4> k{};
  // u1..u4 in fractions of rated stroke; > 0 underlap, < 0 overlap (paper 004 sign convention).
  std::array<double, 4> lap{};
  double null_offset = 0.0;  // spool position at zero input, fraction of rated stroke
  // Below this drop the square-root law blends into a laminar (linear) one, see orifice_flow().
  double laminar_transition_Pa = 1.0e4;
};

// Turbulent orifice flow K * opening * sgn(dp) sqrt|dp| for opening >= 0 (eq. 26's sg()), zero
// for a closed land. The square root has an infinite slope at dp = 0, which makes an explicit
// integrator unstable around equalised pressures; it is replaced by dp / (dp^2 + dp_t^2)^(1/4),
// which equals sgn(dp) sqrt|dp| to within (dp_t/dp)^2 / 4 (2e-6 relative at 35 bar for
// dp_t = 0.1 bar) and is linear with slope 1/sqrt(dp_t) near zero, as real orifices are.
double orifice_flow(double k, double opening, double dp, double dp_t) noexcept;

struct ValveFlows {
  double into_a = 0.0;    // m^3/s into chamber A (eq. 26's q_b: the bottom/cap side)
  double out_of_b = 0.0;  // m^3/s out of chamber B (eq. 27's q_t)
};

// Eqs. (26)-(27) at spool position `spool` (fraction of rated stroke, null offset not included).
ValveFlows valve_flows(const ValveParams& v, double spool, double pa, double pb, double supply,
                       double ret) noexcept;

// K of one land from a rated flow at a rated *total* valve drop (both metering lands in series,
// so dp_rated / 2 per land), e.g. G761: 19 L/min at 70 bar.
double land_coefficient(double rated_flow_m3ps, double rated_total_drop_Pa) noexcept;

// Keys: rated_V, bandwidth_Hz, damping, rated_flow_L_per_min + rated_drop_Pa, or
// coefficients_m3_per_s_sqrtPa: [K1, K2, K3, K4]; laps: [u1..u4]; null_offset;
// laminar_transition_Pa. Calls r.done().
ValveParams read_valve(config::Reader& r);

}  // namespace rig::sim
