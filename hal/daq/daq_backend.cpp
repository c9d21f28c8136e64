#include "daq/daq_backend.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace rig::daq {
namespace {

using hal::daq::InputFrame;
using hal::daq::OutputFrame;

bool bit(std::uint32_t word, std::size_t i) noexcept {
  return ((word >> i) & 1u) != 0;
}
void set_bit(std::uint32_t& word, std::size_t i, bool on) noexcept {
  if (on) {
    word |= 1u << i;
  } else {
    word &= ~(1u << i);
  }
}

// A device's configure() error names its line as "analog_inputs[2]: ..."; put the line's
// YAML location in front, so the operator is pointed at the key.
std::string locate(const DeviceEntry& d, const std::string& reason) {
  const std::pair<const char*, const std::vector<std::string>*> lists[] = {
      {"analog_inputs[", &d.where_analog_inputs},
      {"analog_outputs[", &d.where_analog_outputs},
      {"digital_inputs[", &d.where_digital_inputs},
      {"digital_outputs[", &d.where_digital_outputs}};
  for (const auto& [prefix, where] : lists) {
    const std::string p = prefix;
    if (reason.rfind(p, 0) != 0) continue;
    const auto close = reason.find("]:", p.size());
    if (close == std::string::npos) break;
    std::size_t index = 0;
    const char* first = reason.data() + p.size();
    const auto [end, ec] = std::from_chars(first, reason.data() + close, index);
    if (ec == std::errc{} && end == reason.data() + close && index < where->size()) {
      return (*where)[index] + ": device '" + d.name +
             "': " + reason.substr(reason.find_first_not_of(' ', close + 2));
    }
  }
  return d.where + ": device '" + d.name + "': " + reason;
}

// The converter read one of its range ends: the true value is beyond what it can tell.
bool at_range_end(std::uint32_t counts, std::uint32_t maxdata) noexcept {
  return counts == 0 || counts >= maxdata;
}

bool output_level(const DigitalRole& role, bool on) noexcept {
  return on == role.active_high;
}

}  // namespace

DaqBackend::DaqBackend(DaqConfig config) : config_(std::move(config)) {
  const std::size_t n = config_.devices.size();
  resolved_.resize(n);
  in_.resize(n);
  out_.resize(n);
  safe_out_.resize(n);
  for (std::size_t d = 0; d < n; ++d) fill_safe_frame(d);
}

DaqBackend::~DaqBackend() {
  close();
}

void DaqBackend::fill_safe_frame(std::size_t d) {
  const auto& plan = config_.devices[d].plan;
  auto& f = safe_out_[d];
  f = OutputFrame{};
  for (std::size_t i = 0; i < plan.analog_outputs.size() && i < f.value.size(); ++i) {
    f.value[i] = plan.analog_outputs[i].safe_value;
  }
  for (std::size_t i = 0; i < plan.digital_outputs.size() && i < 32; ++i) {
    set_bit(f.digital, i, plan.digital_outputs[i].safe_level);
  }
  out_[d] = f;
}

std::pair<LineRef, LineRef> DaqBackend::add_loopback(std::size_t out_device,
                                                     hal::daq::AnalogLine out,
                                                     std::size_t in_device,
                                                     hal::daq::AnalogLine in) {
  auto& o = config_.devices[out_device];
  o.plan.analog_outputs.push_back(out);
  o.where_analog_outputs.push_back("--loopback output");
  auto& i = config_.devices[in_device];
  i.plan.analog_inputs.push_back(in);
  i.where_analog_inputs.push_back("--loopback input");
  fill_safe_frame(out_device);
  fill_safe_frame(in_device);
  return {{out_device, o.plan.analog_outputs.size() - 1},
          {in_device, i.plan.analog_inputs.size() - 1}};
}

// Every device is tried even after one fails: the ones that open are driven safe at once, so a
// missing A/D card cannot leave the valve D/A holding its last value (rigd safe-outputs relies
// on it). Each failure is reported, one per line.
SetupResult DaqBackend::open() {
  failures_ = {};
  non_finite_valve_ = {};
  reads_ = 0;
  writes_ = 0;
  std::string errors;
  for (std::size_t d = 0; d < config_.devices.size(); ++d) {
    auto& e = config_.devices[d];
    auto r = e.device->open();
    if (r) {
      r = e.device->configure(e.plan, resolved_[d]);
      if (!r) e.device->close();
    }
    if (r) {
      open_[d] = true;
      r = e.device->write_safe();
    }
    if (!r) {
      if (!errors.empty()) errors += '\n';
      errors += locate(e, r.reason);
    }
  }
  return errors.empty() ? SetupResult::success() : SetupResult::failure(errors);
}

