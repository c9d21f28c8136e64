#pragma once
// Histogram of a per-cycle duration in microseconds (wake-up latency, compute time).
//
// Buckets: 1 us wide over [0, 2000) us, where a 1 kHz loop's values live and where a p99.9 must
// be exact to the microsecond; then kLogBuckets log-spaced buckets over [2000 us, 1 s), each
// ~3.2 % wide, for rare long stalls; then one overflow bucket for >= 1 s. All storage is inline
// (no allocation at all), so a Histogram can live in the RT loop's state.
//
// percentile(p) uses the nearest-rank definition (the smallest recorded value v such that at
// least p % of the values are <= v) and returns the upper edge of the bucket holding that value,
// capped at the exact maximum: it never under-reports, and over-reports by less than one bucket
// width (1 us below 2 ms).

#include <array>
#include <cstddef>
#include <cstdint>

namespace rig::telemetry {

class Histogram {
 public:
  static constexpr double kLinearEndUs = 2000.0;
  static constexpr std::size_t kLinearBuckets = 2000;  // 1 us each
  static constexpr double kLogEndUs = 1e6;
  static constexpr std::size_t kLogBuckets = 200;
  static constexpr std::size_t kBuckets = kLinearBuckets + kLogBuckets + 1;  // + overflow

  // RT, O(1). Negative values count as 0; NaN is ignored.
  void record(double us) noexcept;
  void reset() noexcept { *this = Histogram(); }

  // p in [0, 100]; NaN when nothing was recorded.
  [[nodiscard]] double percentile(double p) const noexcept;
  [[nodiscard]] std::uint64_t count() const noexcept { return count_; }
  [[nodiscard]] double max() const noexcept;
  [[nodiscard]] double mean() const noexcept;

  // Bucket geometry, for tests and for printing.
  [[nodiscard]] static std::size_t bucket_of(double us) noexcept;
  [[nodiscard]] static double upper_edge(std::size_t bucket) noexcept;

 private:
  std::array<std::uint64_t, kBuckets> counts_{};
  std::uint64_t count_ = 0;
  double sum_ = 0.0;
  double max_ = 0.0;
};

}  // namespace rig::telemetry
