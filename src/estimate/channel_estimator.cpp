#include <cmath>

#include "rig/estimate.hpp"

namespace rig::estimate {

void ChannelEstimator::configure(const FilterConfig& cfg, double dt_s) {
  position_.configure(cfg, dt_s);
  far_end_.configure(cfg, dt_s);
}

void ChannelEstimator::reset(const ChannelSample& y) noexcept {
  position_.reset(std::isfinite(y.position_m) ? y.position_m : 0.0);
  far_end_.reset(std::isfinite(y.far_end_position_m) ? y.far_end_position_m : 0.0);
}

namespace {

// An invalid or non-finite sample is not fed to the filter (one bad reading would ring through
// the derivative for several time constants); the filter coasts on its last state and the
// estimate holds. The supervisor acts on the position fault itself.
void track(DerivativeFilter& f, bool valid, double x, double& velocity) noexcept {
  if (valid && std::isfinite(x)) f.update(x);
  velocity = f.derivative();
}

}  // namespace

void ChannelEstimator::update(ChannelSample& y) noexcept {
  track(position_, y.valid(Signal::position), y.position_m, y.velocity_mps);
  track(far_end_, y.valid(Signal::far_end_position), y.far_end_position_m, y.far_end_velocity_mps);
}

FilterConfig read_filter_config(config::Reader& r) {
  FilterConfig cfg;
  cfg.cutoff_Hz = r.number("cutoff_Hz", config::Range::positive(), cfg.cutoff_Hz);
  // zeta above ~5 makes the filter a slow first-order lag; below 0.3 it rings. Both are legal
  // filters but almost surely typos for a velocity estimator.
  cfg.damping = r.number("damping", config::Range::closed(0.3, 5.0), cfg.damping);
  r.done();
  return cfg;
}

}  // namespace rig::estimate
