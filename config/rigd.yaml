# /etc/rigd/rigd.yaml: the configuration `rigd serve` starts with under systemd
# (systemd/rigd.service). Installed on the simulated rig of paper 000 -- the same job as
# config/sim.yaml, on the real clock -- so a fresh install starts, answers rigctl and moves nothing
# real. For the rig PC replace `hal:` with the boards (config/hardware/) and re-commission the
# limits. `rigd check-config /etc/rigd/rigd.yaml` before `systemctl restart rigd`.
rig: paper 000 force-loading system on the simulated rig (the service's default)

serve:
  socket:
    path: /run/rigd/rigd.sock        # the unit's RuntimeDirectory
    mode: "0660"
    group: rigd-operators            # who may connect (systemd/rigd.sysusers creates it)
    operators_group: rigd-operators  # who may move the actuator
  log_level: info

loop:
  period_s: 0.001          # 1 kHz, as in papers 000, 003, 004
  priority: 80             # SCHED_FIFO priority (real clock only)
  cpu: -1                  # -1: no pinning
  realtime: enforce        # the service has CAP_SYS_NICE, CAP_IPC_LOCK and LimitRTPRIO
  overrun: {policy: skip, max_consecutive: 10}

run:
  duration_s: 10
  fade_s: 0.5              # reference faded smoothly to zero after the test
  clock: real
  out_dir: /var/lib/rigd/runs   # the unit's StateDirectory

telemetry:
  ring_records: 16384
  decimation: 1

metrics:
  window: {last_periods: 5}   # paper 001 style: the last N reference periods

channels:
  - name: force
    controlled: force
    valve_limit_V: 10
    velocity_filter: {cutoff_Hz: 30, damping: 1.0}
    reference: {type: sine, amplitude: 3000, frequency_Hz: 1, soft_start: true}
    # Paper 000's PI (Kp = 0.0012 V/N) plus command feed-forward, as a commercial servo-hydraulic
    # controller is tuned. The feed-forward inverts the rig's force-rate gain: the valve gives
    # ~6.0e-5 m^3/s per volt against a 1.6 MPa load (38 L/min rated at 70 bar, loaded drop
    # (8 - 0.1 - 1.6)/2 MPa per land), and the 5e5 N/m specimen (config/rigs/paper000.yaml)
    # turns piston flow into force rate at k_f / A_p = 2.66e8 N/m^3, so dF/dt = 1.6e4 N/s per
    # volt and kff = 1 / 1.6e4 = 6e-5 V/(N/s). The PI then only corrects the residue.
    controller:
      type: pid
      kp: 0.0012               # V/N
      ki: 0.03                 # V/(N s)
      kd: 0.0
      kff: 6.0e-5              # V/(N/s) of reference rate
    # Commissioned limits (README "Safety"): the force interlock; a position backstop (a load
    # cell that drifts makes the force loop push the true force away: 20 mm of specimen
    # deflection is 10 kN on this 5e5 N/m specimen, inside the force limit); a tracking-error
    # interlock; the supply minimum while a test runs; a stop when the valve sits saturated.
    limits:
      force_N: {lower: -12000, upper: 12000}
      position_m: {lower: -0.02, upper: 0.02}
      tracking_error: {lower: -1500, upper: 1500, persistence: 20}
      supply_Pa: {lower: 4.0e6, persistence: 5}
      valve_V: {lower: -9.8, upper: 9.8, persistence: 200, action: stop}
    validity:
      force_N: {max_rate: 2.0e6}   # N/s; the 3 kN 1 Hz sine needs 19 kN/s
    stop: {target: 0}

# Named test profiles for `rigd serve`: `rigctl start NAME` runs one, `rigctl start` (or `start
# default`) the channels' own references above. A profile's references replace those of the
# channels it names, for that test only (a channel it leaves out keeps its own); each takes what
# a channel's `reference:` takes. duration_s (program time) ends the test with the normal stop
# ramp; without it the test runs until `rigctl stop`. `rigd run` always runs the channels' own.
tests:
  - name: sine_1500N_0.5Hz
    duration_s: 20
    channels:
      - name: force
        reference: {type: sine, amplitude: 1500, frequency_Hz: 0.5, soft_start: true}
  - name: step_1kN
    channels:
      - name: force
        reference: {type: tanh_step, amplitude: 1000, tau_s: 0.2, start_s: 1}

hal:
  backend: sim
  sim:
    seed: 1
    channels:
      - plant: rigs/paper000.yaml
