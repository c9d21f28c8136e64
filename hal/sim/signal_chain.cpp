#include "sim/signal_chain.hpp"

#include <cmath>

namespace rig::sim {

hal::Reading MeasuredSignal::measure(double true_si) noexcept {
  if (!config_.wired) return {0.0, Fault::missing};
  const double noisy =
      config_.noise_std > 0.0 ? true_si + config_.noise_std * noise_.draw() : true_si;
  counts_ = hal::to_counts(noisy, config_.adc, config_.scaling);
  return hal::to_si(counts_, config_.adc, config_.scaling);
}

SignalConfig current_loop_signal(double lo, double hi) {
  SignalConfig s;
  s.scaling.kind = hal::InputScaling::Kind::current_loop;
  s.scaling.shunt_ohm = 500.0;
  s.scaling.lo_si = lo;
  s.scaling.hi_si = hi;
  return s;
}

SignalConfig read_signal(config::Reader& r, const SignalConfig& fallback) {
  SignalConfig s = fallback;
  s.wired = r.boolean("wired", fallback.wired);
  s.noise_std = r.number("noise", config::Range::non_negative(), fallback.noise_std);
  if (auto sc = r.optional_child("scaling")) s.scaling = hal::read_input_scaling(*sc);
  if (auto adc = r.optional_child("adc")) s.adc = hal::read_converter(*adc, fallback.adc);
  r.done();
  return s;
}

}  // namespace rig::sim
