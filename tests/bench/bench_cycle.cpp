// One full cycle (sim read with the plant integrated over 1 ms, estimate, reference, interlocks,
// controller, shaping, write, telemetry push) on the default rig, per controller. The telemetry
// writer thread drains the ring to /dev/null-like temp storage meanwhile, as in a real run.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "app/rig_setup.hpp"
#include "app/scenario.hpp"
#include "rt/clock.hpp"
#include "rt/cycle.hpp"
#include "safety/event_log.hpp"
#include "telemetry/columns.hpp"
#include "telemetry/writer.hpp"

namespace {

void run_setup(benchmark::State& state, rig::app::RigSetup setup) {
  setup.plan.duration_s = 1e6;  // steady state, no fade-out
  if (!setup.ok()) {
    state.SkipWithError(setup.errors.front().str().c_str());
    return;
  }
  (void)setup.backend->open();
  std::vector<rig::telemetry::ChannelLayout> layout;
  for (const auto& c : setup.channels) layout.push_back({c.name, c.controlled, {}});
  rig::telemetry::Writer writer(rig::telemetry::Columns(layout), 1 << 16, 1);
  const auto csv = std::filesystem::temp_directory_path() / "rigd_bench_cycle.csv";
  (void)writer.start(csv, {});
  // The daemon's full set of reporting: events, gate, heartbeat, flight recorder, sequence.
  rig::rt::RunSequence sequence(rig::rt::sequence_plan(setup.plan));
  rig::safety::EventLog events(4096);
  rig::safety::OutputGate gate;
  rig::safety::Heartbeat heartbeat;
  rig::telemetry::FlightRecorder recorder(setup.recorder, setup.loop.period_s);
  rig::rt::CycleIo io{&writer, &events, &gate, &heartbeat, &recorder, &sequence};
  rig::rt::Cycle cycle(*setup.backend, setup.channels, io, setup.plan, {rig::telemetry::Window{}});
  cycle.arm(0.0);
  std::uint64_t k = 0;
  // Pressurise (the HPU needs its dwell to reach supply pressure) and start before timing.
  const auto start = static_cast<std::uint64_t>((setup.plan.low_s + setup.plan.high_s) / 1e-3) + 1;
  for (; k <= start; ++k) (void)cycle.step(static_cast<double>(k) * 1e-3, k, 0, 0.0);
  for (auto _ : state) {
    const bool done = cycle.step(static_cast<double>(k) * 1e-3, k, rig::rt::monotonic_ns(), 0.0);
    benchmark::DoNotOptimize(done);
    ++k;
  }
  writer.stop();
  std::filesystem::remove(csv);
  state.counters["dropped"] = static_cast<double>(writer.dropped());
  state.counters["faulted"] = cycle.interlock().faulted() ? 1.0 : 0.0;
  state.counters["running"] = cycle.state() == rig::safety::StationState::running ? 1.0 : 0.0;
}

void run_cycles(benchmark::State& state, const std::vector<std::string>& overrides) {
  run_setup(state, rig::app::load_rig(RIG_SOURCE_DIR "/config/sim.yaml", overrides));
}

// A variant of a shipped scenario, on its own rig.
void run_scenario_variant(benchmark::State& state, const char* scenario, std::size_t variant) {
  const auto s = rig::app::load_scenario(std::string(RIG_SOURCE_DIR "/config/scenarios/") +
                                         scenario + ".yaml");
  if (!s.ok() || variant >= s.variants.size()) {
    state.SkipWithError("scenario does not load");
    return;
  }
  state.SetLabel(s.variants[variant].name);
  run_setup(state, rig::app::variant_setup(s, s.variants[variant]));
}

void BM_FullCycle_Pid(benchmark::State& state) {
  run_cycles(state, {});
}
void BM_FullCycle_Tvcrc(benchmark::State& state) {
  run_scenario_variant(state, "paper000-case1", 0);
}
void BM_FullCycle_Nlc_Paper004Rig(benchmark::State& state) {
  run_scenario_variant(state, "paper004-step", 0);
}
void BM_FullCycle_Lsfi_Paper004Rig(benchmark::State& state) {
  run_scenario_variant(state, "paper004-step", 2);
}
void BM_FullCycle_OpenLoop(benchmark::State& state) {
  run_cycles(state, {"channels.0.controller={type: open_loop, waveform: {type: sine, "
                     "amplitude: 0.5, frequency_Hz: 1}}",
                     // open loop drifts: only a far force limit, so the cycle is timed running
                     "channels.0.limits={force_N: {lower: -1e9, upper: 1e9}}"});
}

}  // namespace

BENCHMARK(BM_FullCycle_Pid)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FullCycle_OpenLoop)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FullCycle_Tvcrc)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FullCycle_Nlc_Paper004Rig)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FullCycle_Lsfi_Paper004Rig)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
