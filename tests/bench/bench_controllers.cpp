// Per-controller step time (the controller alone, no plant), target well under 10 us.
// Created by the nlc/lsfi engineer with BM_Nlc_Step and BM_Lsfi_Step; BM_Tvcrc_Step and others
// append here (one benchmark per controller, built from YAML through the factory as below).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>

#include "rig/config.hpp"
#include "rig/control/factory.hpp"

namespace {

const std::string kModel =
    "  area_m2: 5.08e-4\n  volume_b_m3: 40.48e-6\n  volume_t_m3: 34.42e-6\n"
    "  bulk_modulus_Pa: 8.5e8\n  leakage_m3_per_s_Pa: 5.0e-13\n"
    "  valve_coefficient_cm3_per_s_mA_sqrtMPa: 2.75\n  rated_current_mA: 62\n"
    "  supply_Pa: 13.85e6\n  return_Pa: 0.101e6\n";

void step_controller(benchmark::State& state, const std::string& yaml,
                     const rig::control::ChannelContext& channel = {}) {
  auto doc = rig::config::load_text(yaml, "bench.yaml", {});
  auto r = doc.root->child("controller");
  auto c = rig::control::make(r, channel);
  if (!c) {
    state.SkipWithError(rig::config::report(*doc.context).c_str());
    return;
  }
  rig::ChannelSample y;
  y.pressure_a_Pa = 8.0e6;
  y.pressure_b_Pa = 6.0e6;
  rig::ChannelReference ref;
  c->reset(y);
  rig::ChannelCommand out;
  const bool position = channel.controlled == rig::ControlledVariable::position;
  double t = 0.0;
  for (auto _ : state) {
    // Vary the state so no branch is predicted for free.
    y.position_m = 1e-4 * std::sin(50.0 * t);
    y.velocity_mps = 5e-3 * std::cos(50.0 * t);
    ref.target = position ? rig::Derivatives{0.05 * std::sin(3.0 * t), 0.15 * std::cos(3.0 * t),
                                             -0.45 * std::sin(3.0 * t), 0.0}
                          : rig::Derivatives{1000.0 + 500.0 * std::sin(30.0 * t),
                                             1.5e4 * std::cos(30.0 * t), 0.0, 0.0};
    const rig::control::StepInput in{y, ref, t, 1e-3};
    benchmark::DoNotOptimize(c->step(in, out));
    benchmark::DoNotOptimize(out.valve_V);
    t += 1e-3;
  }
}

void BM_Nlc_Step(benchmark::State& state) {
  step_controller(state, "controller:\n  type: nlc\n  k0: 750\n" + kModel);
}
void BM_Lsfi_Step(benchmark::State& state) {
  step_controller(state,
                  "controller:\n  type: lsfi\n  poles: [{re: -80}, {re: -160}, {re: -61, im: "
                  "1716}]\n  mass_kg: 5.7\n  specimen_stiffness_N_per_m: 5e6\n" +
                      kModel);
}

void BM_Tvcrc_Step(benchmark::State& state) {
  step_controller(
      state,
      "controller:\n  type: tvcrc\n  lambda1: 0.005\n  lambda2: 0.005\n"
      "  model: {area_m2: 1.88e-3, total_volume_m3: 0.38e-3, bulk_modulus_Pa: 6.9e8,\n"
      "          mass_kg: 500, viscous_Ns_per_m: 7500, sensor_stiffness_N_per_m: 5.0e5}\n"
      "  valve: {rated_flow_L_per_min: 38, rated_drop_Pa: 7.0e6, supply_Pa: 8.0e6}\n");
}

void BM_Aprise_Step(benchmark::State& state) {
  step_controller(state,
                  "controller:\n  type: aprise\n  period_s: 2.001\n  harmonics: 2\n"
                  "  gamma_theta: [5e-15, 2e-12, 1e-2, 1e-5]\n"
                  "  gamma_psi: [0, 1e-4, 1e-4, 1e-4, 1e-4]\n");
}
void BM_Arc_Step(benchmark::State& state) {
  step_controller(state,
                  "controller:\n  type: arc\n  gamma: [5e-15, 2e-10, 1e-2, 1e-5]\n"
                  "  theta0: [4e-7, 5e-6, 15, 4e-4]\n");
}

// Paper 002's position controllers of a pump-controlled EHA (the command is a motor speed), with
// config/scenarios/paper002-case2.yaml's gains; the state is swept like the force controllers'.
rig::control::ChannelContext pump_position_channel() {
  rig::control::ChannelContext c;
  c.controlled = rig::ControlledVariable::position;
  c.actuator = rig::Actuator::drive;
  c.drive_speed_limit_radps = 314.16;
  return c;
}

void BM_AdaptiveBackstepping_Step(benchmark::State& state) {
  step_controller(state,
                  "controller:\n  type: adaptive_backstepping\n  k1: 80\n  k3: 1000\n  k4: 5\n"
                  "  H_mps2: 5\n  delta_mps: 0.03\n  Tg: [1.0e-3, 1.0e-3, 1.0e-3]\n  Th1: 0.1\n"
                  "  Th2: [0, 10, 1.0e-3, 1.0e-4, 1.0e-3]\n"
                  "  model: {area_a_m2: 1.9635e-3, area_b_m2: 1.3477e-3, volume_a_m3: 3.945e-4, "
                  "volume_b_m3: 3.022e-4, bulk_modulus_Pa: 7.0e8, mass_kg: 50, "
                  "leakage_m3_per_s_Pa: 1.9e-12, displacement_m3_per_rad: 1.5915e-6}\n",
                  pump_position_channel());
}
void BM_FuzzyPid_Step(benchmark::State& state) {
  step_controller(state,
                  "controller:\n  type: fuzzy_pid\n  kp: 6545.0\n  ki: 1309.0\n  kd: 261.8\n"
                  "  e_scale: 1000\n  de_scale: 10\n  dkp_scale: 4000\n  dki_scale: 400\n"
                  "  dkd_scale: 87.27\n  derivative_filter_Hz: 30\n",
                  pump_position_channel());
}

}  // namespace

