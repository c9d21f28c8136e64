#include "comedi/converter_source.hpp"

#include <string>

#include "comedi/comedi_vocabulary.hpp"

namespace rig::comedi {

namespace daq = hal::daq;

namespace {

std::string where(const ConverterRequest& l) {
  return "subdevice " + std::to_string(l.subdevice) + " channel " + std::to_string(l.channel) +
         " range " + std::to_string(l.range_index);
}

void nominal(const ConverterRequest& l, daq::ResolvedAnalog& out) {
  // daq::nominal_* reproduce comedi_to_phys/comedi_from_phys as polynomials, so the RT path
  // evaluates every conversion the same way (daq::evaluate) whatever its source. Unlike
  // comedi_to_phys they never return NaN at counts 0 and maxdata: hal/daq judges saturation on
  // the counts themselves.
  out.calibration = daq::Calibration::nominal;
  out.conversion = l.output ? daq::nominal_from_physical(l.range, l.maxdata)
                            : daq::nominal_to_physical(l.range, l.maxdata);
}

}  // namespace

ConverterSource::ConverterSource(ComediApi& api, comedi_t* dev, const ComediSettings& settings)
    : api_(api), dev_(dev), settings_(settings) {}

ConverterSource::~ConverterSource() {
  if (parsed_ != nullptr) api_.comedi_cleanup_calibration(parsed_);
}

const comedi_calibration_t* ConverterSource::calibration() {
  if (parse_tried_) return parsed_;
  parse_tried_ = true;
  path_ = settings_.calibration_file.empty() ? api_.comedi_get_default_calibration_path(dev_)
                                             : settings_.calibration_file;
  if (path_.empty()) {
    why_unparsed_ = "comedilib names no default calibration file; set calibration_file";
    return nullptr;
  }
  parsed_ = api_.comedi_parse_calibration_file(path_.c_str());
  if (parsed_ == nullptr) {
    why_unparsed_ = "calibration file " + path_ +
                    " is missing or unreadable (create it with comedi_soft_calibrate, or name "
                    "one in calibration_file)";
  }
  return parsed_;
}

SetupResult ConverterSource::take(const comedi_polynomial_t& p, daq::Calibration source,
                                  daq::ResolvedAnalog& out) const {
  if (p.order >= daq::Polynomial::kMaxCoefficients) {
    return SetupResult::failure(std::string(daq::calibration_name(source)) +
                                ": conversion polynomial of order " + std::to_string(p.order) +
                                " (at most " +
                                std::to_string(daq::Polynomial::kMaxCoefficients - 1) + ")");
  }
  out.calibration = source;
  out.conversion = polynomial_of(p);
  return SetupResult::success();
}

SetupResult ConverterSource::choose(const ConverterRequest& l, daq::ResolvedAnalog& out) {
  const auto direction = l.output ? COMEDI_FROM_PHYSICAL : COMEDI_TO_PHYSICAL;
  const bool soft_calibrated =
      (static_cast<unsigned>(l.subdevice_flags) & SDF_SOFT_CALIBRATED) != 0;
  comedi_polynomial_t p{};
  switch (settings_.calibration) {
    case CalibrationMode::none:
      nominal(l, out);
      return SetupResult::success();
    case CalibrationMode::softcal: {
      const comedi_calibration_t* cal = calibration();
      if (cal == nullptr) return SetupResult::failure("softcal: " + why_unparsed_);
      if (api_.comedi_get_softcal_converter(l.subdevice, l.channel, l.range_index, direction, cal,
                                            &p) < 0) {
        return SetupResult::failure("softcal: calibration file " + path_ + " has no entry for " +
                                    where(l));
      }
      return take(p, daq::Calibration::softcal, out);
    }
    case CalibrationMode::hardcal:
      if (api_.comedi_get_hardcal_converter(dev_, l.subdevice, l.channel, l.range_index, direction,
                                            &p) < 0) {
        return SetupResult::failure(
            "hardcal: comedilib has no hardware-calibrated converter for " + where(l) +
            (soft_calibrated ? " (the subdevice is soft-calibrated: use calibration: softcal)"
                             : ""));
      }
      return take(p, daq::Calibration::hardcal, out);
    case CalibrationMode::automatic:
      if (soft_calibrated) {
        const comedi_calibration_t* cal = calibration();
        if (cal != nullptr && api_.comedi_get_softcal_converter(
                                  l.subdevice, l.channel, l.range_index, direction, cal, &p) >= 0) {
          return take(p, daq::Calibration::softcal, out);
        }
      }
      if (api_.comedi_get_hardcal_converter(dev_, l.subdevice, l.channel, l.range_index, direction,
                                            &p) >= 0) {
        return take(p, daq::Calibration::hardcal, out);
      }
      nominal(l, out);
      return SetupResult::success();
  }
  nominal(l, out);
  return SetupResult::success();
}

}  // namespace rig::comedi
