#include "app/backends.hpp"

#ifdef RIG_HAVE_HAL_SIM
#include "sim/sim_backend.hpp"
#endif
#ifdef RIG_HAVE_HAL_DAQ
#include "daq/daq_backend.hpp"
#endif
#ifdef RIG_HAVE_HAL_COMEDI
#include "comedi/comedi_device.hpp"
#endif
#ifdef RIG_HAVE_HAL_SOCKETCAN
#include "socketcan/socketcan_backend.hpp"
#endif
#ifdef RIG_HAVE_HAL_PCI1716
#include "pci1716/pci1716_device.hpp"
#endif

namespace rig::app {

#ifdef RIG_HAVE_HAL_DAQ
daq::DeviceDrivers device_drivers() {
  daq::DeviceDrivers drivers;
#ifdef RIG_HAVE_HAL_COMEDI
  drivers.emplace("comedi", &comedi::make_comedi_device);
#endif
#ifdef RIG_HAVE_HAL_PCI1716
  drivers.emplace("pci1716", &pci1716::make_pci1716_device);
#endif
  return drivers;
}
#endif

std::vector<std::string> backend_names() {
  std::vector<std::string> names;
#ifdef RIG_HAVE_HAL_SIM
  names.emplace_back("sim");
#endif
#ifdef RIG_HAVE_HAL_DAQ
  names.emplace_back("daq");
#endif
#ifdef RIG_HAVE_HAL_SOCKETCAN
  names.emplace_back("socketcan");
#endif
  return names;
}

std::unique_ptr<hal::Backend> make_backend(config::Reader& hal, std::size_t channels,
                                           double period_s) {
  const std::string name = hal.text("backend");
  std::unique_ptr<hal::Backend> backend;
#ifdef RIG_HAVE_HAL_SIM
  if (name == "sim") {
    auto sim = hal.child("sim");
    backend = sim::make_backend(sim, channels, period_s);
  }
#endif
#ifdef RIG_HAVE_HAL_SOCKETCAN
  if (name == "socketcan") {
    auto can = hal.child("socketcan");
    backend = socketcan::make_backend(can, channels, period_s);
  }
#endif
#ifdef RIG_HAVE_HAL_DAQ
  if (name == "daq") {
    auto daq = hal.child("daq");
    backend = daq::make_backend(daq, channels, device_drivers());
  }
#endif
  if (!backend && hal.ok()) {
    std::string known;
    for (const auto& n : backend_names()) known += (known.empty() ? "" : ", ") + n;
    hal.error("backend",
              "unknown or unavailable backend '" + name + "' (this build has: " + known + ")");
  }
  hal.done();
  return backend;
}

}  // namespace rig::app
