// `type: fuzzy_pid`: the Mamdani machinery (memberships, tables, centroid) against hand values,
// the scheduled gains' bounds, anti-windup and a closed loop, on valve and drive channels.
#include "control/fuzzy_pid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "build_controller.hpp"
#include "control/fuzzy_pid_rules.hpp"
#include "unit/control/loop_fixture.hpp"

namespace rig::control {
namespace {

using fuzzy::kLabels;

TEST(FuzzyRules, MembershipsArePartitionOfUnityWithAtMostTwoActive) {
  for (double x = -4.0; x <= 4.0; x += 0.013) {
    double sum = 0.0;
    int active = 0;
    for (std::size_t k = 0; k < kLabels; ++k) {
      const double mu = fuzzy::membership(k, x);
      EXPECT_GE(mu, 0.0);
      sum += mu;
      active += mu > 0.0 ? 1 : 0;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << x;
    EXPECT_LE(active, 2) << x;
  }
  EXPECT_EQ(fuzzy::membership(0, -10.0), 1.0);         // beyond the universe the outer label holds
  EXPECT_DOUBLE_EQ(fuzzy::membership(4, 0.25), 0.25);  // PS at 0.25
}

// Every rule depends on |e|, |ec| and sign(e ec) only (fuzzy_pid_rules.hpp "Why").
TEST(FuzzyRules, TablesAreEvenUnderNegatingErrorAndRate) {
  for (const fuzzy::Table* t : {&fuzzy::kDeltaKp, &fuzzy::kDeltaKi, &fuzzy::kDeltaKd}) {
    for (std::size_t i = 0; i < kLabels; ++i) {
      for (std::size_t j = 0; j < kLabels; ++j) {
        EXPECT_EQ((*t)[i][j], (*t)[kLabels - 1 - i][kLabels - 1 - j]) << i << "," << j;
      }
    }
  }
}

TEST(FuzzyRules, KpAndKiAreScheduledOnlyAwayFromZeroError) {
  for (std::size_t j = 0; j < kLabels; ++j) {
    EXPECT_EQ(fuzzy::kDeltaKp[3][j], fuzzy::ZO) << j;
    EXPECT_EQ(fuzzy::kDeltaKi[3][j], fuzzy::ZO) << j;
  }
}

// Rows e < 0 (i = 0..2; by the symmetry above they stand for the rows e > 0 too): columns
// j <= 3 are ec <= 0, where the error is growing (e ec >= 0). Going out in |e| (i falling) in
// those columns Kp must not fall and Ki must not rise; along a row, from growing (j = 0) to
// shrinking (j = 6), Kp must not rise and Ki must not fall.
TEST(FuzzyRules, KpRisesAndKiFallsWithGrowingErrorAndTheReverseWhenShrinking) {
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j <= 3; ++j) {
      EXPECT_GE(fuzzy::kDeltaKp[i][j], fuzzy::kDeltaKp[i + 1][j]) << i << "," << j;
      EXPECT_LE(fuzzy::kDeltaKi[i][j], fuzzy::kDeltaKi[i + 1][j]) << i << "," << j;
    }
    for (std::size_t j = 0; j + 1 < kLabels; ++j) {
      EXPECT_GE(fuzzy::kDeltaKp[i][j], fuzzy::kDeltaKp[i][j + 1]) << i << "," << j;
      EXPECT_LE(fuzzy::kDeltaKi[i][j], fuzzy::kDeltaKi[i][j + 1]) << i << "," << j;
    }
    // The largest error with the error still growing is where Kp gets the most.
    EXPECT_EQ(fuzzy::kDeltaKp[0][0], fuzzy::PB);
  }
}

TEST(FuzzyRules, KdIsNeverRaisedBelowTheExtremeRates) {
  for (std::size_t i = 0; i < kLabels; ++i) {
    for (std::size_t j = 1; j + 1 < kLabels; ++j) {
      EXPECT_LE(fuzzy::kDeltaKd[i][j], fuzzy::ZO) << i << "," << j;
    }
  }
  EXPECT_EQ(fuzzy::kDeltaKd[0][3], fuzzy::NB);  // the peak error of a tracked sine: (NB, ZO)
}

TEST(FuzzyRules, CentroidOfOneFiringRuleIsItsConsequentsCentroid) {
  // (e, ec) = (NS, NB) fires only kDeltaKp[2][0] = PM: a full triangle on [1, 3], centroid 2.
  EXPECT_NEAR(fuzzy::infer(fuzzy::kDeltaKp, -1.0, -3.0), 2.0, 1e-9);
  // (NB, NB) -> PB: the triangle on [2, 4] cut at the universe's end 3; its centroid is
  // int_2^3 u (u - 2) du / int_2^3 (u - 2) du = 8/3 (its corners are grid points, so the
  // piecewise-linear integration is exact).
  EXPECT_NEAR(fuzzy::infer(fuzzy::kDeltaKp, -3.0, -3.0), 8.0 / 3.0, 1e-9);
  EXPECT_NEAR(fuzzy::infer(fuzzy::kDeltaKp, 3.0, 3.0), 8.0 / 3.0, 1e-9);
  EXPECT_NEAR(fuzzy::infer(fuzzy::kDeltaKi, 0.0, 0.0), 0.0, 1e-12);
  // Halfway between (ZO, ZO) -> ZO and (PS, ZO) -> PS, equal strengths 1/2: two triangles cut
  // at 1/2, symmetric about +1/2.
  EXPECT_NEAR(fuzzy::infer(fuzzy::kDeltaKp, 0.5, 0.0), 0.5, 1e-9);
}

// E = -2.75, EC = 0: mu_NB(E) = 0.75, mu_NM(E) = 0.25, mu_ZO(EC) = 1. Two rules fire:
// (NB, ZO) -> dKp PM at 0.75 and (NM, ZO) -> dKp PS at 0.25 (rows 0 and 1, column 3). The
// aggregate max(min(0.25, PS(u)), min(0.75, PM(u))) is, piecewise:
//   u on [0, 0.25]: u;  [0.25, 1.25]: 0.25;  [1.25, 1.75]: u - 1;  [1.75, 2.25]: 0.75;
//   [2.25, 3]: 3 - u.
// Areas 1/32, 1/4, 1/4, 3/8, 9/32 (sum 19/16); first moments 1/192, 36/192, 74/192, 144/192,
// 135/192 (sum 390/192); centroid (390/192) / (19/16) = 65/38. Every corner is on the 0.05 grid,
// so infer()'s piecewise-linear integration is exact here.
constexpr double kHandCentroid = 65.0 / 38.0;

TEST(FuzzyRules, TwoRuleOverlapMatchesTheHandCentroid) {
  EXPECT_NEAR(fuzzy::infer(fuzzy::kDeltaKp, -2.75, 0.0), kHandCentroid, 1e-9);
  EXPECT_NEAR(fuzzy::infer(fuzzy::kDeltaKp, 2.75, 0.0), kHandCentroid, 1e-9);  // even table
  // dKi: (NB, ZO) -> NM, (NM, ZO) -> NS, the same shape mirrored about u = 0.
  EXPECT_NEAR(fuzzy::infer(fuzzy::kDeltaKi, -2.75, 0.0), -kHandCentroid, 1e-9);
  // Beyond the universe the input is clamped: E = -30 is NB alone, (NB, ZO) -> PM, centroid 2.
  EXPECT_NEAR(fuzzy::infer(fuzzy::kDeltaKp, -30.0, 0.0), 2.0, 1e-9);
}

FuzzyPidGains gains() {
  FuzzyPidGains g;
  g.kp = 2.0;
  g.ki = 1.0;
  g.kd = 0.05;
  g.e_scale = 30.0;
  g.de_scale = 3.0;
  g.dkp_scale = 0.5;
  g.dki_scale = 0.3;
  g.dkd_scale = 0.01;
  g.anti_windup_gain = 1000.0;
  g.output_limit = 10.0;
  return g;
}

TEST(FuzzyPid, ScheduledGainsStayWithinBaseplusMinusThreeScales) {
  const FuzzyPidGains g = gains();
  FuzzyPid c(g, ControlledVariable::position, Actuator::drive);
  testing::Loop loop;
  c.reset(loop.y);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int n = 0; n < 2000; ++n) {
    loop.y.position_m = u(rng);
    loop.r.target.value = u(rng);
    ASSERT_EQ(loop.step(c), StepStatus::ok);
    const double kp = testing::internal(c, "kp"), ki = testing::internal(c, "ki");
    const double kd = testing::internal(c, "kd");
    EXPECT_GE(kp, g.kp - 3 * g.dkp_scale);
    EXPECT_LE(kp, g.kp + 3 * g.dkp_scale);
    EXPECT_GE(ki, g.ki - 3 * g.dki_scale);
    EXPECT_LE(ki, g.ki + 3 * g.dki_scale);
    EXPECT_GE(kd, std::max(g.kd - 3 * g.dkd_scale, 0.0));
    EXPECT_LE(kd, g.kd + 3 * g.dkd_scale);
    EXPECT_LE(std::abs(loop.out.drive_speed_radps), g.output_limit);
    EXPECT_EQ(loop.out.valve_V, 0.0);
  }
}

