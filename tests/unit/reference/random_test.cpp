// Band-limited uniform noise: determinism, the band-pass against the Butterworth gain formula,
// the resulting RMS, the interpolating periodic B-spline, and YAML errors.

#include "reference/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include "reference_test_support.hpp"

namespace rig::reference {
namespace {

using test::expect_derivatives_match;
using test::from_yaml;
using test::from_yaml_ok;
using test::random_times;

constexpr double kPi = std::numbers::pi;

// Forward-backward amplitude gain of the 4th-order Butterworth high-pass at lo and low-pass at hi
// after the bilinear transform with prewarping: each single pass has |H|^2 = 1 / (1 + x^8) with
// x = tan(pi f / fs) / tan(pi fc / fs) (or its inverse for the high-pass), and forward-backward
// multiplies the amplitude by |H|^2 with zero phase.
double amplitude_gain(double f, double lo, double hi, double fs) {
  const auto t = [fs](double x) { return std::tan(kPi * x / fs); };
  if (f <= 0.0) return 0.0;
  return 1.0 / (1.0 + std::pow(t(f) / t(hi), 8)) / (1.0 + std::pow(t(lo) / t(f), 8));
}

// The table's samples, read back through at() at the knots (the spline interpolates them).
std::vector<double> knots(const Trajectory& f, std::size_t n, double fs) {
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i) y[i] = f.at(static_cast<double>(i) / fs).value;
  return y;
}

// |X_k|^2 of the DFT of x at bin k.
double bin_power(const std::vector<double>& x, std::size_t k) {
  std::complex<double> sum = 0.0;
  const double w = -2.0 * kPi * static_cast<double>(k) / static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    sum += x[i] * std::polar(1.0, w * static_cast<double>(i));
  }
  return std::norm(sum);
}

double mean_square(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v * v;
  return s / static_cast<double>(x.size());
}

TEST(RandomNoise, SameSeedGivesTheSameSignalAndAnotherSeedAnUnrelatedOne) {
  const std::string base = "ref: {type: random, amplitude: 200, f_lo_Hz: 4, f_hi_Hz: 20, ";
  auto a = from_yaml_ok(base + "seed: 5, duration_s: 10}\n");
  auto b = from_yaml_ok(base + "seed: 5, duration_s: 10}\n");
  auto c = from_yaml_ok(base + "seed: 6, duration_s: 10}\n");
  double diff = 0.0, power = 0.0;
  for (double t : random_times(0.0, 10.0, 2000)) {
    EXPECT_EQ(a.trajectory->at(t).value, b.trajectory->at(t).value) << t;
    EXPECT_EQ(a.trajectory->at(t).d3, b.trajectory->at(t).d3) << t;
    const double d = a.trajectory->at(t).value - c.trajectory->at(t).value;
    diff += d * d;
    power += a.trajectory->at(t).value * a.trajectory->at(t).value;
  }
  // Independent signals of equal power: E(a - c)^2 = 2 E a^2.
  EXPECT_GT(diff, 1.5 * power);
  EXPECT_LT(diff, 2.5 * power);
}

TEST(RandomNoise, UniformSamplesFillTheAmplitudeRangeWithUniformStatistics) {
  const double a = 200.0;
  const auto x = uniform_noise(3, 100000, a);
  double lo = a, hi = -a, mean = 0.0;
  for (double v : x) {
    lo = std::min(lo, v), hi = std::max(hi, v), mean += v;
    ASSERT_GE(v, -a);
    ASSERT_LT(v, a);
  }
  mean /= static_cast<double>(x.size());
  EXPECT_LT(lo, -0.999 * a);
  EXPECT_GT(hi, 0.999 * a);
  // Standard error of the mean A / sqrt(3 n) = 0.37; of the variance ~0.3 %.
  EXPECT_NEAR(mean, 0.0, 2.0);
  EXPECT_NEAR(mean_square(x), a * a / 3.0, 0.015 * a * a / 3.0);
}

