// Every fault-injection kind against its physically expected effect, computed independently:
// a run with the fault is compared cycle by cycle with a fault-free twin (same seed, same
// commands), so everything outside the fault must match exactly and the difference inside it
// must be what the fault means.
#include "sim/injection.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "sim/sim_backend.hpp"
#include "sim_test_util.hpp"

namespace rig::sim {
namespace {

using testing::Cycle;
using testing::idx;
using testing::load_sim;
using testing::loop_lsb;
using testing::run_open_loop;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Paper 000's rig with noisy force and position, so that a stuck or injected reading cannot
// coincide with a healthy one by accident.
const char* kRig = R"(
seed: 7
channels:
  - plant: config/rigs/paper000.yaml
    signals:
      force: {noise: 3.0}
      position: {noise: 2.0e-6}
)";

// Default transmitter spans of paper 000 (sim_config.cpp's default_signals): force
// +/- 1.25 p_S A = 18.8 kN, position +/- 0.6 stroke = 60 mm.
constexpr double kForceSpan = 1.25 * 8.0e6 * 1.88e-3;
constexpr double kPositionSpan = 0.06;

double value(const Cycle& c, Signal s) {
  const auto& y = c.sample.ch[0];
  return s == Signal::force ? y.force_N : y.position_m;
}
Fault fault(const Cycle& c, Signal s) {
  return c.sample.ch[0].fault[idx(s)];
}
bool inside(double t, double at, double duration) {
  return t >= at - 1e-9 && t < at + duration - 1e-9;
}

struct Twin {
  std::vector<Cycle> healthy;
  std::vector<Cycle> faulty;
};

Twin run_twin(const Injection& in, int cycles, const char* yaml = kRig) {
  auto a = load_sim(yaml);
  auto b = load_sim(yaml);
  EXPECT_TRUE(a.doc.context->errors.empty()) << a.errors();
  b.sim().inject(in);
  return {run_open_loop(a.sim(), cycles), run_open_loop(b.sim(), cycles)};
}

Injection make(InjectionKind kind, double at_s, double duration_s, double magnitude = NAN,
               Signal s = Signal::force) {
  Injection in;
  in.kind = kind;
  in.signal = s;
  in.at_s = at_s;
  in.duration_s = duration_s;
  in.magnitude = magnitude;
  return in;
}

TEST(Injection, OpenCircuitReadsBelowRangeOnTheFirstReadAfterOnsetAndValidAfter) {
  const auto r = run_twin(make(InjectionKind::open_circuit, 0.25, 0.1), 500);
  // 2 mA on a 4-20 mA loop over [-F, F]: -F + 2F (2 - 4) / 16 = -1.25 F.
  const double expected = -1.25 * kForceSpan;
  for (const auto& c : r.faulty) {
    const double t = c.sample.t_s;
    if (inside(t, 0.25, 0.1)) {
      EXPECT_EQ(fault(c, Signal::force), Fault::below_range) << t;
      EXPECT_NEAR(value(c, Signal::force), expected, loop_lsb(-kForceSpan, kForceSpan)) << t;
    } else {
      EXPECT_EQ(fault(c, Signal::force), Fault::none) << t;
    }
    EXPECT_EQ(fault(c, Signal::position), Fault::none) << t;  // only the one signal
  }
  // The plant never knew: the truth is the twin's.
  EXPECT_EQ(r.faulty.back().true_force_N, r.healthy.back().true_force_N);
}

TEST(Injection, OpenCircuitAtTheLiveZeroIsNotDetectable) {
  // 4 mA is the bottom of the span, not a fault: the magnitude really is the loop current.
  const auto r = run_twin(make(InjectionKind::open_circuit, 0.1, kInf, 4.0), 200);
  const auto& c = r.faulty.back();
  EXPECT_EQ(fault(c, Signal::force), Fault::none);
  EXPECT_NEAR(value(c, Signal::force), -kForceSpan, loop_lsb(-kForceSpan, kForceSpan));
}

TEST(Injection, StuckRepeatsTheOnsetReadingWhileTheTruthMoves) {
  const auto r = run_twin(make(InjectionKind::stuck, 0.2, 0.3, NAN, Signal::position), 700);
  const double lsb = loop_lsb(-kPositionSpan, kPositionSpan);
  double held = NAN, truth_lo = 1e9, truth_hi = -1e9;
  int held_reads = 0;
  for (std::size_t k = 0; k < r.faulty.size(); ++k) {
    const auto& c = r.faulty[k];
    const double t = c.sample.t_s;
    if (inside(t, 0.2, 0.3)) {
      if (std::isnan(held)) held = value(c, Signal::position);
      EXPECT_EQ(value(c, Signal::position), held) << t;
      EXPECT_EQ(fault(c, Signal::position), Fault::none) << t;  // the supervisor must notice
      truth_lo = std::min(truth_lo, c.true_position_m);
      truth_hi = std::max(truth_hi, c.true_position_m);
      ++held_reads;
    } else {
      EXPECT_EQ(value(c, Signal::position), value(r.healthy[k], Signal::position)) << t;
    }
  }
  EXPECT_EQ(held_reads, 300);
  EXPECT_GT(truth_hi - truth_lo, 50.0 * lsb);  // the position really moved meanwhile
}

TEST(Injection, SpikeOffsetsExactlyOneSampleByItsMagnitude) {
  const auto r = run_twin(make(InjectionKind::spike, 0.4, 0.05, 500.0), 600);
  const double lsb = loop_lsb(-kForceSpan, kForceSpan);
  int differing = 0;
  for (std::size_t k = 0; k < r.faulty.size(); ++k) {
    const double d = value(r.faulty[k], Signal::force) - value(r.healthy[k], Signal::force);
    if (d != 0.0) {
      ++differing;
      EXPECT_NEAR(r.faulty[k].sample.t_s, 0.4, 1e-9);
      EXPECT_NEAR(d, 500.0, lsb);  // both quantised: at most one count apart
    }
  }
  EXPECT_EQ(differing, 1);
}

TEST(Injection, NoiseBurstAddsGaussianNoiseOfTheGivenDeviationOnlyInsideTheBurst) {
  const auto in = make(InjectionKind::noise_burst, 0.2, 0.8, 40.0);
  const auto r = run_twin(in, 1200);
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < r.faulty.size(); ++k) {
    const double d = value(r.faulty[k], Signal::force) - value(r.healthy[k], Signal::force);
    if (inside(r.faulty[k].sample.t_s, 0.2, 0.8)) {
      sum += d;
      sum2 += d * d;
      ++n;
    } else {
      EXPECT_EQ(d, 0.0) << r.faulty[k].sample.t_s;
    }
  }
  ASSERT_EQ(n, 800);
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  // SE of an SD estimate at n = 800 is 2.5 %; 10 % is 4 SE. Mean: 4 SE = 4 * 40 / sqrt(800).
  EXPECT_NEAR(sd, 40.0, 4.0);
  EXPECT_NEAR(mean, 0.0, 5.7);
  // Seeded: the same injection on the same rig gives the same burst.
  const auto again = run_twin(in, 1200);
  for (std::size_t k = 0; k < r.faulty.size(); ++k)
    ASSERT_EQ(value(again.faulty[k], Signal::force), value(r.faulty[k], Signal::force)) << k;
}

