// The device model's arithmetic (include/rig/hal/daq.hpp): calibration polynomials and the
// nominal converter.
#include <cmath>

#include "rig/hal/daq.hpp"

namespace rig::hal::daq {

double evaluate(const Polynomial& p, double x) noexcept {
  const double dx = x - p.origin;
  const unsigned order =
      p.order < Polynomial::kMaxCoefficients ? p.order : Polynomial::kMaxCoefficients - 1;
  double y = p.c[order];
  for (unsigned i = order; i-- > 0;) y = y * dx + p.c[i];
  return y;
}

// comedi_to_phys: value = min + (max - min) * counts / maxdata, so count maxdata is the range's
// top exactly (the data-sheet convention of scaling.hpp differs by one LSB in the slope; comedi's
// own is used here because its calibrated converters are fitted against it).
Polynomial nominal_to_physical(const Range& range, std::uint32_t maxdata) noexcept {
  Polynomial p;
  p.order = 1;
  p.c[0] = range.min;
  p.c[1] = maxdata > 0 ? (range.max - range.min) / static_cast<double>(maxdata) : 0.0;
  return p;
}

Polynomial nominal_from_physical(const Range& range, std::uint32_t maxdata) noexcept {
  Polynomial p;
  p.order = 1;
  p.origin = range.min;
  const double span = range.max - range.min;
  p.c[1] = span != 0.0 ? static_cast<double>(maxdata) / span : 0.0;
  return p;
}

std::string_view kind_name(SubdeviceKind k) noexcept {
  switch (k) {
    case SubdeviceKind::analog_input:
      return "analog input";
    case SubdeviceKind::analog_output:
      return "analog output";
    case SubdeviceKind::digital_input:
      return "digital input";
    case SubdeviceKind::digital_output:
      return "digital output";
    case SubdeviceKind::digital_io:
      return "digital I/O";
    case SubdeviceKind::other:
      break;
  }
  return "other";
}

std::string_view aref_name(Aref a) noexcept {
  switch (a) {
    case Aref::ground:
      return "ground";
    case Aref::common:
      return "common";
    case Aref::differential:
      return "differential";
    case Aref::other:
      break;
  }
  return "other";
}

std::string_view calibration_name(Calibration c) noexcept {
  switch (c) {
    case Calibration::softcal:
      return "softcal";
    case Calibration::hardcal:
      return "hardcal";
    case Calibration::nominal:
      break;
  }
  return "nominal";
}

}  // namespace rig::hal::daq
