# Paper 003 (Chen et al., Actuators 2024) sec. 4.1, large load: F_s = 200 sin(0.25 pi t) kN with
# the testing system (far end) moving at 0.01 m/s, on the single-rod rig of Table 2
# (../paper003.yaml, ../rigs/paper003.yaml). Adaptive NN with sec. 4.1's o, gamma, a, F, Gamma,
# W_hat(0), V_hat(0) and bounds (the base config), against "PID based on velocity feed-forward".
# PID mapping. The paper's P 0.036, I 0.003, D 0.01, feed-forward 0.081 have no units; read
# with force in kN (its bounds and errors are in kN) and the I and D gains per 1 ms sample (the
# way a PID coded in the paper's QT loop at 0.001 s usually is): kp = 0.036 V/kN = 3.6e-5 V/N,
# ki = 0.003 V/kN per sample = 3.0e-3 V/(N s), kd = 0.01 V/(kN/sample) = 1.0e-8 V/(N/s); the
# feed-forward 0.081 read per mm/s: 81 V/(m/s) of the commanded far-end velocity (0.81 V of the
# ~2.8 V the 0.01 m/s motion needs; the integrator supplies the rest). "Integral limit 200" is
# in unknown units; the integrator is left at the valve limit.
# Result (what we get, tests/integration/paper_scenarios_test.cpp): both at RMSE ~650 N, the NN
# slightly worse; neither reaches a BLF bound. The floor is not the controllers': a 125 Hz
# oscillation of ~700 N the far-end motion excites through the rig's Stribeck friction (static
# 3 kN > Coulomb 2 kN, config/rigs/paper003.yaml: our choice, not Table 2's); with static_N =
# coulomb_N the NN gets 49 N and the PID 113 N: the last two variants show it.
scenario: "paper 003 sec. 4.1: large load, 200 kN 0.125 Hz sine, far end at 0.01 m/s"
rig: ../paper003.yaml
duration_s: 32
variants:
  - name: Adaptive NN
    controller: &adaptive_nn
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
      bounds:
        kb1: {base: 400, transient: 100, transient_rate_per_s: 2, ripples: [{amplitude: 10, radps: 0.7853981634}]}
        kb2: {base: 0.5, transient: 1, transient_rate_per_s: 5}
        kb3: {base: 400, transient: 100, transient_rate_per_s: 2, ripples: [{amplitude: 10, radps: 0.7853981634}]}
      model: {area_a_m2: 0.095115, area_b_m2: 0.069668, volume_a_m3: 0.035290,
              volume_b_m3: 0.026384, bulk_modulus_Pa: 6.9e8, leakage_m3_per_s_Pa: 2.0e-15,
              mass_kg: 300, viscous_Ns_per_m: 2000, stiffness_N_per_m: 1.0e8, coulomb_N: 2000}
      valve: {rated_flow_L_per_min: 100, rated_drop_Pa: 7.0e6, supply_Pa: 21.0e6, return_Pa: 1.0e5}
  - name: PID velocity FF
    controller: &pid_vff {type: pid, kp: 3.6e-5, ki: 3.0e-3, kd: 1.0e-8, velocity_ff: 81}
  # The same pair without the rig's Stribeck peak (static = Coulomb friction): what is left when
  # the friction-excited oscillation is gone.
  - name: Adaptive NN, no Stribeck peak
    controller: *adaptive_nn
    set: ["hal.sim.channels.0.plant.mechanics.friction.static_N=2000"]
  - name: PID velocity FF, no Stribeck peak
    controller: *pid_vff
    set: ["hal.sim.channels.0.plant.mechanics.friction.static_N=2000"]
