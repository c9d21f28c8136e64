#pragma once
// What a comedi device's YAML map says (beside the `name` and `driver` keys hal/daq reads):
//
//   - name: io0
//     driver: comedi
//     file: /dev/comedi0            # required
//     calibration: auto             # auto | softcal | hardcal | none
//     calibration_file: /var/lib/comedi/calibrations/...   # optional, softcal only

#include <cstdint>
#include <string>

#include "rig/config.hpp"

namespace rig::comedi {

enum class CalibrationMode : std::uint8_t {
  automatic,  // softcal where the subdevice is soft-calibrated and a file parses, else hardcal,
              // else the nominal converter
  softcal,    // comedilib's calibration file, or configure() fails
  hardcal,    // comedi_get_hardcal_converter, or configure() fails
  none,       // the nominal converter of the range
};

struct ComediSettings {
  std::string file;  // the device file, /dev/comediN
  CalibrationMode calibration = CalibrationMode::automatic;
  std::string calibration_file;  // empty: comedi_get_default_calibration_path
};

// Declares and reads the keys above; the caller calls r.done().
[[nodiscard]] ComediSettings read_comedi_settings(config::Reader& r);

}  // namespace rig::comedi
