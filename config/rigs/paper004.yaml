# Paper 004 (near IO-linearising force control, IET CTA 2007), sec. 2 + Table 1: 5 gpm (19 L/min)
# two-stage servovalve close-coupled to a 10 kN, 102 mm-stroke symmetric actuator on a fatigue
# load frame. A_p = 5.08 cm^2, V_b = 40.48 cm^3, V_t = 34.42 cm^3 (at x = 0, incl. lines),
# m_p = 5.7 kg, beta_e = 850 MPa, C_L = 0.5 cm^3/(s MPa), p_S = 13.85 MPa, p_R = 0.101 MPa.
# Chamber A is the paper's bottom chamber b, B its top chamber t (eqs. 23-27).
#
# Values not in the paper, and why:
# - rated drop: US valves quoted in gpm are rated at 1000 psi = 6.9 MPa total drop.
#   (Table 1's C_v = 2.75 cm^3/(s mA MPa^0.5) is per mA of coil current, which the paper does
#   not give a rated value for, so the rated flow sets K instead.)
# - specimen 5e6 N/m, 300 N s/m: our choice; the paper's specimen is neoprene rubber (Section 4)
#   and gives no stiffness. It is SOFTER than the oil column (k_s = 0.42 k_h), and this is what
#   makes the NLC overshoot here (issue 3): the NLC cancels -k_h v in f_F (eq. 12), so with
#   F = k_s x that term is k_h/k_s = 2.4 x dF/dt, and the 30 Hz velocity estimate's ~10 ms lag
#   leaves a cancellation error of up to 1.3 x the reference's peak dF/dt (2 ms tanh step). The
#   unmodelled 100 Hz spool (the paper ignores spool dynamics) adds the rest: with k_s = 2e8
#   the NLC overshoots 20/46/98 % at k0 = 250/750/1500 with this valve, 2/2/0 % at 2 kHz.
#   The specimen mode (sqrt(k_s/m_p) = 149 Hz, zeta 0.056) rings the load cell on fast steps even
#   when F_p is tracked ideally (25 % vs 6 % in F_p, tau_s 2 ms; none at tau_s 5 ms).
# - friction: Coulomb 30 N / breakaway 45 N, viscous 300 N s/m (0.4 % of 7 kN stall force).
#
# k_h = 8.5e8 * (5.08e-4)^2 * (1/40.48e-6 + 1/34.42e-6) = 1.18e7 N/m;
#   omega_h = sqrt((1.18e7 + 5e6) / 5.7) = 1716 rad/s = 273 Hz.
supply_Pa: 13.85e6
return_Pa: 0.101e6
valve:
  rated_V: 10.0
  bandwidth_Hz: 100.0
  damping: 0.7
  rated_flow_L_per_min: 19.0
  rated_drop_Pa: 6.9e6
  laps: [0.0, 0.0, 0.0, 0.0]   # u1..u4: the paper neglects lap in Appendix B; set to study it
  null_offset: 0.0
cylinder:
  area_a_m2: 5.08e-4
  area_b_m2: 5.08e-4
  volume_a_m3: 40.48e-6
  volume_b_m3: 34.42e-6
  stroke_m: 0.102
  bulk_modulus_Pa: 8.5e8
  leakage_m3_per_s_Pa: 5.0e-13   # 0.5 cm^3/(s MPa)
mechanics:
  mass_kg: 5.7
  friction:
    viscous_Ns_per_m: 300.0
    coulomb_N: 30.0
    static_N: 45.0
  specimen:
    stiffness_N_per_m: 5.0e6
    damping_Ns_per_m: 300.0
