#include "app/backends.hpp"

#include <algorithm>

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
#ifdef RIG_HAVE_HAL_COMPOSITE
#include "composite/composite_backend.hpp"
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
#ifdef RIG_HAVE_HAL_COMPOSITE
  names.emplace_back("composite");
#endif
  return names;
}

namespace {

std::unique_ptr<hal::Backend> read_backend(config::Reader& hal, std::size_t channels,
                                           double period_s, bool in_composite);

#ifdef RIG_HAVE_HAL_COMPOSITE
// hal.composite.parts: each element has the shape of `hal` itself and is read by the same code.
std::unique_ptr<hal::Backend> make_composite(config::Reader& composite, std::size_t channels,
                                             double period_s) {
  auto list = composite.list("parts", 1, composite::kMaxParts);
  std::vector<composite::Part> parts;
  bool complete = !list.empty();
  for (auto& r : list) {
    auto part = read_backend(r, channels, period_s, true);
    if (!part) {
      complete = false;
      continue;
    }
    std::string name = r.path() + " (" + std::string(part->name()) + ")";
    parts.push_back({std::move(name), std::move(part)});
  }
  composite.done();
  if (!complete) return nullptr;
  return std::make_unique<composite::CompositeBackend>(std::move(parts));
}
#endif

std::unique_ptr<hal::Backend> read_backend(config::Reader& hal, std::size_t channels,
                                           double period_s, bool in_composite) {
  const std::string name = hal.text("backend");
  std::unique_ptr<hal::Backend> backend;
#ifdef RIG_HAVE_HAL_COMPOSITE
  if (name == "composite") {
    if (in_composite) {
      (void)hal.raw("composite");  // one error for the part, not another for its contents
      hal.error("backend", "a composite part cannot itself be composite");
      hal.done();
      return nullptr;
    }
    auto composite = hal.child("composite");
    backend = make_composite(composite, channels, period_s);
  }
#else
  (void)in_composite;
#endif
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
  // By name, not by a null backend: a part's errors must not hide another part's unknown name.
  const auto names = backend_names();
  if (hal.has("backend") && std::find(names.begin(), names.end(), name) == names.end()) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    hal.error("backend",
              "unknown or unavailable backend '" + name + "' (this build has: " + known + ")");
  }
  hal.done();
  return backend;
}

}  // namespace

std::unique_ptr<hal::Backend> make_backend(config::Reader& hal, std::size_t channels,
                                           double period_s) {
  return read_backend(hal, channels, period_s, false);
}

}  // namespace rig::app
