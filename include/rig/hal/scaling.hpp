#pragma once
// Engineering scaling shared by every backend that sees raw converter counts (sim, comedi,
// PCI-1716): counts <-> volts over the converter range, a 4-20 mA transmitter seen through a
// shunt/converter (paper 000: 4-20 mA -> 2-10 V) with NAMUR NE 43 fault ranges, or a plain
// linear gain/offset; A/D saturation detection at the range ends. See src/scaling.

#include <cstdint>

#include "rig/config.hpp"
#include "rig/signals.hpp"

namespace rig::hal {

// An A/D or D/A converter: `bits` of resolution over [min_V, max_V].
struct Converter {
  double min_V = -10.0;
  double max_V = 10.0;
  std::uint32_t max_count = 65535;  // comedi's maxdata
};

// How one analog input maps volts to an SI value.
struct InputScaling {
  enum class Kind : std::uint8_t { linear, current_loop } kind = Kind::linear;
  // linear: si = gain * volts + offset
  double gain = 1.0;
  double offset = 0.0;
  // current_loop: loop current I = volts / shunt_ohm; 4 mA -> lo_si, 20 mA -> hi_si.
  double shunt_ohm = 500.0;  // 500 ohm turns 4-20 mA into 2-10 V (paper 000)
  double lo_si = 0.0;
  double hi_si = 1.0;
};

struct Reading {
  double si = 0.0;
  Fault fault = Fault::none;
};

// RT. Counts -> SI value with validity: A/D range ends -> saturated; NE 43 below 3.6 mA ->
// below_range, above 21 mA -> above_range.
Reading to_si(std::uint32_t counts, const Converter& adc, const InputScaling& s) noexcept;
// RT. The same from a calibrated voltage (a board whose driver calibrates counts -> volts,
// rig/hal/daq.hpp); `at_range_end` = the converter read 0 or its maxdata.
Reading volts_to_si(double volts, bool at_range_end, const InputScaling& s) noexcept;
// RT. The exact inverse of to_si's scaling, quantised to counts (for the sim's signal chain).
std::uint32_t to_counts(double si, const Converter& adc, const InputScaling& s) noexcept;
// RT. Volts -> counts for a D/A, clamped to the converter range.
std::uint32_t volts_to_counts(double volts, const Converter& dac) noexcept;
// RT. Counts -> volts.
double counts_to_volts(std::uint32_t counts, const Converter& c) noexcept;

// Non-RT. Reads an input's scaling from YAML, e.g.
//   {kind: current_loop, shunt_ohm: 500, lo: 0, hi: 50000}   or   {kind: linear, gain: 1, offset:
//   0}
InputScaling read_input_scaling(config::Reader& r);
Converter read_converter(config::Reader& r, const Converter& fallback);

}  // namespace rig::hal
