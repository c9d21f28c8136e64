# Paper 004 Figs. 7-9: NLC robustness to its nominal beta_e, C_v (+/-25 %) and C_L.
# C_L runs exaggerate as the paper does (x3, and a hypothetical negative coefficient).
scenario: "paper 004 Figs. 7-9: NLC parameter mismatch on a 3 kN tanh step"
rig: ../paper004.yaml
duration_s: 1.0
analysis: step
variants:
  - name: NLC nominal
    controller: {type: nlc, k0: 750, area_m2: 5.08e-4, volume_b_m3: 40.48e-6, volume_t_m3: 34.42e-6, leakage_m3_per_s_Pa: 5.0e-13, valve_coefficient_cm3_per_s_mA_sqrtMPa: 2.75, rated_current_mA: 62, supply_Pa: 13.85e6, return_Pa: 0.101e6, bulk_modulus_Pa: 8.5e8}
  - name: beta_e -25%
    controller: {type: nlc, k0: 750, area_m2: 5.08e-4, volume_b_m3: 40.48e-6, volume_t_m3: 34.42e-6, leakage_m3_per_s_Pa: 5.0e-13, valve_coefficient_cm3_per_s_mA_sqrtMPa: 2.75, rated_current_mA: 62, supply_Pa: 13.85e6, return_Pa: 0.101e6, bulk_modulus_Pa: 6.375e8}
  - name: beta_e +25%
    controller: {type: nlc, k0: 750, area_m2: 5.08e-4, volume_b_m3: 40.48e-6, volume_t_m3: 34.42e-6, leakage_m3_per_s_Pa: 5.0e-13, valve_coefficient_cm3_per_s_mA_sqrtMPa: 2.75, rated_current_mA: 62, supply_Pa: 13.85e6, return_Pa: 0.101e6, bulk_modulus_Pa: 10.625e8}
  - name: C_v -25%
    controller: {type: nlc, k0: 750, area_m2: 5.08e-4, volume_b_m3: 40.48e-6, volume_t_m3: 34.42e-6, leakage_m3_per_s_Pa: 5.0e-13, valve_coefficient_cm3_per_s_mA_sqrtMPa: 2.0625, rated_current_mA: 62, supply_Pa: 13.85e6, return_Pa: 0.101e6, bulk_modulus_Pa: 8.5e8}
  - name: C_v +25%
    controller: {type: nlc, k0: 750, area_m2: 5.08e-4, volume_b_m3: 40.48e-6, volume_t_m3: 34.42e-6, leakage_m3_per_s_Pa: 5.0e-13, valve_coefficient_cm3_per_s_mA_sqrtMPa: 3.4375, rated_current_mA: 62, supply_Pa: 13.85e6, return_Pa: 0.101e6, bulk_modulus_Pa: 8.5e8}
  - name: C_L x3
    controller: {type: nlc, k0: 750, area_m2: 5.08e-4, volume_b_m3: 40.48e-6, volume_t_m3: 34.42e-6, leakage_m3_per_s_Pa: 1.5e-12, valve_coefficient_cm3_per_s_mA_sqrtMPa: 2.75, rated_current_mA: 62, supply_Pa: 13.85e6, return_Pa: 0.101e6, bulk_modulus_Pa: 8.5e8}
  - name: C_L -1 x nominal
    controller: {type: nlc, k0: 750, area_m2: 5.08e-4, volume_b_m3: 40.48e-6, volume_t_m3: 34.42e-6, leakage_m3_per_s_Pa: -5.0e-13, valve_coefficient_cm3_per_s_mA_sqrtMPa: 2.75, rated_current_mA: 62, supply_Pa: 13.85e6, return_Pa: 0.101e6, bulk_modulus_Pa: 8.5e8}
