# Paper 000's rig (Zang et al., Symmetry 2021) on real hardware: the load cell, the LVDT and
# the chamber/supply pressure transmitters are 4-20 mA loops converted to 2-10 V by 500 ohm
# shunts into an Advantech PCI-1716 (rigd's register-level driver: mainline comedi does not
# know the card); the servovalve amplifier (+/-10 V -> +/-40 mA) hangs on a PCI-1723 through
# comedi (adv_pci1723, /dev/comedi0), whose DIO lines carry the e-stop chain and the HPU
# solenoids. Commission it with
#   rigd hwcheck --config config/hardware/paper000-pci1716-pci1723.yaml
# and wire PCI-1723 AO 7 to PCI-1716 AI 15 for the loopback check:
#   rigd hwcheck --config ... --loopback dac:7=adc:15
# The transmitter spans below are this rig's; replace them with your data sheets'.
rig: paper 000 force-loading system on PCI-1716 + PCI-1723, PID

loop:
  period_s: 0.001
  priority: 80
  cpu: 1
  realtime: enforce
  overrun: {policy: skip, max_consecutive: 10}

run:
  duration_s: 10
  fade_s: 0.5
  clock: real
  out_dir: /var/lib/rigd/runs/latest

channels:
  - name: force
    controlled: force
    valve_limit_V: 10
    velocity_filter: {cutoff_Hz: 30, damping: 1.0}
    reference: {type: sine, amplitude: 3000, frequency_Hz: 1, soft_start: true}
    controller: {type: pid, kp: 0.0012, ki: 0.03, kd: 0.0, kff: 6.0e-5}
    limits:
      force_N: {lower: -12000, upper: 12000}
      position_m: {lower: -0.02, upper: 0.02}
      tracking_error: {lower: -1500, upper: 1500, persistence: 20}
      supply_Pa: {lower: 4.0e6, persistence: 5}
      valve_V: {lower: -9.8, upper: 9.8, persistence: 200, action: stop}
    validity:
      force_N: {max_rate: 2.0e6}
    stop: {target: 0}

hal:
  backend: daq
  daq:
    devices:
      - {name: adc, driver: pci1716, board_id: 0}
      - {name: dac, driver: comedi, file: /dev/comedi0, calibration: auto}
    channels:
      - inputs:
          # 4-20 mA over 500 ohm = 2-10 V: the 0..10 V range leaves 0-2 V for NE 43's broken
          # wire (< 3.6 mA = 1.8 V); above 20 mA the input saturates (reported as such).
          force:      {device: adc, channel: 0, range_V: [0, 10], aref: ground,
                       scaling: {kind: current_loop, shunt_ohm: 500, lo: -20000, hi: 20000}}
          position:   {device: adc, channel: 1, range_V: [0, 10], aref: ground,
                       scaling: {kind: current_loop, shunt_ohm: 500, lo: -0.06, hi: 0.06}}
          pressure_a: {device: adc, channel: 2, range_V: [0, 10], aref: ground,
                       scaling: {kind: current_loop, shunt_ohm: 500, lo: 0, hi: 25.0e6}}
          pressure_b: {device: adc, channel: 3, range_V: [0, 10], aref: ground,
                       scaling: {kind: current_loop, shunt_ohm: 500, lo: 0, hi: 25.0e6}}
          supply:     {device: adc, channel: 4, range_V: [0, 10], aref: ground,
                       scaling: {kind: current_loop, shunt_ohm: 500, lo: 0, hi: 25.0e6}}
        # The amplifier's null is trimmed in hardware; null_V takes up what is left.
        valve: {device: dac, channel: 0, range_V: [-10, 10], null_V: 0.0, min_V: -10, max_V: 10,
                amplifier_mA_per_V: 4}
    station:
      estop: [{device: dac, channel: 0, healthy: high}]   # PCI-1723 DIO 0: chain closed = 24 V
      hydraulics_enable: {device: dac, channel: 8}        # HPU unloader: pump on
      high_pressure: {device: dac, channel: 9}            # high-pressure solenoid
      watchdog: {device: dac, channel: 10}                # external safety relay's toggle input
