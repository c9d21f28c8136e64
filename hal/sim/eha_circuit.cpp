#include "sim/eha_circuit.hpp"

#include <algorithm>

namespace rig::sim {

double pump_flow_m3ps(const PumpParams& p, double omega_radps, double ph_Pa,
                      double pr_Pa) noexcept {
  return p.displacement_m3_per_rad * omega_radps - p.leakage_m3_per_s_Pa * (ph_Pa - pr_Pa);
}

double pump_torque_Nm(const PumpParams& p, double ph_Pa, double pr_Pa) noexcept {
  return p.displacement_m3_per_rad * (ph_Pa - pr_Pa);
}

double check_valve_flow_m3ps(const CheckValveParams& v, double reservoir_Pa, double p_line_Pa,
                             double p_other_Pa) noexcept {
  const double dp = reservoir_Pa - p_line_Pa;
  const double forward = std::max(dp - v.cracking_Pa, 0.0);
  double piloted = 0.0;
  if (v.shuttle) {
    piloted = std::clamp((p_other_Pa - p_line_Pa) / v.shuttle_span_Pa, 0.0, 1.0) * dp;
  }
  // Both terms vanish at dp = 0, so the max is continuous; a line above the reservoir only
  // discharges through the shuttle (forward is 0, piloted < 0).
  return v.gain_m3_per_s_Pa * (dp >= 0.0 ? std::max(forward, piloted) : piloted);
}

double relief_flow_m3ps(const ReliefParams& r, double p_Pa) noexcept {
  if (p_Pa <= r.cracking_Pa || r.override_Pa <= 0.0) return 0.0;
  return r.full_flow_m3ps * (p_Pa - r.cracking_Pa) / r.override_Pa;
}

EhaFlows eha_flows(const EhaParams& p, double omega_radps, double ph_Pa, double pr_Pa) noexcept {
  const auto& c = p.cylinder;
  return {pump_flow_m3ps(p.pump, omega_radps, ph_Pa, pr_Pa),
          check_valve_flow_m3ps(p.check_valves, p.reservoir_Pa, ph_Pa, pr_Pa),
          check_valve_flow_m3ps(p.check_valves, p.reservoir_Pa, pr_Pa, ph_Pa),
          relief_flow_m3ps(c.relief, ph_Pa),
          relief_flow_m3ps(c.relief, pr_Pa),
          c.leakage_m3_per_s_Pa * (ph_Pa - pr_Pa)};
}

ChamberRates eha_chamber_rates(const EhaParams& p, double x_m, double v_mps, double omega_radps,
                               double ph_Pa, double pr_Pa) noexcept {
  const double q_pump = pump_flow_m3ps(p.pump, omega_radps, ph_Pa, pr_Pa);
  const double q_v1 = check_valve_flow_m3ps(p.check_valves, p.reservoir_Pa, ph_Pa, pr_Pa);
  const double q_v2 = check_valve_flow_m3ps(p.check_valves, p.reservoir_Pa, pr_Pa, ph_Pa);
  // chamber_rates adds C_t (P_H - P_R) and the reliefs v3/v4 itself.
  return chamber_rates(p.cylinder, x_m, v_mps, ph_Pa, pr_Pa, q_pump + q_v1, q_pump - q_v2, 0.0);
}

}  // namespace rig::sim