TEST(Injection, OffsetDriftGrowsAtItsRateFromOnset) {
  const double rate = 2.0e-3;  // m/s
  const auto r =
      run_twin(make(InjectionKind::offset_drift, 0.3, kInf, rate, Signal::position), 800);
  const double lsb = loop_lsb(-kPositionSpan, kPositionSpan);
  for (std::size_t k = 0; k < r.faulty.size(); ++k) {
    const double t = r.faulty[k].sample.t_s;
    const double d = value(r.faulty[k], Signal::position) - value(r.healthy[k], Signal::position);
    const double expected = t >= 0.3 - 1e-9 ? rate * (t - 0.3) : 0.0;
    EXPECT_NEAR(d, expected, 1.0001 * lsb) << t;
  }
  // 1 mm after 0.5 s: far more than quantisation, so the test is not vacuous.
  EXPECT_GT(rate * (0.799 - 0.3), 100.0 * lsb);
}

TEST(Injection, NanDeliversNaNWithoutAFault) {
  const auto r = run_twin(make(InjectionKind::nan, 0.1, 0.05), 300);
  for (const auto& c : r.faulty) {
    const double t = c.sample.t_s;
    EXPECT_EQ(std::isnan(value(c, Signal::force)), inside(t, 0.1, 0.05)) << t;
    EXPECT_EQ(fault(c, Signal::force), Fault::none) << t;
  }
}

