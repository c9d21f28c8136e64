# Paper 001 (APRISE, hydraulic load simulator), Table 1: Moog G761-3003 (19 L/min at 70 bar,
# >= 120 Hz), 904.78 mm^2 double-rod ram, 44 mm stroke, 30 kg load, 120 bar supply. The far end
# is the aircraft actuator, coupled through a stiff shaft joint and the force sensor.
#
# Values not in the paper, and why:
# - chamber volumes: ram area * half stroke (19.9 cm^3) + 15 cm^3 of manifold and valve ports
#   (valve close-coupled on the cylinder) = 3.5e-5 m^3 each.
# - bulk modulus 7e8 Pa: mineral oil with a little entrained air, the usual effective value.
# - coupling stiffness 2e7 N/m: "connected directly by a stiff structure" (sec. I); of the order
#   of the oil columns' own k_h, so the extraneous force of the motion disturbance is strong.
# - friction: Coulomb 50 N / breakaway 80 N (~5 % of the 10.9 kN stall force, servo seals).
#
# k_h = 7e8 * 2 * (9.0478e-4)^2 / 3.5e-5 = 3.27e7 N/m; omega_h = sqrt((3.27e7 + 2e7) / 30)
#   = 1326 rad/s = 211 Hz.
supply_Pa: 12.0e6
return_Pa: 1.0e5
valve:
  rated_V: 10.0
  bandwidth_Hz: 120.0
  damping: 0.7
  rated_flow_L_per_min: 19.0
  rated_drop_Pa: 7.0e6
cylinder:
  area_a_m2: 9.0478e-4
  area_b_m2: 9.0478e-4
  volume_a_m3: 3.5e-5
  volume_b_m3: 3.5e-5
  stroke_m: 0.044
  bulk_modulus_Pa: 7.0e8
  leakage_m3_per_s_Pa: 1.0e-13
mechanics:
  mass_kg: 30.0
  friction:
    viscous_Ns_per_m: 1000.0
    coulomb_N: 50.0
    static_N: 80.0
  specimen:
    stiffness_N_per_m: 2.0e7
    damping_Ns_per_m: 2000.0
