channels:
  - name: a
    reference: {type: sine, amplitude: 1000, frequency_Hz: 1}
    controller: &c {type: pid, kp: 0.001}
  - name: b
    reference: {type: sine, amplitude: 1000, frequency_Hz: 1}
    controller: *c
hal:
  backend: sim
  sim:
    channels:
      - plant: rigs/paper000.yaml
      - plant: rigs/paper000.yaml
#set channels.0.controller.nosuch=1
