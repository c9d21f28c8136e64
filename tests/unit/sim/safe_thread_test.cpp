// safe() from another thread or a signal handler while the RT thread is inside read()/write():
// the contract of rig::hal::Backend::safe(). Build this binary once with -fsanitize=thread to
// prove the absence of data races (see hal/sim/README.md).
#include <gtest/gtest.h>

#include <atomic>
#include <csignal>
#include <thread>

#include "sim/sim_backend.hpp"
#include "sim_test_util.hpp"

namespace rig::sim {
namespace {

using testing::load_sim;

const char* kRig = R"(
channels:
  - plant: config/rigs/paper000.yaml
    signals: {force: {noise: 2.0}}
  - plant: config/rigs/paper003.yaml
)";

TEST(Safe, HammeredFromAnotherThreadWhileTheLoopRunsNeverTearsARegister) {
  auto l = load_sim(kRig, 2);
  ASSERT_TRUE(l.doc.context->errors.empty()) << l.errors();
  auto& sim = l.sim();
  // The only codes channel 0's D/A may ever hold: the loop's +/-2 V and safe()'s null.
  const auto plus = hal::volts_to_counts(2.0, hal::Converter{});
  const auto minus = hal::volts_to_counts(-2.0, hal::Converter{});
  const auto null = hal::volts_to_counts(0.0, hal::Converter{});
  std::atomic<bool> stop{false};
  std::atomic<long> calls{0}, torn{0};
  std::thread watchdog([&] {
    while (!stop.load()) {
      sim.safe();
      const auto c = sim.valve_counts(0);
      if (c != plus && c != minus && c != null) torn.fetch_add(1);
      const auto h = sim.hydraulics_command();
      if (h != Hydraulics::off && h != Hydraulics::high) torn.fetch_add(1);
      calls.fetch_add(1);
    }
  });
  Sample s;
  CommandSet cmd;
  cmd.station.hydraulics = Hydraulics::high;
  int bad = 0;
  for (int k = 0; k < 20000; ++k) {
    s.t_s = 1.0e-4 * k;  // 0.1 ms cycles: many reads per second of wall time
    bad += sim.read(s) != StepStatus::ok;
    cmd.ch[0].valve_V = k % 2 == 0 ? 2.0 : -2.0;
    cmd.ch[1].valve_V = 0.5;
    cmd.station.watchdog_toggle = !cmd.station.watchdog_toggle;
    bad += sim.write(cmd) != StepStatus::ok;
  }
  stop.store(true);
  watchdog.join();
  EXPECT_EQ(bad, 0);
  EXPECT_EQ(torn.load(), 0);
  EXPECT_GT(calls.load(), 100);  // the two really overlapped
  // After the last safe() the next read applies it: every valve at null, hydraulics off.
  sim.safe();
  s.t_s += 1.0e-4;
  ASSERT_EQ(sim.read(s), StepStatus::ok);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(sim.valve_V(i), 0.0) << i;
    EXPECT_EQ(sim.plant(i).spool_command(), 0.0) << i;
  }
  EXPECT_EQ(sim.hydraulics_command(), Hydraulics::off);
}

SimBackend* g_sim = nullptr;
extern "C" void on_signal(int) {
  g_sim->safe();
}

TEST(Safe, WorksFromASignalHandler) {
  auto l = load_sim(kRig, 2);
  auto& sim = l.sim();
  g_sim = &sim;
  CommandSet cmd;
  cmd.ch[0].valve_V = 3.0;
  cmd.station.hydraulics = Hydraulics::high;
  ASSERT_EQ(sim.write(cmd), StepStatus::ok);
  ASSERT_NE(sim.valve_V(0), 0.0);
  auto* previous = std::signal(SIGUSR1, on_signal);
  ASSERT_EQ(std::raise(SIGUSR1), 0);
  std::signal(SIGUSR1, previous);
  EXPECT_EQ(sim.valve_V(0), 0.0);
  EXPECT_EQ(sim.hydraulics_command(), Hydraulics::off);
  g_sim = nullptr;
}

}  // namespace
}  // namespace rig::sim
