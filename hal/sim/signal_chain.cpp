#include "sim/signal_chain.hpp"

#include <cmath>
#include <limits>

namespace rig::sim {

hal::Reading MeasuredSignal::measure(double true_si, const SignalTamper& tamper) noexcept {
  if (!config_.wired) return {0.0, Fault::missing};
  const double noise = config_.noise_std > 0.0 ? config_.noise_std * noise_.draw() : 0.0;
  // A held conversion keeps the counts latched when the hold began.
  if (!(tamper.hold_counts && holding_)) {
    if (std::isnan(tamper.forced_loop_mA)) {
      counts_ = hal::to_counts(true_si + noise + tamper.add_si, config_.adc, config_.scaling);
    } else {
      const bool loop = config_.scaling.kind == hal::InputScaling::Kind::current_loop;
      const double volts = loop ? 1.0e-3 * tamper.forced_loop_mA * config_.scaling.shunt_ohm : 0.0;
      counts_ = hal::volts_to_counts(volts, config_.adc);
    }
  }
  holding_ = tamper.hold_counts;
  auto r = hal::to_si(counts_, config_.adc, config_.scaling);
  if (tamper.deliver_nan) r.si = std::numeric_limits<double>::quiet_NaN();
  return r;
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
