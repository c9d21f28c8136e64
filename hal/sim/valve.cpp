#include "sim/valve.hpp"

#include <algorithm>
#include <cmath>

namespace rig::sim {

double orifice_flow(double k, double opening, double dp, double dp_t) noexcept {
  if (opening <= 0.0) return 0.0;
  return k * opening * dp / std::sqrt(std::sqrt(dp * dp + dp_t * dp_t));
}

ValveFlows valve_flows(const ValveParams& v, double spool, double pa, double pb, double supply,
                       double ret) noexcept {
  const double x = spool + v.null_offset;
  const double dpt = v.laminar_transition_Pa;
  // Eq. (26): S->A through land 1 opens with +x, A->R through land 2 with -x.
  const double qa = orifice_flow(v.k[0], x + v.lap[0], supply - pa, dpt) -
                    orifice_flow(v.k[1], -x + v.lap[1], pa - ret, dpt);
  // Eq. (27): B->R through land 3 opens with +x, S->B through land 4 with -x.
  const double qb = orifice_flow(v.k[2], x + v.lap[2], pb - ret, dpt) -
                    orifice_flow(v.k[3], -x + v.lap[3], supply - pb, dpt);
  return {qa, qb};
}

double land_coefficient(double rated_flow_m3ps, double rated_total_drop_Pa) noexcept {
  return rated_flow_m3ps / std::sqrt(0.5 * rated_total_drop_Pa);
}

ValveParams read_valve(config::Reader& r) {
  using config::Range;
  ValveParams v;
  v.rated_V = r.number("rated_V", Range::positive(), 10.0);
  v.bandwidth_Hz = r.number("bandwidth_Hz", Range::positive(), 120.0);
  v.damping = r.number("damping", Range::closed(0.05, 5.0), 0.7);
  const bool direct = r.has("coefficients_m3_per_s_sqrtPa");
  if (direct) {
    const auto k = r.numbers("coefficients_m3_per_s_sqrtPa", Range::positive(), 4, 4);
    if (k.size() == 4) std::copy(k.begin(), k.end(), v.k.begin());
    if (r.has("rated_flow_L_per_min") || r.has("rated_drop_Pa")) {
      r.error("coefficients_m3_per_s_sqrtPa",
              "give either the coefficients or rated_flow_L_per_min + rated_drop_Pa, not both");
    }
  } else {
    const double q = r.number("rated_flow_L_per_min", Range::positive()) / 60000.0;
    const double dp = r.number("rated_drop_Pa", Range::positive(), 70.0e5);
    v.k.fill(land_coefficient(q, dp));
  }
  const auto lap = r.numbers("laps", Range::closed(-0.5, 0.5), 4, 4, std::vector<double>(4, 0.0));
  if (lap.size() == 4) std::copy(lap.begin(), lap.end(), v.lap.begin());
  v.null_offset = r.number("null_offset", Range::closed(-0.5, 0.5), 0.0);
  v.laminar_transition_Pa = r.number("laminar_transition_Pa", Range::positive(), 1.0e4);
  r.done();
  return v;
}

}  // namespace rig::sim