TEST(Injection, SpecimenFailureDropsTheForcePerDeflectionByItsMagnitude) {
  // Pump the piston 0.1 s into the specimen once the HPU is up, then hold the valve at null:
  // the load-cell force is then stiffness * deflection. A failure at 0.5 s leaves the
  // deflection (a state) continuous while the force falls to 2 %.
  auto l = load_sim(kRig);
  auto& sim = l.sim();
  sim.inject(make(InjectionKind::specimen_failure, 0.5, kInf, 0.02));
  std::vector<double> per_deflection, force;
  Sample s;
  CommandSet cmd;
  cmd.station.hydraulics = Hydraulics::high;
  for (int k = 0; k <= 501; ++k) {
    s.t_s = 1.0e-3 * k;
    ASSERT_EQ(sim.read(s), StepStatus::ok);
    const auto& plant = sim.plant(0);
    force.push_back(plant.force_N());
    per_deflection.push_back(plant.force_N() /
                             (plant.state().position_m - plant.far_end_position_m()));
    cmd.ch[0].valve_V = s.t_s >= 0.25 && s.t_s < 0.35 ? 1.0 : 0.0;
    ASSERT_EQ(sim.write(cmd), StepStatus::ok);
  }
  const double k_s = sim.plant(0).params().mechanics.specimen.stiffness_N_per_m;
  EXPECT_GT(std::abs(force[499]), 500.0);             // the specimen was really loaded
  EXPECT_NEAR(per_deflection[499], k_s, 0.05 * k_s);  // intact: k (the damping term is small)
  EXPECT_NEAR(per_deflection[501] / per_deflection[499], 0.02, 0.002);
}

TEST(Injection, SupplyLossDecaysTheSupplyExponentiallyWithTheHpuTimeConstant) {
  auto l = load_sim(kRig);
  auto& sim = l.sim();
  sim.inject(make(InjectionKind::supply_loss, 0.5, kInf));
  const auto c = run_open_loop(sim, 800);
  const double p_r = 1.0e5, tau = 0.05;  // paper 000's return; the documented default lag
  const double p0 = c[500].true_supply_Pa;
  EXPECT_GT(p0, 0.99 * 8.0e6);  // 10 time constants after the command: at nominal
  for (std::size_t k = 500; k < c.size(); ++k) {
    const double t = c[k].sample.t_s - 0.5;
    const double expected = p_r + (p0 - p_r) * std::exp(-t / tau);
    EXPECT_NEAR(c[k].true_supply_Pa, expected, 1e-6 * p0) << t;
    // The transmitter reports it (0..1.25 x relief cracking over 4-20 mA, 16 bit).
    EXPECT_NEAR(c[k].sample.ch[0].supply_Pa, c[k].true_supply_Pa, 2.0e3) << t;
  }
}

TEST(Injection, ValveNullShiftDrivesThePistonInItsDirectionAtZeroCommand) {
  for (double shift : {0.02, -0.02}) {
    auto healthy = load_sim(kRig);
    auto faulty = load_sim(kRig);
    faulty.sim().inject(make(InjectionKind::valve_null_shift, 0.2, kInf, shift));
    const auto a = run_open_loop(healthy.sim(), 500, 0.0);
    const auto b = run_open_loop(faulty.sim(), 500, 0.0);
    // At 0 V with the HPU up a zero-lapped valve holds the piston; a shifted null meters oil
    // into A (shift > 0: extends) or B (retracts) until the specimen balances the pressures.
    const double drift = b.back().true_position_m - a.back().true_position_m;
    EXPECT_GT(drift * shift, 0.0) << shift;
    EXPECT_GT(std::abs(drift), 1.0e-3) << shift;
    EXPECT_LT(std::abs(a.back().true_position_m), 1.0e-5);
    EXPECT_EQ(b[199].true_position_m, a[199].true_position_m);  // nothing before onset
  }
}

TEST(Injection, StuckSpoolStaysWhereItWasAtOnsetAndMovesAgainAfter) {
  auto l = load_sim(kRig);
  auto& sim = l.sim();
  sim.inject(make(InjectionKind::stuck_spool, 0.1, 0.2));
  const auto c = run_open_loop(sim, 400, 2.0);
  const double frozen = c[100].spool;  // the read at 0.1 s integrated up to the onset
  EXPECT_GT(std::abs(frozen), 0.01);
  for (std::size_t k = 100; k < 300; ++k) EXPECT_EQ(c[k].spool, frozen) << k;
  EXPECT_NE(c[310].spool, frozen);
  // The command kept moving meanwhile (2 V at 2 Hz), so a free spool would have moved.
  EXPECT_GT(std::abs(c[225].spool - c[100].spool) + std::abs(c[350].spool - frozen), 0.01);
}