TEST(RandomNoise, BandPassIsZeroPhaseWithTheButterworthGainAtEveryFrequency) {
  // Cosines with a whole number of periods in the table are eigenvectors of the circular filter:
  // they come out scaled by the real gain, unshifted.
  const double fs = 1000.0, lo = 4.0, hi = 20.0;
  const std::size_t n = 4000;  // 4 s: bins every 0.25 Hz
  for (double f : {0.5, 2.0, 4.0, 8.0, 12.0, 20.0, 30.0, 80.0, 400.0}) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = std::cos(2 * kPi * f * static_cast<double>(i) / fs);
    const auto input = x;
    zero_phase_band_pass(x, lo, hi, fs);
    const double g = amplitude_gain(f, lo, hi, fs);
    for (std::size_t i = 0; i < n; i += 37) EXPECT_NEAR(x[i], g * input[i], 1e-9) << f << " Hz";
  }
  EXPECT_NEAR(amplitude_gain(4.0, lo, hi, fs), 0.5, 0.01);  // -6 dB at the band edges
  EXPECT_NEAR(amplitude_gain(20.0, lo, hi, fs), 0.5, 0.01);
}

TEST(RandomNoise, MostPowerLiesInsideTheBand) {
  const double fs = 1000.0, lo = 4.0, hi = 20.0, duration = 8.0;
  auto b = from_yaml_ok(
      "ref: {type: random, amplitude: 200, f_lo_Hz: 4, f_hi_Hz: 20, seed: 11, "
      "duration_s: 8}\n");
  const auto n = static_cast<std::size_t>(duration * fs);
  const auto x = knots(*b.trajectory, n, fs);
  // One-sided power: bins k and n - k carry the same |X|^2; Parseval: sum |X_k|^2 = n sum x^2.
  const double total = static_cast<double>(n) * static_cast<double>(n) * mean_square(x);
  auto power_between = [&](double f0, double f1) {
    double p = 0.0;
    for (auto k = static_cast<std::size_t>(std::ceil(f0 * duration));
         static_cast<double>(k) <= f1 * duration; ++k) {
      p += 2.0 * bin_power(x, k);
    }
    return p;
  };
  // White input: the expected share of a bin is its power gain over the sum of all of them.
  double expected_in = 0.0, expected_total = 0.0;
  for (std::size_t k = 1; k < n / 2; ++k) {
    const double g = std::pow(amplitude_gain(static_cast<double>(k) / duration, lo, hi, fs), 2);
    expected_total += g;
    if (static_cast<double>(k) >= lo * duration && static_cast<double>(k) <= hi * duration) {
      expected_in += g;
    }
  }
  const double in_band = power_between(lo, hi) / total;
  // The skirts (48 dB/octave after forward-backward, -6 dB at the edges) leave ~4.6 % outside the
  // band in expectation; 8 s gives 129 in-band bins, each periodogram value exponential, so the
  // share's standard deviation is ~0.5 %: 90 % is a ~9-sigma floor and the 2 % band ~4 sigma.
  EXPECT_GT(in_band, 0.90);
  EXPECT_NEAR(in_band, expected_in / expected_total, 0.02);
  EXPECT_GT(expected_in / expected_total, 0.95);
  // Well outside the band the gain is below (1/257)^2: essentially nothing there.
  EXPECT_LT(power_between(0.1, lo / 2.0) / total, 1e-3);
  EXPECT_LT(power_between(2.0 * hi, 100.0) / total, 1e-3);
}

