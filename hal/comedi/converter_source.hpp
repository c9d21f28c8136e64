#pragma once
// Where one configure() pass takes each analog line's counts <-> value conversion from, by the
// device's `calibration` setting: comedilib's software calibration file, the hardware-calibrated
// converter, or the nominal one. The calibration file is parsed at most once, on the first line
// that needs it, and released with this object (the polynomials are copied out).

#include <comedilib.h>

#include <string>

#include "comedi/comedi_api.hpp"
#include "comedi/comedi_settings.hpp"
#include "rig/hal/daq.hpp"
#include "rig/status.hpp"

namespace rig::comedi {

// One analog line, resolved to comedi's indices.
struct ConverterRequest {
  unsigned subdevice = 0;
  unsigned channel = 0;
  unsigned range_index = 0;
  hal::daq::Range range;
  lsampl_t maxdata = 0;
  int subdevice_flags = 0;
  bool output = false;  // outputs convert value -> counts (COMEDI_FROM_PHYSICAL)
};

class ConverterSource {
 public:
  ConverterSource(ComediApi& api, comedi_t* dev, const ComediSettings& settings);
  ~ConverterSource();
  ConverterSource(const ConverterSource&) = delete;
  ConverterSource& operator=(const ConverterSource&) = delete;

  // Sets out.calibration and out.conversion, or says why the requested calibration cannot be
  // had (the caller prefixes the line's name).
  [[nodiscard]] SetupResult choose(const ConverterRequest& line, hal::daq::ResolvedAnalog& out);

 private:
  // The parsed calibration file, or nullptr (then `why_unparsed_` says why).
  const comedi_calibration_t* calibration();
  SetupResult take(const comedi_polynomial_t& p, hal::daq::Calibration source,
                   hal::daq::ResolvedAnalog& out) const;

  ComediApi& api_;
  comedi_t* dev_;
  const ComediSettings& settings_;
  bool parse_tried_ = false;
  comedi_calibration_t* parsed_ = nullptr;
  std::string path_;
  std::string why_unparsed_;
};

}  // namespace rig::comedi
