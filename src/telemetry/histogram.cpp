#include "telemetry/histogram.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rig::telemetry {
namespace {

// Bucket k of the log range spans [L r^k, L r^(k+1)) with L = 2000 us and r^kLogBuckets = 500.
const double kLogRatioLn =
    std::log(Histogram::kLogEndUs / Histogram::kLinearEndUs) / Histogram::kLogBuckets;

}  // namespace

std::size_t Histogram::bucket_of(double us) noexcept {
  if (!(us > 0.0)) return 0;
  if (us < kLinearEndUs) return static_cast<std::size_t>(us);
  if (us >= kLogEndUs) return kBuckets - 1;
  auto k = static_cast<std::size_t>(std::log(us / kLinearEndUs) / kLogRatioLn);
  // Guard the edges against rounding in log(): keep us inside [lower, upper) of bucket k.
  k = std::min(k, kLogBuckets - 1);
  if (k > 0 && us < upper_edge(kLinearBuckets + k - 1)) --k;
  if (k + 1 < kLogBuckets && us >= upper_edge(kLinearBuckets + k)) ++k;
  return kLinearBuckets + k;
}

double Histogram::upper_edge(std::size_t bucket) noexcept {
  if (bucket < kLinearBuckets) return static_cast<double>(bucket + 1);
  if (bucket >= kBuckets - 1) return std::numeric_limits<double>::infinity();
  const std::size_t k = bucket - kLinearBuckets;
  if (k + 1 == kLogBuckets) return kLogEndUs;
  return kLinearEndUs * std::exp(kLogRatioLn * static_cast<double>(k + 1));
}

void Histogram::record(double us) noexcept {
  if (std::isnan(us)) return;
  const double v = std::max(us, 0.0);
  ++counts_[bucket_of(v)];
  ++count_;
  sum_ += v;
  max_ = std::max(max_, v);
}

double Histogram::percentile(double p) const noexcept {
  if (count_ == 0) return std::numeric_limits<double>::quiet_NaN();
  // Nearest rank: the ceil(p/100 * n)-th smallest value, at least the 1st.
  const double exact = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(count_);
  auto rank = static_cast<std::uint64_t>(std::ceil(exact - 1e-9 * exact));
  rank = std::clamp<std::uint64_t>(rank, 1, count_);
  std::uint64_t seen = 0;
  for (std::size_t b = 0; b < kBuckets; ++b) {
    seen += counts_[b];
    if (seen >= rank) return std::min(upper_edge(b), max_);
  }
  return max_;
}

double Histogram::max() const noexcept {
  return count_ == 0 ? std::numeric_limits<double>::quiet_NaN() : max_;
}

double Histogram::mean() const noexcept {
  return count_ == 0 ? std::numeric_limits<double>::quiet_NaN()
                     : sum_ / static_cast<double>(count_);
}

}  // namespace rig::telemetry
