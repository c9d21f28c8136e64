// Limit detectors (safety/limit_detector.hpp): persistence, the hysteresis re-arm band, idle
// cycles, the reported limit, and the `limits:` YAML read through read_limit_map.
#include "safety/limit_detector.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "rig/config.hpp"
#include "safety/channel_safety.hpp"

namespace rig::safety {
namespace {

using ::testing::HasSubstr;

LimitSpec band(double lower, double upper, std::uint32_t persistence, double hysteresis) {
  LimitSpec s;
  s.lower = lower;
  s.upper = upper;
  s.persistence = persistence;
  s.hysteresis = hysteresis;
  return s;
}

TEST(LimitDetector, InsideValuesNeverTrip) {
  LimitDetector d(band(-10.0, 10.0, 1, 0.0));
  for (const double v : {-10.0, -9.99, 0.0, 9.99, 10.0}) {
    EXPECT_FALSE(d.update(v).tripped) << v;  // the limits themselves are inside
  }
  EXPECT_FALSE(d.latched());
}

TEST(LimitDetector, TripsOnTheNthConsecutiveOutsideCycleNotBefore) {
  constexpr std::uint32_t kN = 5;
  LimitDetector d(band(-10.0, 10.0, kN, 0.0));
  for (std::uint32_t i = 1; i < kN; ++i) {
    EXPECT_FALSE(d.update(11.0).tripped) << "cycle " << i;
    EXPECT_FALSE(d.latched());
  }
  const auto out = d.update(11.0);
  EXPECT_TRUE(out.tripped);
  EXPECT_TRUE(d.latched());
}

TEST(LimitDetector, AnInsideSampleRestartsThePersistenceCount) {
  constexpr std::uint32_t kN = 4;
  LimitDetector d(band(-10.0, 10.0, kN, 0.0));
  for (std::uint32_t i = 1; i < kN; ++i) ASSERT_FALSE(d.update(12.0).tripped);
  EXPECT_FALSE(d.update(0.0).tripped);
  // N - 1 more outside cycles after the inside one are again not enough...
  for (std::uint32_t i = 1; i < kN; ++i) EXPECT_FALSE(d.update(-12.0).tripped) << i;
  // ...the Nth is. Values outside on either side count together.
  EXPECT_TRUE(d.update(12.0).tripped);
}

TEST(LimitDetector, IdleCyclesRestartThePersistenceCount) {
  LimitDetector d(band(-10.0, 10.0, 3, 0.0));
  ASSERT_FALSE(d.update(20.0).tripped);
  ASSERT_FALSE(d.update(20.0).tripped);
  d.idle();
  EXPECT_FALSE(d.update(20.0).tripped);
  EXPECT_FALSE(d.update(20.0).tripped);
  EXPECT_TRUE(d.update(20.0).tripped);
}

TEST(LimitDetector, IdleKeepsATripAlreadyLatched) {
  LimitDetector d(band(-10.0, 10.0, 1, 0.0));
  ASSERT_TRUE(d.update(20.0).tripped);
  d.idle();
  EXPECT_TRUE(d.latched());
}

TEST(LimitDetector, ReportsTheLimitThatWasCrossed) {
  LimitDetector up(band(-3.0, 7.0, 1, 0.0));
  const auto a = up.update(7.5);
  ASSERT_TRUE(a.tripped);
  EXPECT_EQ(a.limit, 7.0);
  LimitDetector down(band(-3.0, 7.0, 1, 0.0));
  const auto b = down.update(-3.5);
  ASSERT_TRUE(b.tripped);
  EXPECT_EQ(b.limit, -3.0);
}

TEST(LimitDetector, ALowerOnlyLimitTripsBelowAndReportsTheLowerLimit) {
  LimitSpec s;
  s.lower = 5.0e6;
  LimitDetector d(s);
  EXPECT_FALSE(d.update(1.0e9).tripped);
  const auto out = d.update(4.9e6);
  ASSERT_TRUE(out.tripped);
  EXPECT_EQ(out.limit, 5.0e6);
}

TEST(LimitDetector, DoesNotTripAgainWhileLatched) {
  LimitDetector d(band(-10.0, 10.0, 1, 2.0));
  ASSERT_TRUE(d.update(11.0).tripped);
  for (int i = 0; i < 100; ++i) {
    const auto out = d.update(i % 2 == 0 ? 11.0 : -11.0);
    EXPECT_FALSE(out.tripped) << i;
    EXPECT_FALSE(out.rearmed) << i;
  }
  EXPECT_TRUE(d.latched());
}

TEST(LimitDetector, RearmsOnlyInsideTheHysteresisBand) {
  // Re-arm band [lower + h, upper - h] = [-8, 8].
  LimitDetector d(band(-10.0, 10.0, 1, 2.0));
  ASSERT_TRUE(d.update(10.5).tripped);
  for (const double v : {10.0, 9.0, 8.01, -8.01, -9.5, -10.0}) {
    const auto out = d.update(v);
    EXPECT_FALSE(out.rearmed) << v;
    EXPECT_TRUE(d.latched()) << v;
  }
  const auto out = d.update(8.0);  // the band's edge is inside it
  EXPECT_TRUE(out.rearmed);
  EXPECT_FALSE(out.tripped);
  EXPECT_FALSE(d.latched());
}

TEST(LimitDetector, RearmsAtTheLowerBandEdgeToo) {
  LimitDetector d(band(-10.0, 10.0, 1, 2.0));
  ASSERT_TRUE(d.update(-10.5).tripped);
  EXPECT_FALSE(d.update(-8.5).rearmed);
  EXPECT_TRUE(d.update(-8.0).rearmed);
}

TEST(LimitDetector, TripsAgainAfterRearmingWithAFreshPersistenceCount) {
  LimitDetector d(band(-10.0, 10.0, 3, 1.0));
  for (int i = 0; i < 3; ++i) (void)d.update(15.0);
  ASSERT_TRUE(d.latched());
  ASSERT_TRUE(d.update(0.0).rearmed);
  EXPECT_FALSE(d.update(15.0).tripped);
  EXPECT_FALSE(d.update(15.0).tripped);
  const auto out = d.update(15.0);
  EXPECT_TRUE(out.tripped);
  EXPECT_EQ(out.limit, 10.0);
}

TEST(LimitDetector, ClearForgetsTheTrip) {
  LimitDetector d(band(-1.0, 1.0, 1, 0.0));
  ASSERT_TRUE(d.update(2.0).tripped);
  d.clear();
  EXPECT_FALSE(d.latched());
  EXPECT_TRUE(d.update(2.0).tripped);
}

TEST(LimitDetector, DefaultWhenIsRunningForSupplyAndTrackingErrorAndAlwaysOtherwise) {
  EXPECT_EQ(default_when(Quantity::supply), ActiveWhen::running);
  EXPECT_EQ(default_when(Quantity::tracking_error), ActiveWhen::running);
  for (const auto q : {Quantity::force, Quantity::position, Quantity::pressure_a,
                       Quantity::pressure_b, Quantity::return_line, Quantity::far_end_position,
                       Quantity::velocity, Quantity::valve_command, Quantity::drive_speed}) {
    EXPECT_EQ(default_when(q), ActiveWhen::always) << name(q);
  }
}

// ---- YAML ----

struct Read {
  std::vector<LimitSpec> limits;
  std::vector<config::Error> errors;
};

Read read_yaml(const std::string& text) {
  auto doc = config::load_text(text, "rig.yaml", {});
  Read out;
  if (doc.root) {
    auto limits = doc.root->child("limits");
    out.limits = read_limit_map(limits);
    doc.root->done();
  }
  out.errors = doc.context->errors;
  return out;
}

TEST(LimitYaml, ReadsOneMapWithEveryKey) {
  const auto r = read_yaml(
      "limits:\n"
      "  force_N: {lower: -12000, upper: 12000, action: power_off, persistence: 3,\n"
      "            hysteresis: 200, when: hydraulics_on}\n");
  ASSERT_TRUE(r.errors.empty()) << r.errors[0].str();
  ASSERT_EQ(r.limits.size(), 1u);
  const LimitSpec& s = r.limits[0];
  EXPECT_EQ(s.quantity, Quantity::force);
  EXPECT_EQ(s.lower, -12000.0);
  EXPECT_EQ(s.upper, 12000.0);
  EXPECT_EQ(s.action, Action::power_off);
  EXPECT_EQ(s.persistence, 3u);
  EXPECT_EQ(s.hysteresis, 200.0);
  EXPECT_EQ(s.when, ActiveWhen::hydraulics_on);
}

TEST(LimitYaml, DefaultsAreInterlockPersistenceOneNoHysteresisAndOneSidedBounds) {
  const auto r = read_yaml("limits:\n  position_m: {upper: 0.05}\n");
  ASSERT_TRUE(r.errors.empty()) << r.errors[0].str();
  ASSERT_EQ(r.limits.size(), 1u);
  const LimitSpec& s = r.limits[0];
  EXPECT_EQ(s.quantity, Quantity::position);
  EXPECT_EQ(s.lower, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(s.upper, 0.05);
  EXPECT_EQ(s.action, Action::interlock);
  EXPECT_EQ(s.persistence, 1u);
  EXPECT_EQ(s.hysteresis, 0.0);
  EXPECT_EQ(s.when, ActiveWhen::always);
}

TEST(LimitYaml, ReadsAListOfLevelsInOrder) {
  const auto r = read_yaml(
      "limits:\n"
      "  tracking_error: [{lower: -500, upper: 500, action: indicate},\n"
      "                   {lower: -2000, upper: 2000, action: interlock, persistence: 5}]\n");
  ASSERT_TRUE(r.errors.empty()) << r.errors[0].str();
  ASSERT_EQ(r.limits.size(), 2u);
  EXPECT_EQ(r.limits[0].quantity, Quantity::tracking_error);
  EXPECT_EQ(r.limits[0].upper, 500.0);
  EXPECT_EQ(r.limits[0].action, Action::indicate);
  EXPECT_EQ(r.limits[1].quantity, Quantity::tracking_error);
  EXPECT_EQ(r.limits[1].lower, -2000.0);
  EXPECT_EQ(r.limits[1].persistence, 5u);
  EXPECT_EQ(r.limits[1].action, Action::interlock);
}

TEST(LimitYaml, SupplyAndTrackingErrorDefaultToRunningAndAnExplicitWhenWins) {
  const auto r = read_yaml(
      "limits:\n"
      "  supply_Pa: {lower: 5.0e6, action: stop, persistence: 20}\n"
      "  tracking_error: {lower: -1, upper: 1}\n"
      "  pressure_a_Pa: {upper: 2.1e7, when: running}\n"
      "  valve_V: {lower: -9.5, upper: 9.5, action: indicate}\n");
  ASSERT_TRUE(r.errors.empty()) << r.errors[0].str();
  ASSERT_EQ(r.limits.size(), 4u);
  bool seen_supply = false, seen_error = false, seen_pa = false, seen_valve = false;
  for (const auto& s : r.limits) {
    if (s.quantity == Quantity::supply) {
      seen_supply = true;
      EXPECT_EQ(s.when, ActiveWhen::running);
      EXPECT_EQ(s.action, Action::stop);
      EXPECT_EQ(s.persistence, 20u);
    } else if (s.quantity == Quantity::tracking_error) {
      seen_error = true;
      EXPECT_EQ(s.when, ActiveWhen::running);
    } else if (s.quantity == Quantity::pressure_a) {
      seen_pa = true;
      EXPECT_EQ(s.when, ActiveWhen::running);
    } else if (s.quantity == Quantity::valve_command) {
      seen_valve = true;
      EXPECT_EQ(s.when, ActiveWhen::always);
      EXPECT_EQ(s.action, Action::indicate);
    }
  }
  EXPECT_TRUE(seen_supply && seen_error && seen_pa && seen_valve);
}

TEST(LimitYaml, EveryQuantityKeyIsRead) {
  std::string text = "limits:\n";
  for (std::size_t q = 0; q < kQuantityCount; ++q) {
    text += "  " + std::string(limit_key(static_cast<Quantity>(q))) + ": {upper: 1}\n";
  }
  const auto r = read_yaml(text);
  ASSERT_TRUE(r.errors.empty()) << r.errors[0].str();
  ASSERT_EQ(r.limits.size(), kQuantityCount);
  std::vector<bool> seen(kQuantityCount, false);
  for (const auto& s : r.limits) seen[static_cast<std::size_t>(s.quantity)] = true;
  for (std::size_t q = 0; q < kQuantityCount; ++q) EXPECT_TRUE(seen[q]) << q;
}

TEST(LimitYaml, LowerNotBelowUpperIsAnErrorAtTheUpperKey) {
  const auto r = read_yaml("limits:\n  force_N: {lower: 100, upper: 100}\n");
  ASSERT_FALSE(r.errors.empty());
  EXPECT_EQ(r.errors[0].key, "limits.force_N.upper");
  EXPECT_EQ(r.errors[0].where, "rig.yaml:2:32");
  EXPECT_THAT(r.errors[0].message, HasSubstr("greater than lower"));
}

TEST(LimitYaml, AHysteresisWiderThanHalfTheBandIsAnError) {
  // Band 20 wide: a hysteresis of 10 leaves the single point 0, 10.5 leaves nothing.
  EXPECT_TRUE(
      read_yaml("limits:\n  force_N: {lower: -10, upper: 10, hysteresis: 10}\n").errors.empty());
  const auto r = read_yaml(
      "limits:\n"
      "  force_N:\n"
      "    lower: -10\n"
      "    upper: 10\n"
      "    hysteresis: 10.5\n");
  ASSERT_EQ(r.errors.size(), 1u) << r.errors[0].str();
  EXPECT_EQ(r.errors[0].key, "limits.force_N.hysteresis");
  EXPECT_EQ(r.errors[0].where, "rig.yaml:5:17");
  EXPECT_THAT(r.errors[0].message, HasSubstr("re-arm band"));
}

TEST(LimitYaml, AnUnknownActionIsAnErrorListingTheActions) {
  const auto r = read_yaml("limits:\n  force_N: {upper: 10, action: explode}\n");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].key, "limits.force_N.action");
  EXPECT_EQ(r.errors[0].where, "rig.yaml:2:32");
  EXPECT_THAT(r.errors[0].message, HasSubstr("interlock"));
}

TEST(LimitYaml, ALimitWithoutAnyBoundIsAnError) {
  const auto r = read_yaml("limits:\n  force_N: {action: indicate}\n");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].key, "limits.force_N.upper");
  EXPECT_THAT(r.errors[0].where, HasSubstr("rig.yaml:2:"));
  EXPECT_THAT(r.errors[0].message, HasSubstr("lower or an upper"));
}

