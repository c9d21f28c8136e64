// The supervisor's share of a cycle: validity of all seven signals, the limit detectors (the
// default job's five commissioned ones, then 16 to see the per-detector cost) and the command
// limits, on one channel of a running station, with events going to the SPSC event log.
#include <benchmark/benchmark.h>

#include <cmath>

#include "safety/event_log.hpp"
#include "safety/supervisor.hpp"

namespace {

using rig::safety::Quantity;

rig::safety::ChannelSafety channel_with(int detectors) {
  rig::safety::ChannelSafety c;
  const Quantity quantities[] = {Quantity::force, Quantity::position, Quantity::tracking_error,
                                 Quantity::supply, Quantity::valve_command};
  for (int i = 0; i < detectors; ++i) {
    rig::safety::LimitSpec s;
    s.quantity = quantities[i % 5];
    s.lower = -1e12;
    s.upper = 1e12;
    s.persistence = 5;
    c.limits.push_back(s);
  }
  for (auto& v : c.validity) v = {200, 1e12};
  c.used_signals = 1u;  // force
  return c;
}

void BM_SupervisorCycle(benchmark::State& state) {
  rig::safety::EventLog events(4096);
  rig::safety::Supervisor sup({channel_with(static_cast<int>(state.range(0)))}, &events);
  rig::safety::Stamp at;
  for (const auto c : {rig::safety::Command::hydraulics_low, rig::safety::Command::hydraulics_high,
                       rig::safety::Command::start}) {
    (void)sup.request(c, at);
  }
  rig::Sample y;
  rig::ChannelCommand u;
  rig::safety::Event sink;
  std::uint64_t k = 0;
  for (auto _ : state) {
    const double t = 1e-3 * static_cast<double>(++k);
    y.ch[0].force_N = 3000.0 * std::sin(6.283 * t);
    y.ch[0].position_m = 0.006 * std::sin(6.283 * t);
    y.ch[0].supply_Pa = 8e6 + static_cast<double>(k % 7);
    for (auto& f : y.ch[0].fault) f = rig::Fault::none;
    at = {t, k};
    sup.validate(y, 1e-3, at);
    benchmark::DoNotOptimize(sup.check_measured(0, y.ch[0], 10.0, at));
    u.valve_V = 1.0;
    benchmark::DoNotOptimize(sup.check_command(0, u, at));
    while (events.pop(sink)) {
    }
  }
  state.counters["faulted"] = sup.interlock().faulted() ? 1.0 : 0.0;
}
BENCHMARK(BM_SupervisorCycle)->Arg(5)->Arg(16);

}  // namespace

BENCHMARK_MAIN();
