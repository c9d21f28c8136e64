// Simulated-rig speed: one iteration = 1 ms of plant (read integrating 1 ms, write) for each
// shipped rig. Counters: virtual seconds per wall second (real-time factor), substeps per
// millisecond and the hydraulic natural frequency the step has to resolve.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "rig/config.hpp"
#include "sim/sim_backend.hpp"

namespace {

// The timed loop: 1 ms of plant per iteration, the sim pressurised first (it starts with the
// hydraulics off), `command` setting each cycle's outputs from the loop time.
template <class Command>
void step_sim(benchmark::State& state, rig::hal::Backend& backend, Command command) {
  rig::Sample sample;
  rig::CommandSet cmd;
  cmd.station.hydraulics = rig::Hydraulics::high;
  (void)backend.write(cmd);
  std::uint64_t k = 0;
  for (auto _ : state) {
    ++k;
    sample.t_s = 1.0e-3 * static_cast<double>(k);
    benchmark::DoNotOptimize(backend.read(sample));
    command(sample.t_s, cmd);
    benchmark::DoNotOptimize(backend.write(cmd));
  }
  const double virtual_s = 1.0e-3 * static_cast<double>(state.iterations());
  state.counters["rtf"] = benchmark::Counter(virtual_s, benchmark::Counter::kIsRate);
}

void sim_rig(benchmark::State& state, const std::string& rig) {
  auto doc = rig::config::load_text(
      "channels:\n  - plant: " RIG_SOURCE_DIR "/config/rigs/" + rig + ".yaml\n", "bench.yaml", {});
  auto backend = rig::sim::make_backend(*doc.root, 1, 1.0e-3);
  if (!doc.context->errors.empty()) {
    state.SkipWithError(rig::config::report(*doc.context).c_str());
    return;
  }
  // A 1 Hz, 1 V valve sine keeps the plant moving through every regime of the orifices.
  step_sim(state, *backend, [](double t_s, rig::CommandSet& cmd) {
    cmd.ch[0].valve_V = std::sin(2.0 * M_PI * t_s);
  });
  auto& sim = static_cast<rig::sim::SimBackend&>(*backend);
  state.counters["steps_per_ms"] = std::ceil(1.0e-3 / sim.step_s(0) - 1e-9);
  state.counters["f_hyd_Hz"] =
      rig::sim::natural_frequency_radps(sim.plant(0).params()) / (2.0 * M_PI);
}

// Paper 002's rig: the pump-controlled EHA alone (a 20 rad/s, 1 Hz motor speed sine, no load),
// and the whole two-channel rig of config/paper002.yaml -- the EHA and the valve-controlled load
// simulator coupled through the specimen, stepped in one read.
void sim_paper002(benchmark::State& state, bool with_load_simulator) {
  auto doc = with_load_simulator
                 ? rig::config::load(RIG_SOURCE_DIR "/config/paper002.yaml", {})
                 : rig::config::load_text(
                       "hal:\n  sim:\n    channels:\n      - kind: eha\n"
                       "        plant: " RIG_SOURCE_DIR "/config/rigs/paper002.yaml\n",
                       "bench.yaml", {});
  const std::size_t channels = with_load_simulator ? 2 : 1;
  auto sim_config = doc.root->child("hal").child("sim");
  auto backend = rig::sim::make_backend(sim_config, channels, 1.0e-3);
  if (!doc.context->errors.empty()) {
    state.SkipWithError(rig::config::report(*doc.context).c_str());
    return;
  }
  step_sim(state, *backend, [](double t_s, rig::CommandSet& cmd) {
    cmd.ch[0].drive_speed_radps = 20.0 * std::sin(2.0 * M_PI * t_s);
    cmd.ch[1].valve_V = 0.5 * std::sin(2.0 * M_PI * t_s);
  });
}

BENCHMARK_CAPTURE(sim_paper002, eha, false);
BENCHMARK_CAPTURE(sim_paper002, eha_and_load_simulator, true);
BENCHMARK_CAPTURE(sim_rig, paper000, std::string("paper000"));
BENCHMARK_CAPTURE(sim_rig, paper001, std::string("paper001"));
BENCHMARK_CAPTURE(sim_rig, paper003, std::string("paper003"));
BENCHMARK_CAPTURE(sim_rig, paper004, std::string("paper004"));

}  // namespace

BENCHMARK_MAIN();
