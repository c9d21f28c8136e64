// The sim backend through rig::hal::Backend: configuration, signal chain, determinism, timing.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "rig/config.hpp"
#include "sim/sim_backend.hpp"

namespace rig::sim {
namespace {

struct Loaded {
  config::Document doc;
  std::unique_ptr<hal::Backend> backend;
  SimBackend& sim() { return static_cast<SimBackend&>(*backend); }
};

Loaded load(const std::string& yaml, std::size_t channels = 1) {
  Loaded l{config::load_text(yaml, "test.yaml", {}), nullptr};
  EXPECT_TRUE(l.doc.root.has_value());
  l.backend = make_backend(*l.doc.root, channels, 1.0e-3);
  return l;
}

const char* kNoisy = R"(
seed: 42
channels:
  - plant: config/rigs/paper000.yaml
    signals:
      force: {noise: 5.0}
      position: {noise: 1.0e-6}
)";

TEST(SimBackend, LoadsTheShippedRigsWithoutErrors) {
  for (const char* rig : {"paper000", "paper001", "paper003", "paper004"}) {
    auto l = load(std::string("channels:\n  - plant: config/rigs/") + rig + ".yaml\n");
    EXPECT_TRUE(l.doc.context->errors.empty()) << rig << "\n" << config::report(*l.doc.context);
    EXPECT_EQ(l.backend->name(), "sim");
    EXPECT_TRUE(l.backend->open());
  }
}

TEST(SimBackend, ReportsUnknownKeysAndWrongChannelCount) {
  auto l = load("channels:\n  - plant: config/rigs/paper000.yaml\n    signals: {forse: {}}\n", 2);
  const auto text = config::report(*l.doc.context);
  EXPECT_NE(text.find("forse"), std::string::npos) << text;
  EXPECT_NE(text.find("channels"), std::string::npos) << text;
}

TEST(SimBackend, RejectsAStepTooLongForTheStiffMode) {
  auto l = load("step_s: 1.0e-3\nchannels:\n  - plant: config/rigs/paper004.yaml\n");
  EXPECT_NE(config::report(*l.doc.context).find("step_s"), std::string::npos);
}

TEST(SimBackend, SameSeedGivesTheSameSamplesAndAnotherSeedDoesNot) {
  auto a = load(kNoisy);
  auto b = load(kNoisy);
  std::string other = kNoisy;
  other.replace(other.find("42"), 2, "43");
  auto c = load(other);
  CommandSet cmd;
  cmd.ch[0].valve_V = 0.5;
  bool differs = false;
  for (int k = 0; k < 200; ++k) {
    Sample sa, sb, sc;
    sa.t_s = sb.t_s = sc.t_s = 1.0e-3 * k;
    ASSERT_EQ(a.backend->read(sa), StepStatus::ok);
    ASSERT_EQ(b.backend->read(sb), StepStatus::ok);
    ASSERT_EQ(c.backend->read(sc), StepStatus::ok);
    ASSERT_EQ(sa.ch[0].force_N, sb.ch[0].force_N) << k;
    ASSERT_EQ(sa.ch[0].position_m, sb.ch[0].position_m) << k;
    differs = differs || sa.ch[0].force_N != sc.ch[0].force_N;
    ASSERT_EQ(a.backend->write(cmd), StepStatus::ok);
    ASSERT_EQ(b.backend->write(cmd), StepStatus::ok);
    ASSERT_EQ(c.backend->write(cmd), StepStatus::ok);
  }
  EXPECT_TRUE(differs);
}

// rigd serve restarts its loop after a reload in SAFE state: the new loop's clock starts at 0
// again, on the same simulated rig, whose physics must continue where it was.
TEST(SimBackend, ReopenedItReadsFromANewLoopsTimeZeroAndThePlantContinues) {
  auto l = load("channels:\n  - plant: config/rigs/paper000.yaml\n");
  ASSERT_TRUE(l.backend->open());
  CommandSet cmd;
  cmd.ch[0].valve_V = 0.5;
  cmd.station.hydraulics = Hydraulics::high;
  Sample s;
  for (int k = 0; k <= 300; ++k) {
    s.t_s = 1.0e-3 * k;
    ASSERT_EQ(l.backend->read(s), StepStatus::ok) << k;
    cmd.station.watchdog_toggle = (k % 2) == 0;
    ASSERT_EQ(l.backend->write(cmd), StepStatus::ok);
  }
  const double t_before = l.sim().plant(0).time_s();
  const double f_before = l.sim().plant(0).force_N();
  ASSERT_NEAR(t_before, 0.3, 1e-9);
  ASSERT_GT(std::abs(f_before), 10.0) << "the actuator loaded the specimen under the open valve";
  l.backend->close();
  ASSERT_TRUE(l.backend->open());
  Sample again;
  again.t_s = 0.0;
  EXPECT_EQ(l.backend->read(again), StepStatus::ok)
      << "t = 0 of the new loop is not time going back";
  // No time passed for the plant: it is where it was.
  EXPECT_DOUBLE_EQ(l.sim().plant(0).time_s(), t_before);
  EXPECT_DOUBLE_EQ(l.sim().plant(0).force_N(), f_before);
  again.t_s = 1.0e-3;
  EXPECT_EQ(l.backend->read(again), StepStatus::ok);
  EXPECT_NEAR(l.sim().plant(0).time_s(), t_before + 1.0e-3, 1e-12);
  // Time going back within one loop is still an error.
  again.t_s = 0.5e-3;
  EXPECT_EQ(l.backend->read(again), StepStatus::error);
}

TEST(SimBackend, NoiseHasTheConfiguredStandardDeviation) {
  auto l = load(kNoisy);
  // Static plant (valve at null): the force reading scatters around the true force.
  double sum = 0.0, sum2 = 0.0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    Sample s;
    s.t_s = 1.0e-3 * k;
    ASSERT_EQ(l.backend->read(s), StepStatus::ok);
    const double e = s.ch[0].force_N - l.sim().plant(0).force_N();
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(sd, 5.0, 0.3);  // +/- 6 % is ~4 standard errors of an SD estimate at n = 4000
  EXPECT_NEAR(mean, 0.0, 0.5);
}

TEST(SimBackend, MeasurementsAreQuantisedToTheAdcGrid) {
  auto l = load(R"(
channels:
  - plant: config/rigs/paper000.yaml
    signals:
      force: {scaling: {kind: current_loop, lo: -20000, hi: 20000}, adc: {min_V: 0, max_V: 10, bits: 12}}
)");
  ASSERT_TRUE(l.doc.context->errors.empty()) << config::report(*l.doc.context);
  CommandSet cmd;
  cmd.ch[0].valve_V = 0.3;
  cmd.station.hydraulics = Hydraulics::high;  // the sim starts with the HPU off
  ASSERT_EQ(l.backend->write(cmd), StepStatus::ok);
  // N per count: 40 kN over 16 mA; one count = 10 V / 4096 over 500 ohm.
  const double lsb = 40000.0 / 16.0e-3 * (10.0 / 4096.0 / 500.0);
  int distinct_counts = 0;
  double last = NAN;
  for (int k = 1; k <= 100; ++k) {
    Sample s;
    s.t_s = 1.0e-3 * k;
    ASSERT_EQ(l.backend->read(s), StepStatus::ok);
    const double f = s.ch[0].force_N;
    EXPECT_LE(std::abs(f - l.sim().plant(0).force_N()), 0.5 * lsb + 1e-9) << k;
    // On the grid: -20000 N at 4 mA = 2 V = 819.2 counts, so f = -20000 + (c - 819.2) lsb.
    const double c = (f + 20000.0) / lsb + 819.2;
    EXPECT_NEAR(c, std::round(c), 1e-6) << k;
    if (f != last) ++distinct_counts;
    last = f;
  }
  EXPECT_GT(distinct_counts, 10);  // the force did move across many counts
}

TEST(SimBackend, ValveCommandPassesThroughTheDacCounts) {
  auto l = load("channels:\n  - plant: config/rigs/paper000.yaml\n");
  CommandSet cmd;
  cmd.ch[0].valve_V = 1.23456;
  ASSERT_EQ(l.backend->write(cmd), StepStatus::ok);
  const double lsb = 20.0 / 65536.0;
  auto& sim = l.sim();
  EXPECT_LE(std::abs(sim.valve_V(0) - 1.23456), 0.5 * lsb);
  EXPECT_DOUBLE_EQ(sim.valve_V(0), -10.0 + sim.valve_counts(0) * lsb);
  EXPECT_DOUBLE_EQ(sim.plant(0).spool_command(), sim.valve_V(0) / 10.0);
  cmd.ch[0].valve_V = 25.0;  // beyond the D/A range
  ASSERT_EQ(l.backend->write(cmd), StepStatus::ok);
  EXPECT_EQ(sim.valve_counts(0), 65535u);
}

TEST(SimBackend, NonFiniteCommandIsAnErrorAndNullsTheValve) {
  auto l = load("channels:\n  - plant: config/rigs/paper000.yaml\n");
  CommandSet cmd;
  cmd.ch[0].valve_V = 5.0;
  ASSERT_EQ(l.backend->write(cmd), StepStatus::ok);
  cmd.ch[0].valve_V = NAN;
  EXPECT_EQ(l.backend->write(cmd), StepStatus::error);
  EXPECT_EQ(l.sim().valve_V(0), 0.0);
  cmd.ch[0].valve_V = 5.0;
  ASSERT_EQ(l.backend->write(cmd), StepStatus::ok);
  l.backend->safe();
  // safe() only stores the D/A register (it may run on another thread); the plant takes the
  // register's null code at the next read.
  EXPECT_EQ(l.sim().valve_V(0), 0.0);
  Sample s;
  s.t_s = 1.0e-3;
  ASSERT_EQ(l.backend->read(s), StepStatus::ok);
  EXPECT_EQ(l.sim().plant(0).spool_command(), 0.0);
}

TEST(SimBackend, ReadIntegratesUpToTheSampleTimeAndRejectsGoingBack) {
  auto l = load("channels:\n  - plant: config/rigs/paper000.yaml\n");
  Sample s;
  s.t_s = 0.0125;
  ASSERT_EQ(l.backend->read(s), StepStatus::ok);
  EXPECT_DOUBLE_EQ(l.sim().plant(0).time_s(), 0.0125);
  s.t_s = 0.01;
  EXPECT_EQ(l.backend->read(s), StepStatus::error);
  s.t_s = NAN;
  EXPECT_EQ(l.backend->read(s), StepStatus::error);
}

TEST(SimBackend, UnwiredSignalReadsMissingAndOthersValid) {
  auto l = load(
      "channels:\n  - plant: config/rigs/paper000.yaml\n    signals: {far_end_position: {wired: "
      "false}}\n");
  CommandSet cmd;
  cmd.station.hydraulics = Hydraulics::high;
  ASSERT_EQ(l.backend->write(cmd), StepStatus::ok);
  Sample s;
  s.t_s = 1.0;  // 20 HPU time constants: the supply has settled at its nominal 80 bar
  ASSERT_EQ(l.backend->read(s), StepStatus::ok);
  EXPECT_EQ(s.ch[0].fault[static_cast<std::size_t>(Signal::far_end_position)], Fault::missing);
  for (auto sig : {Signal::force, Signal::position, Signal::pressure_a, Signal::pressure_b,
                   Signal::supply, Signal::return_line}) {
    EXPECT_TRUE(s.ch[0].valid(sig)) << static_cast<int>(sig);
  }
  EXPECT_NEAR(s.ch[0].supply_Pa, 8.0e6, 1.0e3);
}

TEST(SimBackend, ConfiguredDisturbanceActsOnThePlant) {
  auto l = load(R"(
channels:
  - plant: config/rigs/paper000.yaml
    disturbance: {d1: {type: constant, value: 800}}
)");
  ASSERT_TRUE(l.doc.context->errors.empty()) << config::report(*l.doc.context);
  EXPECT_DOUBLE_EQ(l.sim().plant(0).d1_N(), 800.0);
  EXPECT_DOUBLE_EQ(l.sim().plant(0).d2_Paps(), 0.0);
}

}  // namespace
}  // namespace rig::sim
