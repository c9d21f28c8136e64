# Paper 002 (Ahn, Nam, Jin, IEEE/ASME TMech 19(3) 2014) sec. IV-A: the two-actuator rig.
# Channel 0, the main EHA (position generator): the pump-controlled EHA of config/rigs/paper002.yaml
# in position control, its command the servo motor's speed. Channel 1, the load simulator: in
# force control, generating the main EHA's load ("the simulated load is generated out from the
# load simulator via force control"). Paper 002's load simulator is a second Yuken pack; here it
# is a valve-controlled cylinder, so that every force law rigd has (the model-based ones invert a
# servovalve) can generate the load. Rods face each other through the load channel's specimen
# (a load cell and a buffer spring): hal/sim/README.md "Coupled channels".
#   rigd run --config config/paper002.yaml           (case 1: 100 mm, 0.05 Hz, no load)
#   rigd compare --scenario config/scenarios/paper002-case1.yaml   (and case2, case3)
#
# PID of sec. IV-B (K_P = 0.25, K_I = 0.05, K_D = 0.01), units. The paper's controller ran on a
# PC whose Advantech D/A (PCI-1720) drove the SGDM servopack's analog speed reference; the gains
# only make sense as volts per millimetre of position error (in m or in rad/s per mm they would
# be 4 orders of magnitude too small or large). The servopack turns volts into speed at its
# speed reference gain, Pn300 = 6.00 V per rated speed (the factory default); the SGMGH-44A's
# rated speed is 1500 rpm = 157.08 rad/s, so 26.18 (rad/s)/V. Hence, in rigd's units
# ((rad/s) per m of error):
#   kp = 0.25 V/mm  * 1000 mm/m * 26.18 = 6545  (rad/s)/m
#   ki = 0.05 V/(mm s) ...               = 1309  (rad/s)/(m s)
#   kd = 0.01 V s/mm ...                 = 261.8 (rad/s)/(m/s)
# The position loop gain is then kp D / A_H = 6545 * 8.105e-4 = 5.3 1/s (D / A_H = 1.5915e-6 /
# 1.9635e-3 m/rad): a velocity error of v / 5.3 before the integrator acts.
rig: paper 002 two-EHA rig, main EHA position control + load simulator force control

loop:
  period_s: 0.001
  priority: 80
  cpu: -1
  realtime: ignore
  overrun: {policy: skip, max_consecutive: 10}

run:
  duration_s: 40           # two periods of the 0.05 Hz sine
  fade_s: 0.5
  clock: virtual
  out_dir: runs/paper002

telemetry:
  ring_records: 16384
  decimation: 1

metrics:
  window: {last_periods: 1}

channels:
  - name: main_eha
    controlled: position
    actuator: drive
    drive_speed_limit_radps: 314.16    # 3000 rpm, the motor's maximum (rig file)
    velocity_filter: {cutoff_Hz: 30, damping: 1.0}
    reference: {type: sine, amplitude: 0.100, frequency_Hz: 0.05}   # x1d = 100 sin(0.1 pi t) mm
    controller:
      type: pid
      kp: 6545.0           # (rad/s)/m   = 0.25 V/mm, see the header
      ki: 1309.0           # (rad/s)/(m s)
      kd: 261.8            # (rad/s)/(m/s)
      derivative_filter_Hz: 30
    limits:
      position_m: {lower: -0.145, upper: 0.145}    # 5 mm inside the 300 mm stroke's ends
      force_N: {lower: -25000, upper: 25000}       # the load cell: below the 27 kN stall force
    stop: {target: 0}

  # The load simulator. Its far end is the main EHA's rod: x_far = -y (rods facing), so the
  # far-end feed-forward gets the main EHA's reference, negated. Force-loop tuning on the load
  # plant below: valve flow gain at 10 kN, K_q = 62 L/min / 10 V = 1.03e-4 m^3/(s V) (rated 40
  # L/min at 70 bar, per-land drop (21 - 0.1 - 4) / 2 MPa); series stiffness of the 5e6 N/m
  # specimen, the load cylinder's oil column (1.84e7 N/m) and the main EHA's (1.11e7 N/m):
  # k_e = 2.9e6 N/m; dF/dt = k_e K_q / A per volt = 1.2e5 N/s/V. kp = 5e-4 V/N puts the force
  # loop's crossover at 60 rad/s (the load mode is at 1080 rad/s), ki = 10 kp, kff = 1 / 1.2e5,
  # velocity_ff = A / K_q = 2.5e-3 / 1.03e-4 = 24 V/(m/s) (src/control/pid.hpp).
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
  backend: sim
  sim:
    seed: 1
    channels:
      - kind: eha
        plant: rigs/paper002.yaml
      - far_end: {channel: 0}
        # Load simulator: double-rod cylinder 63/28 mm (A = pi/4 (0.063^2 - 0.028^2) = 2.5e-3
        # m^2), 21 MPa supply (stall 52 kN, 12 kN needs 4.8 MPa), 300 mm stroke like the main
        # EHA's (it follows the EHA's +/-100 mm), V0 = A 0.15 + 0.1 L per side; a 100 Hz,
        # 40 L/min (at 70 bar) servovalve; 20 kg of piston and rod. Specimen: the load cell in
        # series with a buffer spring, 5e6 N/m (2 mm at 10 kN), lightly damped.
        # k_h = beta 2 A^2 / V0 = 7e8 * 2 * 6.25e-6 / 4.75e-4 = 1.84e7 N/m.
        plant:
          supply_Pa: 2.1e7
          return_Pa: 1.0e5
          valve:
            rated_V: 10.0
            bandwidth_Hz: 100.0
            damping: 0.7
            rated_flow_L_per_min: 40.0
            rated_drop_Pa: 7.0e6
          cylinder:
            area_a_m2: 2.5e-3
            area_b_m2: 2.5e-3
            volume_a_m3: 4.75e-4
            volume_b_m3: 4.75e-4
            stroke_m: 0.30
            bulk_modulus_Pa: 7.0e8
            leakage_m3_per_s_Pa: 1.0e-13
          mechanics:
            mass_kg: 20.0
            friction:
              viscous_Ns_per_m: 1000.0
              coulomb_N: 200.0
              static_N: 250.0
              stribeck_velocity_mps: 0.01
            specimen:
              stiffness_N_per_m: 5.0e6
              damping_Ns_per_m: 500.0
