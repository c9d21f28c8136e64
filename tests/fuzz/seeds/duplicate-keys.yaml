# Duplicate keys (yaml-cpp keeps the first), duplicate channel names, an empty key.
rig: one
rig: two
channels:
  - name: force
    name: position
    reference: {type: sine, type: constant, amplitude: 1, frequency_Hz: 1}
    controller: {type: pid, kp: 0.001}
  - name: force
    reference: {type: constant, value: 0}
    controller: {type: pid, kp: 0.001}
"": empty
? [complex, key]
: value
? {map: key}
: value
hal: {backend: sim, backend: comedi, sim: {channels: [{plant: rigs/paper000.yaml}]}}
