#pragma once
// The typed contents of the YAML map hal.daq: the devices, what each rig channel reads and
// writes on them, and the station's digital roles. See hal/daq/README.md for the keys.

#include <array>
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rig/config.hpp"
#include "rig/hal/daq.hpp"
#include "rig/hal/scaling.hpp"
#include "rig/signals.hpp"

namespace rig::daq {
inline constexpr std::size_t kMaxDevices = 16;  // hal.daq.devices
}

namespace rig::daq {

// Builds a device from its YAML map (the keys after `name` and `driver`); calls r.done().
using DeviceFactory =
    std::function<std::unique_ptr<hal::daq::Device>(std::string name, config::Reader& r)>;
// The drivers this build has, by their YAML `driver` name (src/app/backends.cpp fills it).
using DeviceDrivers = std::map<std::string, DeviceFactory>;

// Where a role's line sits: device index and its index in that device's plan list.
struct LineRef {
  std::size_t device = 0;
  std::size_t line = 0;
};

struct InputMap {
  std::optional<LineRef> ref;  // empty = not wired (Fault::missing)
  hal::InputScaling scaling;
};

// The valve drive: the D/A volts are command + null_V, limited to [min_V, max_V]. The amplifier
// turns volts into coil current (paper 000: +/-10 V -> +/-40 mA); hwcheck shows it.
struct ValveMap {
  std::optional<LineRef> ref;
  double null_V = 0.0;
  double min_V = -10.0;
  double max_V = 10.0;
  double amplifier_mA_per_V = 0.0;  // 0 = not stated
};

struct ChannelMap {
  std::array<InputMap, kSignalCount> inputs{};
  ValveMap valve;
};

struct DigitalRole {
  LineRef ref;
  bool active_high = true;  // inputs: the healthy (chain closed) level; outputs: the "on" level
};

struct StationMap {
  std::vector<DigitalRole> estop;  // every line must read healthy for the chain to be closed
  std::optional<DigitalRole> hydraulics_enable;  // on at low and high pressure
  std::optional<DigitalRole> high_pressure;      // on at high pressure only
  std::optional<DigitalRole> watchdog;           // follows StationOutputs::watchdog_toggle
};

struct DeviceEntry {
  std::string name;
  std::string driver;
  std::unique_ptr<hal::daq::Device> device;
  hal::daq::IoPlan plan;
  // "file:line:col: key" of every plan line, in plan order, for errors found when the device
  // is configured.
  std::vector<std::string> where_analog_inputs, where_analog_outputs, where_digital_inputs,
      where_digital_outputs;
  std::string where;  // the device's own entry
};

struct DaqConfig {
  std::vector<DeviceEntry> devices;
  std::vector<ChannelMap> channels;
  StationMap station;
};

// Reads hal.daq for `channels` rig channels; errors land in r's context. Calls r.done().
DaqConfig read_daq_config(config::Reader& r, std::size_t channels, const DeviceDrivers& drivers);

}  // namespace rig::daq
