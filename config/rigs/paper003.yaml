# Paper 003 (Chen et al., Actuators 2024), Table 2: single-rod cylinder D = 0.348 m, d = 0.180 m,
# stroke L = 0.7 m, m = 300 kg, B = 2000 N s/m, K = 1e8 N/m (force sensor / specimen),
# beta = 6.9e8 Pa, C_ip = 2e-15 m^5/(N s), P_s = 21 MPa, servovalve 100 L/min (sec. 4).
#   A_a = pi/4 D^2 = 0.095115 m^2 (rodless), A_b = A_a - pi/4 d^2 = 0.069668 m^2 (rod side).
#
# Values not in the paper, and why:
# - rated drop 70 bar for the "maximum flow rate of 100 L/min" (the usual rating point).
# - V_10, V_20 (eq. 9): area * L/2 plus 2 L of hose and manifold per side:
#   V_a0 = 0.095115 * 0.35 + 2e-3 = 0.035290 m^3, V_b0 = 0.069668 * 0.35 + 2e-3 = 0.026384 m^3.
# - friction: Coulomb 2 kN / breakaway 3 kN (0.1 % of the 2 MN stall force, large seals).
# - 14 % rod-side area ratio means null pressures p_a = 8.9 MPa, p_b = 12.2 MPa at zero force.
#
# k_h = 6.9e8 (A_a^2 / V_a0 + A_b^2 / V_b0) = 3.04e8 N/m; omega_h = sqrt((3.04e8 + 1e8) / 300)
#   = 1160 rad/s = 185 Hz.
# Check of the large-load scenario (200 kN at 0.125 Hz, far end at 0.01 m/s): far-end flow
#   A_a * 0.01 = 57 L/min, force rate 200e3 * 0.785 / 1e8 * A_a = 9 L/min; the valve gives
#   100 * sqrt((21 - 0.1 - 2.1) / 7) = 164 L/min at that load.
supply_Pa: 21.0e6
return_Pa: 1.0e5
valve:
  rated_V: 10.0
  bandwidth_Hz: 80.0   # a 100 L/min two-stage valve is slower than a G761
  damping: 0.7
  rated_flow_L_per_min: 100.0
  rated_drop_Pa: 7.0e6
cylinder:
  area_a_m2: 0.095115
  area_b_m2: 0.069668
  volume_a_m3: 0.035290
  volume_b_m3: 0.026384
  stroke_m: 0.7
  bulk_modulus_Pa: 6.9e8
  leakage_m3_per_s_Pa: 2.0e-15
mechanics:
  mass_kg: 300.0
  friction:
    viscous_Ns_per_m: 2000.0
    coulomb_N: 2000.0
    static_N: 3000.0
  specimen:
    stiffness_N_per_m: 1.0e8
    damping_Ns_per_m: 1.0e4
