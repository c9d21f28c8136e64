#include "comedi/comedi_settings.hpp"

namespace rig::comedi {

ComediSettings read_comedi_settings(config::Reader& r) {
  ComediSettings s;
  s.file = r.text("file");
  if (r.has("file") && s.file.empty())
    r.error("file", "must name a device file, e.g. /dev/comedi0");
  s.calibration = r.choice<CalibrationMode>("calibration",
                                            {{"auto", CalibrationMode::automatic},
                                             {"softcal", CalibrationMode::softcal},
                                             {"hardcal", CalibrationMode::hardcal},
                                             {"none", CalibrationMode::none}},
                                            CalibrationMode::automatic);
  s.calibration_file = r.text("calibration_file", std::string{});
  if (!s.calibration_file.empty() &&
      (s.calibration == CalibrationMode::hardcal || s.calibration == CalibrationMode::none)) {
    r.error("calibration_file", "only used with calibration: auto or softcal");
  }
  return s;
}

}  // namespace rig::comedi
