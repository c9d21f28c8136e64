#pragma once
// The HAL backends this build knows, by their YAML `hal.backend` name. The core never includes
// a backend header; this file is the one place that does.

#include <memory>
#include <string>
#include <vector>

#include "rig/config.hpp"
#include "rig/hal/backend.hpp"
#ifdef RIG_HAVE_HAL_DAQ
#include "daq/daq_config.hpp"
#endif

namespace rig::app {

// Reads the `hal` map ({backend: NAME, NAME: {...}}) and builds the backend for `channels`
// actuator channels. Errors go to r's context; returns nullptr on error. NAME composite takes
// {composite: {parts: [...]}}, each part a map of this same shape read by this same code (but
// not itself composite): hal/composite/composite_backend.hpp.
std::unique_ptr<hal::Backend> make_backend(config::Reader& hal, std::size_t channels,
                                           double period_s);

std::vector<std::string> backend_names();

#ifdef RIG_HAVE_HAL_DAQ
// The data-acquisition device drivers this build has (hal.daq.devices[].driver).
daq::DeviceDrivers device_drivers();
#endif

}  // namespace rig::app
