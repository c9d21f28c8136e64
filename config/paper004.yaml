# Paper 004 (Ayalew & Kulakowski et al., IET CTA 2007): near input-output linearising force
# control of a fatigue-test actuator, on the simulated rig of config/rigs/paper004.yaml.
#   rigd run --config config/paper004.yaml
# The default job is the tanh-smoothed step of Section 4 (Figs. 4, 6-9) under the NLC with
# k0 = 750 1/s. The paper prints its reference levels only in the figures; rigd uses a 1 kN
# compressive preload (the specimen "always in compression") and a 3 kN step on top of it,
# applied at 0.2 s and removed at 0.7 s, 10-90 % rise time 2.2 tau_s = 11 ms: fast against
# the 273 Hz hydraulic mode, slow against the 1 kHz loop. The 3 kN step stays below half the
# 7.0 kN stall force p_S A_p, so the valve is never flow-starved by load pressure.
rig: paper 004 fatigue-test actuator, tanh step force tracking, NLC k0 = 750

loop:
  period_s: 0.001          # 1 kHz, as in the paper
  priority: 80
  cpu: -1
  realtime: ignore
  overrun: {policy: skip, max_consecutive: 10}

run:
  duration_s: 1.0
  fade_s: 0.2
  clock: virtual
  out_dir: runs/latest

telemetry:
  ring_records: 16384
  decimation: 1

metrics:
  window: {from_s: 0.1, to_s: 1.0}   # the whole pulse, after the preload has settled

channels:
  - name: force
    controlled: force
    valve_limit_V: 10
    velocity_filter: {cutoff_Hz: 30, damping: 1.0}   # the paper's 30 Hz LVDT filter
    reference: {type: tanh_step, offset: 1000, amplitude: 3000, start_s: 0.2, end_s: 0.7,
                tau_s: 0.005}
    # The NLC with Table 1's nominal parameters (see src/control/nlc.hpp). rated_current_mA = 62
    # is the current at which Table 1's C_v delivers the valve's 19 L/min rating at 6.9 MPa,
    # i.e. the nominal C_v matches the simulated valve (src/control/nlc_model.hpp).
    controller:
      type: nlc
      k0: 750                                   # 1/s
      area_m2: 5.08e-4
      volume_b_m3: 40.48e-6
      volume_t_m3: 34.42e-6
      bulk_modulus_Pa: 8.5e8
      leakage_m3_per_s_Pa: 5.0e-13
      valve_coefficient_cm3_per_s_mA_sqrtMPa: 2.75
      rated_current_mA: 62
      supply_Pa: 13.85e6
      return_Pa: 0.101e6
    limits:
      force_N: {lower: -6500, upper: 6500}

hal:
  backend: sim
  sim:
    seed: 1
    channels:
      - plant: rigs/paper004.yaml
        initial: {position_m: 2.0e-4, far_end_position_m: 0}   # 1 kN preload, 5e6 N/m specimen
