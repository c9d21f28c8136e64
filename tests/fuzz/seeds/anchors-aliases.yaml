# Anchors, aliases and merge keys: one controller map shared by two channels, a merged loop.
defaults: &loop {period_s: 0.001, priority: 80}
loop:
  <<: *loop
  cpu: -1
channels:
  - name: a
    reference: &ref {type: sine, amplitude: 1000, frequency_Hz: 1}
    controller: &pid {type: pid, kp: 0.001, ki: 0.01}
  - name: *ref
    reference: *ref
    controller: *pid
    far_end: *ref
hal: &hal
  backend: sim
  sim: {channels: [{plant: rigs/paper000.yaml}, {plant: rigs/paper000.yaml}]}
self: *hal
