# Includes that are not plant files: a missing file, a rig file, a scenario, the input itself.
channels:
  - reference: {type: sine, amplitude: 1000, frequency_Hz: 1}
    controller: {type: pid, kp: 0.001}
hal:
  backend: sim
  sim:
    channels:
      - plant: rigs/missing.yaml
      - plant: sim.yaml
      - plant: scenarios/paper004-step.yaml
      - plant: fuzz-input.yaml