TEST(FuzzyPid, AtZeroErrorAndRateTheGainsAreTheBaseGains) {
  FuzzyPid c(gains(), ControlledVariable::force, Actuator::valve);
  testing::Loop loop;
  c.reset(loop.y);
  ASSERT_EQ(loop.step(c), StepStatus::ok);
  EXPECT_NEAR(testing::internal(c, "kp"), 2.0, 1e-12);
  EXPECT_NEAR(testing::internal(c, "ki"), 1.0, 1e-12);
}

// One step at e = -2.75 / e_scale with ec = 0 (the first step seeds the rate filter with e):
// the scheduled gains are the base gains plus the scales times the hand centroid above, and
// the command is Kp e + Ki e T (D on a measurement that has not moved).
TEST(FuzzyPid, ScheduledGainsAtAGivenErrorAreTheHandInference) {
  const FuzzyPidGains g = gains();
  FuzzyPid c(g, ControlledVariable::position, Actuator::drive);
  testing::Loop loop;
  loop.y.position_m = 0.2;
  c.reset(loop.y);
  const double e = -2.75 / g.e_scale;
  loop.r.target.value = loop.y.position_m + e;
  ASSERT_EQ(loop.step(c), StepStatus::ok);
  const double kp = g.kp + g.dkp_scale * kHandCentroid;
  const double ki = g.ki - g.dki_scale * kHandCentroid;
  EXPECT_NEAR(testing::internal(c, "kp"), kp, 1e-9);
  EXPECT_NEAR(testing::internal(c, "ki"), ki, 1e-9);
  // dKd: (NB, ZO) -> NB at 0.75, (NM, ZO) -> NM at 0.25. Aggregate on [-3, -1]: 0.75 to
  // -2.75, -2 - u to -2.25, 0.25 to -1.25, -1 - u to -1; areas 36, 48, 48, 6 (/192, sum 23/32),
  // moments -103.5, -122, -84, -7 (/192); centroid -(633/384) / (23/32) = -211/92.
  EXPECT_NEAR(testing::internal(c, "kd"), g.kd - g.dkd_scale * 211.0 / 92.0, 1e-9);
  EXPECT_NEAR(loop.out.drive_speed_radps, kp * e + ki * e * loop.dt_s, 1e-12);
}

