# Numbers at and past the edges of double and int64, in every key kind the reader has.
loop: {period_s: 1e-320, priority: 9223372036854775807, cpu: -9223372036854775809}
run: {duration_s: 1.7976931348623157e308, fade_s: .inf, post_fault_s: .nan}
telemetry: {ring_records: 18446744073709551616, decimation: 0x7fffffff}
channels:
  - valve_limit_V: -0.0
    velocity_filter: {cutoff_Hz: 1e308, damping: -.inf}
    reference: {type: sine, amplitude: 1e309, frequency_Hz: 4.9e-324, offset: -1e308}
    controller: {type: pid, kp: 1e308, ki: 1e308, kd: 1e308, kff: 0o777}
hal:
  backend: sim
  sim:
    seed: -1
    channels: [{plant: rigs/paper000.yaml}]
