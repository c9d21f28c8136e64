#include "pci1716/pci1716_device.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "pci1716/ioport_port.hpp"
#include "pci1716/sysfs_discovery.hpp"
#include "pci1716/sysfs_port.hpp"

namespace rig::pci1716 {

using hal::daq::Aref;
using hal::daq::aref_bit;
using hal::daq::SubdeviceKind;

Pci1716Device::Pci1716Device(std::string name, Settings settings)
    : name_(std::move(name)), settings_(std::move(settings)) {}

Pci1716Device::Pci1716Device(std::string name, Settings settings, std::unique_ptr<PortIo> port)
    : name_(std::move(name)), settings_(std::move(settings)), port_(std::move(port)) {}

Pci1716Device::~Pci1716Device() = default;

SetupResult Pci1716Device::discover() {
  const Access access = settings_.access;
  const PortOpener opener = [access](const CardLocation& card,
                                     std::string& error) -> std::unique_ptr<PortIo> {
    if (access == Access::ioport) return IoportPort::open(card.io_base, card.io_length, error);
    return SysfsPort::open(card.device_dir / ("resource" + std::to_string(kIoBar)), card.io_length,
                           error);
  };
  OpenedCard card;
  if (auto found =
          open_card(settings_.sysfs_root, {settings_.slot, settings_.board_id}, opener, card);
      !found)
    return found;
  std::array<char, 32> io{};
  std::snprintf(io.data(), io.size(), "0x%llx",
                static_cast<unsigned long long>(card.location.io_base));
  location_ = card.location.slot + " (I/O " + io.data() + ", board ID " +
              std::to_string(card.board_id) + ", " +
              (access == Access::sysfs ? "sysfs" : "ioport") + ")";
  board_id_ = card.board_id;
  port_ = std::move(card.port);
  return SetupResult::success();
}

SetupResult Pci1716Device::open() {
  if (opened_) return SetupResult::success();
  if (!port_) {
    if (auto found = discover(); !found) return found;
  } else if (location_.empty()) {  // an injected port, opened for the first time
    if (!read_board_id(*port_, board_id_)) return port_failure("reading the board ID (BASE+20)");
    location_ = "injected port (board ID " + std::to_string(board_id_) + ")";
    if (settings_.board_id && *settings_.board_id != board_id_)
      return SetupResult::failure("PCI-1716 " + location_ + ": board ID " +
                                  std::to_string(*settings_.board_id) + " was asked for");
  }
  // Quiesce the A/D side a previous program may have left running (a pacer filling the FIFO,
  // interrupts enabled): no trigger source, FIFO empty. The outputs are not touched.
  if (!port_->write16(reg::kControl, 0) || !port_->write8(reg::kClearFifo, 0))
    return port_failure("stopping the A/D (BASE+6, BASE+9)");
  live_port_.store(port_.get(), std::memory_order_release);
  opened_ = true;
  return SetupResult::success();
}

hal::daq::DeviceInfo Pci1716Device::describe() const {
  hal::daq::DeviceInfo info;
  info.driver = "pci1716 (rigd register backend)";
  info.board = "PCI-1716";
  info.location = location_;
  std::vector<hal::daq::Range> ai_ranges;
  for (const auto& r : kAdRanges) ai_ranges.push_back({r.min_V, r.max_V});
  std::vector<hal::daq::Range> ao_ranges;
  for (const auto& r : kDaRanges) ao_ranges.push_back({0.0, r.max_V});
  const auto ground = aref_bit(Aref::ground);
  info.subdevices = {
      {kSubdeviceAi, SubdeviceKind::analog_input, kAdChannels, kMaxData, std::move(ai_ranges),
       static_cast<hal::daq::ArefSet>(ground | aref_bit(Aref::differential))},
      {kSubdeviceAo, SubdeviceKind::analog_output, kDaChannels, kMaxData, std::move(ao_ranges),
       ground},
      {kSubdeviceDi, SubdeviceKind::digital_input, kDigitalChannels, 1, {}, 0},
      {kSubdeviceDo, SubdeviceKind::digital_output, kDigitalChannels, 1, {}, 0},
      // The 82C54's three 16-bit counters: listed, never used.
      {kSubdeviceCounter, SubdeviceKind::other, 3, 0xFFFF, {}, 0},
  };
  return info;
}

SetupResult Pci1716Device::port_failure(const std::string& what) const {
  const std::string where = "PCI-1716 " + (location_.empty() ? name_ : location_) + ": " + what;
  const int error = port_ ? port_->last_error() : 0;
  return SetupResult::failure(error != 0 ? describe_access_error(error, where) : where + " failed");
}

SetupResult Pci1716Device::write_safe() {
  if (!configured_)
    return SetupResult::failure("PCI-1716 " + name_ + ": write_safe before configure");
  if (!write_safe_values()) return port_failure("writing the safe outputs");
  return SetupResult::success();
}

bool Pci1716Device::write_safe_values() noexcept {
  if (!armed_.load(std::memory_order_acquire)) return true;
  PortIo* port = live_port_.load(std::memory_order_acquire);
  if (port == nullptr) return false;
  bool ok = true;
  const auto da_mask = safe_da_mask_.load(std::memory_order_relaxed);
  if (da_mask != 0) {
    // The reference first: the codes are fractions of it. Rewriting it is idempotent once the
    // plan's ranges are on the card, and makes safe() correct even before write_safe().
    ok = port->write16(reg::kDaRef, da_reference_.load(std::memory_order_relaxed)) && ok;
    for (unsigned c = 0; c < kDaChannels; ++c)
      if ((da_mask >> c) & 1u)
        ok =
            port->write16(da_data_register(c), safe_code_[c].load(std::memory_order_relaxed)) && ok;
  }
  if (safe_do_enabled_.load(std::memory_order_relaxed)) {
    const auto word = safe_do_.load(std::memory_order_relaxed);
    do_shadow_.store(word, std::memory_order_relaxed);
    ok = port->write16(reg::kDo, word) && ok;
  }
  return ok;
}

void Pci1716Device::safe() noexcept {
  (void)write_safe_values();
}

void Pci1716Device::close() noexcept {
  safe();
  armed_.store(false, std::memory_order_seq_cst);
  configured_ = false;
  opened_ = false;
  // port_ stays until destruction: a signal handler's safe() may still hold the pointer.
}

StepStatus Pci1716Device::fail(IoFault fault) noexcept {
  last_fault_.store(fault, std::memory_order_relaxed);
  return StepStatus::error;
}

StepStatus Pci1716Device::convert(const Step& step, std::uint16_t& counts) noexcept {
  PortIo& port = *port_;
  if (step.point_mux && !port.write16(reg::kMux, step.mux)) return fail(IoFault::port);
  if (!port.write16(reg::kAdData, 0)) return fail(IoFault::port);  // any value triggers
  for (unsigned poll = 0; poll < settings_.poll_limit; ++poll) {
    std::uint16_t status = 0;
    if (!port.read16(reg::kStatus, status)) return fail(IoFault::port);
    if (status & kStatusFifoFull) return fail(IoFault::overrun);
    if ((status & kStatusFifoEmpty) == 0)
      return port.read16(reg::kAdData, counts) ? StepStatus::ok : fail(IoFault::port);
  }
  return fail(IoFault::timeout);
}

StepStatus Pci1716Device::read(hal::daq::InputFrame& frame) noexcept {
  if (!configured_) return fail(IoFault::port);
  PortIo& port = *port_;
  if (step_count_ > 0) {
    if (span_scan_ && !port.write16(reg::kMux, scan_mux_)) return fail(IoFault::port);
    if (!port.write8(reg::kClearFifo, 0)) return fail(IoFault::port);
    for (std::size_t i = 0; i < step_count_; ++i) {
      std::uint16_t counts = 0;
      if (convert(steps_[i], counts) != StepStatus::ok) return StepStatus::error;
      const int line = steps_[i].line;
      if (line < 0) continue;
      const auto l = static_cast<std::size_t>(line);
      frame.counts[l] = counts;
      frame.value[l] = input_offset_[l] + input_gain_[l] * static_cast<double>(counts);
    }
    // One sample per trigger was popped, so the FIFO must be empty: anything left means a
    // conversion this cycle did not ask for, and the samples above may be misaligned.
    std::uint16_t status = 0;
    if (!port.read16(reg::kStatus, status)) return fail(IoFault::port);
    if (status & kStatusFifoFull) return fail(IoFault::overrun);
    if ((status & kStatusFifoEmpty) == 0) return fail(IoFault::extra_samples);
  }
  if (di_count_ > 0) {
    std::uint16_t word = 0;
    if (!port.read16(reg::kDi, word)) return fail(IoFault::port);
    std::uint32_t bits = 0;
    for (std::size_t i = 0; i < di_count_; ++i)
      bits |= static_cast<std::uint32_t>((word >> di_channel_[i]) & 1u) << i;
    frame.digital = bits;
  }
  return StepStatus::ok;
}

StepStatus Pci1716Device::write(const hal::daq::OutputFrame& frame) noexcept {
  if (!configured_) return fail(IoFault::port);
  PortIo& port = *port_;
  bool ok = true;
  bool finite = true;
  for (std::size_t i = 0; i < ao_count_; ++i) {
    const Output& out = outputs_[i];
    std::uint16_t code = safe_code_[out.channel].load(std::memory_order_relaxed);
    if (std::isfinite(frame.value[i])) {
      const double counts = std::clamp(frame.value[i] * out.counts_per_volt, 0.0, 65535.0);
      code = static_cast<std::uint16_t>(std::lround(counts));
    } else {
      finite = false;
    }
    ok = port.write16(da_data_register(out.channel), code) && ok;
  }
  if (do_count_ > 0) {
    auto word =
        static_cast<std::uint16_t>(do_shadow_.load(std::memory_order_relaxed) & ~do_plan_mask_);
    for (std::size_t i = 0; i < do_count_; ++i)
      if ((frame.digital >> i) & 1u)
        word = static_cast<std::uint16_t>(word | (1u << do_channel_[i]));
    do_shadow_.store(word, std::memory_order_relaxed);
    ok = port.write16(reg::kDo, word) && ok;
  }
  if (!ok) return fail(IoFault::port);
  if (!finite) return fail(IoFault::not_finite);
  return StepStatus::ok;
}

}  // namespace rig::pci1716