// Even tables make the law odd, u(-e) = -u(e), like a PID's: mirrored measurements give
// mirrored commands on every step (the published odd tables break this).
TEST(FuzzyPid, MirroredErrorHistoryGivesMirroredCommand) {
  FuzzyPid a(gains(), ControlledVariable::position, Actuator::drive);
  FuzzyPid b(gains(), ControlledVariable::position, Actuator::drive);
  testing::Loop la, lb;
  a.reset(la.y);
  b.reset(lb.y);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.15, 0.15);
  for (int n = 0; n < 3000; ++n) {
    const double y = u(rng), r = 0.1 * std::sin(0.01 * n);
    la.y.position_m = y;
    la.r.target.value = r;
    lb.y.position_m = -y;
    lb.r.target.value = -r;
    ASSERT_EQ(la.step(a), StepStatus::ok);
    ASSERT_EQ(lb.step(b), StepStatus::ok);
    ASSERT_NEAR(la.out.drive_speed_radps, -lb.out.drive_speed_radps, 1e-9) << n;
  }
}

// Held in saturation (y and r constant, so ec = dy/dt = 0 after the first step and the gains
// are constant), back-calculation with Kt T = 1 re-seats the integrator each step:
//   I'_k = I_k + (limit - u_k),  u_{k+1} = Kp e + I'_k + Ki e T = limit + Ki e T,
// so the unsaturated output stays one integral increment above the limit instead of ramping.
// Without anti-windup I grows by Ki e T per step.
TEST(FuzzyPid, BackCalculationHoldsTheUnsaturatedOutputAtTheLimit) {
  FuzzyPidGains g = gains();
  g.output_limit = 0.05;
  const double e = 0.2;  // Kp e ~ 0.4 > limit
  for (const double kt : {1000.0, 0.0}) {
    g.anti_windup_gain = kt;
    FuzzyPid c(g, ControlledVariable::position, Actuator::drive);
    testing::Loop loop;
    c.reset(loop.y);
    loop.r.target.value = e;
    ASSERT_EQ(loop.step(c), StepStatus::ok);
    const double ki = testing::internal(c, "ki");
    const int steps = 5000;
    for (int n = 1; n < steps; ++n) ASSERT_EQ(loop.step(c), StepStatus::ok);
    EXPECT_DOUBLE_EQ(loop.out.drive_speed_radps, g.output_limit);
    if (kt > 0.0) {
      EXPECT_NEAR(testing::internal(c, "unsaturated"), g.output_limit + ki * e * loop.dt_s, 1e-12);
    } else {
      EXPECT_NEAR(testing::internal(c, "integrator"), steps * ki * e * loop.dt_s, 1e-9);
    }
  }
}