TEST(Injection, HalReadErrorFailsReadsWhileActiveButStillFillsTheSample) {
  const auto r = run_twin(make(InjectionKind::hal_read_error, 0.1, 0.01), 200);
  for (std::size_t k = 0; k < r.faulty.size(); ++k) {
    const auto& c = r.faulty[k];
    EXPECT_EQ(c.read == StepStatus::error, inside(c.sample.t_s, 0.1, 0.01)) << c.sample.t_s;
    EXPECT_EQ(value(c, Signal::force), value(r.healthy[k], Signal::force));
  }
}

TEST(Injection, HalWriteErrorFailsWritesAndLeavesTheOutputsAsTheyWere) {
  auto l = load_sim(kRig);
  auto& sim = l.sim();
  sim.inject(make(InjectionKind::hal_write_error, 0.1, 0.01));
  Sample s;
  CommandSet cmd;
  for (int k = 0; k < 200; ++k) {
    s.t_s = 1.0e-3 * k;
    ASSERT_EQ(sim.read(s), StepStatus::ok);
    const auto before = sim.valve_counts(0);
    cmd.ch[0].valve_V = 0.01 * k;  // a new code every cycle
    cmd.station.hydraulics = k % 2 == 0 ? Hydraulics::high : Hydraulics::low;
    const auto hydraulics_before = sim.hydraulics_command();
    const bool failing = inside(s.t_s, 0.1, 0.01);
    EXPECT_EQ(sim.write(cmd) == StepStatus::error, failing) << s.t_s;
    if (failing) {
      EXPECT_EQ(sim.valve_counts(0), before) << s.t_s;
      EXPECT_EQ(sim.hydraulics_command(), hydraulics_before) << s.t_s;
    } else {
      EXPECT_NEAR(sim.valve_V(0), cmd.ch[0].valve_V, 20.0 / 65536.0) << s.t_s;
    }
  }
}

TEST(Injection, EstopOpenOpensTheChainOnlyWhileActive) {
  const auto r = run_twin(make(InjectionKind::estop_open, 0.05, 0.02), 100);
  for (const auto& c : r.faulty) {
    EXPECT_EQ(c.sample.inputs.estop_closed, !inside(c.sample.t_s, 0.05, 0.02)) << c.sample.t_s;
  }
  for (const auto& c : r.healthy) EXPECT_TRUE(c.sample.inputs.estop_closed);
}

TEST(Injection, SlowReadBurnsItsMagnitudeOfRealTimePerRead) {
  auto l = load_sim(kRig);
  auto& sim = l.sim();
  sim.inject(make(InjectionKind::slow_read, 0.01, 0.005, 3.0e-3));
  std::vector<double> inside_s, outside_s;
  Sample s;
  for (int k = 0; k < 30; ++k) {
    s.t_s = 1.0e-3 * k;
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_EQ(sim.read(s), StepStatus::ok);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    (inside(s.t_s, 0.01, 0.005) ? inside_s : outside_s).push_back(wall);
  }
  ASSERT_EQ(inside_s.size(), 5u);
  for (double w : inside_s) EXPECT_GE(w, 3.0e-3);
  std::nth_element(outside_s.begin(), outside_s.begin() + outside_s.size() / 2, outside_s.end());
  EXPECT_LT(outside_s[outside_s.size() / 2], 1.0e-3);  // a 1 ms paper000 read is ~10 us
}

TEST(Injection, ClearInjectionsRestoresTheHealthyRig) {
  auto l = load_sim(kRig);
  auto& sim = l.sim();
  sim.inject(make(InjectionKind::estop_open, 0.0, kInf));
  sim.inject(make(InjectionKind::open_circuit, 0.0, kInf));
  EXPECT_EQ(sim.injections(), 2u);
  Sample s;
  ASSERT_EQ(sim.read(s), StepStatus::ok);
  EXPECT_FALSE(s.inputs.estop_closed);
  sim.clear_injections();
  s.t_s = 1.0e-3;
  ASSERT_EQ(sim.read(s), StepStatus::ok);
  EXPECT_TRUE(s.inputs.estop_closed);
  EXPECT_TRUE(s.ch[0].valid(Signal::force));
}