// Paper 003's adaptive NN with sec. 4.1's sizes (2-, 7- and 9-input networks, one neuron each).
void BM_AdaptiveNn_Step(benchmark::State& state) {
  const std::string kb =
      "{base: 400, transient: 100, transient_rate_per_s: 2, "
      "ripples: [{amplitude: 10, radps: 0.785}]}";
  step_controller(
      state,
      "controller:\n  type: adaptive_nn\n  k: [100, 300, 400]\n  coupling: 0.3\n"
      "  o: [0.35, 0.3, 0.4]\n  gamma: [0.3, 0.3, 0.3]\n  a: [0.3, 0.5, 0.4]\n"
      "  f_gain: 2.5\n  gamma_gain: 1.5\n"
      "  initial_weights: {w1: 1.16, v1: [0.2, 0.2], w2: 0.6, "
      "v2: [0.2, -0.15, 0.1, 0.1, 0.0001, 0.3, -0.002], w3: 0.91, "
      "v3: [0.2, -0.15, 0.1, 0.1, 0.0001, 0.3, -0.002, 0.0002, 0.0002]}\n"
      "  bounds: {kb1: " +
          kb +
          ", kb2: {base: 0.5, transient: 1, transient_rate_per_s: 5}, "
          "kb3: " +
          kb +
          "}\n"
          "  model: {area_a_m2: 0.095115, area_b_m2: 0.069668, volume_a_m3: 0.035290, "
          "volume_b_m3: 0.026384, bulk_modulus_Pa: 6.9e8, mass_kg: 300, viscous_Ns_per_m: 2000, "
          "stiffness_N_per_m: 1.0e8, coulomb_N: 2000}\n"
          "  valve: {rated_flow_L_per_min: 100, rated_drop_Pa: 7.0e6, supply_Pa: 21.0e6}\n");
}

BENCHMARK(BM_Nlc_Step);
BENCHMARK(BM_Lsfi_Step);
BENCHMARK(BM_Tvcrc_Step);
BENCHMARK(BM_AdaptiveNn_Step);
BENCHMARK(BM_Aprise_Step);
BENCHMARK(BM_Arc_Step);
BENCHMARK(BM_AdaptiveBackstepping_Step);
BENCHMARK(BM_FuzzyPid_Step);
BENCHMARK_MAIN();
