#include "telemetry/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace rig::telemetry {
namespace {

TEST(Metrics, MatchHandComputationOnASmallVector) {
  // |e| = 1, 2, 3, 4: PE 4; RMSE sqrt(30/4); mean 2.5;
  // sigma = sqrt((1.5^2 + 0.5^2 + 0.5^2 + 1.5^2) / 4) = sqrt(1.25)  (paper 001 (29): 1/N).
  MetricsAccumulator acc;
  const std::vector<double> e = {1.0, -2.0, 3.0, -4.0};
  for (std::size_t i = 0; i < e.size(); ++i) acc.update(0.001 * static_cast<double>(i), e[i]);
  const Metrics m = acc.result();
  EXPECT_EQ(m.samples, 4u);
  EXPECT_DOUBLE_EQ(m.pe, 4.0);
  EXPECT_DOUBLE_EQ(m.t_pe_s, 0.003);
  EXPECT_DOUBLE_EQ(m.rmse, std::sqrt(7.5));
  EXPECT_DOUBLE_EQ(m.mean_abs, 2.5);
  EXPECT_DOUBLE_EQ(m.std_abs, std::sqrt(1.25));
}

TEST(Metrics, SineErrorGivesTheAnalyticIndexes) {
  // e = A sin(2 pi f t) over whole periods: RMSE = A/sqrt2, mean|e| = 2A/pi, PE = A,
  // std|e| = sqrt(E[e^2] - (E|e|)^2) = A sqrt(1/2 - 4/pi^2).
  constexpr double kA = 250.0;
  constexpr double kF = 1.0;
  constexpr double kDt = 1e-3;
  MetricsAccumulator acc;
  for (int k = 0; k < 5000; ++k) {  // 5 periods at 1 kHz; t = 0.25 s hits the peak exactly
    const double t = kDt * k;
    acc.update(t, kA * std::sin(2.0 * std::numbers::pi * kF * t));
  }
  const Metrics m = acc.result();
  EXPECT_NEAR(m.pe, kA, 1e-9);
  EXPECT_NEAR(m.rmse, kA / std::sqrt(2.0), 1e-9 * kA);
  // Sampled mean of |sin| differs from 2/pi by O(dt^2).
  EXPECT_NEAR(m.mean_abs, 2.0 * kA / std::numbers::pi, 1e-5 * kA);
  EXPECT_NEAR(m.std_abs, kA * std::sqrt(0.5 - 4.0 / (std::numbers::pi * std::numbers::pi)),
              1e-5 * kA);
}

TEST(Metrics, CountOnlySamplesInsideTheClosedWindow) {
  MetricsAccumulator acc(Window{5.0, 10.0, false});
  for (int k = 0; k <= 150; ++k) {
    const double t = 0.1 * k;
    acc.update(t, t < 4.95 || t > 10.05 ? 1000.0 : 2.0);
  }
  const Metrics m = acc.result();
  EXPECT_EQ(m.samples, 51u);  // t = 5.0, 5.1, ..., 10.0
  EXPECT_DOUBLE_EQ(m.pe, 2.0);
  EXPECT_DOUBLE_EQ(m.rmse, 2.0);
  EXPECT_NEAR(m.std_abs, 0.0, 1e-12);
}

TEST(Metrics, NonFiniteErrorsAreCountedButLeaveTheIndexesAlone) {
  MetricsAccumulator acc;
  acc.update(0.0, 3.0);
  acc.update(0.1, std::nan(""));
  acc.update(0.2, INFINITY);
  acc.update(0.3, -3.0);
  const Metrics m = acc.result();
  EXPECT_EQ(m.samples, 2u);
  EXPECT_EQ(m.non_finite, 2u);
  EXPECT_DOUBLE_EQ(m.pe, 3.0);
  EXPECT_DOUBLE_EQ(m.rmse, 3.0);
}

TEST(Metrics, EmptyWindowGivesNanIndexes) {
  MetricsAccumulator acc(Window{10.0, 20.0, false});
  acc.update(1.0, 5.0);
  const Metrics m = acc.result();
  EXPECT_EQ(m.samples, 0u);
  EXPECT_TRUE(std::isnan(m.pe));
  EXPECT_TRUE(std::isnan(m.rmse));
  EXPECT_TRUE(std::isnan(m.mean_abs));
  EXPECT_TRUE(std::isnan(m.std_abs));
}

TEST(Metrics, StdOfAbsErrorStaysAccurateOnALargeOffset) {
  // |e| alternates 1e8 and 1e8 + 1 over 1e6 samples: sigma = 0.5 exactly. Sum-of-squares
  // (E[a^2] - E[a]^2 at 1e16 scale) would lose every digit of it.
  MetricsAccumulator acc;
  for (int k = 0; k < 1'000'000; ++k) acc.update(1e-3 * k, 1e8 + (k % 2));
  const Metrics m = acc.result();
  EXPECT_NEAR(m.std_abs, 0.5, 1e-6);
  EXPECT_NEAR(m.mean_abs, 1e8 + 0.5, 1e-6);
}

TEST(Metrics, ResetForgetsSamplesButKeepsTheWindow) {
  MetricsAccumulator acc(Window{1.0, 2.0, false});
  acc.update(1.5, 9.0);
  acc.reset();
  acc.update(0.5, 100.0);  // outside: still filtered after reset
  acc.update(1.5, 1.0);
  EXPECT_EQ(acc.result().samples, 1u);
  EXPECT_DOUBLE_EQ(acc.result().pe, 1.0);
}

}  // namespace
}  // namespace rig::telemetry
