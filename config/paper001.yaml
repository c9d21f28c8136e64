# Paper 001 (adaptive repetitive RISE force control of an electro-hydraulic load simulator):
# the simulated load simulator of config/rigs/paper001.yaml (Table 1) under the 0.1 Hz test of
# sec. IV: T_d = 5000 sin(0.314 t)[1 - exp(-0.5 t^3)] N against the aircraft actuator's motion
# y = 0.02 sin(0.314 t)[same envelope] m (sine with soft_start: the envelope is exactly
# 1 - exp(-t^3 / 2)). The paper calls it "0.1 Hz"; 0.314 rad/s is 0.05 Hz (period 20.01 s), and
# the equations are what we follow. The paper's sampling time is 0.5 ms; so is ours here.
# Scenarios config/scenarios/paper001-*.yaml compare APRISE, ARC, FLC and VPID on it.
#   rigd run --config config/paper001.yaml
rig: paper 001 load simulator, 5000 N 0.05 Hz sine with 0.02 m far-end motion, APRISE

loop:
  period_s: 0.0005
  priority: 80
  cpu: -1
  realtime: ignore
  overrun: {policy: skip, max_consecutive: 10}

run:
  duration_s: 200          # 10 periods: the estimates start poor and converge over the first few
  fade_s: 0.5
  clock: virtual
  out_dir: runs/latest

telemetry:
  ring_records: 16384
  decimation: 2

metrics:
  window: {last_periods: 3}   # Table 2: the last three cycles

channels:
  - name: force
    controlled: force
    valve_limit_V: 10
    velocity_filter: {cutoff_Hz: 30, damping: 1.0}
    reference: {type: sine, amplitude: 5000, frequency_Hz: 0.0499747, soft_start: true}
    far_end: {type: sine, amplitude: 0.02, frequency_Hz: 0.0499747, soft_start: true}
    controller:
      type: aprise
      k1: 1
      kr: 3.2e-4
      beta: 0.01
      period_s: 20.0101
      harmonics: 2
      gamma_theta: [5.0e-15, 2.0e-12, 1.0e-2, 1.0e-5]   # theta2: see the scenarios
      gamma_psi: [0, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4]
      theta0: [0, 0, 0, 0]
      theta_min: [0, 0, 0, 0]
      theta_max: [2.0e-6, 4.0e-5, 52, 0.01]
    limits:
      # The 10 kN tests run at 93 % of the 10.8 kN stall force; transients from the paper's
      # deliberately poor start (theta^ = 0) overshoot it (the paper's own M_e of 1.9 kN on
      # 10 kN at "1 Hz"), so the interlock sits above the stall force, below 3x A p_S.
      force_N: {lower: -14000, upper: 14000}

hal:
  backend: sim
  sim:
    seed: 1
    channels:
      - plant: rigs/paper001.yaml