TEST(RandomNoise, RmsIsTheUniformRmsScaledByTheNoiseBandwidth) {
  const double a = 200.0, fs = 1000.0;
  for (auto [lo, hi, ratio] : {std::tuple{4.0, 20.0, 0.0943}, std::tuple{2.0, 20.0, 0.1021}}) {
    auto b = from_yaml_ok("ref: {type: random, amplitude: 200, f_lo_Hz: " + std::to_string(lo) +
                          ", f_hi_Hz: " + std::to_string(hi) + "}\n");
    const std::size_t n = 60000;  // the default 60 s at 1 kHz
    EXPECT_DOUBLE_EQ(b.trajectory->period_s(), 60.0);
    const auto x = knots(*b.trajectory, n, fs);
    // E y^2 = (A^2 / 3) mean_k G(f_k) for circular filtering of white noise of variance A^2 / 3.
    double g = 0.0;
    for (std::size_t k = 1; k < n; ++k) {
      const double f = static_cast<double>(std::min(k, n - k)) / 60.0;
      g += std::pow(amplitude_gain(f, lo, hi, fs), 2);
    }
    const double expected = a * std::sqrt(g / static_cast<double>(n) / 3.0);
    EXPECT_NEAR(expected / a, ratio, 0.0005);  // the header's figures
    // ~2 B T = 1600+ degrees of freedom: the RMS estimate's relative sd is ~2 %; allow 3 sigma.
    EXPECT_NEAR(std::sqrt(mean_square(x)), expected, 0.06 * expected) << lo;
  }
}

TEST(RandomNoise, StaysWellInsideTheUniformAmplitudeAndOffsetShiftsIt) {
  const std::string keys = "type: random, amplitude: 200, f_lo_Hz: 4, f_hi_Hz: 20, seed: 2";
  auto b = from_yaml_ok("ref: {" + keys + "}\n");
  auto shifted = from_yaml_ok("ref: {" + keys + ", offset: 1000}\n");
  double peak = 0.0;
  for (int i = 0; i < 240000; ++i) {  // four points per sample, so between the knots too
    const double t = i * 0.25e-3;
    peak = std::max(peak, std::abs(b.trajectory->at(t).value));
    ASSERT_NEAR(shifted.trajectory->at(t).value - 1000.0, b.trajectory->at(t).value, 1e-9);
  }
  // RMS is 0.094 A (previous test) and the filtered signal is near-Gaussian: its peak over 60 s
  // is ~4-5 RMS, not A. Six RMS is a bound a Gaussian exceeds with odds ~1e-9 per sample.
  EXPECT_LT(peak, 0.6 * 200.0);
  EXPECT_GT(peak, 0.25 * 200.0);
}

TEST(RandomNoise, DerivativesMatchCentralDifferencesAndAreContinuousAcrossTheLoop) {
  auto b =
      from_yaml_ok("ref: {type: random, amplitude: 200, f_lo_Hz: 4, f_hi_Hz: 20, duration_s: 5}\n");
  const auto& f = *b.trajectory;
  // d3 steps at the knots (every 1 ms): keep the difference stencil inside one interval.
  std::vector<double> ts;
  for (double t : random_times(-1.0, 11.0, 400)) {
    const double frac = t * 1000.0 - std::floor(t * 1000.0);
    if (frac > 0.05 && frac < 0.95) ts.push_back(t);
  }
  expect_derivatives_match(f, ts, 1e-5);
  // C2 across knots and across the wrap at t = 5 s (= 0 s).
  for (double t : {0.0, 1.234, 5.0, 10.0}) {
    const auto lo = f.at(t - 1e-9), hi = f.at(t + 1e-9);
    const auto scale = f.at(t);
    EXPECT_NEAR(lo.value, hi.value, 1e-6 * (1.0 + std::abs(scale.value))) << t;
    EXPECT_NEAR(lo.d1, hi.d1, 1e-4 * (1.0 + std::abs(scale.d1))) << t;
    EXPECT_NEAR(lo.d2, hi.d2, 1e-3 * (1.0 + std::abs(scale.d2))) << t;
  }
  for (double t : random_times(0.0, 5.0, 50)) {
    EXPECT_NEAR(f.at(t).value, f.at(t + 5.0).value, 1e-9) << t;
    EXPECT_NEAR(f.at(t).value, f.at(t - 10.0).value, 1e-9) << t;
  }
}

