#pragma once
// The EHA's hydraulic circuit (paper 002, Fig. 1): pump flow, valve flows and the two chamber
// pressure rates of eqs. (2)-(4).
//
// Eq. (4): Q_pump = D omega - k_leakage (P_H - P_R), delivered into the H line and drawn from
// the R line (Q_PH = -Q_PR = Q_pump); omega > 0 extends.
// Eq. (3): Q_H = Q_pump + Q_v1 - Q_v3, Q_R = -Q_pump + Q_v2 - Q_v4: inflows into each chamber.
// Eq. (2): P_H' = beta / (V01 + A_H y) (Q_H - A_H y' - C_t (P_H - P_R)),
//          P_R' = beta / (V02 - A_R y) (Q_R + A_R y' + C_t (P_H - P_R)).
// Eq. (7) as printed has -Q_v2 in P_R' (and (9) carries it on); substituting (3) into (2)
// gives +Q_v2: the check valve supplies oil into the rod chamber, raising its pressure. We use
// (2)-(3), i.e. every Q_v below is signed as an inflow into its chamber (v1, v2) or an outflow
// from it (v3, v4). The chamber law itself is sim/cylinder.hpp's chamber_rates() (the same
// eq. with a volume floor at the stroke ends and a cavitation floor); its relief is v3/v4.

#include "sim/cylinder.hpp"
#include "sim/eha_params.hpp"

namespace rig::sim {

struct EhaFlows {
  double pump_m3ps = 0.0;      // eq. (4), into H, out of R
  double v1_m3ps = 0.0;        // reservoir -> H (negative: H discharging through the shuttle)
  double v2_m3ps = 0.0;        // reservoir -> R
  double v3_m3ps = 0.0;        // relief H -> reservoir, >= 0
  double v4_m3ps = 0.0;        // relief R -> reservoir, >= 0
  double internal_m3ps = 0.0;  // past the piston, H -> R: C_t (P_H - P_R)
};

// Eq. (4).
double pump_flow_m3ps(const PumpParams& p, double omega_radps, double ph_Pa, double pr_Pa) noexcept;
// Torque the pressure difference puts on the pump shaft, opposing omega > 0: D (P_H - P_R)
// (ideal hydro-mechanical conversion; the drive's viscous term carries the losses).
double pump_torque_Nm(const PumpParams& p, double ph_Pa, double pr_Pa) noexcept;
// Flow from the reservoir into a line at p_line through its check valve (and shuttle, with
// the other line at p_other), see
// CheckValveParams.
double check_valve_flow_m3ps(const CheckValveParams& v, double reservoir_Pa, double p_line_Pa,
                             double p_other_Pa) noexcept;
// Relief flow out of a chamber at p: linear above cracking (the law cylinder.cpp applies).
double relief_flow_m3ps(const ReliefParams& r, double p_Pa) noexcept;

EhaFlows eha_flows(const EhaParams& p, double omega_radps, double ph_Pa, double pr_Pa) noexcept;

// Eq. (2) with (3)-(4): dP_H/dt, dP_R/dt (ChamberRates::dpa = H, dpb = R).
ChamberRates eha_chamber_rates(const EhaParams& p, double x_m, double v_mps, double omega_radps,
                               double ph_Pa, double pr_Pa) noexcept;

}  // namespace rig::sim
