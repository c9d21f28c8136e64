// The pci1716 device's YAML keys (after name and driver) and the hal/daq factory.
#include "pci1716/pci1716_device.hpp"

namespace rig::pci1716 {

Settings read_settings(config::Reader& r) {
  Settings s;
  s.slot = r.text("slot", std::string());
  if (r.has("board_id")) s.board_id = static_cast<unsigned>(r.integer("board_id", 0, 15));
  s.access = r.choice<Access>("access", {{"sysfs", Access::sysfs}, {"ioport", Access::ioport}},
                              Access::sysfs);
  s.sysfs_root = r.text("sysfs_root", std::string("/sys"));
  if (s.sysfs_root.empty()) r.error("sysfs_root", "must name a directory");
  // 200 polls is ~50x the 4 us conversion even at a fast ~1 us per status read.
  s.poll_limit = static_cast<unsigned>(r.integer("poll_limit", 1, 100000, 200));
  r.done();
  return s;
}

std::unique_ptr<hal::daq::Device> make_pci1716_device(std::string name, config::Reader& r) {
  return std::make_unique<Pci1716Device>(std::move(name), read_settings(r));
}

}  // namespace rig::pci1716
