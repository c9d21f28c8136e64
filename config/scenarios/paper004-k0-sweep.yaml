# Paper 004 Fig. 6: the NLC tuned by its single gain k0.
# Same tanh pulse as paper004-step.yaml but tau_s = 2 ms, nearer the paper's step, so k0 (not the
# reference) sets the rise.
# On this rig every k0 overshoots ~20-35 % (the paper: none below 1500): see the specimen note in
# config/rigs/paper004.yaml. The NLC law itself is exact: on a stiff specimen with a 2 kHz valve
# it tracks this step with <= 2 % overshoot at every k0.
scenario: "paper 004 Fig. 6: NLC k0 sweep on a 3 kN tanh step"
rig: ../paper004.yaml
duration_s: 1.0
set:
  - "channels.0.reference.tau_s=0.002"
analysis: step
variants:
  - name: NLC k0=750
    controller: {type: nlc, k0: 750, area_m2: 5.08e-4, volume_b_m3: 40.48e-6, volume_t_m3: 34.42e-6, leakage_m3_per_s_Pa: 5.0e-13, valve_coefficient_cm3_per_s_mA_sqrtMPa: 2.75, rated_current_mA: 62, supply_Pa: 13.85e6, return_Pa: 0.101e6, bulk_modulus_Pa: 8.5e8}
  - name: NLC k0=250
    controller: {type: nlc, k0: 250, area_m2: 5.08e-4, volume_b_m3: 40.48e-6, volume_t_m3: 34.42e-6, leakage_m3_per_s_Pa: 5.0e-13, valve_coefficient_cm3_per_s_mA_sqrtMPa: 2.75, rated_current_mA: 62, supply_Pa: 13.85e6, return_Pa: 0.101e6, bulk_modulus_Pa: 8.5e8}
  - name: NLC k0=500
    controller: {type: nlc, k0: 500, area_m2: 5.08e-4, volume_b_m3: 40.48e-6, volume_t_m3: 34.42e-6, leakage_m3_per_s_Pa: 5.0e-13, valve_coefficient_cm3_per_s_mA_sqrtMPa: 2.75, rated_current_mA: 62, supply_Pa: 13.85e6, return_Pa: 0.101e6, bulk_modulus_Pa: 8.5e8}
  - name: NLC k0=1000
    controller: {type: nlc, k0: 1000, area_m2: 5.08e-4, volume_b_m3: 40.48e-6, volume_t_m3: 34.42e-6, leakage_m3_per_s_Pa: 5.0e-13, valve_coefficient_cm3_per_s_mA_sqrtMPa: 2.75, rated_current_mA: 62, supply_Pa: 13.85e6, return_Pa: 0.101e6, bulk_modulus_Pa: 8.5e8}
  - name: NLC k0=1500
    controller: {type: nlc, k0: 1500, area_m2: 5.08e-4, volume_b_m3: 40.48e-6, volume_t_m3: 34.42e-6, leakage_m3_per_s_Pa: 5.0e-13, valve_coefficient_cm3_per_s_mA_sqrtMPa: 2.75, rated_current_mA: 62, supply_Pa: 13.85e6, return_Pa: 0.101e6, bulk_modulus_Pa: 8.5e8}
