// Signal validity beyond the HAL's verdict (safety/validity.hpp): non-finite values, stuck
// converters, implausible rates of change, and the `validity:` YAML.
#include "safety/validity.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "rig/config.hpp"
#include "safety/channel_safety.hpp"
#include "safety/supervisor.hpp"

namespace rig::safety {
namespace {

using ::testing::HasSubstr;

constexpr double kDt = 1e-3;

SignalValidator rate_limited(double max_rate) {
  ValiditySpec s;
  s.max_rate = max_rate;
  return SignalValidator(s);
}

TEST(SignalValidator, AcceptsOrdinaryValuesWithoutAnyCheckConfigured) {
  SignalValidator v;
  for (int i = 0; i < 1000; ++i) {
    EXPECT_EQ(v.update(std::sin(0.01 * i) * 1e4, Fault::none, kDt), Fault::none) << i;
  }
  // No stuck check by default: a constant is fine.
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(v.update(3.0, Fault::none, kDt), Fault::none);
}

TEST(SignalValidator, TheHalsVerdictPassesThroughAndWins) {
  SignalValidator v;
  for (const Fault f : {Fault::below_range, Fault::above_range, Fault::saturated, Fault::stale}) {
    EXPECT_EQ(v.update(1.0, f, kDt), f);
    EXPECT_EQ(v.update(std::nan(""), f, kDt), f);  // over our own non-finite verdict too
  }
  EXPECT_EQ(v.update(1.0, Fault::none, kDt), Fault::none);
}

TEST(SignalValidator, NonFiniteValuesAreInvalid) {
  SignalValidator v;
  EXPECT_EQ(v.update(std::numeric_limits<double>::quiet_NaN(), Fault::none, kDt),
            Fault::non_finite);
  EXPECT_EQ(v.update(std::numeric_limits<double>::infinity(), Fault::none, kDt), Fault::non_finite);
  EXPECT_EQ(v.update(-std::numeric_limits<double>::infinity(), Fault::none, kDt),
            Fault::non_finite);
  EXPECT_EQ(v.update(0.25, Fault::none, kDt), Fault::none);
}

TEST(SignalValidator, StuckAfterExactlyStuckCyclesIdenticalValues) {
  constexpr std::uint32_t kN = 6;
  ValiditySpec spec;
  spec.stuck_cycles = kN;
  SignalValidator v(spec);
  for (const double x : {1.0, 2.0, 3.0}) ASSERT_EQ(v.update(x, Fault::none, kDt), Fault::none);
  // The run of identical values starts with the first 7.5: readings 1..N-1 of it are fine.
  for (std::uint32_t i = 1; i < kN; ++i) {
    EXPECT_EQ(v.update(7.5, Fault::none, kDt), Fault::none) << "reading " << i;
  }
  EXPECT_EQ(v.update(7.5, Fault::none, kDt), Fault::stuck) << "reading " << kN;
  EXPECT_EQ(v.update(7.5, Fault::none, kDt), Fault::stuck);
  // The smallest change is a live converter again.
  EXPECT_EQ(v.update(std::nextafter(7.5, 8.0), Fault::none, kDt), Fault::none);
  EXPECT_EQ(v.update(7.5, Fault::none, kDt), Fault::none);
}

TEST(SignalValidator, ANonFiniteSampleBreaksARunOfIdenticalValues) {
  ValiditySpec spec;
  spec.stuck_cycles = 3;
  SignalValidator v(spec);
  ASSERT_EQ(v.update(4.0, Fault::none, kDt), Fault::none);
  ASSERT_EQ(v.update(4.0, Fault::none, kDt), Fault::none);
  ASSERT_EQ(v.update(std::nan(""), Fault::none, kDt), Fault::non_finite);
  EXPECT_EQ(v.update(4.0, Fault::none, kDt), Fault::none);
  EXPECT_EQ(v.update(4.0, Fault::none, kDt), Fault::none);
  EXPECT_EQ(v.update(4.0, Fault::none, kDt), Fault::stuck);
}

TEST(SignalValidator, AOneSampleSpikeIsRejectedAndTheNextNormalSampleAccepted) {
  // 1000 units/s at 1 kHz: at most 1 unit per cycle since the last accepted value.
  auto v = rate_limited(1000.0);
  ASSERT_EQ(v.update(0.0, Fault::none, kDt), Fault::none);
  ASSERT_EQ(v.update(0.5, Fault::none, kDt), Fault::none);
  EXPECT_EQ(v.update(250.0, Fault::none, kDt), Fault::implausible_rate);
  // 0.5 -> 1.2 over the two cycles since 0.5 was accepted is 350 units/s: plausible.
  EXPECT_EQ(v.update(1.2, Fault::none, kDt), Fault::none);
  EXPECT_EQ(v.update(2.1, Fault::none, kDt), Fault::none);
  EXPECT_EQ(v.update(-250.0, Fault::none, kDt), Fault::implausible_rate);
}

TEST(SignalValidator, AChangeAtExactlyTheMaxRateIsPlausible) {
  auto v = rate_limited(1000.0);
  ASSERT_EQ(v.update(0.0, Fault::none, 0.5), Fault::none);
  EXPECT_EQ(v.update(500.0, Fault::none, 0.5), Fault::none);  // 500 / 0.5 s = the limit
  EXPECT_EQ(v.update(1000.5, Fault::none, 0.5), Fault::implausible_rate);
}

// A genuine step of height S from the last accepted value becomes plausible once the time since
// that value reaches S / max_rate: after n = ceil(S / (max_rate dt)) cycles of the new value.
TEST(SignalValidator, AGenuineStepIsAcceptedAfterStepOverMaxRateSeconds) {
  constexpr double kMaxRate = 1000.0;
  for (const double step : {2.5, 10.5, -37.3, 123.4}) {
    auto v = rate_limited(kMaxRate);
    ASSERT_EQ(v.update(5.0, Fault::none, kDt), Fault::none);
    const int n = static_cast<int>(std::ceil(std::abs(step) / (kMaxRate * kDt)));
    int accepted_at = -1;
    for (int i = 1; i <= n + 5 && accepted_at < 0; ++i) {
      if (v.update(5.0 + step, Fault::none, kDt) == Fault::none) accepted_at = i;
    }
    EXPECT_EQ(accepted_at, n) << "step " << step;
    // Once accepted the new level is the reference: it stays valid.
    EXPECT_EQ(v.update(5.0 + step, Fault::none, kDt), Fault::none);
  }
}

TEST(SignalValidator, TimeSpentInvalidCountsTowardsPlausibility) {
  // 20 cycles of a HAL fault, then a value 15 units away: 15 / 21 ms < 1000 units/s.
  auto v = rate_limited(1000.0);
  ASSERT_EQ(v.update(0.0, Fault::none, kDt), Fault::none);
  for (int i = 0; i < 20; ++i) ASSERT_EQ(v.update(0.0, Fault::stale, kDt), Fault::stale);
  EXPECT_EQ(v.update(15.0, Fault::none, kDt), Fault::none);
}

TEST(SignalValidator, ResetForgetsTheLastAcceptedValue) {
  auto v = rate_limited(1000.0);
  ASSERT_EQ(v.update(0.0, Fault::none, kDt), Fault::none);
  ASSERT_EQ(v.update(500.0, Fault::none, kDt), Fault::implausible_rate);
  v.reset();
  EXPECT_EQ(v.update(500.0, Fault::none, kDt), Fault::none);
}

// ---- YAML ----

struct Read {
  std::array<ValiditySpec, kSignalCount> specs{};
  ForceCrossCheck cross_check;
  std::vector<config::Error> errors;
};

Read read_yaml(const std::string& text) {
  auto doc = config::load_text(text, "rig.yaml", {});
  Read out;
  if (doc.root) {
    auto r = doc.root->child("validity");
    ChannelSafety c;
    read_validity_map(r, c);
    out.specs = c.validity;
    out.cross_check = c.force_cross_check;
    doc.root->done();
  }
  out.errors = doc.context->errors;
  return out;
}

TEST(ValidityYaml, ReadsEachSignalsChecksAndLeavesTheOthersOff) {
  const auto r = read_yaml(
      "validity:\n"
      "  force_N: {stuck_cycles: 200, max_rate: 5.0e6}\n"
      "  supply_Pa: {max_rate: 1.0e9}\n");
  ASSERT_TRUE(r.errors.empty()) << r.errors[0].str();
  const auto& force = r.specs[static_cast<std::size_t>(Signal::force)];
  EXPECT_EQ(force.stuck_cycles, 200u);
  EXPECT_EQ(force.max_rate, 5.0e6);
  const auto& supply = r.specs[static_cast<std::size_t>(Signal::supply)];
  EXPECT_EQ(supply.stuck_cycles, 0u);
  EXPECT_EQ(supply.max_rate, 1.0e9);
  const auto& position = r.specs[static_cast<std::size_t>(Signal::position)];
  EXPECT_EQ(position.stuck_cycles, 0u);
  EXPECT_EQ(position.max_rate, std::numeric_limits<double>::infinity());
}

TEST(ValidityYaml, EveryMeasuredSignalKeyIsAccepted) {
  std::string text = "validity:\n";
  for (std::size_t s = 0; s < kSignalCount; ++s) {
    text += "  " + std::string(limit_key(static_cast<Quantity>(s))) +
            ": {stuck_cycles: " + std::to_string(10 + s) + "}\n";
  }
  const auto r = read_yaml(text);
  ASSERT_TRUE(r.errors.empty()) << r.errors[0].str();
  for (std::size_t s = 0; s < kSignalCount; ++s) EXPECT_EQ(r.specs[s].stuck_cycles, 10 + s);
}

TEST(ValidityYaml, AZeroOrNegativeMaxRateIsAnError) {
  for (const char* rate : {"0", "-5"}) {
    const auto r = read_yaml(std::string("validity:\n  force_N: {max_rate: ") + rate + "}\n");
    ASSERT_EQ(r.errors.size(), 1u) << rate;
    EXPECT_EQ(r.errors[0].key, "validity.force_N.max_rate");
    EXPECT_EQ(r.errors[0].where, "rig.yaml:2:23");
  }
}

TEST(ValidityYaml, ANegativeStuckCountIsAnError) {
  const auto r = read_yaml("validity:\n  position_m: {stuck_cycles: -1}\n");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].key, "validity.position_m.stuck_cycles");
}

