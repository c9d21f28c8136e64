# The default job's PI with and without its command feed-forward, and with velocity
# synchronisation against a far-end motion: what each term of the default tuning buys.
#   rigd compare --scenario config/scenarios/sim-feedforward.yaml
scenario: "paper 000 rig, 3000 N 1 Hz sine: PI + feed-forward vs plain PI"
rig: ../sim.yaml
duration_s: 10
variants:
  - name: PI + command feed-forward
    controller: {type: pid, kp: 0.0012, ki: 0.03, kff: 6.0e-5}
  - name: PI
    controller: {type: pid, kp: 0.0012, ki: 0.03}
  - name: PI + ff, far-end motion
    controller: {type: pid, kp: 0.0012, ki: 0.03, kff: 6.0e-5}
    set: ["channels.0.far_end={type: sine, amplitude: 0.004, frequency_Hz: 2}"]
  - name: PI + ff + velocity ff, far-end motion
    # velocity_ff = A_p / K_q = 1.88e-3 m^2 / 6.0e-5 m^3/s/V = 31 V/(m/s)
    controller: {type: pid, kp: 0.0012, ki: 0.03, kff: 6.0e-5, velocity_ff: 31}
    set: ["channels.0.far_end={type: sine, amplitude: 0.004, frequency_Hz: 2}"]
