// sine (with paper 001's soft start), multisine, chirp.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reference/chirp.hpp"
#include "reference/multisine.hpp"
#include "reference/shaped.hpp"
#include "reference_test_support.hpp"

namespace rig::reference {
namespace {

using test::expect_derivatives_match;
using test::from_yaml_ok;
using test::random_times;
constexpr double kPi = std::numbers::pi;

TEST(Sine, ValueIsOffsetPlusSineAndDerivativesMatchDifferences) {
  auto b = from_yaml_ok(
      "ref: {type: sine, amplitude: 2.0, frequency_Hz: 1.5, offset: 1.0, phase_rad: 0.3}\n");
  for (double t : random_times(0.0, 5.0, 50)) {
    EXPECT_NEAR(b.trajectory->at(t).value, 1.0 + 2.0 * std::sin(2 * kPi * 1.5 * t + 0.3), 1e-12);
  }
  expect_derivatives_match(*b.trajectory, random_times(0.01, 5.0, 200), 1e-5);
  EXPECT_DOUBLE_EQ(b.trajectory->period_s(), 1.0 / 1.5);
}

TEST(SoftStart, EnvelopeStartsFlatWithThirdDerivativeThreeAndTendsToOne) {
  const auto at0 = soft_start_envelope(0.0);
  EXPECT_EQ(at0.value, 0.0);
  EXPECT_EQ(soft_start_envelope(-1.0).value, 0.0);  // never the diverging formula
  const auto near0 = soft_start_envelope(1e-4);
  EXPECT_NEAR(near0.value, 0.5e-12, 1e-15);  // 1 - exp(-x) ~ x = tau^3 / 2
  EXPECT_NEAR(near0.d1, 1.5e-8, 1e-11);
  EXPECT_NEAR(near0.d2, 3e-4, 1e-7);
  EXPECT_NEAR(near0.d3, 3.0, 1e-6);
  const auto late = soft_start_envelope(4.0);
  EXPECT_NEAR(late.value, 1.0, 1e-13);
  EXPECT_NEAR(late.d1, 0.0, 1e-11);
  EXPECT_NEAR(late.d3, 0.0, 1e-8);
  EXPECT_NEAR(soft_start_envelope(1.0).value, 1.0 - std::exp(-0.5), 1e-15);
}

TEST(SoftStart, EnvelopeDerivativesMatchDifferences) {
  struct Envelope final : Trajectory {
    Derivatives at(double t) const noexcept override { return soft_start_envelope(t); }
  } envelope;
  expect_derivatives_match(envelope, random_times(1e-3, 5.0, 200), 1e-5);
}

TEST(SoftStart, SineMatchesPaper001CommandAndItsDerivatives) {
  // Paper 001: T_d = 5000 sin(0.314 t)[1 - exp(-0.5 t^3)] N.
  auto b = from_yaml_ok("ref:\n  type: sine\n  amplitude: 5000\n  frequency_Hz: " +
                        std::to_string(0.314 / (2 * kPi)) + "\n  soft_start: true\n");
  const double f = std::stod(std::to_string(0.314 / (2 * kPi)));
  for (double t : random_times(0.0, 40.0, 100)) {
    const double expected = 5000 * std::sin(2 * kPi * f * t) * (1 - std::exp(-0.5 * t * t * t));
    EXPECT_NEAR(b.trajectory->at(t).value, expected, 1e-9);
  }
  std::vector<double> ts = random_times(1e-3, 40.0, 200);
  for (double t : {1e-3, 0.01, 0.1, 0.5, 0.9, 1.0, 1.3, 2.0, 3.0}) ts.push_back(t);
  expect_derivatives_match(*b.trajectory, ts, 1e-5);
  const auto start = b.trajectory->at(0.0);
  EXPECT_EQ(start.value, 0.0);
  EXPECT_EQ(start.d1, 0.0);
}

TEST(SoftStart, DelayedSoftStartHoldsOffsetUntilStartThenGrowsSmoothly) {
  auto b = from_yaml_ok(
      "ref: {type: sine, amplitude: 1, frequency_Hz: 2, offset: 3, start_s: 1.5, "
      "soft_start: true, phase_rad: 1.0}\n");
  for (double t : {0.0, 0.7, 1.5}) {
    const auto y = b.trajectory->at(t);
    EXPECT_EQ(y.value, 3.0);
    EXPECT_EQ(y.d1, 0.0);
  }
  const auto y = b.trajectory->at(1.5 + 1e-3);
  EXPECT_NEAR(y.value, 3.0, 1e-8);
  EXPECT_NEAR(y.d2, 0.0, 1e-2);
  expect_derivatives_match(*b.trajectory, random_times(1.501, 6.0, 200), 1e-5);
}

TEST(Multisine, ValueIsTheSumOfItsComponents) {
  auto b = from_yaml_ok(
      "ref:\n  type: multisine\n  offset: 0.5\n  components:\n"
      "    - {amplitude: 1.0, frequency_Hz: 1.0}\n"
      "    - {amplitude: 0.25, frequency_Hz: 7.5, phase_rad: 2.0}\n");
  for (double t : random_times(0.0, 3.0, 50)) {
    const double expected = 0.5 + std::sin(2 * kPi * t) + 0.25 * std::sin(2 * kPi * 7.5 * t + 2.0);
    EXPECT_NEAR(b.trajectory->at(t).value, expected, 1e-12);
  }
  expect_derivatives_match(*b.trajectory, random_times(0.01, 3.0, 200), 1e-6);
  EXPECT_NEAR(b.trajectory->period_s(), 2.0, 1e-12);  // fundamental 0.5 Hz
}

TEST(Multisine, PeriodIsThatOfTheCommonFundamentalOrZero) {
  EXPECT_NEAR(common_period_s({{1, 3.0, 0}}), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(common_period_s({{1, 0.2, 0}, {1, 0.3, 0}, {1, 0.5, 0}}), 10.0, 1e-9);
  EXPECT_NEAR(common_period_s({{1, 4.0, 0}, {1, 6.0, 0}}), 0.5, 1e-12);
  EXPECT_EQ(common_period_s({{1, 1.0, 0}, {1, std::sqrt(2.0), 0}}), 0.0);
  EXPECT_EQ(common_period_s({{1, 1.0, 0}, {1, kPi, 0}}), 0.0);
  const Multisine m({{1, 0.2, 0.1}, {0.3, 0.3, 0.0}, {2, 0.5, 1.0}});
  for (double t : random_times(0.0, 10.0, 20)) {
    EXPECT_NEAR(m.at(t).value, m.at(t + m.period_s()).value, 1e-9);
  }
}

// Sign changes of the value over (t0, t1] sampled every dt.
int zero_crossings(const Trajectory& f, double t0, double t1, double dt) {
  int n = 0;
  double prev = f.at(t0).value;
  for (double t = t0 + dt; t <= t1; t += dt) {
    const double v = f.at(t).value;
    if ((v > 0) != (prev > 0)) ++n;
    prev = v;
  }
  return n;
}

TEST(Chirp, LinearSweepCrossesZeroAsOftenAsItsPhaseSays) {
  // theta(D) = 2 pi D (f0 + f1) / 2 = 2 pi * 4 * 3 = 24 pi: 24 sign changes after t = 0+.
  const Chirp c(1.0, 1.0, 5.0, 4.0, Sweep::linear, 0.1);
  EXPECT_EQ(zero_crossings(c, 0.0, 4.0, 1e-4), 24);
}

TEST(Chirp, InstantaneousFrequencyFollowsTheSweepLaw) {
  const Chirp lin(1.0, 2.0, 20.0, 10.0, Sweep::linear, 0.0);
  const Chirp log(1.0, 2.0, 20.0, 10.0, Sweep::log, 0.0);
  EXPECT_NEAR(lin.frequency_Hz(5.0), 11.0, 1e-12);
  EXPECT_NEAR(log.frequency_Hz(5.0), std::sqrt(2.0 * 20.0), 1e-12);  // geometric mean
  EXPECT_NEAR(log.frequency_Hz(10.0), 20.0, 1e-12);
  EXPECT_NEAR(log.frequency_Hz(12.0), 20.0, 1e-12);  // continues at f1
  // Locally measured: zero crossings in a short window around t are 2 f(t) per second.
  for (const double t : {2.0, 5.0, 8.0}) {
    for (const Chirp* c : {&lin, &log}) {
      const double window = 0.5;
      const int n = zero_crossings(*c, t - window / 2, t + window / 2, 1e-5);
      EXPECT_NEAR(n / (2 * window), c->frequency_Hz(t), 2.0) << t;
    }
  }
  // Log sweep phase: theta(D) = 2 pi f0 D (k - 1) / ln k, k = 10 -> 156.3 half-turns (counted
  // from just after the zero at t = 0).
  const double half_turns = 2.0 * 2.0 * 10.0 * 9.0 / std::log(10.0);
  EXPECT_EQ(zero_crossings(log, 1e-6, 10.0, 1e-5), static_cast<int>(std::floor(half_turns)));
}

TEST(Chirp, DerivativesMatchDifferencesForBothSweeps) {
  for (const char* sweep : {"linear", "log"}) {
    auto b = from_yaml_ok(std::string("ref: {type: chirp, amplitude: 3, f0_Hz: 0.5, f1_Hz: 8, "
                                      "duration_s: 6, offset: 1, sweep: ") +
                          sweep + ", start_s: 0.5}\n");
    std::vector<double> ts = random_times(0.51, 6.49, 200);
    const auto after = random_times(6.51, 9.0, 50);
    ts.insert(ts.end(), after.begin(), after.end());
    expect_derivatives_match(*b.trajectory, ts, 1e-6, 1e-5);
    // The phase is continuous at the end of the sweep (value and d1 do not jump).
    const auto before_end = b.trajectory->at(6.5 - 1e-10),
               after_end = b.trajectory->at(6.5 + 1e-10);
    EXPECT_NEAR(before_end.value, after_end.value, 1e-6);
    EXPECT_NEAR(before_end.d1, after_end.d1, 1e-5);
  }
}

}  // namespace
}  // namespace rig::reference