TEST(LoopedSamples, PassesThroughEverySampleAndConvergesToASmoothPeriodicSignal) {
  const std::vector<double> y = {3.0, -1.0, 4.0, 1.0, -5.0, 9.0, 2.0};
  const LoopedSamples s(y, 10.0, 0.5);
  for (std::size_t i = 0; i < y.size(); ++i) {
    EXPECT_NEAR(s.at(static_cast<double>(i) / 10.0).value, y[i] + 0.5, 1e-12) << i;
    EXPECT_NEAR(s.at(static_cast<double>(i + y.size()) / 10.0).value, y[i] + 0.5, 1e-12) << i;
  }
  EXPECT_DOUBLE_EQ(s.period_s(), 0.7);
  // 100 samples per period of a sine: cubic spline error O(h^4) ~ 1e-7 relative.
  const double fs = 100.0, w = 2.0 * kPi;
  std::vector<double> sine(100);
  for (std::size_t i = 0; i < sine.size(); ++i) sine[i] = std::sin(w * static_cast<double>(i) / fs);
  const LoopedSamples p(sine, fs, 0.0);
  for (double t : random_times(-2.0, 3.0, 100)) {
    const auto v = p.at(t);
    EXPECT_NEAR(v.value, std::sin(w * t), 1e-6);
    EXPECT_NEAR(v.d1, w * std::cos(w * t), 1e-3 * w);
    EXPECT_NEAR(v.d2, -w * w * std::sin(w * t), 1e-2 * w * w);
  }
}

TEST(RandomNoise, BandEdgesOutOfOrderOrAboveNyquistAreErrorsAtTheirPosition) {
  auto swapped = from_yaml("ref:\n  type: random\n  amplitude: 1\n  f_lo_Hz: 30\n  f_hi_Hz: 20\n");
  ASSERT_EQ(swapped.context->errors.size(), 1u) << swapped.errors();
  EXPECT_EQ(swapped.context->errors[0].where, "test.yaml:4:12");
  EXPECT_EQ(swapped.context->errors[0].key, "ref.f_lo_Hz");
  EXPECT_EQ(swapped.trajectory->at(0.3).value, 0.0);

  auto nyquist = from_yaml(
      "ref:\n  type: random\n  amplitude: 1\n  f_lo_Hz: 2\n  f_hi_Hz: 50\n  sample_rate_Hz: 100\n");
  ASSERT_EQ(nyquist.context->errors.size(), 1u) << nyquist.errors();
  EXPECT_EQ(nyquist.context->errors[0].where, "test.yaml:5:12");
  EXPECT_EQ(nyquist.context->errors[0].key, "ref.f_hi_Hz");
  EXPECT_NE(nyquist.context->errors[0].message.find("Nyquist"), std::string::npos);

  auto short_table =
      from_yaml("ref: {type: random, amplitude: 1, f_lo_Hz: 0.5, f_hi_Hz: 20, duration_s: 1}\n");
  ASSERT_EQ(short_table.context->errors.size(), 1u) << short_table.errors();
  EXPECT_EQ(short_table.context->errors[0].key, "ref.f_lo_Hz");

  auto typo = from_yaml("ref: {type: random, amplitude: 1, f_lo_Hz: 1, f_hi_Hz: 20, sead: 2}\n");
  ASSERT_EQ(typo.context->errors.size(), 1u) << typo.errors();
  EXPECT_EQ(typo.context->errors[0].key, "ref.sead");

  auto missing = from_yaml("ref: {type: random, f_lo_Hz: 1, f_hi_Hz: 20}\n");
  ASSERT_EQ(missing.context->errors.size(), 1u) << missing.errors();
  EXPECT_EQ(missing.context->errors[0].key, "ref.amplitude");
}

}  // namespace
}  // namespace rig::reference
