// Counts <-> volts <-> SI for every backend that sees converter counts
// (include/rig/hal/scaling.hpp).
//
// Converter convention: an N-bit converter splits [min_V, max_V] into 2^N equal steps, so one
// count is (max_V - min_V) / (max_count + 1) and count c stands for min_V + c * step. This is the
// PCI-1716/PCI-1723 data-sheet LSB (20 V / 65536 = 0.305 mV on +/-10 V); the top count is one LSB
// below max_V, and a value at or above max_V saturates at max_count.
#include "rig/hal/scaling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rig::hal {
namespace {

constexpr double kLoopLo_A = 4.0e-3;  // 4-20 mA transmitter span
constexpr double kLoopSpan_A = 16.0e-3;
// NAMUR NE 43: a healthy transmitter stays within 3.8..20.5 mA; below 3.6 mA is a failure low
// (broken wire, dead transmitter), above 21 mA a failure high (short).
constexpr double kNe43Low_A = 3.6e-3;
constexpr double kNe43High_A = 21.0e-3;

double step_V(const Converter& c) noexcept {
  return (c.max_V - c.min_V) / (static_cast<double>(c.max_count) + 1.0);
}

double si_to_volts(double si, const InputScaling& s) noexcept {
  if (s.kind == InputScaling::Kind::linear) return (si - s.offset) / s.gain;
  const double current_A = kLoopLo_A + kLoopSpan_A * (si - s.lo_si) / (s.hi_si - s.lo_si);
  return current_A * s.shunt_ohm;
}

}  // namespace

double counts_to_volts(std::uint32_t counts, const Converter& c) noexcept {
  return c.min_V + static_cast<double>(std::min(counts, c.max_count)) * step_V(c);
}

std::uint32_t volts_to_counts(double volts, const Converter& dac) noexcept {
  if (std::isnan(volts)) volts = 0.5 * (dac.min_V + dac.max_V);
  const double top = static_cast<double>(dac.max_count);
  const double c = std::round((volts - dac.min_V) / step_V(dac));
  return static_cast<std::uint32_t>(std::clamp(c, 0.0, top));
}

Reading to_si(std::uint32_t counts, const Converter& adc, const InputScaling& s) noexcept {
  return volts_to_si(counts_to_volts(counts, adc), counts == 0 || counts >= adc.max_count, s);
}

Reading volts_to_si(double volts, bool at_range_end, const InputScaling& s) noexcept {
  Reading out;
  if (!std::isfinite(volts)) {
    out.si = volts;
    out.fault = Fault::non_finite;
    return out;
  }
  if (s.kind == InputScaling::Kind::linear) {
    out.si = s.gain * volts + s.offset;
  } else {
    const double current_A = volts / s.shunt_ohm;
    out.si = s.lo_si + (s.hi_si - s.lo_si) * (current_A - kLoopLo_A) / kLoopSpan_A;
    // The loop diagnosis comes first: it names the cause (wire, short), where "saturated" would
    // only say that the converter ran out of range.
    if (current_A < kNe43Low_A) {
      out.fault = Fault::below_range;
      return out;
    }
    if (current_A > kNe43High_A) {
      out.fault = Fault::above_range;
      return out;
    }
  }
  if (at_range_end) out.fault = Fault::saturated;
  return out;
}

std::uint32_t to_counts(double si, const Converter& adc, const InputScaling& s) noexcept {
  if (!std::isfinite(si)) return si > 0.0 ? adc.max_count : 0;  // NaN reads as the bottom end
  return volts_to_counts(si_to_volts(si, s), adc);
}

InputScaling read_input_scaling(config::Reader& r) {
  InputScaling s;
  s.kind = r.choice<InputScaling::Kind>(
      "kind",
      {{"linear", InputScaling::Kind::linear}, {"current_loop", InputScaling::Kind::current_loop}});
  if (s.kind == InputScaling::Kind::linear) {
    s.gain = r.number("gain", config::Range::any());
    s.offset = r.number("offset", config::Range::any(), 0.0);
    if (s.gain == 0.0) r.error("gain", "must not be 0 (the scaling would not be invertible)");
  } else {
    s.shunt_ohm = r.number("shunt_ohm", config::Range::positive(), 500.0);
    s.lo_si = r.number("lo", config::Range::any());
    s.hi_si = r.number("hi", config::Range::any());
    if (s.hi_si == s.lo_si) r.error("hi", "must differ from lo (the value at 4 mA)");
  }
  r.done();
  return s;
}

Converter read_converter(config::Reader& r, const Converter& fallback) {
  Converter c;
  c.min_V = r.number("min_V", config::Range::any(), fallback.min_V);
  c.max_V = r.number("max_V", config::Range::any(), fallback.max_V);
  // bits of the fallback, recovered from max_count = 2^bits - 1
  const auto fallback_bits = static_cast<std::int64_t>(
      std::llround(std::log2(static_cast<double>(fallback.max_count) + 1.0)));
  const auto bits = r.integer("bits", 1, 32, fallback_bits);
  c.max_count = static_cast<std::uint32_t>((std::uint64_t{1} << bits) - 1);
  if (c.max_V <= c.min_V) r.error("max_V", "must be greater than min_V");
  r.done();
  return c;
}

}  // namespace rig::hal
