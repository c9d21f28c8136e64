#pragma once
// Tracking performance indexes of a run, over the samples of a time window.
//
// With e(i) the tracking error (reference - measured) of the N samples in the window:
//   PE   = max_i |e(i)|                                     paper 000 eq. (59); = M_e, 001 (27)
//   RMSE = sqrt( (1/N) sum_i e(i)^2 )                       paper 000 eq. (60)
//   mu   = (1/N) sum_i |e(i)|                               paper 001 eq. (28), mean |e|
//   sigma= sqrt( (1/N) sum_i (|e(i)| - mu)^2 )              paper 001 eq. (29), std |e|
// Paper 000's extracted (59) lost the absolute value bars; a peak error is a magnitude, and its
// tables report positive PEs, so |e| is used. Paper 001's sigma divides by N (population
// standard deviation of |e|), not N-1, and so does this code. The extracted (60) reads
// "sqrt(sum (R_in - R_out)^2 / n)": the mean square inside the root.
//
// The accumulator keeps running means (Welford's update) rather than raw sums so that a long run
// of large errors (1e4 N over 1e7 cycles) loses no precision, and so that it is O(1) per sample.
// Non-finite errors (an invalid sensor) are not counted in the indexes but in non_finite.

#include <cstdint>
#include <limits>

#include "telemetry/window.hpp"

namespace rig::telemetry {

struct Metrics {
  std::uint64_t samples = 0;     // N
  std::uint64_t non_finite = 0;  // samples in the window whose error was NaN or infinite
  // The indexes, in the controlled variable's unit; NaN when N = 0.
  double pe = std::numeric_limits<double>::quiet_NaN();
  double rmse = std::numeric_limits<double>::quiet_NaN();
  double mean_abs = std::numeric_limits<double>::quiet_NaN();
  double std_abs = std::numeric_limits<double>::quiet_NaN();
  double t_pe_s = std::numeric_limits<double>::quiet_NaN();  // time of the first peak
};

class MetricsAccumulator {
 public:
  MetricsAccumulator() = default;  // whole run
  explicit MetricsAccumulator(Window window) noexcept : window_(window) {}

  // RT, O(1). Counts the sample when window.start_s <= t_s <= window.end_s.
  void update(double t_s, double error) noexcept;
  // RT. Forgets every sample, keeps the window.
  void reset() noexcept;

  [[nodiscard]] Metrics result() const noexcept;
  [[nodiscard]] const Window& window() const noexcept { return window_; }

 private:
  Window window_;
  std::uint64_t n_ = 0;
  std::uint64_t non_finite_ = 0;
  double max_abs_ = 0.0;
  double t_max_ = 0.0;
  double mean_abs_ = 0.0;
  double m2_abs_ = 0.0;   // sum of squared deviations of |e| from the running mean (Welford)
  double mean_sq_ = 0.0;  // running mean of e^2
};

}  // namespace rig::telemetry
