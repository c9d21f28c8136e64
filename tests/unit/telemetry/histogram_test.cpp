#include "telemetry/histogram.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

namespace rig::telemetry {
namespace {

// Nearest-rank percentile on the sorted values; p given in tenths of a percent so that the rank
// is computed in integers, independently of the histogram's floating-point rank.
double nearest_rank(const std::vector<double>& sorted, int p_tenths) {
  const std::size_t n = sorted.size();
  std::size_t rank = (static_cast<std::size_t>(p_tenths) * n + 999) / 1000;
  rank = std::max<std::size_t>(rank, 1);
  return sorted[rank - 1];
}

std::vector<double> latency_like_values(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> typical(40.0, 8.0);
  std::uniform_real_distribution<double> stall(2000.0, 300000.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> v;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = u(rng);
    v.push_back(r < 0.995 ? std::abs(typical(rng)) : r < 0.9995 ? stall(rng) : 2e6 * u(rng) + 1e6);
  }
  return v;
}

TEST(Histogram, PercentilesBracketTheSortedArrayValueWithinOneBucket) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const auto values = latency_like_values(100'000, seed);
    Histogram h;
    for (double v : values) h.record(v);
    auto sorted = values;
    std::sort(sorted.begin(), sorted.end());
    for (int p : {10, 500, 900, 990, 999, 1000}) {
      const double exact = nearest_rank(sorted, p);
      const double got = h.percentile(p / 10.0);
      EXPECT_GE(got, exact) << "p" << p / 10.0;
      EXPECT_LE(got, Histogram::upper_edge(Histogram::bucket_of(exact))) << "p" << p / 10.0;
      if (exact < Histogram::kLinearEndUs) {
        EXPECT_LE(got - exact, 1.0) << "p" << p / 10.0;
      }
    }
  }
}

TEST(Histogram, CountMaxAndMeanAreExact) {
  const auto values = latency_like_values(10'000, 7);
  Histogram h;
  for (double v : values) h.record(v);
  EXPECT_EQ(h.count(), values.size());
  EXPECT_EQ(h.max(), *std::max_element(values.begin(), values.end()));
  const double mean =
      std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  EXPECT_NEAR(h.mean(), mean, 1e-9 * mean);
  EXPECT_EQ(h.percentile(100.0), h.max());
}

TEST(Histogram, SmallSampleMatchesNearestRankExactlyOnIntegerMicroseconds) {
  // Integer values sit at bucket lower edges, so the reported upper edge is value + 1, except
  // where capped by the maximum.
  Histogram h;
  for (int v : {5, 1, 4, 2, 3, 10, 9, 8, 7, 6}) h.record(v);
  EXPECT_DOUBLE_EQ(h.percentile(50.0), 6.0);   // 5th smallest = 5, bucket [5, 6)
  EXPECT_DOUBLE_EQ(h.percentile(10.0), 2.0);   // 1st smallest = 1
  EXPECT_DOUBLE_EQ(h.percentile(99.0), 10.0);  // 10th = 10, capped at the max
}

TEST(Histogram, BucketsTileTheAxisWithoutGapsOrOverlap) {
  for (std::size_t b = 0; b + 2 < Histogram::kBuckets; ++b) {
    const double edge = Histogram::upper_edge(b);
    ASSERT_LT(edge, Histogram::upper_edge(b + 1)) << b;
    ASSERT_EQ(Histogram::bucket_of(edge), b + 1) << b;
    ASSERT_EQ(Histogram::bucket_of(std::nextafter(edge, 0.0)), b) << b;
  }
  EXPECT_EQ(Histogram::bucket_of(Histogram::kLogEndUs), Histogram::kBuckets - 1);
  // The log range keeps its promised relative resolution.
  const double width = Histogram::upper_edge(Histogram::kLinearBuckets) / Histogram::kLinearEndUs;
  EXPECT_LT(width, 1.035);
}

TEST(Histogram, NegativeCountsAsZeroNanIsIgnoredEmptyIsNan) {
  Histogram h;
  EXPECT_TRUE(std::isnan(h.percentile(50.0)));
  EXPECT_TRUE(std::isnan(h.max()));
  EXPECT_TRUE(std::isnan(h.mean()));
  h.record(std::nan(""));
  EXPECT_EQ(h.count(), 0u);
  h.record(-3.0);
  EXPECT_EQ(h.count(), 1u);
  EXPECT_EQ(h.max(), 0.0);
  EXPECT_EQ(h.percentile(50.0), 0.0);
}

TEST(Histogram, OverflowValuesReportTheExactMaximum) {
  Histogram h;
  h.record(10.0);
  h.record(5e6);
  EXPECT_EQ(h.percentile(99.0), 5e6);
}

}  // namespace
}  // namespace rig::telemetry
