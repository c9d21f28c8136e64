# Paper 001 sec. IV, Table 4 (the paper's '1 Hz': 3.14 rad/s is 0.5 Hz, period 2.00 s):
# T_d = 10000 sin(3.14 t)[1 - exp(-0.5 t^3)] N against the far-end motion
# y = 0.02 sin(3.14 t)[1 - exp(-0.5 t^3)] m (sine, soft_start); M_e, mu, sigma = PE, mean|e|,
# std|e| over the last 10 cycles, after 80 s (40 cycles: the estimates start
# poor). Variants in the paper's order; gains of sec. IV (src/control/aprise.hpp and arc.hpp
# derive the laws and the unit mappings):
# - APRISE: k1 = 1 1/s, kr = 3.2e-4 V/N, beta = 0.01 V/s, Gamma_theta and Gamma_psi as printed
#   except Gamma_theta2 = 2e-12, not 2e-10: the integral law (18) feeds -w^T Gamma w z1 back
#   instantaneously (aprise.hpp), and 2e-10 x1d'^2 is 5e-4 V/N at 0.1 Hz (PE 531 N instead of
#   44 N; with the undifferentiated regressor a 125 Hz limit cycle) and 0.2 V/N at 1 Hz.
#   Scaling every rate to hold w^T Gamma w at its 0.1 Hz value was tried and learns too slowly
#   (1 Hz mean|e| 1204 N). m = 4 harmonics of the reference period, not the paper's m = 2
#   (its psi has 5 entries): with m = 2 the error left in the window is purely the 3rd, 5th
#   and 7th harmonics (0.5 Hz: 223, 182, 116 N; 1 Hz: 242, 226, 160 N by DFT), the odd
#   distortion of the square-root valve law near stall (the flow gain changes ~5x where the
#   valve reverses at the force peak), which no term of a 2-harmonic phi can cancel: it
#   showed as PE spikes at the peaks (0.5 Hz PE 950 N against ARC's 359 N). Gamma_psi is
#   not the cause: 1e-5 or 3e-5 made PE worse (976, 1005 N), 3e-4 better (671 N). m = 3
#   gives 0.5 Hz PE 498 N, m = 4 301 N, m = 5 159 N; m = 7 goes unstable at 1 Hz (the
#   resonant terms' high-frequency integral gain Gamma_psi sum (n w)^2 grows with m). Each
#   added harmonic uses the printed rate 1e-4. theta^(0) = 0 (the paper's deliberately
#   poor start), theta bounds [0, 0, 0, 0]..[2e-6, 4e-5, 52, 0.01]
#   (ARC's, with theta3_min lowered to 0 so the zero start is admissible), psi in +/-5 V.
# - ARC: the same bounds as the paper's ARC, Gamma as printed, k1 = 3.2e-4 V/N (the printed
#   k1 = 1 would be 1 V/N: see arc.hpp), theta^(0) = [4e-7, 5e-6, 15, 4e-4] — "reasonable"
#   initial values (sec. IV-B: FLC beating VPID shows they are), ~60-70 % of the rig's
#   6.7e-7, ~3e-6, 21.9, 6.7e-4 (force_model_001.hpp).
# - FLC: ARC with Gamma = 0, the same theta^(0).
# - VPID: pid with kp = kr = 3.2e-4 V/N, ki = 0.5 kp (the paper's ki / kp = 0.05 / 0.1),
#   velocity_ff = A / g = 9.0478e-4 / 4.13e-5 = 21.9 V/(m/s): the synchronisation coefficient
#   of 1 (Fig. 3) means the valve delivers exactly the flow A y' of the commanded far-end
#   velocity, which in volts is A / g per m/s.
scenario: "paper 001 1 Hz: 10000 N at 3.14 rad/s, far end 0.02 m"
rig: ../paper001.yaml
duration_s: 80
set:
  - "channels.0.reference={type: sine, amplitude: 10000, frequency_Hz: 0.4997465, soft_start: true}"
  - "channels.0.far_end={type: sine, amplitude: 0.02, frequency_Hz: 0.4997465, soft_start: true}"
  - "metrics.window.last_periods=10"
variants:
  - name: APRISE
    controller:
      type: aprise
      k1: 1
      kr: 3.2e-4
      beta: 0.01
      period_s: 2.001014
      harmonics: 4
      gamma_theta: [5.0e-15, 2.0e-12, 1.0e-2, 1.0e-5]
      gamma_psi: [0, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4]
      theta0: [0, 0, 0, 0]
      theta_min: [0, 0, 0, 0]
      theta_max: [2.0e-6, 4.0e-5, 52, 0.01]
  - name: ARC
    controller:
      type: arc
      k1: 3.2e-4
      epsilon: 5000
      delta_d_V: 0.5
      gamma: [5.0e-15, 2.0e-10, 1.0e-2, 1.0e-5]
      theta0: [4.0e-7, 5.0e-6, 15, 4.0e-4]
      theta_min: [0, 0, 10, 0]
      theta_max: [2.0e-6, 4.0e-5, 52, 0.01]
  - name: FLC
    controller:
      type: flc
      k1: 3.2e-4
      epsilon: 5000
      delta_d_V: 0.5
      theta0: [4.0e-7, 5.0e-6, 15, 4.0e-4]
      theta_min: [0, 0, 10, 0]
      theta_max: [2.0e-6, 4.0e-5, 52, 0.01]
  - name: VPID
    controller:
      type: pid
      kp: 3.2e-4
      ki: 1.6e-4
      kd: 0
      velocity_ff: 21.9
