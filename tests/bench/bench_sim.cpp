// Simulated-rig speed: one iteration = 1 ms of plant (read integrating 1 ms, write) for each
// shipped rig. Counters: virtual seconds per wall second (real-time factor), substeps per
// millisecond and the hydraulic natural frequency the step has to resolve.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "rig/config.hpp"
#include "sim/sim_backend.hpp"

namespace {

void sim_rig(benchmark::State& state, const std::string& rig) {
  auto doc = rig::config::load_text(
      "channels:\n  - plant: " RIG_SOURCE_DIR "/config/rigs/" + rig + ".yaml\n", "bench.yaml", {});
  auto backend = rig::sim::make_backend(*doc.root, 1, 1.0e-3);
  if (!doc.context->errors.empty()) {
    state.SkipWithError(rig::config::report(*doc.context).c_str());
    return;
  }
  auto& sim = static_cast<rig::sim::SimBackend&>(*backend);
  rig::Sample sample;
  rig::CommandSet cmd;
  cmd.station.hydraulics = rig::Hydraulics::high;  // the sim starts depressurised
  (void)backend->write(cmd);
  std::uint64_t k = 0;
  for (auto _ : state) {
    ++k;
    sample.t_s = 1.0e-3 * static_cast<double>(k);
    benchmark::DoNotOptimize(backend->read(sample));
    // A 1 Hz, 1 V valve sine keeps the plant moving through every regime of the orifices.
    cmd.ch[0].valve_V = std::sin(2.0 * M_PI * sample.t_s);
    benchmark::DoNotOptimize(backend->write(cmd));
  }
  const double virtual_s = 1.0e-3 * static_cast<double>(state.iterations());
  state.counters["rtf"] = benchmark::Counter(virtual_s, benchmark::Counter::kIsRate);
  state.counters["steps_per_ms"] = std::ceil(1.0e-3 / sim.step_s(0) - 1e-9);
  state.counters["f_hyd_Hz"] =
      rig::sim::natural_frequency_radps(sim.plant(0).params()) / (2.0 * M_PI);
}

BENCHMARK_CAPTURE(sim_rig, paper000, std::string("paper000"));
BENCHMARK_CAPTURE(sim_rig, paper001, std::string("paper001"));
BENCHMARK_CAPTURE(sim_rig, paper003, std::string("paper003"));
BENCHMARK_CAPTURE(sim_rig, paper004, std::string("paper004"));

}  // namespace

BENCHMARK_MAIN();
