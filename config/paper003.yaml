# Paper 003 (Chen et al., Actuators 2024): adaptive NN backstepping force control with symmetric
# time-varying barrier Lyapunov functions, on the single-rod rig of config/rigs/paper003.yaml
# (Table 2).   rigd run --config config/paper003.yaml
# Default job: sec. 4.1's large-load case, F_s = 200 sin(0.25 pi t) kN while the testing system
# (the far end) moves at 0.01 m/s, under the adaptive NN with sec. 4.1's parameters. The paper
# does not say where in the 0.7 m stroke the test starts; we start at x = -0.25 m so the far-end
# ramp (0.01 m/s, -0.25 m at 0 s to +0.15 m at 40 s) stays 0.1 m clear of the end stops. 32 s =
# 4 periods of the 8 s force command; the indexes are over the last 3. The fade is 10 s because
# it also returns the far end to 0 (from +0.07 m): a 0.5 s fade would drag it back at 0.2 m/s,
# beyond what the 100 L/min valve can follow (the force then overshoots the 400 kN limit).
rig: paper 003 load simulator, 200 kN 0.125 Hz sine with the far end at 0.01 m/s, adaptive NN

loop:
  period_s: 0.001          # "the system sampling rate fixed at 0.001 s" (sec. 4)
  priority: 80
  cpu: -1
  realtime: ignore
  overrun: {policy: skip, max_consecutive: 10}

run:
  duration_s: 32
  fade_s: 10
  clock: virtual
  out_dir: runs/latest

telemetry:
  ring_records: 16384
  decimation: 1

metrics:
  window: {last_periods: 3}

channels:
  - name: force
    controlled: force
    valve_limit_V: 10
    velocity_filter: {cutoff_Hz: 30, damping: 1.0}
    reference: {type: sine, amplitude: 200000, frequency_Hz: 0.125}
    far_end: {type: ramps, points: [{t_s: 0, value: -0.25}, {t_s: 40, value: 0.15}], blend_s: 1.0}
    # src/control/adaptive_nn.hpp and adaptive_nn_law.hpp: the law, its units (kN) and what
    # was reconstructed. o, gamma, a, F, Gamma, W_hat(0), V_hat(0) and the bounds are sec. 4.1's;
    # k1..k3 are not given in the paper: chosen here, the force-loop pole k1 = 100 1/s and the
    # inner loops 3x and 4x faster (RMSE flat within 10 % for k1 60-200, k2 150-600, k3 200-
    # 600). coupling 0.3 scales the BLF cross-term cancellations (adaptive_nn_law.hpp: the full
    # term limit-cycles this rig's valve: RMSE 5.8 kN at 1, 1.3 kN at 0, 661 N at 0.3).
    controller:
      type: adaptive_nn
      force_unit_N: 1000
      k: [100, 300, 400]
      coupling: 0.3
      o: [0.35, 0.3, 0.4]
      gamma: [0.3, 0.3, 0.3]
      a: [0.3, 0.5, 0.4]
      f_gain: 2.5
      gamma_gain: 1.5
      initial_weights:
        w1: 1.16
        v1: [0.2, 0.2]
        w2: 0.6
        v2: [0.2, -0.15, 0.1, 0.1, 0.0001, 0.3, -0.002]
        w3: 0.91
        v3: [0.2, -0.15, 0.1, 0.1, 0.0001, 0.3, -0.002, 0.0002, 0.0002]
      bounds:   # kN, m/s, kN (src/control/symmetric_blf.hpp)
        kb1: {base: 400, transient: 100, transient_rate_per_s: 2, ripples: [{amplitude: 10, radps: 0.7853981634}]}
        kb2: {base: 0.5, transient: 1, transient_rate_per_s: 5}
        kb3: {base: 400, transient: 100, transient_rate_per_s: 2, ripples: [{amplitude: 10, radps: 0.7853981634}]}
      model: {area_a_m2: 0.095115, area_b_m2: 0.069668, volume_a_m3: 0.035290,
              volume_b_m3: 0.026384, bulk_modulus_Pa: 6.9e8, leakage_m3_per_s_Pa: 2.0e-15,
              mass_kg: 300, viscous_Ns_per_m: 2000, stiffness_N_per_m: 1.0e8, coulomb_N: 2000}
      valve: {rated_flow_L_per_min: 100, rated_drop_Pa: 7.0e6, supply_Pa: 21.0e6, return_Pa: 1.0e5}
    limits:
      force_N: {lower: -400000, upper: 400000}

hal:
  backend: sim
  sim:
    seed: 1
    channels:
      - plant: rigs/paper003.yaml
        initial: {position_m: -0.25}
