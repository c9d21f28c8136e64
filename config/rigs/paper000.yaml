# Paper 000 (Zang et al., Symmetry 2021): electro-hydraulic force loading rig, Table 1 + Table 3.
# A double-rod force cylinder, Moog G762 servovalve, pushing through a force sensor against a
# position cylinder (the far end). All pressures absolute.
#
# Values not in the paper, and why:
# - rated_drop_Pa: Table 1 gives Q_r = 38 L/min and "P_r = 6 MPa"; Moog rates its G76x valves at
#   70 bar total drop, which we use (at 6 MPa the valve would be 8 % stronger; either way the
#   3000 N check below holds with a wide margin).
# - volumes: V_t = 0.38e-3 m^3 split evenly, 0.19e-3 m^3 per chamber at mid-stroke.
# - stroke: not given; +/-50 mm keeps V_a, V_b > 0.09e-3 m^3 at the ends.
# - specimen stiffness k_f: not given. 5e5 N/m (6 mm at 3000 N: a spring specimen plus the force
#   detector) is where the paper's own PI gains (Kp = 0.0012 V/N, KI = 0.03 V/(N s), sec. 4.3)
#   track the 1 Hz sine with a stability margin: in this model that PI starts to ring on the
#   hydraulic mode at k_f ~ 1e6 N/m (its crossover Kp K_q k_eff / A_p, K_q = 6.8e-5 m^3/s/V,
#   k_eff = k_f k_h / (k_f + k_h), grows with k_f, the lightly damped mode does not move);
#   at 5e5 it gives ~270 N peak error without noise, the paper's rig 564 N with it.
# - friction: Coulomb 100 N / breakaway 150 N (~1 % of the 15 kN stall force P_s A_p).
#
# Hydraulic stiffness at x = 0: k_h = beta (A^2/V_a + A^2/V_b) = 6.9e8 * 2 * 3.534e-6 / 1.9e-4
#   = 2.57e7 N/m; omega_h = sqrt((2.57e7 + 5e5) / 500) = 229 rad/s = 36.4 Hz.
#
# Check: 3000 N, 1 Hz sine is comfortably achievable.
#   P_L amplitude = 3000 / 1.88e-3 = 1.60 MPa (20 % of P_s).
#   Piston speed through the specimen: 3000 * 2 pi / 5e5 = 3.8e-2 m/s -> A v = 4.25 L/min;
#   oil compression V_t/(4 beta) dP_L/dt = 0.38e-3 / 2.76e9 * 1.0e7 = 0.08 L/min; total 4.3 L/min.
#   Valve at full opening against that load: 38 * sqrt((8.0 - 0.1 - 1.6) / 2 / 3.5) = 36 L/min,
#   so the sine needs 12 % of the spool stroke (1.2 V). With the paper's 6 mm, 0.5 Hz far-end
#   motion on top (1.9e-2 m/s -> 2.1 L/min more) it needs under 20 %.
supply_Pa: 8.0e6
return_Pa: 1.0e5
valve:
  rated_V: 10.0
  bandwidth_Hz: 120.0
  damping: 0.7
  rated_flow_L_per_min: 38.0
  rated_drop_Pa: 7.0e6
cylinder:
  area_a_m2: 1.88e-3
  area_b_m2: 1.88e-3
  volume_a_m3: 0.19e-3
  volume_b_m3: 0.19e-3
  stroke_m: 0.10
  bulk_modulus_Pa: 6.9e8
  leakage_m3_per_s_Pa: 4.6e-17   # Table 1's C_tl (negligible as printed)
mechanics:
  mass_kg: 500.0
  friction:
    viscous_Ns_per_m: 7500.0     # Table 1's B_p
    coulomb_N: 100.0
    static_N: 150.0
    stribeck_velocity_mps: 0.01
  specimen:
    stiffness_N_per_m: 5.0e5
    damping_Ns_per_m: 200.0      # a lightly damped specimen (zeta ~ 0.01 on its own)
