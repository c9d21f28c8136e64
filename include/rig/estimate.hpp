#pragma once
// Derivative estimation of measured signals (src/estimate). Paper 004 low-passes the position at
// 30 Hz before differentiating; rigd uses a critically damped second-order state-variable filter
// that gives the filtered value and its derivative together.

#include "rig/config.hpp"
#include "rig/signals.hpp"

namespace rig::estimate {

struct FilterConfig {
  double cutoff_Hz = 30.0;
  double damping = 1.0;  // zeta of the second-order filter
};

// Second-order low-pass x_f'' = w^2 (x - x_f) - 2 zeta w x_f', discretised exactly (ZOH on the
// input) so it is stable for any cutoff below Nyquist. RT-safe.
class DerivativeFilter {
 public:
  void configure(const FilterConfig& cfg, double dt_s);
  void reset(double x) noexcept;
  void update(double x) noexcept;
  [[nodiscard]] double value() const noexcept { return x_; }
  [[nodiscard]] double derivative() const noexcept { return v_; }

 private:
  double a11_ = 1, a12_ = 0, a21_ = 0, a22_ = 1, b1_ = 0, b2_ = 0;
  double x_ = 0.0, v_ = 0.0;
};

// Fills the estimated fields of a channel sample (velocity_mps, far_end_velocity_mps).
class ChannelEstimator {
 public:
  void configure(const FilterConfig& cfg, double dt_s);
  void reset(const ChannelSample& y) noexcept;
  void update(ChannelSample& y) noexcept;

 private:
  DerivativeFilter position_;
  DerivativeFilter far_end_;
};

FilterConfig read_filter_config(config::Reader& r);

}  // namespace rig::estimate
