# Paper 000 (Zang et al., Symmetry 2021) sec. 4.3, Tables 4-5: 3000 N 1 Hz sine while the
# position cylinder (the far end) moves 0.006 m, 0.5 Hz; TVCRC with two DOs, without, and the
# paper's PI. Paper ordering: TVCRC with DOs < TVCRC without DOs < PI (PE and RMSE).
#
# PI: u_L = Kp e + KI sum(e) with Kp = 0.0012, KI = 0.03 (sec. 4.3), read as V/N and V/(N s)
# (the sum as the integral; read per sample it would be 30 V/(N s) and unstable). The rig's
# specimen stiffness (5e5 N/m, config/rigs/paper000.yaml) was chosen so that these gains work;
# no feed-forward, as in the paper (config/sim.yaml's default PID adds kff).
# TVCRC: the paper's experimental gains (kappa 435/426/375 with DOs, 420/421/365 without)
# ring on this rig (RMSE ~200 N: kappa2 ~ 420 1/s is past what the 120 Hz valve and the
# velocity estimate allow), so both TVCRC variants keep sec. 4.1's kappa 190/100/190. DOs at
# lambda1 = lambda2 = 5 ms as in the simulation cases; the paper's experimental 0.05 / 0.025 s
# halve the RMSE too (4.7 vs 10.1 N) but leave the peak error at the start-up transient equal
# to the run without DOs (16.0 vs 15.9 N), too slow to help there. Velocity filter 100 Hz for
# every variant (see paper000-case1.yaml). Far-end sign: our far-end position is on the
# piston's axis, F = k (x - x_far); the law maps the paper's x_p = -x_far (tvcrc_law.hpp).
scenario: "paper 000 experiment: 3000 N 1 Hz sine, far end 0.006 m 0.5 Hz sine"
rig: ../sim.yaml
duration_s: 10
set:
  - "channels.0.far_end={type: sine, amplitude: 0.006, frequency_Hz: 0.5}"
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
  - name: PI
    controller: {type: pid, kp: 0.0012, ki: 0.03}