void DaqBackend::close() noexcept {
  for (std::size_t d = 0; d < config_.devices.size(); ++d) {
    if (open_[d]) config_.devices[d].device->close();
    open_[d] = false;
  }
}

void DaqBackend::safe() noexcept {
  for (std::size_t d = 0; d < config_.devices.size(); ++d) {
    if (open_[d]) config_.devices[d].device->safe();
  }
}

StepStatus DaqBackend::read(Sample& sample) noexcept {
  ++reads_;
  bool ok = true;
  for (std::size_t d = 0; d < config_.devices.size(); ++d) {
    read_ok_[d] = config_.devices[d].device->read(in_[d]) == StepStatus::ok;
    ok = ok && read_ok_[d];
    if (!read_ok_[d]) ++failures_[d].reads;
  }
  for (std::size_t c = 0; c < config_.channels.size() && c < kMaxChannels; ++c) {
    auto& y = sample.ch[c];
    const auto& map = config_.channels[c];
    double* const out[kSignalCount] = {&y.force_N,           &y.position_m, &y.pressure_a_Pa,
                                       &y.pressure_b_Pa,     &y.supply_Pa,  &y.return_Pa,
                                       &y.far_end_position_m};
    for (std::size_t s = 0; s < kSignalCount; ++s) {
      const auto& in = map.inputs[s];
      if (!in.ref) {
        y.fault[s] = Fault::missing;
        continue;
      }
      const auto [d, i] = *in.ref;
      if (!read_ok_[d]) {
        y.fault[s] = Fault::stale;  // the previous value stays, marked unusable
        continue;
      }
      const auto counts = in_[d].counts[i];
      const auto maxdata = resolved_[d].analog_inputs[i].maxdata;
      const auto r = hal::volts_to_si(in_[d].value[i], at_range_end(counts, maxdata), in.scaling);
      *out[s] = r.si;
      y.fault[s] = r.fault;
    }
  }
  // The e-stop chain is closed only while every one of its lines reads healthy; an unreadable
  // line is an open chain.
  bool closed = true;
  for (const auto& role : config_.station.estop) {
    const auto [d, i] = role.ref;
    closed = closed && read_ok_[d] && bit(in_[d].digital, i) == role.active_high;
  }
  sample.inputs.estop_closed = closed;
  return ok ? StepStatus::ok : StepStatus::error;
}

StepStatus DaqBackend::write(const CommandSet& command) noexcept {
  ++writes_;
  bool ok = true;
  for (std::size_t c = 0; c < config_.channels.size() && c < kMaxChannels; ++c) {
    const auto& v = config_.channels[c].valve;
    if (!v.ref) continue;
    const double u = command.ch[c].valve_V;
    const bool finite = std::isfinite(u);
    ok = ok && finite;
    if (!finite) ++non_finite_valve_[c];
    out_[v.ref->device].value[v.ref->line] =
        finite ? std::clamp(u + v.null_V, v.min_V, v.max_V) : v.null_V;
  }
  const auto& st = config_.station;
  const auto h = command.station.hydraulics;
  const auto drive = [&](const std::optional<DigitalRole>& role, bool on) {
    if (role) set_bit(out_[role->ref.device].digital, role->ref.line, output_level(*role, on));
  };
  drive(st.hydraulics_enable, h == Hydraulics::low || h == Hydraulics::high);
  drive(st.high_pressure, h == Hydraulics::high);
  drive(st.watchdog, command.station.watchdog_toggle);
  for (std::size_t d = 0; d < config_.devices.size(); ++d) {
    const bool written = config_.devices[d].device->write(out_[d]) == StepStatus::ok;
    if (!written) ++failures_[d].writes;
    ok = written && ok;
  }
  return ok ? StepStatus::ok : StepStatus::error;
}

