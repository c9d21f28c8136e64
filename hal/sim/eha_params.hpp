#pragma once
// Everything that describes one pump-controlled electro-hydraulic actuator (paper 002, Fig. 1):
// servo motor + drive, bidirectional fixed-displacement pump, check valves v1/v2 from a
// low-pressure reservoir, relief valves v3/v4, asymmetric cylinder, moving mass. The contents
// of a config/rigs/*.yaml EHA plant file (config/rigs/paper002.yaml).
//
// Naming: chamber A of CylinderParams is the head (H, cap) chamber, B the rod (R) chamber;
// +x extends the rod and grows H (paper 002 eq. (2): V_H = V01 + A_H y, V_R = V02 - A_R y).

#include "rig/config.hpp"
#include "sim/cylinder.hpp"
#include "sim/mechanics.hpp"
#include "sim/servo_drive_model.hpp"

namespace rig::sim {

struct PumpParams {
  double displacement_m3_per_rad = 0.0;  // D of eq. (4): cm^3/rev * 1e-6 / (2 pi)
  // k_leakage of eq. (4): cross-port leakage from the H to the R line, m^3/(s Pa).
  double leakage_m3_per_s_Pa = 0.0;
};

// v1 (H line) and v2 (R line), both from the reservoir at EhaParams::reservoir_Pa.
// Forward (supplement) flow once the reservoir exceeds the line by the cracking pressure:
//   Q = K max(P_res - P - P_crack, 0).
// Optionally with a shuttle (shuttle = true): a spool piloted by both lines connects the
// lower-pressure line to the reservoir both ways, opening
//   o = clamp((P_other - P) / shuttle_span, 0, 1),   Q = K o (P_res - P)
// (or the forward flow, whichever is larger): closed centre (both shut at equal pressures),
// the lower line fully open once the other exceeds it by shuttle_span.
// Paper 002 draws plain check valves; its asymmetric cylinder, though, sends (A_H - A_R) |v|
// more oil out of H on retraction than the pump takes, which with plain check valves only the
// relief v3 can pass (retraction at P_set). Real single-rod pump circuits discharge it through
// a shuttle or pilot-operated check valves. Pilot-operated checks (each opened by the other
// line, ratio 3) were tried first: at no load they fell into the circuit's known relaxation
// oscillation (v1 closes, the trapped H pressure pilots v2 open, which keeps v1 shut; ~8 Hz,
// +/-0.1 m/s around a 0.12 m/s retraction), so the rig file uses the shuttle, whose two paths
// are complementary. An open-centre shuttle with a 2 bar span oscillated too (at no load both
// lines sit within 1 bar and half the pump flow leaked to the reservoir); closed-centre with
// 0.5 bar runs smoothly. shuttle = false gives the paper's plain check valves.
struct CheckValveParams {
  double cracking_Pa = 2.0e4;
  double gain_m3_per_s_Pa = 0.0;
  bool shuttle = false;
  double shuttle_span_Pa = 5.0e4;
};

struct EhaParams {
  double reservoir_Pa = 0.0;  // absolute: charge pressure of the reservoir / accumulator
  PumpParams pump;
  CheckValveParams check_valves;
  // Cylinder A = H, B = R; internal leakage C_t (eq. (2)); relief = v3 / v4 (eq. (3)):
  // cracking_Pa = P_set, flow gain full_flow / override above it, into the reservoir.
  CylinderParams cylinder;
  // mass m of eq. (1), friction (viscous b + tanh-smoothed Coulomb/Stribeck, sim/mechanics.hpp),
  // end stops. The specimen stays zero: an EHA's load is its external force (EhaPlant).
  MechanicsParams mechanics;
  ServoDriveParams drive;
};

// Reads an EHA plant map: reservoir_Pa, pump {displacement_m3_per_rad, leakage_m3_per_s_Pa},
// check_valves {cracking_Pa, gain_m3_per_s_Pa, shuttle, shuttle_span_Pa}, cylinder {as
// read_cylinder; relief required}, mechanics {mass_kg, friction, end_stop}, drive {as
// read_servo_drive}. Fills the derived end-stop defaults and calls r.done().
EhaParams read_eha(config::Reader& r);

// Hydraulic natural frequency sqrt(k_h(x) / m) with the pump blocked, largest over the stroke
// (x = 0 and both ends), rad/s.
double natural_frequency_radps(const EhaParams& p) noexcept;
// Largest fixed RK4 step that resolves the fastest modes (0.05 rad per step on the fastest
// oscillatory one: hydraulic, end stop, speed loop; 0.5 on the fastest real one: leakage,
// check, shuttle and relief conductances into the smallest chamber over the stroke, friction
// smoothing, speed-loop proportional gain).
double suggested_step_s(const EhaParams& p) noexcept;

}  // namespace rig::sim
