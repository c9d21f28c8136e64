#pragma once
// comedi's constants (COMEDI_SUBD_*, SDF_*, AREF_*, UNIT_*) and structs (comedi_range,
// comedi_polynomial_t) translated to the device model of rig/hal/daq.hpp, and their wording in
// error messages.

#include <comedilib.h>

#include <string>

#include "rig/hal/daq.hpp"

namespace rig::comedi {

[[nodiscard]] hal::daq::SubdeviceKind kind_of(int comedi_subdevice_type) noexcept;
// The Arefs whose SDF_GROUND/SDF_COMMON/SDF_DIFF/SDF_OTHER flag is set.
[[nodiscard]] hal::daq::ArefSet arefs_of(int subdevice_flags) noexcept;
// AREF_GROUND, AREF_COMMON, AREF_DIFF or AREF_OTHER, for CR_PACK.
[[nodiscard]] unsigned aref_code(hal::daq::Aref a) noexcept;
[[nodiscard]] hal::daq::Range range_of(const comedi_range& r) noexcept;
// The comedi_polynomial_t's coefficients, origin and order (order < kMaxCoefficients checked by
// the caller).
[[nodiscard]] hal::daq::Polynomial polynomial_of(const comedi_polynomial_t& p) noexcept;

// "-10..10 V", "4..20 mA".
[[nodiscard]] std::string describe_range(const hal::daq::Range& r);
// "ground, differential"; "none" for an empty set.
[[nodiscard]] std::string describe_arefs(hal::daq::ArefSet arefs);

}  // namespace rig::comedi
