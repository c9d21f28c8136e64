// read()/write() must not allocate: every operator new in this test binary is counted.
#include <gtest/gtest.h>

#include "rig/config.hpp"
#include "sim/sim_backend.hpp"
#include "support/allocation_counter.hpp"

namespace rig::sim {
namespace {

TEST(SimBackend, ReadAndWriteDoNotAllocate) {
  auto doc = config::load_text(R"(
channels:
  - plant: config/rigs/paper000.yaml
    disturbance: {d1: {type: sine, amplitude: 2000, frequency_Hz: 2}}
    signals: {force: {noise: 2.0}}
  - plant: config/rigs/paper003.yaml
)",
                               "test.yaml", {});
  auto backend = make_backend(*doc.root, 2, 1.0e-3);
  ASSERT_TRUE(doc.context->errors.empty()) << config::report(*doc.context);
  Sample sample;
  CommandSet cmd;
  const rig::testing::CountAllocations counter;
  for (int k = 0; k < 2000; ++k) {
    sample.t_s = 1.0e-3 * k;
    ASSERT_EQ(backend->read(sample), StepStatus::ok);
    cmd.ch[0].valve_V = 0.001 * sample.ch[0].force_N;
    cmd.ch[1].valve_V = 1.0;
    ASSERT_EQ(backend->write(cmd), StepStatus::ok);
  }
  backend->safe();
  EXPECT_EQ(counter.count(), 0);
}

TEST(SimBackend, ReadAndWriteDoNotAllocateWithEveryInjectionKindArmed) {
  auto doc = config::load_text(
      "watchdog_relay: {timeout_s: 0.02}\nchannels:\n  - plant: config/rigs/paper000.yaml\n",
      "test.yaml", {});
  auto backend = make_backend(*doc.root, 1, 1.0e-3);
  ASSERT_TRUE(doc.context->errors.empty()) << config::report(*doc.context);
  auto& sim = static_cast<SimBackend&>(*backend);
  for (auto kind : kInjectionKinds) {
    Injection in;
    in.kind = kind;
    in.at_s = 0.1;
    in.duration_s = 0.05;
    in.magnitude = kind == InjectionKind::slow_read ? 1.0e-5 : 0.01;
    if (kind == InjectionKind::open_circuit) in.magnitude = 2.0;
    sim.inject(in);
  }
  Sample sample;
  CommandSet cmd;
  cmd.station.hydraulics = Hydraulics::high;
  const rig::testing::CountAllocations counter;
  for (int k = 0; k < 300; ++k) {
    sample.t_s = 1.0e-3 * k;
    (void)backend->read(sample);
    cmd.ch[0].valve_V = 0.5;
    cmd.station.watchdog_toggle = !cmd.station.watchdog_toggle;
    (void)backend->write(cmd);
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_EQ(sim.injections(), kInjectionKindCount);
}

}  // namespace
}  // namespace rig::sim
