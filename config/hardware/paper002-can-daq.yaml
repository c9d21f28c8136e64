# Paper 002's two-actuator rig (Ahn, Nam, Jin, TMech 2014, sec. IV-A; see ../paper002.yaml) on
# real hardware, through two backends at once (hal.backend: composite, README "Several backends
# in one rig"):
#  - socketcan: the main EHA's servo drive (CiA 402, node 1 on can0) takes channel 0's motor
#    speed and reports the piston position (TPDO2) -- the only signal it has;
#  - daq: everything else. 4-20 mA transmitters over 500 ohm shunts (2-10 V) into an Advantech
#    PCI-1716 (rigd's register-level driver): the load cell, the main EHA's chamber pressures
#    P_H / P_R (adaptive_backstepping needs both), the load simulator's LVDT, chamber and supply
#    pressures. A PCI-1723 through comedi (/dev/comedi0) drives the load simulator's servovalve
#    amplifier and carries the station's digital roles (e-stop chain, HPU, watchdog relay).
# No signal is mapped twice across the parts (open() refuses that). The one load cell sits
# between the facing rods, so both channels read it: each actuator pushing on it is compression,
# the same sign for both.
#   rigd check-config config/hardware/paper002-can-daq.yaml
# The transmitter spans and the drive's scaling below are this rig's; replace them with your
# data sheets'.
rig: paper 002 two-EHA rig on CAN servo drive + PCI-1716 + PCI-1723, adaptive backstepping

loop:
  period_s: 0.001
  priority: 80
  cpu: 1
  realtime: enforce
  overrun: {policy: skip, max_consecutive: 10}

run:
  duration_s: 40           # two periods of the 0.05 Hz sine (case 1)
  fade_s: 0.5
  clock: real
  out_dir: /var/lib/rigd/runs/latest

channels:
  # The main EHA in position control; its command is the servo motor's speed over CAN. The
  # adaptive backstepping gains are ../scenarios/paper002-case1.yaml's (why they are not sec.
  # IV-B's is derived there), the nominal model ../rigs/paper002.yaml's.
  - name: main_eha
    controlled: position
    actuator: drive
    drive_speed_limit_radps: 314.16    # 3000 rpm, the motor's maximum
    velocity_filter: {cutoff_Hz: 30, damping: 1.0}
    reference: {type: sine, amplitude: 0.100, frequency_Hz: 0.05, soft_start: true}
    controller:
      type: adaptive_backstepping
      k1: 80
      k3: 1000
      k4: 5
      H_mps2: 5
      delta_mps: 0.03
      load_compensation: measured_force
      Tg: [0, 0, 0]
      Th1: 0.1
      Th2: [0, 10, 1.0e-3, 1.0e-4, 1.0e-3]
      model: {area_a_m2: 1.9635e-3, area_b_m2: 1.3477e-3, volume_a_m3: 3.945e-4,
              volume_b_m3: 3.022e-4, bulk_modulus_Pa: 7.0e8, mass_kg: 50,
              leakage_m3_per_s_Pa: 1.9e-12, displacement_m3_per_rad: 1.5915e-6}
    limits:
      position_m: {lower: -0.145, upper: 0.145}    # 5 mm inside the 300 mm stroke's ends
      force_N: {lower: -25000, upper: 25000}       # below the 27 kN stall force
    stop: {target: 0}

  # The load simulator in force control (../paper002.yaml's tuning): its far end is the main
  # EHA's rod, x_far = -y.
  - name: load
    controlled: force
    actuator: valve
    valve_limit_V: 10
    velocity_filter: {cutoff_Hz: 30, damping: 1.0}
    reference: {type: constant, value: 0}          # case 1: no load
    far_end: {type: sine, amplitude: -0.100, frequency_Hz: 0.05}
    controller:
      type: pid
      kp: 5.0e-4           # V/N
      ki: 5.0e-3           # V/(N s)
      kd: 0.0
      kff: 8.0e-6          # V/(N/s)
      velocity_ff: 24.0    # V/(m/s) of the far end's commanded velocity
    limits:
      force_N: {lower: -25000, upper: 25000}
      supply_Pa: {lower: 1.0e7, persistence: 5}
    stop: {target: 0}

hal:
  backend: composite
  composite:
    parts:
      - backend: daq
        daq:
          devices:
            - {name: adc, driver: pci1716, board_id: 0}
            - {name: dac, driver: comedi, file: /dev/comedi0, calibration: auto}
          channels:
            # Channel 0: no position here (the drive has it), no valve (the drive is its
            # actuator). 0..10 V leaves 0-2 V for NE 43's broken wire (< 3.6 mA = 1.8 V).
            - inputs:
                force:      {device: adc, channel: 0, range_V: [0, 10], aref: ground,
                             scaling: {kind: current_loop, shunt_ohm: 500, lo: -30000, hi: 30000}}
                pressure_a: {device: adc, channel: 1, range_V: [0, 10], aref: ground,
                             scaling: {kind: current_loop, shunt_ohm: 500, lo: 0, hi: 25.0e6}}
                pressure_b: {device: adc, channel: 2, range_V: [0, 10], aref: ground,
                             scaling: {kind: current_loop, shunt_ohm: 500, lo: 0, hi: 25.0e6}}
            - inputs:
                force:      {device: adc, channel: 0, range_V: [0, 10], aref: ground,
                             scaling: {kind: current_loop, shunt_ohm: 500, lo: -30000, hi: 30000}}
                position:   {device: adc, channel: 3, range_V: [0, 10], aref: ground,
                             scaling: {kind: current_loop, shunt_ohm: 500, lo: -0.15, hi: 0.15}}
                pressure_a: {device: adc, channel: 4, range_V: [0, 10], aref: ground,
                             scaling: {kind: current_loop, shunt_ohm: 500, lo: 0, hi: 25.0e6}}
                pressure_b: {device: adc, channel: 5, range_V: [0, 10], aref: ground,
                             scaling: {kind: current_loop, shunt_ohm: 500, lo: 0, hi: 25.0e6}}
                supply:     {device: adc, channel: 6, range_V: [0, 10], aref: ground,
                             scaling: {kind: current_loop, shunt_ohm: 500, lo: 0, hi: 25.0e6}}
              valve: {device: dac, channel: 0, range_V: [-10, 10], null_V: 0.0, min_V: -10,
                      max_V: 10, amplifier_mA_per_V: 4}
          station:
            estop: [{device: dac, channel: 0, healthy: high}]   # PCI-1723 DIO 0: chain closed
            hydraulics_enable: {device: dac, channel: 8}        # the load simulator's HPU
            high_pressure: {device: dac, channel: 9}
            watchdog: {device: dac, channel: 10}                # safety relay's toggle input
      - backend: socketcan
        socketcan:
          interface: can0
          # Cyclic synchronous velocity in rpm, a 2^20-count motor encoder; position actual
          # (0x6064) from the cylinder's linear encoder on the drive's second encoder input,
          # 1 um per count. Set all three to what the drive is parametrised to.
          drives:
            - {node: 1, channel: 0, mode: csv, velocity_unit: rpm, counts_per_rev: 1048576,
               position_counts_per_m: 1.0e6, heartbeat_timeout_ms: 100}
