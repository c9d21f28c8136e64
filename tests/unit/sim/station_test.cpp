// The station around the channels: HPU supply lag, watchdog relay, e-stop input, safe().
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/hpu.hpp"
#include "sim/sim_backend.hpp"
#include "sim_test_util.hpp"

namespace rig::sim {
namespace {

using testing::load_sim;
using testing::run_open_loop;

const char* kRig = "channels:\n  - plant: config/rigs/paper000.yaml\n";
constexpr double kSupply = 8.0e6, kReturn = 1.0e5;  // paper 000

TEST(Hpu, StartsOffWithTheSupplyAtReturnPressure) {
  auto l = load_sim(kRig);
  Sample s;
  s.t_s = 0.5;  // nothing commanded: the HPU stays off however long we wait
  ASSERT_EQ(l.backend->read(s), StepStatus::ok);
  EXPECT_EQ(l.sim().supply_Pa(0), kReturn);
  EXPECT_NEAR(s.ch[0].supply_Pa, kReturn, 2.0e3);  // one count of the 0..11.25 MPa transmitter
  EXPECT_EQ(l.sim().hydraulics_command(), Hydraulics::off);
}

TEST(Hpu, SupplyRisesFromOffToHighAsAFirstOrderLag) {
  auto l = load_sim(kRig + std::string("hpu: {time_constant_s: 0.08}\n"));
  ASSERT_TRUE(l.doc.context->errors.empty()) << l.errors();
  const auto c = run_open_loop(l.sim(), 400, 0.0);
  // p(t) = p_S + (p_R - p_S) e^{-t/tau}: 63.2 % of the step after one time constant.
  for (const auto& cycle : c) {
    const double t = cycle.sample.t_s;
    const double expected = kSupply + (kReturn - kSupply) * std::exp(-t / 0.08);
    EXPECT_NEAR(cycle.true_supply_Pa, expected, 1e-6 * kSupply) << t;
  }
  EXPECT_NEAR(c[80].true_supply_Pa, kReturn + 0.632 * (kSupply - kReturn), 2.0e3);
}

TEST(Hpu, LowPressureDefaultsToAFifthOfNominalAndCanBeConfigured) {
  for (const auto& [yaml, expected] :
       {std::pair{std::string(kRig), 0.2 * kSupply},
        std::pair{kRig + std::string("hpu: {low_Pa: 3.0e6}\n"), 3.0e6}}) {
    auto l = load_sim(yaml);
    ASSERT_TRUE(l.doc.context->errors.empty()) << l.errors();
    CommandSet cmd;
    cmd.station.hydraulics = Hydraulics::low;
    ASSERT_EQ(l.backend->write(cmd), StepStatus::ok);
    Sample s;
    s.t_s = 1.0;  // 20 time constants
    ASSERT_EQ(l.backend->read(s), StepStatus::ok);
    EXPECT_NEAR(l.sim().supply_Pa(0), expected, 1e-6 * kSupply);
  }
}

TEST(Hpu, ValveFlowUsesTheCurrentSupply) {
  // The same open valve moves the piston far less with the HPU off than at full pressure.
  double travel[2];
  for (int high = 0; high < 2; ++high) {
    auto l = load_sim(kRig);
    CommandSet cmd;
    cmd.ch[0].valve_V = 2.0;
    cmd.station.hydraulics = high ? Hydraulics::high : Hydraulics::off;
    ASSERT_EQ(l.backend->write(cmd), StepStatus::ok);
    Sample s;
    s.t_s = 0.5;
    ASSERT_EQ(l.backend->read(s), StepStatus::ok);
    travel[high] = l.sim().plant(0).state().position_m;
  }
  EXPECT_GT(travel[1], 1.0e-3);
  EXPECT_LT(std::abs(travel[0]), 0.2 * travel[1]);
}

TEST(Hpu, RejectsALowPressureOutsideReturnToSupplyAndUnknownKeys) {
  auto l = load_sim(kRig + std::string("hpu: {low_Pa: 9.0e6, tau: 1}\n"));
  const auto e = l.errors();
  EXPECT_NE(e.find("low_Pa"), std::string::npos) << e;
  EXPECT_NE(e.find("tau"), std::string::npos) << e;
}

// Loop at 1 kHz with hydraulics high that toggles its watchdog output up to `stop_ms` and
// again from `resume_ms`; returns the relay state and supply per cycle.
struct RelayRun {
  std::vector<bool> energised;
  std::vector<double> supply;
};
RelayRun run_relay(testing::LoadedSim& l, int cycles, int stop_ms, int resume_ms) {
  RelayRun r;
  CommandSet cmd;
  cmd.station.hydraulics = Hydraulics::high;
  Sample s;
  for (int k = 0; k < cycles; ++k) {
    s.t_s = 1.0e-3 * k;
    EXPECT_EQ(l.backend->read(s), StepStatus::ok);
    r.energised.push_back(l.sim().relay_energised());
    r.supply.push_back(l.sim().supply_Pa(0));
    if (k < stop_ms || k >= resume_ms) cmd.station.watchdog_toggle = !cmd.station.watchdog_toggle;
    EXPECT_EQ(l.backend->write(cmd), StepStatus::ok);
  }
  return r;
}

TEST(WatchdogRelay, DropsTheHydraulicsWhenTheToggleStopsAndPicksUpWhenItMovesAgain) {
  auto l = load_sim(kRig + std::string("watchdog_relay: {timeout_s: 0.02}\n"));
  ASSERT_TRUE(l.doc.context->errors.empty()) << l.errors();
  const auto r = run_relay(l, 900, 400, 700);
  // The last toggle change is written after the read at k = 399 (t = 0.399 s); the relay
  // holds for 20 ms from there and the read whose interval starts at 0.421 s sees it dropped.
  EXPECT_GT(r.supply[399], 0.99 * kSupply);
  for (int k = 2; k <= 419; ++k) EXPECT_TRUE(r.energised[k]) << k;
  for (int k = 421; k <= 700; ++k) EXPECT_FALSE(r.energised[k]) << k;
  // Then the supply decays as the HPU's lag towards return pressure.
  EXPECT_NEAR(r.supply[420 + 250], kReturn, 0.01 * kSupply);
  // Toggling again picks the relay up and the supply rises again.
  EXPECT_TRUE(r.energised[702]);
  EXPECT_GT(r.supply.back(), 0.95 * kSupply);
}

TEST(WatchdogRelay, NeverPicksUpForALoopThatDoesNotToggle) {
  auto l = load_sim(kRig + std::string("watchdog_relay: {timeout_s: 0.02}\n"));
  const auto r = run_relay(l, 300, 0, 1000000);
  EXPECT_EQ(r.supply.back(), kReturn);
  EXPECT_FALSE(r.energised.back());
}

TEST(WatchdogRelay, AbsentRelayLeavesTheHydraulicsToTheCommand) {
  auto l = load_sim(kRig);
  const auto r = run_relay(l, 300, 0, 1000000);  // never toggles
  EXPECT_GT(r.supply.back(), 0.99 * kSupply);
}

TEST(WatchdogRelay, RequiresItsTimeout) {
  auto l = load_sim(kRig + std::string("watchdog_relay: {}\n"));
  EXPECT_NE(l.errors().find("timeout_s"), std::string::npos) << l.errors();
}

TEST(Estop, ChainReadsClosedOnAHealthyRig) {
  auto l = load_sim(kRig);
  Sample s;
  s.inputs.estop_closed = false;  // read() must fill it, not leave it
  ASSERT_EQ(l.backend->read(s), StepStatus::ok);
  EXPECT_TRUE(s.inputs.estop_closed);
}

TEST(Safe, NullsTheValvesTurnsTheHydraulicsOffAndHoldsTheFarEnds) {
  auto l = load_sim(kRig);
  auto& sim = l.sim();
  CommandSet cmd;
  cmd.ch[0].valve_V = 1.0;
  cmd.ch[0].far_end = {0.0, 0.01, 0.0, 0.0};  // far end moving at 10 mm/s
  cmd.station.hydraulics = Hydraulics::high;
  Sample s;
  for (int k = 0; k < 300; ++k) {
    s.t_s = 1.0e-3 * k;
    ASSERT_EQ(sim.read(s), StepStatus::ok);
    if (k == 0) {
      ASSERT_EQ(sim.write(cmd), StepStatus::ok);
    }
  }
  ASSERT_GT(sim.supply_Pa(0), 0.99 * kSupply);
  sim.safe();
  // +/-10 V over 16 bit: 0 V is code 10 / (20 / 65536) = 32768, exactly 0 V.
  EXPECT_EQ(sim.valve_counts(0), 32768u);
  EXPECT_EQ(sim.valve_V(0), 0.0);
  EXPECT_EQ(sim.hydraulics_command(), Hydraulics::off);
  s.t_s = 0.3;
  ASSERT_EQ(sim.read(s), StepStatus::ok);
  const double far = sim.plant(0).far_end_position_m();
  EXPECT_EQ(sim.plant(0).spool_command(), 0.0);
  for (int k = 301; k < 800; ++k) {
    s.t_s = 1.0e-3 * k;
    ASSERT_EQ(sim.read(s), StepStatus::ok);
  }
  EXPECT_EQ(sim.plant(0).far_end_position_m(), far);
  EXPECT_NEAR(sim.supply_Pa(0), kReturn, 0.001 * kSupply);  // 10 time constants later
}

}  // namespace
}  // namespace rig::sim
