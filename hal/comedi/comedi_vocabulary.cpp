#include "comedi/comedi_vocabulary.hpp"

#include <cstdio>

namespace rig::comedi {

namespace daq = hal::daq;

daq::SubdeviceKind kind_of(int comedi_subdevice_type) noexcept {
  switch (comedi_subdevice_type) {
    case COMEDI_SUBD_AI:
      return daq::SubdeviceKind::analog_input;
    case COMEDI_SUBD_AO:
      return daq::SubdeviceKind::analog_output;
    case COMEDI_SUBD_DI:
      return daq::SubdeviceKind::digital_input;
    case COMEDI_SUBD_DO:
      return daq::SubdeviceKind::digital_output;
    case COMEDI_SUBD_DIO:
      return daq::SubdeviceKind::digital_io;
    default:
      return daq::SubdeviceKind::other;
  }
}

daq::ArefSet arefs_of(int subdevice_flags) noexcept {
  const auto flags = static_cast<unsigned>(subdevice_flags);
  daq::ArefSet set = 0;
  if ((flags & SDF_GROUND) != 0) set |= daq::aref_bit(daq::Aref::ground);
  if ((flags & SDF_COMMON) != 0) set |= daq::aref_bit(daq::Aref::common);
  if ((flags & SDF_DIFF) != 0) set |= daq::aref_bit(daq::Aref::differential);
  if ((flags & SDF_OTHER) != 0) set |= daq::aref_bit(daq::Aref::other);
  return set;
}

unsigned aref_code(daq::Aref a) noexcept {
  switch (a) {
    case daq::Aref::ground:
      return AREF_GROUND;
    case daq::Aref::common:
      return AREF_COMMON;
    case daq::Aref::differential:
      return AREF_DIFF;
    case daq::Aref::other:
      return AREF_OTHER;
  }
  return AREF_GROUND;
}

daq::Range range_of(const comedi_range& r) noexcept {
  daq::RangeUnit unit = daq::RangeUnit::other;
  if (r.unit == UNIT_volt) unit = daq::RangeUnit::volt;
  if (r.unit == UNIT_mA) unit = daq::RangeUnit::milliampere;
  return {r.min, r.max, unit};
}

daq::Polynomial polynomial_of(const comedi_polynomial_t& p) noexcept {
  daq::Polynomial out;
  out.order = p.order;
  out.origin = p.expansion_origin;
  for (std::size_t i = 0; i <= p.order && i < daq::Polynomial::kMaxCoefficients; ++i) {
    out.c[i] = p.coefficients[i];
  }
  return out;
}

std::string describe_range(const daq::Range& r) {
  const char* unit = r.unit == daq::RangeUnit::volt          ? "V"
                     : r.unit == daq::RangeUnit::milliampere ? "mA"
                                                             : "(no unit)";
  char text[96];
  std::snprintf(text, sizeof text, "%g..%g %s", r.min, r.max, unit);
  return text;
}

std::string describe_arefs(daq::ArefSet arefs) {
  std::string out;
  for (auto a : {daq::Aref::ground, daq::Aref::common, daq::Aref::differential, daq::Aref::other}) {
    if ((arefs & daq::aref_bit(a)) == 0) continue;
    if (!out.empty()) out += ", ";
    out += daq::aref_name(a);
  }
  return out.empty() ? "none" : out;
}

}  // namespace rig::comedi
