#include "telemetry/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace rig::telemetry {

void MetricsAccumulator::update(double t_s, double error) noexcept {
  if (!(t_s >= window_.start_s && t_s <= window_.end_s)) return;
  if (!std::isfinite(error)) {
    ++non_finite_;
    return;
  }
  const double a = std::abs(error);
  ++n_;
  const double inv_n = 1.0 / static_cast<double>(n_);
  if (n_ == 1 || a > max_abs_) {
    max_abs_ = a;
    t_max_ = t_s;
  }
  // Welford: m2 accumulates (a - mean_old)(a - mean_new), the exact increment of the sum of
  // squared deviations.
  const double delta = a - mean_abs_;
  mean_abs_ += delta * inv_n;
  m2_abs_ += delta * (a - mean_abs_);
  mean_sq_ += (a * a - mean_sq_) * inv_n;
}

void MetricsAccumulator::reset() noexcept {
  *this = MetricsAccumulator(window_);
}

Metrics MetricsAccumulator::result() const noexcept {
  Metrics m;
  m.samples = n_;
  m.non_finite = non_finite_;
  if (n_ == 0) return m;
  m.pe = max_abs_;
  m.t_pe_s = t_max_;
  m.rmse = std::sqrt(mean_sq_);
  m.mean_abs = mean_abs_;
  m.std_abs = std::sqrt(std::max(0.0, m2_abs_ / static_cast<double>(n_)));
  return m;
}

}  // namespace rig::telemetry
