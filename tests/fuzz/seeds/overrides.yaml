# Overrides spelled as "#set key.path=value" lines (the harness applies them as --set): an
# existing key, an index, an out-of-range index, a key inside the included plant file, bad YAML.
channels:
  - reference: {type: sine, amplitude: 1000, frequency_Hz: 1}
    controller: {type: pid, kp: 0.001}
hal:
  backend: sim
  sim:
    channels:
      - plant: rigs/paper000.yaml
#set channels[0].controller.kp=0.002
#set channels.7.name=x
#set hal.sim.channels.0.plant.supply_Pa=9e6
#set run={duration_s: [1, 2}
