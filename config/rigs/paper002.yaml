# Paper 002 (Ahn, Nam, Jin, IEEE/ASME TMech 19(3) 2014): pump-controlled EHA (Fig. 1), the
# position generator ("main EHA") of the two-EHA rig of sec. IV-A: Yuken intelligent hydraulic
# servo drive pack, AC servo motor on a Yaskawa SGDM-50ADA servopack, fixed-displacement
# bidirectional piston pump, check valves v1/v2, relief valves v3/v4, single-rod cylinder.
# Read by rig::sim::read_eha (hal/sim/eha_params.hpp). All pressures absolute.
#
# Table I ("setting parameters for the EHA system") did not survive the text extraction; the
# only number the text gives is the equivalent mass m = 50 kg (sec. IV-B). Everything else is
# chosen to be physically sound for the paper's case studies, derived below:
#   case 1: 100 mm, 0.05 Hz, F = 0      -> peak speed 100e-3 * 2 pi 0.05 = 0.031 m/s
#   case 2:  50 mm, 0.5 Hz,  F = 10 kN  -> peak speed  50e-3 * 2 pi 0.5  = 0.157 m/s
#   case 3:  50 mm, 0.05 Hz, F = 2.5 -> 11 -> 12 -> 8 kN
#
# Cylinder: bore 50 mm, rod 28 mm (an ISO 3320 pair): A_H = pi/4 0.050^2 = 1.9635e-3 m^2,
#   A_R = A_H - pi/4 0.028^2 = 1.3477e-3 m^2 (k_A = A_R / A_H = 0.686). 12 kN needs
#   12e3 / A_H = 6.1 MPa, under half of P_set.
# Stroke 300 mm (case 1 sweeps +/-100 mm about the centre, x = 0 at mid-stroke).
# V01, V02 (eq. (2), at x = 0): half the swept volume plus 0.1 L of pack manifold and hose per
#   side: V01 = 1.9635e-3 * 0.15 + 1e-4 = 3.945e-4 m^3, V02 = 1.3477e-3 * 0.15 + 1e-4 =
#   3.022e-4 m^3 (0.1 L left in each chamber at its stroke end).
# beta_e: 700 MPa, an effective value for mineral oil with hoses and some entrained air.
# Oil-column stiffness at x = 0: beta (A_H^2 / V01 + A_R^2 / V02) = 1.11e7 N/m,
#   omega_h = sqrt(1.11e7 / 50) = 470 rad/s (75 Hz).
# C_t (internal leakage, eq. (2)): 1e-13 m^3/(s Pa), 0.06 L/min at 10 MPa (a sound seal).
# Relief v3/v4: P_set = 14 MPa (the pack's working range; a 50 mm bore then stalls at 27 kN),
#   passing the pump's full 30 L/min at 10 % override (gain 3.6e-10 m^3/(s Pa)).
#
# Pump: D = 10 cm^3/rev = 1e-5 / (2 pi) = 1.5915e-6 m^3/rad. At the motor's 3000 rpm that is
#   30 L/min (0.25 m/s extending); case 2's 0.157 m/s needs A_H v / D = 194 rad/s (1850 rpm).
# k_leakage (eq. (4)): 95 % volumetric efficiency at 30 L/min and 14 MPa: 1.5 L/min / 14 MPa =
#   2.5e-5 / 1.4e7 = 1.8e-12 m^3/(s Pa).
#
# Reservoir / charge: a small pressurised tank at 3 bar abs. Check valves v1/v2: 0.2 bar
#   cracking, 12 L/min per bar (2e-9 m^3/(s Pa)): the largest supplement flow, (A_H - A_R) v
#   at 0.25 m/s = 9.2 L/min, then needs 0.77 bar, so a sucked chamber stays above 2 bar abs.
#   shuttle: true adds the shuttle that discharges the low-pressure line into the reservoir;
#   see CheckValveParams in hal/sim/eha_params.hpp for why (the paper's circuit cannot
#   retract its single-rod cylinder below P_set otherwise, and pilot-operated checks
#   oscillated at no load); closed centre, fully shifted at 0.5 bar difference.
#
# Mechanics: m = 50 kg (sec. IV-B). Friction not given: viscous 1500 N s/m (the hydraulic mode's
#   damping ratio from it alone is 1500 / (2 sqrt(1.11e7 * 50)) = 0.03), seal Coulomb 200 N,
#   breakaway 250 N (~1 % of the 27 kN stall force).
#
# Drive: SGDM-50ADA (5 kW servopack) runs the SGMGH-44A (4.4 kW, 1500 rpm rated, 3000 rpm max,
#   28.4 N m rated, 71.1 N m peak, rotor 67.5e-4 kg m^2, Sigma-II catalogue); + 1e-3 kg m^2 of
#   pump and coupling. Torque at P_set: D * 14 MPa = 22 N m, within the rated torque; the peak
#   torque accelerates the bare pump at (71.1 - 22) / 7.75e-3 = 6300 rad/s^2.
#   Speed loop: the servopack's defaults Pn100 Kv = 40 Hz, Pn101 Ti = 20 ms. Over-speed alarm
#   (A.51) at 1.1 x the maximum speed.
reservoir_Pa: 3.0e5
pump:
  displacement_m3_per_rad: 1.5915e-6
  leakage_m3_per_s_Pa: 1.8e-12
check_valves:
  cracking_Pa: 2.0e4
  gain_m3_per_s_Pa: 2.0e-9
  shuttle: true
  shuttle_span_Pa: 5.0e4
cylinder:
  area_a_m2: 1.9635e-3       # A_H, head
  area_b_m2: 1.3477e-3       # A_R, rod side
  volume_a_m3: 3.945e-4      # V01
  volume_b_m3: 3.022e-4      # V02
  stroke_m: 0.30
  bulk_modulus_Pa: 7.0e8
  leakage_m3_per_s_Pa: 1.0e-13   # C_t
  relief:                    # v3 / v4
    cracking_Pa: 1.4e7       # P_set
    override_Pa: 1.4e6
    full_flow_L_per_min: 30.0
mechanics:
  mass_kg: 50.0
  friction:
    viscous_Ns_per_m: 1500.0
    coulomb_N: 200.0
    static_N: 250.0
    stribeck_velocity_mps: 0.01
drive:
  inertia_kg_m2: 7.75e-3
  torque_limit_Nm: 71.1
  speed_limit_radps: 314.16    # 3000 rpm
  overspeed_radps: 345.6
  speed_loop_gain_Hz: 40.0
  integral_time_s: 0.02
