# Paper 004 Fig. 5: sinusoidal force tracking, NLC vs PID vs LSFI.
# Fig. 5's levels are only plotted; rigd uses 2.5 kN +/- 1.5 kN (always compressive) at 5 Hz,
# starting on the preload with paper 001's soft start; metrics over the last 5 periods.
scenario: "paper 004 Fig. 5: 2.5 kN +/- 1.5 kN, 5 Hz"
rig: ../paper004.yaml
duration_s: 3.0
set:
  - "channels.0.reference={type: sine, offset: 2500, amplitude: 1500, frequency_Hz: 5, soft_start: true}"
  - "hal.sim.channels.0.initial.position_m=5.0e-4"
  - "metrics.window={last_periods: 5}"
variants:
  - name: NLC k0=750
    controller: {type: nlc, k0: 750, area_m2: 5.08e-4, volume_b_m3: 40.48e-6, volume_t_m3: 34.42e-6, leakage_m3_per_s_Pa: 5.0e-13, valve_coefficient_cm3_per_s_mA_sqrtMPa: 2.75, rated_current_mA: 62, supply_Pa: 13.85e6, return_Pa: 0.101e6, bulk_modulus_Pa: 8.5e8}
  - name: PID
    controller: {type: pid, kp: 1.0e-3, ki: 0.05}
  - name: LSFI
    controller: {type: lsfi, poles: [{re: -80}, {re: -160}, {re: -61, im: 1716}], operating_force_N: 2500, mass_kg: 5.7, specimen_stiffness_N_per_m: 5e6, specimen_damping_Ns_per_m: 300, viscous_Ns_per_m: 300, area_m2: 5.08e-4, volume_b_m3: 40.48e-6, volume_t_m3: 34.42e-6, leakage_m3_per_s_Pa: 5.0e-13, valve_coefficient_cm3_per_s_mA_sqrtMPa: 2.75, rated_current_mA: 62, supply_Pa: 13.85e6, return_Pa: 0.101e6, bulk_modulus_Pa: 8.5e8}
