# Paper 002 (Ahn, Nam, Jin, TMech 2014) sec. IV-C, case study 1: x1d = 100 sin(0.1 pi t) mm,
# no load (the load simulator holds F = 0 in force control while the main EHA moves it).
# Paper: adaptive backstepping error mostly within +/-0.02 mm, fuzzy PID close, PID worst.
# Variants (channel 0, the main EHA; its command is the motor speed in rad/s):
#  - adaptive backstepping: sec. IV-B's gains (m = 50 kg, H = 2.5, delta = 0.4, k1 = 10, k3 = 4,
#    k4 = 5, T_g, T_h1, T_h2), the nominal model = config/rigs/paper002.yaml (leakage = the
#    pump's k_leakage 1.8e-12 + the piston's C_t 1e-13), no load compensation (the paper's law).
#  - fuzzy PID: base gains = the PID's; E = 1000 e (3 labels = 3 mm), EC = 100 de/dt (3 labels =
#    30 mm/s), each gain tuned over +/-3 labels of 2000 / 400 / 80 (Kp 545..12545 (rad/s)/m).
#  - PID: K_P 0.25, K_I 0.05, K_D 0.01 of sec. IV-B read as V/mm into the servopack's speed
#    reference (6 V per 1500 rpm): 6545 (rad/s)/m, 1309 (rad/s)/(m s), 261.8 (rad/s)/(m/s);
#    the derivation is in ../paper002.yaml.
# Channel 1, the load simulator, keeps ../paper002.yaml's force PID with far-end feed-forward.
scenario: "paper 002 case 1: 100 mm 0.05 Hz sine, no load"
rig: ../paper002.yaml
duration_s: 40
set:
  - "metrics.window.last_periods=1"
variants:
  - name: adaptive backstepping
    controller:
      type: adaptive_backstepping
      k1: 10
      k3: 4
      k4: 5
      H_mps2: 2.5
      delta_mps: 0.4
      Tg: [1, 1.0e-2, 0]
      Th1: 0.1
      Th2: [0, 10, 1.0e-3, 1.0e-4, 1.0e-3]
      model: {area_a_m2: 1.9635e-3, area_b_m2: 1.3477e-3, volume_a_m3: 3.945e-4, volume_b_m3: 3.022e-4, bulk_modulus_Pa: 7.0e8, mass_kg: 50, leakage_m3_per_s_Pa: 1.9e-12, displacement_m3_per_rad: 1.5915e-6}
  - name: fuzzy PID
    controller:
      type: fuzzy_pid
      kp: 6545.0
      ki: 1309.0
      kd: 261.8
      e_scale: 1000
      de_scale: 100
      dkp_scale: 2000
      dki_scale: 400
      dkd_scale: 80
      derivative_filter_Hz: 30
  - name: PID
    controller:
      type: pid
      kp: 6545.0
      ki: 1309.0
      kd: 261.8
      derivative_filter_Hz: 30
