#include "app/hardware_commands.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <thread>

#include "app/exit_codes.hpp"
#include "app/rig_setup.hpp"
#include "safety/quantity.hpp"
#ifdef RIG_HAVE_HAL_DAQ
#include "daq/daq_backend.hpp"
#endif

namespace rig::app {
namespace {

struct HwOptions {
  std::string config;
  std::string loopback;  // "OUTDEV:CH=INDEV:CH"
  int points = 9;
  int samples = 20;
  double tolerance_mV = 20.0;
};

std::optional<std::string> parse(const std::vector<std::string>& args, HwOptions& o, bool hwcheck) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const auto& a = args[i];
    if (i + 1 >= args.size()) return "option " + a + " needs a value";
    const std::string& v = args[++i];
    const auto number = [&](auto& out) -> bool {
      const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
      return ec == std::errc() && p == v.data() + v.size();
    };
    if (a == "--config") {
      o.config = v;
    } else if (hwcheck && a == "--loopback") {
      o.loopback = v;
    } else if (hwcheck && a == "--points") {
      if (!number(o.points) || o.points < 2) return "--points needs an integer >= 2";
    } else if (hwcheck && a == "--samples") {
      if (!number(o.samples) || o.samples < 1) return "--samples needs an integer >= 1";
    } else if (hwcheck && a == "--tolerance-mV") {
      if (!number(o.tolerance_mV) || !(o.tolerance_mV > 0)) return "--tolerance-mV needs > 0";
    } else {
      return "unknown option '" + a + "'";
    }
  }
  if (o.config.empty()) return "--config FILE is required";
  return std::nullopt;
}

// Loads the rig file; prints its errors.
std::optional<RigSetup> load(const std::string& command, const std::string& file) {
  RigSetup setup = load_rig(file, {});
  if (setup.ok()) return setup;
  for (const auto& e : setup.errors) std::cerr << e.str() << "\n";
  std::cerr << "rigd " << command << ": " << setup.errors.size()
            << " configuration error(s); no output was touched\n";
  return std::nullopt;
}

}  // namespace

int safe_outputs_command(const std::vector<std::string>& args) {
  HwOptions o;
  if (const auto err = parse(args, o, false)) {
    std::cerr << "rigd safe-outputs: " << *err << "\n";
    return kExitUsage;
  }
  auto setup = load("safe-outputs", o.config);
  if (!setup) return kExitConfig;
  // open() writes every output's safe value as soon as the device is configured; close()
  // writes them again. Nothing else runs.
  auto& backend = *setup->backend;
  if (const auto r = backend.open(); !r) {
    std::cerr << "rigd safe-outputs: " << r.reason << "\n";
    backend.safe();
    return kExitHal;
  }
  backend.safe();
  backend.close();
  std::cout << "rigd safe-outputs: " << backend.name()
            << ": every output at its safe value (valves at null, hydraulics off)\n";
  return kExitOk;
}

#ifdef RIG_HAVE_HAL_DAQ
namespace {

using hal::daq::Range;

std::string range_text(const Range& r) {
  char buf[64];
  const char* unit = r.unit == hal::daq::RangeUnit::milliampere ? "mA"
                     : r.unit == hal::daq::RangeUnit::volt      ? "V"
                                                                : "";
  std::snprintf(buf, sizeof buf, "[%g, %g] %s", r.min, r.max, unit);
  return buf;
}

void print_devices(const daq::DaqBackend& b) {
  for (std::size_t d = 0; d < b.devices(); ++d) {
    const auto& e = b.device(d);
    const auto info = e.device->describe();
    std::cout << "device '" << e.name << "' (" << e.driver << "): " << info.board << ", driver "
              << info.driver << ", at " << info.location << "\n";
    for (const auto& s : info.subdevices) {
      std::cout << "  subdevice " << s.index << ": " << hal::daq::kind_name(s.kind) << ", "
                << s.channels << " channels, maxdata " << s.maxdata;
      if (s.arefs != 0) {
        std::cout << ", aref";
        for (auto a : {hal::daq::Aref::ground, hal::daq::Aref::common, hal::daq::Aref::differential,
                       hal::daq::Aref::other}) {
          if (s.arefs & hal::daq::aref_bit(a)) std::cout << " " << hal::daq::aref_name(a);
        }
      }
      std::cout << "\n";
      for (std::size_t r = 0; r < s.ranges.size(); ++r) {
        std::cout << "    range " << r << ": " << range_text(s.ranges[r]) << "\n";
      }
    }
  }
}

void print_lines(daq::DaqBackend& b) {
  std::cout << "\nconfigured channels (one read):\n";
  for (const auto& l : b.probe()) {
    std::printf("  %-22s %-8s sub %u ch %2u  %-16s %-8s", l.role.c_str(),
                b.device(l.device).name.c_str(), l.resolved.subdevice, l.line.channel,
                range_text(l.line.range).c_str(),
                std::string(hal::daq::calibration_name(l.resolved.calibration)).c_str());
    if (l.output) {
      std::printf("  out %+.4f V\n", l.value);
    } else {
      std::printf("  counts %6u  %+.5f V  -> %.6g", l.counts, l.value, l.si.si);
      if (l.si.fault != Fault::none) {
        std::printf("  FAULT %s", std::string(safety::name(l.si.fault)).c_str());
      }
      std::printf("\n");
    }
  }
  for (const auto& d : b.probe_digital()) {
    std::printf("  %-22s %-8s ch %2u  %s %s (%s)\n", d.role.c_str(),
                b.device(d.device).name.c_str(), d.line.channel, d.output ? "out" : "in ",
                d.level ? "high" : "low",
                d.output ? (d.active ? "on" : "off") : (d.active ? "healthy" : "OPEN"));
  }
}

// "dev:ch" -> device index and channel.
std::optional<std::pair<std::size_t, unsigned>> parse_line(const daq::DaqBackend& b,
                                                           const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos) return std::nullopt;
  unsigned ch = 0;
  const auto [p, ec] = std::from_chars(text.data() + colon + 1, text.data() + text.size(), ch);
  if (ec != std::errc() || p != text.data() + text.size()) return std::nullopt;
  for (std::size_t d = 0; d < b.devices(); ++d) {
    if (b.device(d).name == text.substr(0, colon)) return std::pair{d, ch};
  }
  return std::nullopt;
}

