# A scenario with shared controllers, overrides, variants whose names give the same folder.
scenario: tricky
rig: ../sim.yaml
duration_s: 0.01
set: ["run.fade_s=0", "nosuch=1"]
analysis: step
variants:
  - name: "C_v +25 %"
    controller: &c {type: pid, kp: 0.001}
  - name: "C_v -25 %"
    controller: *c
    set: ["channels.0.controller.kp=abc"]
  - name: "c v 25"
    controller: [not, a, map]
  - name: "C V 25"