TEST(Injection, InjectRejectsWhatCannotApply) {
  auto l = load_sim(kRig);
  auto& sim = l.sim();
  auto bad_channel = make(InjectionKind::stuck, 0.0, kInf);
  bad_channel.channel = 1;
  EXPECT_THROW(sim.inject(bad_channel), std::invalid_argument);
  EXPECT_THROW(sim.inject(make(InjectionKind::spike, 0.0, kInf)),
               std::invalid_argument);  // no magnitude
  EXPECT_THROW(sim.inject(make(InjectionKind::specimen_failure, 0.0, kInf, 1.5)),
               std::invalid_argument);
  EXPECT_THROW(sim.inject(make(InjectionKind::nan, -1.0, kInf)), std::invalid_argument);
  EXPECT_THROW(sim.inject(make(InjectionKind::nan, 0.0, 0.0)), std::invalid_argument);
  EXPECT_EQ(sim.injections(), 0u);
  // A station kind ignores the channel.
  auto station = make(InjectionKind::estop_open, 0.0, kInf);
  station.channel = 3;
  EXPECT_NO_THROW(sim.inject(station));
}

TEST(InjectionKinds, EveryKindHasAUniqueNameThatParsesBack) {
  std::set<std::string_view> names;
  for (auto k : kInjectionKinds) {
    const auto n = name(k);
    EXPECT_NE(n, "unknown");
    EXPECT_TRUE(names.insert(n).second) << n;
    ASSERT_TRUE(injection_kind(n).has_value()) << n;
    EXPECT_EQ(*injection_kind(n), k);
  }
  EXPECT_EQ(names.size(), 14u);  // the kinds issue 5 asks for
  EXPECT_FALSE(injection_kind("open_cicuit").has_value());
}

// --- YAML -----------------------------------------------------------------------------------

TEST(InjectionYaml, FaultsFromTheSimMapAreArmed) {
  auto l = load_sim(R"(
channels:
  - plant: config/rigs/paper000.yaml
faults:
  - {kind: open_circuit, channel: 0, signal: force, at_s: 0.002, duration_s: .inf, magnitude: 2.0}
  - {kind: estop_open, at_s: 0.001, duration_s: 0.001}
)");
  ASSERT_TRUE(l.doc.context->errors.empty()) << l.errors();
  EXPECT_EQ(l.sim().injections(), 2u);
  const auto c = run_open_loop(l.sim(), 4);
  EXPECT_TRUE(c[0].sample.inputs.estop_closed);
  EXPECT_FALSE(c[1].sample.inputs.estop_closed);
  EXPECT_TRUE(c[2].sample.inputs.estop_closed);
  EXPECT_TRUE(c[1].sample.ch[0].valid(Signal::force));
  EXPECT_EQ(fault(c[2], Signal::force), Fault::below_range);
  EXPECT_EQ(fault(c[3], Signal::force), Fault::below_range);
}

std::string fault_errors(const std::string& fault_map) {
  auto l =
      load_sim("channels:\n  - plant: config/rigs/paper000.yaml\nfaults:\n  - " + fault_map + "\n");
  EXPECT_EQ(l.sim().injections(), 0u) << fault_map;
  return l.errors();
}

TEST(InjectionYaml, ReportsBadFaultsWithFileLineAndKey) {
  auto e = fault_errors("{kind: open_cicuit, signal: force}");
  EXPECT_NE(e.find("test.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("open_cicuit"), std::string::npos) << e;
  EXPECT_NE(e.find("faults[0].kind"), std::string::npos) << e;
  e = fault_errors("{kind: stuck, signal: force, magnitude: 3}");  // stuck has none
  EXPECT_NE(e.find("magnitude"), std::string::npos) << e;
  e = fault_errors("{kind: stuck, signal: forse}");
  EXPECT_NE(e.find("forse"), std::string::npos) << e;
  e = fault_errors("{kind: stuck}");  // signal kinds need the signal
  EXPECT_NE(e.find("signal"), std::string::npos) << e;
  e = fault_errors("{kind: stuck_spool, channel: 1}");
  EXPECT_NE(e.find("channel"), std::string::npos) << e;
  e = fault_errors("{kind: supply_loss, channel: 0}");  // a station fault has no channel
  EXPECT_NE(e.find("channel"), std::string::npos) << e;
  e = fault_errors("{kind: spike, signal: force}");
  EXPECT_NE(e.find("needs a magnitude"), std::string::npos) << e;
  e = fault_errors("{kind: nan, signal: force, duration_s: 0}");
  EXPECT_NE(e.find("duration_s"), std::string::npos) << e;
  e = fault_errors("{kind: nan, signal: force, when: 3}");
  EXPECT_NE(e.find("when"), std::string::npos) << e;
}

}  // namespace
}  // namespace rig::sim
