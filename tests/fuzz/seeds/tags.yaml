# Explicit and custom tags on values the reader converts.
rig: !!binary aGVsbG8=
loop: !!map {period_s: !!str 0.001, priority: !!float 80, cpu: !custom -1}
run: !!seq [duration_s, 1]
channels: !!seq
  - reference: !<tag:yaml.org,2002:map> {type: !!str sine, amplitude: !!int 1000, frequency_Hz: !!null}
    controller: {type: pid, kp: !!bool true}
hal: {backend: !!binary c2lt, sim: {channels: [{plant: !!str rigs/paper000.yaml}]}}
