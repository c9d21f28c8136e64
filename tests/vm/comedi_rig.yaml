# vm.comedi_rig_loop (tests/vm/README.md): rigd's real-clock loop at 1 kHz against the comedi_test
# board on /dev/comedi4, inside the VM. comedi_test loops AO channel n back to AI channel n in
# counts, so the valve's D/A (AO 0) is read back as the load cell (AI 0) on the next cycle:
# F_k = G u_{k-1} with G = 1000 N/V (the force scaling below). That is a genuine closed loop.
#
# Gains: PI u_k = kp e_k + ki Ts sum e_j on y_k = G u_{k-1} has the characteristic polynomial
# z^2 + (G kp + G ki Ts - 1) z - G kp. With G kp = 0.3 and G ki Ts = 0.2 (Ts = 1 ms) it is
# z^2 - 0.5 z - 0.3, roots 0.852 and -0.352: stable, settling in ~25 cycles. At 1 Hz the loop
# lags the 2 kN sine by a few ms, a tracking error of tens of newtons.
rig: comedi_test loopback, 2000 N 1 Hz sine, PI

loop:
  period_s: 0.001
  priority: 80
  cpu: -1
  realtime: ignore         # the guest has no RT scheduling guarantees under TCG
  overrun: {policy: catch_up, max_consecutive: 100000, max_per_second: 0}

run:
  duration_s: 3
  fade_s: 0.2
  clock: real
  out_dir: runs/vm-comedi

telemetry:
  ring_records: 16384
  decimation: 1

metrics:
  window: {last_periods: 1}

channels:
  - name: force
    controlled: force
    valve_limit_V: 10
    reference: {type: sine, amplitude: 2000, frequency_Hz: 1, soft_start: true}
    controller:
      type: pid
      kp: 0.0003               # V/N: G kp = 0.3
      ki: 0.2                  # V/(N s): G ki Ts = 0.2
      kd: 0.0
    limits:
      force_N: {lower: -8000, upper: 8000}
    stop: {target: 0}

hal:
  backend: daq
  daq:
    devices:
      - {name: board, driver: comedi, file: /dev/comedi4, calibration: auto}
    channels:
      - inputs:
          force: {device: board, channel: 0, range_V: [-10, 10], aref: ground, scaling: {kind: linear, gain: 1000, offset: 0}}
          position: {device: board, channel: 1, range_V: [-10, 10], scaling: {kind: linear, gain: 0.001}}
        valve: {device: board, channel: 0, range_V: [-10, 10], null_V: 0.0, min_V: -10, max_V: 10}
    station:
      estop: []
