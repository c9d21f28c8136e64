# Paper 002 (Ahn, Nam, Jin, TMech 2014) sec. IV-C, case study 1: x1d = 100 sin(0.1 pi t) mm,
# no load (the load simulator holds F = 0 in force control while the main EHA moves it).
# Paper: adaptive backstepping error mostly within +/-0.02 mm, fuzzy PID close, PID worst.
# Variants (channel 0, the main EHA; its command is the motor speed in rad/s):
#  - adaptive backstepping: m = 50 kg, T_h1, T_h2 and k4 of sec. IV-B, the nominal model =
#    config/rigs/paper002.yaml (leakage = k_leakage 1.8e-12 + C_t 1e-13). Re-tuned, because with
#    IV-B's gains in SI the law cannot work here: (a) its static position stiffness is
#    m (1 + k1 k2) = 50 (1 + 10 * 6.25) = 3.2 kN/m, so the plant's 200-250 N seal friction (part of
#    d, and above m H = 125 N) alone holds ~80 mm of error; (b) the command's gain on z34 is
#    k3 / (a_h1 D) = 4 / 210 = 0.02 (rad/s)/(m/s^2) (law header's scaling), so any flow the model
#    misses (check valves, shuttle, drive lag) leaves tens of m/s^2 in z34; (c) the a_g adaptation
#    (T_g) integrates z34 x34d', a jerk built from the differentiated velocity estimate, and drove
#    a_g1 from 1 to ~2000 and g_hat negative. Here k1 = 80, k2 = H / delta = 5 / 0.03 = 167
#    (stiffness 6.7e5 N/m: 0.3 mm under 200 N), k3 = 1000 (5 (rad/s)/(m/s^2)), T_g = 0, and the
#    measured load cell force as d_hat (without it 10 kN leaves z1 = -F / (m (1 + k1 k2)) = 15 mm).
#  - fuzzy PID: Mamdani self-tuning PID (src/control/fuzzy_pid_rules.hpp: the classic 7-label
#    dKp/dKi/dKd tables, made even under (e, ec) -> (-e, -ec)), the same tuning in all three cases.
#    Base gains = the PID's (the tables are ZO on e = 0, so near the set point it is that PID);
#    E = 1000 e (3 labels = 3 mm), EC = 10 de/dt (3 labels = 300 mm/s; 30 gives the same PE to
#    0.1 mm); dkp 4000, dki 400, dkd 87.27 = kd / 3. At a tracked sine's peak error ec ~ 0, rule
#    (PB, ZO): Kp = 6545 + 2 * 4000 = 14545 (rad/s)/m (2.2 x), Ki = 1309 - 2 * 400 = 509,
#    Kd = 261.8 - 8/3 * 87.27 = 29 (the D term on dy/dt is velocity feedback: with K = D / A_H,
#    v = K kp e / (1 + K kd), so the PID's kd costs 21 % of its tracking gain).
#    Why it was worse than the PID (PE 6.06 / 44.3 / 3.50 mm): the published tables are odd in e,
#    so dKp e was a one-signed term: in case 2 Kp fell to 2545 at e = +44 mm and rose to 9245 at
#    -10 mm (peaks +44 / -31 mm against the PID's +/-31); Kd was left at the PID's (dkd 0: 2.2 mm
#    of case 2's 13.7 now). Not windup: the drive never saturates (at most 197 of 314 rad/s, case
#    2), and the EC scale did not matter.
#    Honest caveat: the gain is simply the higher Kp at large |e|. The paper's PID gains are far
#    below this plant's stability limit (loop gain K kp = 5.3 1/s; a plain PID with 4 x kp and ki
#    gives 9.1 mm in case 2, 32 x still runs stably), so a re-tuned PID would match the fuzzy PID here.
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
      # Not IV-B's gains, see the header: k1 = 10, k3 = 4, delta = 0.4 and T_g give a 121 mm
      # error (case 1) and trip the stroke limit (cases 2, 3) on this plant.
      k1: 80
      k3: 1000
      k4: 5
      H_mps2: 5
      delta_mps: 0.03
      load_compensation: measured_force
      Tg: [0, 0, 0]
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
      de_scale: 10
      dkp_scale: 4000
      dki_scale: 400
      dkd_scale: 87.27
      derivative_filter_Hz: 30
  - name: PID
    controller:
      type: pid
      kp: 6545.0
      ki: 1309.0
      kd: 261.8
      derivative_filter_Hz: 30
