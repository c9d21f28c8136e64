# Paper 004 Fig. 4: tanh-smoothed step force tracking, NLC vs PID vs LSFI.
# Reference: config/paper004.yaml's tanh pulse (1 kN preload + 3 kN, tau_s 5 ms); PID
# tuned on the sim (kp 1e-3 V/N, ki 0.05 V/(N s): least overshoot for the shortest rise); LSFI
# poles: integrator and leakage pole moved to -80, -160 1/s, hydraulic pair kept (src/control/lsfi.hpp).
scenario: "paper 004 Fig. 4: 3 kN tanh step on 1 kN preload"
rig: ../paper004.yaml
duration_s: 1.0
analysis: step
variants:
  - name: NLC k0=750
    controller: {type: nlc, k0: 750, area_m2: 5.08e-4, volume_b_m3: 40.48e-6, volume_t_m3: 34.42e-6, leakage_m3_per_s_Pa: 5.0e-13, valve_coefficient_cm3_per_s_mA_sqrtMPa: 2.75, rated_current_mA: 62, supply_Pa: 13.85e6, return_Pa: 0.101e6, bulk_modulus_Pa: 8.5e8}
  - name: PID
    controller: {type: pid, kp: 1.0e-3, ki: 0.05}
  - name: LSFI
    controller: {type: lsfi, poles: [{re: -80}, {re: -160}, {re: -61, im: 1716}], operating_force_N: 2500, mass_kg: 5.7, specimen_stiffness_N_per_m: 5e6, specimen_damping_Ns_per_m: 300, viscous_Ns_per_m: 300, area_m2: 5.08e-4, volume_b_m3: 40.48e-6, volume_t_m3: 34.42e-6, leakage_m3_per_s_Pa: 5.0e-13, valve_coefficient_cm3_per_s_mA_sqrtMPa: 2.75, rated_current_mA: 62, supply_Pa: 13.85e6, return_Pa: 0.101e6, bulk_modulus_Pa: 8.5e8}
