#pragma once
// Why comedi_open failed, worded for whoever commissions the rig: the device file, the cause
// and the fix.

#include <string>

#include "comedi/comedi_api.hpp"

namespace rig::comedi {

// `error` is comedi_errno() after the failed comedi_open (comedilib copies errno there).
[[nodiscard]] std::string open_error(const std::string& file, int error, ComediApi& api);

}  // namespace rig::comedi
