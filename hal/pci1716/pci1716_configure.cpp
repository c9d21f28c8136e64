// Pci1716Device::configure(): the plan checked against the card, the per-cycle batch resolved
// and the A/D side programmed once (control, range entries, multiplexer, FIFO).
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include "pci1716/pci1716_device.hpp"

namespace rig::pci1716 {
namespace {

using hal::daq::Aref;

constexpr double kRangeTolerance = 1e-6;  // daq.hpp: ranges are matched to within 1e-6

std::string line_name(std::string_view list, std::size_t i) {
  return std::string(list) + "[" + std::to_string(i) + "]";
}

std::string volts(double v) {
  std::string text = std::to_string(v);
  text.erase(text.find_last_not_of('0') + 1);
  if (text.back() == '.') text.pop_back();
  return text;
}

std::string range_text(const hal::daq::Range& r) {
  return volts(r.min) + ".." + volts(r.max) + (r.unit == hal::daq::RangeUnit::volt ? " V" : "");
}

bool matches(const hal::daq::Range& r, double min_V, double max_V) {
  return r.unit == hal::daq::RangeUnit::volt && std::abs(r.min - min_V) <= kRangeTolerance &&
         std::abs(r.max - max_V) <= kRangeTolerance;
}

// "" when a line's subdevice (-1 = by kind) is `expected`, else why not.
std::string check_subdevice(int subdevice, unsigned expected, std::string_view kind) {
  if (subdevice < 0 || static_cast<unsigned>(subdevice) == expected) return {};
  static constexpr std::array<std::string_view, 5> kKinds{
      "the analog inputs", "the analog outputs", "the digital inputs", "the digital outputs",
      "the 82C54 counters"};
  if (static_cast<unsigned>(subdevice) >= kKinds.size())
    return "subdevice " + std::to_string(subdevice) + " does not exist (the PCI-1716 has 0..4)";
  return "subdevice " + std::to_string(subdevice) + " is " +
         std::string(kKinds[static_cast<std::size_t>(subdevice)]) + ", not " + std::string(kind);
}

std::string channel_error(unsigned channel, unsigned count, std::string_view what) {
  return "channel " + std::to_string(channel) + " out of range (the PCI-1716 has " +
         std::to_string(count) + " " + std::string(what) + ", 0.." + std::to_string(count - 1) +
         ")";
}

SetupResult line_failure(std::string_view list, std::size_t i, const std::string& why) {
  return SetupResult::failure(line_name(list, i) + ": " + why);
}

}  // namespace

SetupResult Pci1716Device::check_plan(const hal::daq::IoPlan& plan, hal::daq::Resolved& resolved) {
  using hal::daq::kMaxAnalogLines;
  using hal::daq::kMaxDigitalLines;
  if (plan.analog_inputs.size() > kMaxAnalogLines || plan.analog_outputs.size() > kMaxAnalogLines ||
      plan.digital_inputs.size() > kMaxDigitalLines ||
      plan.digital_outputs.size() > kMaxDigitalLines)
    return SetupResult::failure("PCI-1716 " + name_ + ": more than " +
                                std::to_string(kMaxAnalogLines) + " lines in one direction");
  resolved = {};

  // --- analog inputs ---
  std::array<int, kAdChannels> user{};  // plan line reading each channel, -1 = none
  user.fill(-1);
  bool any_differential = false;
  for (std::size_t i = 0; i < plan.analog_inputs.size(); ++i) {
    const auto& line = plan.analog_inputs[i];
    if (auto why = check_subdevice(line.subdevice, kSubdeviceAi, "an analog input"); !why.empty())
      return line_failure("analog_inputs", i, why);
    if (line.channel >= kAdChannels)
      return line_failure("analog_inputs", i,
                          channel_error(line.channel, kAdChannels, "A/D inputs"));
    std::size_t index = kAdRanges.size();
    for (std::size_t r = 0; r < kAdRanges.size(); ++r)
      if (matches(line.range, kAdRanges[r].min_V, kAdRanges[r].max_V)) index = r;
    if (index == kAdRanges.size())
      return line_failure("analog_inputs", i,
                          "range " + range_text(line.range) +
                              " is not an A/D range of the PCI-1716 (+/-10, +/-5, +/-2.5, "
                              "+/-1.25, +/-0.625, 0..10, 0..5, 0..2.5, 0..1.25 V)");
    if (line.aref != Aref::ground && line.aref != Aref::differential)
      return line_failure("analog_inputs", i,
                          "aref " + std::string(line.aref == Aref::common ? "common" : "other") +
                              " is not supported (the PCI-1716 inputs are ground-referenced "
                              "single-ended or differential)");
    const bool differential = line.aref == Aref::differential;
    if (differential && line.channel % 2 != 0)
      return line_failure("analog_inputs", i,
                          "channel " + std::to_string(line.channel) +
                              " is odd: a differential pair is named by its even channel "
                              "(0/1, 2/3, ..., 14/15)");
    if (user[line.channel] >= 0)
      return line_failure(
          "analog_inputs", i,
          "channel " + std::to_string(line.channel) + " is already read by " +
              line_name("analog_inputs", static_cast<std::size_t>(user[line.channel])));
    user[line.channel] = static_cast<int>(i);
    any_differential = any_differential || differential;
    range_code_[line.channel] = static_cast<std::uint16_t>(
        kAdRanges[index].code | (differential ? kRangeDifferential : 0u));
    const double min_V = kAdRanges[index].min_V;
    const double max_V = kAdRanges[index].max_V;
    input_offset_[i] = min_V;
    input_gain_[i] = (max_V - min_V) / kCodeSpan;
    hal::daq::ResolvedAnalog r;
    r.subdevice = kSubdeviceAi;
    r.range_index = static_cast<unsigned>(index);
    r.maxdata = kMaxData;
    r.calibration = hal::daq::Calibration::nominal;
    r.conversion.c = {min_V, (max_V - min_V) / kCodeSpan, 0.0, 0.0};
    r.conversion.order = 1;
    resolved.analog_inputs.push_back(r);
  }
  // The odd channel of a differential pair is its negative input: no other line may read it.
  for (std::size_t i = 0; i < plan.analog_inputs.size(); ++i) {
    const auto& line = plan.analog_inputs[i];
    if (line.aref != Aref::differential) continue;
    if (const int other = user[line.channel + 1]; other >= 0)
      return line_failure("analog_inputs", static_cast<std::size_t>(other),
                          "channel " + std::to_string(line.channel + 1) +
                              " is the negative input of the differential pair of " +
                              line_name("analog_inputs", i) + " (channel " +
                              std::to_string(line.channel) + ")");
  }

  // The batch: span scan or addressed conversions (why: pci1716_device.hpp). Port accesses per
  // read, polls aside: span = 1 + 3 * span, addressed = 4 * used.
  unsigned lo = kAdChannels, hi = 0, used = 0;
  for (unsigned c = 0; c < kAdChannels; ++c)
    if (user[c] >= 0) {
      lo = std::min(lo, c);
      hi = std::max(hi, c);
      ++used;
    }
  step_count_ = 0;
  range_mask_ = 0;
  if (used > 0) {
    const unsigned span = hi - lo + 1;
    span_scan_ = !any_differential && 1 + 3 * span <= 4 * used;
    for (unsigned c = lo; c <= hi; ++c) {
      if (!span_scan_ && user[c] < 0) continue;
      if (user[c] < 0) range_code_[c] = kAdRanges[kIdleRangeIndex].code;
      range_mask_ |= 1u << c;
      steps_[step_count_++] = Step{!span_scan_, mux_word(c, c), user[c]};
    }
    scan_mux_ = mux_word(lo, hi);
  }

  // --- analog outputs ---
  ao_count_ = 0;
  std::uint16_t reference = 0;
  std::uint8_t da_mask = 0;
  std::array<std::uint16_t, kDaChannels> safe_codes{};
  for (std::size_t i = 0; i < plan.analog_outputs.size(); ++i) {
    const auto& line = plan.analog_outputs[i];
    if (auto why = check_subdevice(line.subdevice, kSubdeviceAo, "an analog output"); !why.empty())
      return line_failure("analog_outputs", i, why);
    if (line.channel >= kDaChannels)
      return line_failure("analog_outputs", i,
                          channel_error(line.channel, kDaChannels, "D/A outputs"));
    if (line.range.unit != hal::daq::RangeUnit::volt)
      return line_failure("analog_outputs", i,
                          "current outputs are set by jumpers on the PCI-1716, not by software; "
                          "unverified, not supported");
    if (line.range.min < -kRangeTolerance)
      return line_failure("analog_outputs", i,
                          "bipolar D/A range " + range_text(line.range) +
                              " is not software-selectable on the PCI-1716 (jumpers); "
                              "unverified, not supported");
    const DaRange* range = nullptr;
    for (const auto& r : kDaRanges)
      if (matches(line.range, 0.0, r.max_V)) range = &r;
    if (range == nullptr)
      return line_failure("analog_outputs", i,
                          "range " + range_text(line.range) +
                              " is not a D/A range of the PCI-1716 (0..5 V, 0..10 V)");
    if (line.aref != Aref::ground)
      return line_failure("analog_outputs", i, "the D/A outputs are ground-referenced only");
    if (da_mask & (1u << line.channel))
      return line_failure("analog_outputs", i,
                          "channel " + std::to_string(line.channel) + " is already written");
    if (!(line.safe_value >= 0.0 && line.safe_value <= range->max_V))
      return line_failure(
          "analog_outputs", i,
          "safe_value " + volts(line.safe_value) + " V is outside " + range_text(line.range));
    const double counts_per_volt = kCodeSpan / range->max_V;  // V = code / 65536 * Vref
    da_mask = static_cast<std::uint8_t>(da_mask | (1u << line.channel));
    if (range->ten_volt)
      reference = static_cast<std::uint16_t>(reference | da_ref_10V_bit(line.channel));
    safe_codes[line.channel] = static_cast<std::uint16_t>(
        std::lround(std::min(line.safe_value * counts_per_volt, 65535.0)));
    outputs_[ao_count_++] = Output{line.channel, counts_per_volt};
    hal::daq::ResolvedAnalog r;
    r.subdevice = kSubdeviceAo;
    r.range_index = range->ten_volt ? 1u : 0u;
    r.maxdata = kMaxData;
    r.calibration = hal::daq::Calibration::nominal;
    r.conversion.c = {0.0, counts_per_volt, 0.0, 0.0};
    r.conversion.order = 1;
    resolved.analog_outputs.push_back(r);
  }

  // --- digital ---
  di_count_ = 0;
  for (std::size_t i = 0; i < plan.digital_inputs.size(); ++i) {
    const auto& line = plan.digital_inputs[i];
    if (auto why = check_subdevice(line.subdevice, kSubdeviceDi, "a digital input"); !why.empty())
      return line_failure("digital_inputs", i, why);
    if (line.channel >= kDigitalChannels)
      return line_failure("digital_inputs", i,
                          channel_error(line.channel, kDigitalChannels, "digital inputs"));
    di_channel_[di_count_++] = line.channel;
  }
  do_count_ = 0;
  do_plan_mask_ = 0;
  std::uint16_t safe_bits = 0;
  for (std::size_t i = 0; i < plan.digital_outputs.size(); ++i) {
    const auto& line = plan.digital_outputs[i];
    if (auto why = check_subdevice(line.subdevice, kSubdeviceDo, "a digital output"); !why.empty())
      return line_failure("digital_outputs", i, why);
    if (line.channel >= kDigitalChannels)
      return line_failure("digital_outputs", i,
                          channel_error(line.channel, kDigitalChannels, "digital outputs"));
    const auto bit = static_cast<std::uint16_t>(1u << line.channel);
    if (do_plan_mask_ & bit)
      return line_failure("digital_outputs", i,
                          "channel " + std::to_string(line.channel) + " is already written");
    do_plan_mask_ = static_cast<std::uint16_t>(do_plan_mask_ | bit);
    if (line.safe_level) safe_bits = static_cast<std::uint16_t>(safe_bits | bit);
    do_channel_[do_count_++] = line.channel;
  }

  // What safe() writes. The DO register cannot be read back (BASE+16 reads the DI), so the
  // bits outside the plan are whatever rigd last wrote: 0 from the first write on (assumption:
  // nothing else drives them; the safe choice for outputs nobody configured is off).
  for (unsigned c = 0; c < kDaChannels; ++c)
    safe_code_[c].store(safe_codes[c], std::memory_order_relaxed);
  da_reference_.store(reference, std::memory_order_relaxed);
  safe_da_mask_.store(da_mask, std::memory_order_relaxed);
  const auto others = static_cast<std::uint16_t>(do_shadow_.load() & ~do_plan_mask_);
  safe_do_.store(static_cast<std::uint16_t>(others | safe_bits), std::memory_order_relaxed);
  safe_do_enabled_.store(do_count_ > 0, std::memory_order_relaxed);
  return SetupResult::success();
}

SetupResult Pci1716Device::program_inputs() {
  PortIo& port = *port_;
  // Software trigger only: no pacer, no external trigger, no interrupts.
  if (!port.write16(reg::kControl, kControlSoftwareTrigger))
    return port_failure("writing the control register (BASE+6)");
  // BASE+2 sets the range of the multiplexer's START channel, so select each channel first.
  for (unsigned c = 0; c < kAdChannels; ++c) {
    if (((range_mask_ >> c) & 1u) == 0) continue;
    if (!port.write16(reg::kMux, mux_word(c, c)) || !port.write16(reg::kAdRange, range_code_[c]))
      return port_failure("writing the range of A/D channel " + std::to_string(c));
  }
  if (step_count_ > 0 && !port.write16(reg::kMux, scan_mux_))
    return port_failure("writing the multiplexer (BASE+4)");
  if (!port.write8(reg::kClearFifo, 0)) return port_failure("clearing the FIFO (BASE+9)");
  return SetupResult::success();
}

SetupResult Pci1716Device::configure(const hal::daq::IoPlan& plan, hal::daq::Resolved& resolved) {
  if (!opened_) return SetupResult::failure("PCI-1716 " + name_ + ": configure before open");
  // Disarmed while the safe values change; the previous ones stay valid until then.
  armed_.store(false, std::memory_order_seq_cst);
  configured_ = false;
  if (auto checked = check_plan(plan, resolved); !checked) return checked;
  if (auto programmed = program_inputs(); !programmed) return programmed;
  configured_ = true;
  armed_.store(true, std::memory_order_release);
  return SetupResult::success();
}

}  // namespace rig::pci1716
