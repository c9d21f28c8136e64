channels:
  - reference: {type: sine, amplitude: 1000, frequency_Hz: 1}
    controller: {type: pid, kp: 0.001}
hal:
  backend: sim
  sim:
    channels:
      - plant: ""
