# Paper 000 (Zang et al., Symmetry 2021) sec. 4.1, case 1: constant disturbances.
# 3000 N 1 Hz sine on the paper 000 rig (../sim.yaml); d1 in N on the piston, d2 in Pa/s on P_L
# (hal/sim/plant.hpp explains the units). Table 2: the TVCRC with two DOs beats it without.
# Gains: kappa1 = 190, kappa2 = 100, kappa3 = 190 1/s as sec. 4.1. The DO time constants are
# lambda1 = lambda2 = 5 ms, not the paper's 1 ms and 1/700 s: on this rig those ring (RMSE
# ~180 N, with and without injected disturbances). A DO of bandwidth 1/lambda = 1000 rad/s
# feeds back, one sample later, whatever the model misses above that, and here the model
# misses the servovalve (120 Hz, zeta 0.7: 20-40 deg of lag at 700-1000 rad/s), the 1 ms
# sampling and the lag of the velocity estimate; paper 000's Simulink model had none of them
# (on its real rig, sec. 4.3, the paper itself used lambda1 = 0.05, lambda2 = 0.025). 5 ms is
# the fastest of {50, 10, 5, 1} ms that stays well damped here; 50 ms also works (case 1
# RMSE 4.6 N) but follows case 2's 2-4 Hz disturbances too slowly.
# Velocity estimate: the TVCRC's x2 is channel velocity_mps; the default 30 Hz filter lags
# 11 ms, which the DO reads as a disturbance of its own (with it, the DOs do not help case 3);
# 100 Hz for every variant of these scenarios (the sim's position signal is noise-free).
# Barrier: k_b(t) = (3000 + 300 cos t) sqrt(1 + (y_d / 1000 N)^2) N (src/control/barrier_bound.hpp);
# no shipped run reaches it (telemetry z1_over_kb, constraint_violated).
scenario: "paper 000 simulation case 1: constant d1 = 800 N, d2 = 5e7 Pa/s"
rig: ../sim.yaml
duration_s: 10
set:
  - "hal.sim.channels.0.disturbance={d1: {type: constant, value: 800}, d2: {type: constant, value: 5.0e7}}"
  - "channels.0.velocity_filter.cutoff_Hz=100"
variants:
  - name: TVCRC with DOs
    controller:
      type: tvcrc
      kappa1: 190
      kappa2: 100
      kappa3: 190
      lambda1: 0.005
      lambda2: 0.005
      model: {area_m2: 1.88e-3, total_volume_m3: 0.38e-3, bulk_modulus_Pa: 6.9e8, leakage_m3_per_s_Pa: 4.6e-17, mass_kg: 500, viscous_Ns_per_m: 7500, sensor_stiffness_N_per_m: 5.0e5}
      valve: {rated_flow_L_per_min: 38, rated_drop_Pa: 7.0e6, supply_Pa: 8.0e6, return_Pa: 1.0e5}
      barrier: {kc_N: 3000, kc_ripple_N: 300, kc_ripple_radps: 1, yd_scale_N: 1000}
  - name: TVCRC without DOs
    controller:
      type: tvcrc
      disturbance_observers: false
      kappa1: 190
      kappa2: 100
      kappa3: 190
      model: {area_m2: 1.88e-3, total_volume_m3: 0.38e-3, bulk_modulus_Pa: 6.9e8, leakage_m3_per_s_Pa: 4.6e-17, mass_kg: 500, viscous_Ns_per_m: 7500, sensor_stiffness_N_per_m: 5.0e5}
      valve: {rated_flow_L_per_min: 38, rated_drop_Pa: 7.0e6, supply_Pa: 8.0e6, return_Pa: 1.0e5}
      barrier: {kc_N: 3000, kc_ripple_N: 300, kc_ripple_radps: 1, yd_scale_N: 1000}
