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

TEST(FuzzyRules, KpAndKiTablesAreZeroAtCentreOddWithinOneLabelAndMonotone) {
  EXPECT_EQ(fuzzy::kDeltaKp[3][3], 0);
  EXPECT_EQ(fuzzy::kDeltaKi[3][3], 0);
  for (std::size_t i = 0; i < kLabels; ++i) {
    for (std::size_t j = 0; j < kLabels; ++j) {
      const std::size_t mi = kLabels - 1 - i, mj = kLabels - 1 - j;
      EXPECT_LE(std::abs(fuzzy::kDeltaKp[i][j] + fuzzy::kDeltaKp[mi][mj]), 1) << i << "," << j;
      EXPECT_LE(std::abs(fuzzy::kDeltaKi[i][j] + fuzzy::kDeltaKi[mi][mj]), 1) << i << "," << j;
      if (i + 1 < kLabels) {
        EXPECT_GE(fuzzy::kDeltaKp[i][j], fuzzy::kDeltaKp[i + 1][j]);
        EXPECT_LE(fuzzy::kDeltaKi[i][j], fuzzy::kDeltaKi[i + 1][j]);
      }
      if (j + 1 < kLabels) {
        EXPECT_GE(fuzzy::kDeltaKp[i][j], fuzzy::kDeltaKp[i][j + 1]);
        EXPECT_LE(fuzzy::kDeltaKi[i][j], fuzzy::kDeltaKi[i][j + 1]);
      }
    }
  }
  for (std::size_t j = 0; j < kLabels; ++j) {
    EXPECT_LE(std::abs(fuzzy::kDeltaKd[3][j]), 1);
    EXPECT_EQ(fuzzy::kDeltaKd[4][j], 0);
  }
}

TEST(FuzzyRules, CentroidOfOneFiringRuleIsItsConsequentsCentroid) {
  // (e, ec) = (NS, NB) fires only kDeltaKp[2][0] = PM: a full triangle on [1, 3], centroid 2.
  EXPECT_NEAR(fuzzy::infer(fuzzy::kDeltaKp, -1.0, -3.0), 2.0, 1e-9);
  // (NB, NB) -> PB: the triangle on [2, 4] cut at the universe's end 3; its centroid is
  // int_2^3 u (u - 2) du / int_2^3 (u - 2) du = 8/3 (trapezoidal grid error of the 121-point sum <
  // 0.005).
  EXPECT_NEAR(fuzzy::infer(fuzzy::kDeltaKp, -3.0, -3.0), 8.0 / 3.0, 0.005);
  EXPECT_NEAR(fuzzy::infer(fuzzy::kDeltaKi, 0.0, 0.0), 0.0, 1e-12);
  // Halfway between (ZO, ZO) -> ZO and (PS, ZO) -> NS, equal strengths 1/2: two triangles cut
  // at 1/2, symmetric about -1/2.
  EXPECT_NEAR(fuzzy::infer(fuzzy::kDeltaKp, 0.5, 0.0), -0.5, 1e-9);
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