TEST(ValidityYaml, UnknownKeysAndDerivedQuantitiesAreErrors) {
  const auto r = read_yaml(
      "validity:\n"
      "  force_N: {stuck: 3}\n"
      "  velocity_mps: {max_rate: 1}\n");
  ASSERT_EQ(r.errors.size(), 2u);
  EXPECT_EQ(r.errors[0].key, "validity.force_N.stuck");
  EXPECT_THAT(r.errors[0].message, HasSubstr("unknown key"));
  EXPECT_EQ(r.errors[1].key, "validity.velocity_mps");
  EXPECT_EQ(r.errors[1].where, "rig.yaml:3:3");
}

}  // namespace
}  // namespace rig::safety

namespace rig::safety {
namespace {

TEST(ValidityYaml, ReadsTheForceCrossCheck) {
  auto doc = config::load_text(
      "validity:\n  force_vs_pressure: {area_a_m2: 2.0e-3, area_b_m2: 1.0e-3, tolerance_N: 500,"
      " persistence: 3}\n",
      "rig.yaml", {});
  ChannelSafety c;
  auto r = doc.root->child("validity");
  read_validity_map(r, c);
  ASSERT_TRUE(doc.context->errors.empty()) << doc.context->errors[0].str();
  EXPECT_TRUE(c.force_cross_check.enabled);
  EXPECT_EQ(c.force_cross_check.area_a_m2, 2.0e-3);
  EXPECT_EQ(c.force_cross_check.area_b_m2, 1.0e-3);
  EXPECT_EQ(c.force_cross_check.tolerance_N, 500.0);
  EXPECT_EQ(c.force_cross_check.persistence, 3u);
}

// The load cell against A_a p_a - A_b p_b: within the tolerance valid; beyond it for
// `persistence` cycles marked disagrees (and only then), valid again once back within.
TEST(ForceCrossCheck, MarksTheLoadCellWhenItContradictsThePressuresForPersistenceCycles) {
  ChannelSafety c;
  c.force_cross_check = {true, 2.0e-3, 1.0e-3, 500.0, 3};
  Supervisor sup({c}, nullptr);
  Sample s;
  auto& y = s.ch[0];
  y.pressure_a_Pa = 5.0e6;  // 2e-3 * 5e6 - 1e-3 * 2e6 = 8000 N hydraulic
  y.pressure_b_Pa = 2.0e6;
  const auto cycle = [&](double load_cell_N) {
    y.force_N = load_cell_N;
    for (auto& f : y.fault) f = Fault::none;
    sup.validate(s, 1e-3, {});
    return y.fault[static_cast<std::size_t>(Signal::force)];
  };
  EXPECT_EQ(cycle(8400.0), Fault::none);       // 400 N: friction and inertia
  EXPECT_EQ(cycle(8600.0), Fault::none);       // beyond, 1st cycle
  EXPECT_EQ(cycle(7300.0), Fault::none);       // 2nd
  EXPECT_EQ(cycle(8700.0), Fault::disagrees);  // 3rd
  EXPECT_EQ(cycle(8100.0), Fault::none);
  // A pressure the HAL disowns disables the check rather than accusing the load cell.
  y.fault[static_cast<std::size_t>(Signal::pressure_a)] = Fault::below_range;
  for (int i = 0; i < 5; ++i) {
    y.force_N = 0.0;
    y.fault[static_cast<std::size_t>(Signal::force)] = Fault::none;
    y.fault[static_cast<std::size_t>(Signal::pressure_a)] = Fault::below_range;
    sup.validate(s, 1e-3, {});
    EXPECT_EQ(y.fault[static_cast<std::size_t>(Signal::force)], Fault::none);
  }
}

}  // namespace
}  // namespace rig::safety
