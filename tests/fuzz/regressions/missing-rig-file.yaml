scenario: s
rig: ../nosuch.yaml
variants:
  - name: a
