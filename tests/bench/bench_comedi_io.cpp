// The comedi device's per-cycle cost above the COMEDI_INSNLIST ioctl: read() of 7 analog inputs
// and 2 DIO inputs, write() of 1 analog output and 2 DIO outputs, through the ComediApi seam.
// "bare": the seam returns at once (the device's own work: filling the lists, converting counts
// through the polynomials, gathering bits); "fake_board": the in-memory board of the unit tests
// also runs the instructions.
#if __has_include("comedi/comedi_device.hpp")
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "comedi/comedi_device.hpp"
#include "tests/unit/comedi/fake_comedi.hpp"

namespace {

namespace daq = rig::hal::daq;
using rig::comedi::testing::FakeBoard;
using rig::comedi::testing::FakeComedi;

daq::IoPlan cycle_plan() {
  daq::IoPlan plan;
  for (unsigned c = 0; c < 7; ++c) {
    daq::AnalogLine a;
    a.channel = c;
    plan.analog_inputs.push_back(a);
  }
  plan.analog_outputs.push_back(daq::AnalogLine{});
  plan.digital_inputs = {{-1, 0, false}, {-1, 1, false}};
  plan.digital_outputs = {{-1, 8, true}, {-1, 9, false}};
  return plan;
}

void comedi_cycle(benchmark::State& state, bool pass_through) {
  FakeBoard board = rig::comedi::testing::standard_board();
  board.pass_through = pass_through;
  rig::comedi::ComediDevice device("io0", {"/dev/comedi0", {}, {}},
                                   std::make_unique<FakeComedi>(board));
  daq::Resolved resolved;
  if (!device.open().ok || !device.configure(cycle_plan(), resolved).ok) {
    state.SkipWithError("configure failed");
    return;
  }
  daq::InputFrame in;
  daq::OutputFrame out;
  std::uint32_t k = 0;
  for (auto _ : state) {
    ++k;
    benchmark::DoNotOptimize(device.read(in));
    out.value[0] = 0.5 * in.value[0];
    out.digital = k & 3u;
    benchmark::DoNotOptimize(device.write(out));
    benchmark::ClobberMemory();
  }
  state.counters["lists_per_cycle"] =
      static_cast<double>(board.insnlist_calls) / static_cast<double>(state.iterations());
}

void BM_ComediCycle_BareSeam(benchmark::State& state) {
  comedi_cycle(state, true);
}
void BM_ComediCycle_FakeBoard(benchmark::State& state) {
  comedi_cycle(state, false);
}

}  // namespace

BENCHMARK(BM_ComediCycle_BareSeam);
BENCHMARK(BM_ComediCycle_FakeBoard);
#else
#include <benchmark/benchmark.h>  // built without hal/comedi: nothing to time
#endif
BENCHMARK_MAIN();