std::string DaqBackend::fault_detail() const {
  std::string out;
  char buf[160];
  const auto add = [&out](const std::string& part) { out += (out.empty() ? "" : "; ") + part; };
  for (std::size_t d = 0; d < config_.devices.size(); ++d) {
    const Failures& f = failures_[d];
    if (f.reads == 0 && f.writes == 0) continue;
    std::string part =
        "device " + config_.devices[d].name + " (" + config_.devices[d].driver + "):";
    if (f.reads > 0) {
      std::snprintf(buf, sizeof buf, " %llu of %llu reads failed",
                    static_cast<unsigned long long>(f.reads),
                    static_cast<unsigned long long>(reads_));
      part += buf;
    }
    if (f.writes > 0) {
      std::snprintf(buf, sizeof buf, "%s %llu of %llu writes failed", f.reads > 0 ? "," : "",
                    static_cast<unsigned long long>(f.writes),
                    static_cast<unsigned long long>(writes_));
      part += buf;
    }
    add(part);
  }
  for (std::size_t c = 0; c < config_.channels.size() && c < kMaxChannels; ++c) {
    if (non_finite_valve_[c] == 0) continue;
    std::snprintf(buf, sizeof buf, "channel %zu: %llu non-finite valve command(s), written at null",
                  c, static_cast<unsigned long long>(non_finite_valve_[c]));
    add(buf);
  }
  return out;
}

std::vector<LineReading> DaqBackend::probe() {
  std::vector<LineReading> lines;
  for (std::size_t d = 0; d < config_.devices.size(); ++d) {
    read_ok_[d] = config_.devices[d].device->read(in_[d]) == StepStatus::ok;
  }
  const auto add_input = [&](std::string role, const LineRef& ref, const hal::InputScaling* s) {
    LineReading r;
    r.role = std::move(role);
    r.device = ref.device;
    r.line = config_.devices[ref.device].plan.analog_inputs[ref.line];
    r.resolved = resolved_[ref.device].analog_inputs[ref.line];
    r.counts = in_[ref.device].counts[ref.line];
    r.value = read_ok_[ref.device] ? in_[ref.device].value[ref.line] : std::nan("");
    if (s) r.si = hal::volts_to_si(r.value, at_range_end(r.counts, r.resolved.maxdata), *s);
    lines.push_back(r);
  };
  for (std::size_t c = 0; c < config_.channels.size(); ++c) {
    const auto& map = config_.channels[c];
    const std::string ch = "ch" + std::to_string(c) + ".";
    for (std::size_t s = 0; s < kSignalCount; ++s) {
      if (map.inputs[s].ref)
        add_input(ch + kSignalKeys[s], *map.inputs[s].ref, &map.inputs[s].scaling);
    }
    if (const auto& v = map.valve; v.ref) {
      LineReading r;
      r.role = ch + "valve";
      r.device = v.ref->device;
      r.output = true;
      r.line = config_.devices[v.ref->device].plan.analog_outputs[v.ref->line];
      r.resolved = resolved_[v.ref->device].analog_outputs[v.ref->line];
      r.value = out_[v.ref->device].value[v.ref->line];
      lines.push_back(r);
    }
  }
  return lines;
}

std::vector<DigitalReading> DaqBackend::probe_digital() const {
  std::vector<DigitalReading> lines;
  const auto add = [&](std::string role, const DigitalRole& r, bool output) {
    DigitalReading d;
    d.role = std::move(role);
    d.device = r.ref.device;
    d.output = output;
    const auto& plan = config_.devices[r.ref.device].plan;
    d.line = output ? plan.digital_outputs[r.ref.line] : plan.digital_inputs[r.ref.line];
    d.level = bit(output ? out_[r.ref.device].digital : in_[r.ref.device].digital, r.ref.line);
    d.active = d.level == r.active_high;
    lines.push_back(d);
  };
  const auto& st = config_.station;
  for (std::size_t i = 0; i < st.estop.size(); ++i) {
    add("estop[" + std::to_string(i) + "]", st.estop[i], false);
  }
  if (st.hydraulics_enable) add("hydraulics_enable", *st.hydraulics_enable, true);
  if (st.high_pressure) add("high_pressure", *st.high_pressure, true);
  if (st.watchdog) add("watchdog", *st.watchdog, true);
  return lines;
}

bool DaqBackend::write_analog(std::size_t device, std::size_t line, double volts) {
  auto frame = safe_out_[device];
  frame.value[line] = volts;
  return config_.devices[device].device->write(frame) == StepStatus::ok;
}

double DaqBackend::read_analog(std::size_t device, std::size_t line) {
  if (config_.devices[device].device->read(in_[device]) != StepStatus::ok) return std::nan("");
  return in_[device].value[line];
}

std::unique_ptr<hal::Backend> make_backend(config::Reader& daq, std::size_t channels,
                                           const DeviceDrivers& drivers) {
  return std::make_unique<DaqBackend>(read_daq_config(daq, channels, drivers));
}

}  // namespace rig::daq
