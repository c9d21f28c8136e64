scenario: s
rig: ..
variants:
  - name: a
