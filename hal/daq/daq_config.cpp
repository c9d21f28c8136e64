#include "daq/daq_config.hpp"

#include <algorithm>

namespace rig::daq {
namespace {

using config::Range;
using hal::daq::AnalogLine;
using hal::daq::Aref;
using hal::daq::DigitalLine;

// Finds the device a line names; reports an unknown name with the list of known ones.
std::optional<std::size_t> find_device(config::Reader& r, const DaqConfig& cfg) {
  const std::string name = r.text("device");
  for (std::size_t i = 0; i < cfg.devices.size(); ++i) {
    if (cfg.devices[i].name == name) return i;
  }
  std::string known;
  for (const auto& d : cfg.devices) known += (known.empty() ? "" : ", ") + d.name;
  r.error("device", "no device named '" + name + "' (hal.daq.devices has: " + known + ")");
  return std::nullopt;
}

// Appends a line to one of its device's plan lists, with the YAML place of its `channel` key.
template <class Line>
LineRef append(std::vector<Line>& lines, std::vector<std::string>& where, std::size_t device,
               const Line& line, const config::Reader& r) {
  lines.push_back(line);
  where.push_back(r.locate_key("channel"));
  return {device, lines.size() - 1};
}

int read_subdevice(config::Reader& r) {
  return static_cast<int>(r.integer("subdevice", -1, 255, -1));
}

hal::daq::Range read_range_V(config::Reader& r, hal::daq::Range fallback) {
  const auto v = r.numbers("range_V", Range::any(), 2, 2, std::vector{fallback.min, fallback.max});
  if (v.size() == 2 && v[1] <= v[0]) r.error("range_V", "must be [min, max] with max > min");
  return {v.size() == 2 ? v[0] : fallback.min, v.size() == 2 ? v[1] : fallback.max,
          hal::daq::RangeUnit::volt};
}

// Appends an analog line to its device's plan and returns where it went.
std::optional<LineRef> read_analog(config::Reader& r, DaqConfig& cfg, bool output,
                                   double safe_value, hal::daq::Range default_range) {
  const auto device = find_device(r, cfg);
  AnalogLine line;
  line.subdevice = read_subdevice(r);
  line.channel = static_cast<unsigned>(r.integer("channel", 0, 255));
  line.range = read_range_V(r, default_range);
  if (!output) {
    line.aref = r.choice<Aref>("aref",
                               {{"ground", Aref::ground},
                                {"common", Aref::common},
                                {"differential", Aref::differential},
                                {"other", Aref::other}},
                               Aref::ground);
  }
  line.safe_value = safe_value;
  if (!device) return std::nullopt;
  auto& d = cfg.devices[*device];
  return output ? append(d.plan.analog_outputs, d.where_analog_outputs, *device, line, r)
                : append(d.plan.analog_inputs, d.where_analog_inputs, *device, line, r);
}

std::optional<DigitalRole> read_digital(config::Reader& r, DaqConfig& cfg, bool output,
                                        std::string_view level_key) {
  const auto device = find_device(r, cfg);
  DigitalLine line;
  line.subdevice = read_subdevice(r);
  line.channel = static_cast<unsigned>(r.integer("channel", 0, 255));
  const bool active_high = r.choice<bool>(level_key, {{"high", true}, {"low", false}}, true);
  // An output's safe level is its "off" level; the watchdog's off is its idle level, so an
  // external relay sees no toggling.
  line.safe_level = output ? !active_high : false;
  r.done();
  if (!device) return std::nullopt;
  auto& d = cfg.devices[*device];
  const LineRef ref =
      output ? append(d.plan.digital_outputs, d.where_digital_outputs, *device, line, r)
             : append(d.plan.digital_inputs, d.where_digital_inputs, *device, line, r);
  return DigitalRole{ref, active_high};
}

void read_devices(config::Reader& r, DaqConfig& cfg, const DeviceDrivers& drivers) {
  auto list = r.list("devices", 1, kMaxDevices);
  for (auto& d : list) {
    DeviceEntry e;
    e.name = d.text("name");
    e.driver = d.text("driver");
    e.where = d.locate_key("driver");
    for (const auto& other : cfg.devices) {
      if (other.name == e.name) d.error("name", "duplicate device name '" + e.name + "'");
    }
    const auto it = drivers.find(e.driver);
    if (it == drivers.end()) {
      std::string known;
      for (const auto& [name, factory] : drivers) known += (known.empty() ? "" : ", ") + name;
      d.error("driver",
              "unknown or unavailable driver '" + e.driver + "' (this build has: " + known + ")");
      continue;
    }
    e.device = it->second(e.name, d);
    cfg.devices.push_back(std::move(e));
  }
}

ChannelMap read_channel(config::Reader& r, DaqConfig& cfg) {
  ChannelMap map;
  if (auto inputs = r.optional_child("inputs")) {
    for (std::size_t s = 0; s < kSignalCount; ++s) {
      auto in = inputs->optional_child(kSignalKeys[s]);
      if (!in) continue;
      map.inputs[s].ref = read_analog(*in, cfg, false, 0.0, {0.0, 10.0, hal::daq::RangeUnit::volt});
      auto scaling = in->child("scaling");
      map.inputs[s].scaling = hal::read_input_scaling(scaling);
      in->done();
    }
    inputs->done();
  }
  if (auto valve = r.optional_child("valve")) {
    auto& v = map.valve;
    v.null_V = valve->number("null_V", Range::closed(-10.0, 10.0), 0.0);
    v.min_V = valve->number("min_V", Range::any(), -10.0);
    v.max_V = valve->number("max_V", Range::any(), 10.0);
    v.amplifier_mA_per_V = valve->number("amplifier_mA_per_V", Range::non_negative(), 0.0);
    // The safe value of the valve line is its null: no flow (given the amplifier's null).
    v.ref = read_analog(*valve, cfg, true, v.null_V, {-10.0, 10.0, hal::daq::RangeUnit::volt});
    if (v.ref) {
      const auto& range = cfg.devices[v.ref->device].plan.analog_outputs[v.ref->line].range;
      if (v.max_V <= v.min_V) valve->error("max_V", "must be greater than min_V");
      if (v.min_V < range.min || v.max_V > range.max) {
        valve->error("min_V", "[min_V, max_V] must lie within range_V [" +
                                  std::to_string(range.min) + ", " + std::to_string(range.max) +
                                  "]");
      }
      if (v.null_V < v.min_V || v.null_V > v.max_V) {
        valve->error("null_V", "must lie within [min_V, max_V]");
      }
    }
    valve->done();
  }
  r.done();
  return map;
}

void read_station(config::Reader& r, DaqConfig& cfg) {
  auto& st = cfg.station;
  for (auto& e : r.list("estop", 0, 8)) {
    if (auto role = read_digital(e, cfg, false, "healthy")) st.estop.push_back(*role);
  }
  const auto output = [&](std::string_view key) -> std::optional<DigitalRole> {
    auto line = r.optional_child(key);
    return line ? read_digital(*line, cfg, true, "active") : std::nullopt;
  };
  st.hydraulics_enable = output("hydraulics_enable");
  st.high_pressure = output("high_pressure");
  st.watchdog = output("watchdog");
  r.done();
}

}  // namespace

DaqConfig read_daq_config(config::Reader& r, std::size_t channels, const DeviceDrivers& drivers) {
  DaqConfig cfg;
  read_devices(r, cfg, drivers);
  auto list = r.list("channels", channels, channels);
  for (auto& c : list) cfg.channels.push_back(read_channel(c, cfg));
  cfg.channels.resize(channels);
  if (auto st = r.optional_child("station")) read_station(*st, cfg);
  for (auto& d : cfg.devices) {
    const auto& p = d.plan;
    const auto too_many = [&](std::size_t n, std::size_t max, const char* what) {
      if (n > max) {
        r.error("channels", "device '" + d.name + "' has " + std::to_string(n) + " " + what +
                                " lines (at most " + std::to_string(max) + ")");
      }
    };
    too_many(p.analog_inputs.size(), hal::daq::kMaxAnalogLines, "analog input");
    too_many(p.analog_outputs.size(), hal::daq::kMaxAnalogLines, "analog output");
    too_many(p.digital_inputs.size(), hal::daq::kMaxDigitalLines, "digital input");
    too_many(p.digital_outputs.size(), hal::daq::kMaxDigitalLines, "digital output");
    // Two roles driving one output would fight over it every cycle (and its safe value).
    const auto clash = [&](const auto& lines, const std::vector<std::string>& where) {
      for (std::size_t i = 0; i < lines.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
          if (lines[i].channel == lines[j].channel && lines[i].subdevice == lines[j].subdevice) {
            r.error("channels", where[i] + " drives the same output as " + where[j]);
          }
        }
      }
    };
    clash(p.analog_outputs, d.where_analog_outputs);
    clash(p.digital_outputs, d.where_digital_outputs);
  }
  r.done();
  return cfg;
}

}  // namespace rig::daq