// Least-squares line through (x_i, y_i): y = gain * x + offset.
struct Fit {
  double gain = 0.0;
  double offset = 0.0;
};
Fit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  const double gain = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return {gain, (sy - gain * sx) / n};
}

int loopback(daq::DaqBackend& b, daq::LineRef out, daq::LineRef in, const HwOptions& o) {
  const auto& range = b.device(out.device).plan.analog_outputs[out.line].range;
  std::cout << "\nloopback: " << o.points << " points over 80 % of " << range_text(range) << ", "
            << o.samples << " samples each (every other output held safe)\n";
  std::vector<double> x, y;
  const double mid = 0.5 * (range.min + range.max), half = 0.4 * (range.max - range.min);
  for (int k = 0; k < o.points; ++k) {
    const double v = mid - half + 2.0 * half * k / (o.points - 1);
    if (!b.write_analog(out.device, out.line, v)) {
      std::cerr << "rigd hwcheck: loopback write failed\n";
      b.safe();
      return kExitHal;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // settle
    double sum = 0.0;
    for (int s = 0; s < o.samples; ++s) sum += b.read_analog(in.device, in.line);
    const double mean = sum / o.samples;
    if (!std::isfinite(mean)) {
      std::cerr << "rigd hwcheck: loopback read failed\n";
      b.safe();
      return kExitHal;
    }
    x.push_back(v);
    y.push_back(mean);
    std::printf("  out %+8.4f V   in %+8.4f V   error %+8.3f mV\n", v, mean, (mean - v) * 1e3);
  }
  b.safe();
  const auto f = fit_line(x, y);
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) worst = std::max(worst, std::abs(y[i] - x[i]));
  std::printf("  gain error %+.4f %%   offset %+.3f mV   largest error %.3f mV (tolerance %.1f)\n",
              (f.gain - 1.0) * 100.0, f.offset * 1e3, worst * 1e3, o.tolerance_mV);
  const bool pass = worst * 1e3 <= o.tolerance_mV;
  std::cout << "  loopback " << (pass ? "PASS" : "FAIL") << "\n";
  return pass ? kExitOk : kExitHal;
}

}  // namespace

int hwcheck_command(const std::vector<std::string>& args) {
  HwOptions o;
  if (const auto err = parse(args, o, true)) {
    std::cerr << "rigd hwcheck: " << *err << "\n";
    return kExitUsage;
  }
  auto setup = load("hwcheck", o.config);
  if (!setup) return kExitConfig;
  auto* b = dynamic_cast<daq::DaqBackend*>(setup->backend.get());
  if (!b) {
    std::cerr << "rigd hwcheck: needs hal.backend: daq (this file uses '" << setup->backend->name()
              << "')\n";
    return kExitConfig;
  }
  std::optional<std::pair<daq::LineRef, daq::LineRef>> loop;
  if (!o.loopback.empty()) {
    const auto eq = o.loopback.find('=');
    const auto out = parse_line(*b, o.loopback.substr(0, eq));
    const auto in =
        eq == std::string::npos ? std::nullopt : parse_line(*b, o.loopback.substr(eq + 1));
    if (!out || !in) {
      std::cerr << "rigd hwcheck: --loopback needs OUTDEVICE:CHANNEL=INDEVICE:CHANNEL with "
                   "device names from hal.daq.devices, got '"
                << o.loopback << "'\n";
      return kExitUsage;
    }
    hal::daq::AnalogLine ao, ai;
    ao.channel = out->second;
    ai.channel = in->second;
    loop = b->add_loopback(out->first, ao, in->first, ai);
  }
  if (const auto r = b->open(); !r) {
    std::cerr << "rigd hwcheck: " << r.reason << "\n";
    return kExitHal;
  }
  print_devices(*b);
  print_lines(*b);
  int rc = kExitOk;
  if (loop) rc = loopback(*b, loop->first, loop->second, o);
  b->close();
  return rc;
}
#else
int hwcheck_command(const std::vector<std::string>&) {
  std::cerr << "rigd hwcheck: this build has no data-acquisition backend (RIG_HAL_DAQ=OFF)\n";
  return kExitConfig;
}
#endif

}  // namespace rig::app
