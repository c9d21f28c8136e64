# vm.socketcan_drive (tests/vm/README.md): rigd's real-clock loop at 1 kHz on the socketcan
# backend, inside the VM, against the simulated CiA 402 drive (rigd-sim-drive, node 1) running as
# a separate process on vcan0. The drive turns its motor on a bare inertia driving a screw of
# lead L = 1 mm/rad (sim::InertiaLoad's default), and reports the screw's travel as position
# actual (TPDO2): x = L theta, so dx/dt = L omega -- the plant of this position loop is an
# integrator with gain L behind the drive's speed loop (Kv = 40 Hz, much faster than the loop).
#
# Gains: pid on the position error with omega = kp e + kff dr/dt. kp L = 10 1/s puts the loop's
# crossover at 10 rad/s, far below the delays' corner: the synchronous PDOs add two periods
# (TPDO answers the previous SYNC, RPDO applies at the next) plus the speed loop's 4 ms, and
# TCG wake-ups up to ~12 ms late cost 10 rad/s x 16 ms = 9 degrees of phase margin at most.
# kff = 1 / L cancels the integrator for the reference's own rate, so the 5 mm, 0.5 Hz sine is
# tracked to within the delay (pi mm/s x ~5 ms, about 15 um) instead of r' / (kp L) = 1.6 mm.
# Peak speed: 5 mm x pi rad/s / L = 15.7 rad/s (150 rpm), well inside the 100 rad/s limit.
rig: simulated CiA 402 drive on vcan0, 5 mm 0.5 Hz position sine, P + rate feed-forward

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
  out_dir: runs/vm-socketcan

telemetry:
  ring_records: 16384
  decimation: 1

metrics:
  window: {last_periods: 1}

channels:
  - name: pump
    controlled: position
    actuator: drive
    drive_speed_limit_radps: 100
    reference: {type: sine, amplitude: 0.005, frequency_Hz: 0.5, soft_start: true}
    controller:
      type: pid
      kp: 10000                # (rad/s)/m: kp L = 10 1/s
      ki: 0.0
      kd: 0.0
      kff: 1000                # (rad/s)/(m/s) = 1 / L
    limits:
      position_m: {lower: -0.05, upper: 0.05}

hal:
  backend: socketcan
  socketcan:
    interface: vcan0
    # A TCG guest wakes rigd and the drive process tens of ms late: a position is stale only
    # after 100 ms without a TPDO2 (a rig PC's default is 3 periods).
    position_stale_s: 0.1
    drives:
      # rpm on the wire, the drive's default (object 0x2100 = 0). Heartbeats every 20 ms, lost
      # after 500 ms: generous, because a TCG guest can stall a process for tens of ms.
      - {node: 1, channel: 0, mode: csv, velocity_unit: rpm, position_counts_per_m: 1.0e6,
         heartbeat_timeout_ms: 500, heartbeat_producer_ms: 20, sync: true}