TEST(LimitYaml, AnUnknownKeyInsideALimitIsAnError) {
  const auto r = read_yaml("limits:\n  force_N: {upper: 10, persistance: 3}\n");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].key, "limits.force_N.persistance");
  EXPECT_EQ(r.errors[0].where, "rig.yaml:2:24");
  EXPECT_THAT(r.errors[0].message, HasSubstr("unknown key"));
}

TEST(LimitYaml, AnUnknownQuantityKeyIsAnError) {
  const auto r = read_yaml("limits:\n  force: {upper: 10}\n");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].key, "limits.force");
  EXPECT_EQ(r.errors[0].where, "rig.yaml:2:3");
  EXPECT_TRUE(r.limits.empty());
}

TEST(LimitYaml, ErrorsInAListNameTheLevelsIndex) {
  const auto r = read_yaml(
      "limits:\n"
      "  tracking_error:\n"
      "    - {lower: -5, upper: 5}\n"
      "    - {lower: 5, upper: -5}\n");
  ASSERT_FALSE(r.errors.empty());
  EXPECT_EQ(r.errors[0].key, "limits.tracking_error[1].upper");
  EXPECT_THAT(r.errors[0].where, HasSubstr("rig.yaml:4:"));
}

}  // namespace
}  // namespace rig::safety