// Integrating plant y' = b u: a position axis driven by a speed.
struct Result {
  double overshoot = 0.0, final_error = 0.0;
};
Result step_response(FuzzyPidGains g, double b, double target, double t_end) {
  FuzzyPid c(g, ControlledVariable::position, Actuator::drive);
  testing::Loop loop;
  c.reset(loop.y);
  loop.r.target.value = target;
  double y = 0.0;
  Result r;
  while (loop.t_s < t_end) {
    loop.y.position_m = y;
    EXPECT_EQ(loop.step(c), StepStatus::ok);
    y += loop.dt_s * b * loop.out.drive_speed_radps;
    r.overshoot = std::max(r.overshoot, y - target);
  }
  r.final_error = std::abs(y - target);
  return r;
}

TEST(FuzzyPid, ClosedLoopOnIntegratingPlantSettlesWithSmallOvershoot) {
  // Base PI on y' = u: Y/R = (2s + 1)/(s + 1)^2, step response 1 - e^-t + t e^-t, peak
  // 1 + e^-2 (13.5 % overshoot) at t = 2 s; the scheduling may change it, not double it.
  const Result r = step_response(gains(), 1.0, 0.1, 20.0);
  EXPECT_LT(r.final_error, 1e-4);
  EXPECT_LT(r.overshoot, 0.27 * 0.1);
}

TEST(FuzzyPid, AntiWindupLimitsOvershootAfterLongSaturation) {
  FuzzyPidGains g = gains();
  g.output_limit = 0.05;  // the 1 m step saturates for ~20 s
  const Result with = step_response(g, 1.0, 1.0, 40.0);
  g.anti_windup_gain = 0.0;
  const Result without = step_response(g, 1.0, 1.0, 40.0);
  EXPECT_LT(with.overshoot, 0.02);
  EXPECT_GT(without.overshoot, 5.0 * std::max(with.overshoot, 1e-3));
}

TEST(FuzzyPid, RefusesInvalidControlledSignal) {
  FuzzyPid c(gains(), ControlledVariable::force, Actuator::valve);
  testing::Loop loop;
  c.reset(loop.y);
  loop.y.mark(Signal::force, Fault::stale);
  EXPECT_EQ(loop.step(c), StepStatus::error);
}

const char* kYaml =
    "controller:\n  type: fuzzy_pid\n  kp: 0.25\n  ki: 0.05\n  kd: 0.01\n  e_scale: 30\n"
    "  de_scale: 10\n  dkp_scale: 0.05\n  dki_scale: 0.01\n  dkd_scale: 0.002\n";

TEST(FuzzyPidConfig, BuildsOnValveAndDriveChannelsWithTheUnitOfTheLimit) {
  ChannelContext drive;
  drive.controlled = ControlledVariable::position;
  drive.actuator = Actuator::drive;
  drive.drive_speed_limit_radps = 300.0;
  auto d = testing::build(std::string(kYaml) + "  output_limit_radps: 200\n", drive);
  EXPECT_TRUE(d.controller) << d.errors();
  auto v = testing::build(std::string(kYaml) + "  output_limit_V: 5\n", ChannelContext{});
  EXPECT_TRUE(v.controller) << v.errors();
  auto wrong = testing::build(std::string(kYaml) + "  output_limit_V: 5\n", drive);
  EXPECT_FALSE(wrong.controller);
  EXPECT_NE(wrong.errors().find("output_limit_V"), std::string::npos) << wrong.errors();
}

TEST(FuzzyPidConfig, MissingScaleIsReported) {
  auto b = testing::build(
      "controller:\n  type: fuzzy_pid\n  kp: 1\n  ki: 0\n  kd: 0\n"
      "  e_scale: 1\n  dkp_scale: 0\n  dki_scale: 0\n  dkd_scale: 0\n");
  EXPECT_FALSE(b.controller);
  EXPECT_NE(b.errors().find("de_scale"), std::string::npos) << b.errors();
}

}  // namespace
}  // namespace rig::control
