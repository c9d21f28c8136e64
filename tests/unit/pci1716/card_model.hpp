#pragma once
// A REGISTER-LEVEL MODEL of the Advantech PCI-1716, written from the register tables of the
// PCI-1710 series User's Manual, Appendix C (as summarised for rigd), NOT from any driver code.
// It is a model of the card as the manual describes it, not the card: the driver's tests run
// against it, so a driver that passes is tested against the manual, and where the manual is
// silent the choice made here is stated below and may differ from the silicon.
//
// Not modelled:
// - real time: the 4 us conversion is a count of status reads (set_conversion_polls), nothing
//   depends on the clock;
// - interrupts: IRQEN/ONEFH are stored, the IRQ status bit is always 0, BASE+8 only counts;
// - the 82C54: counter and control writes are stored and read back, nothing counts, and the
//   PACER/EXT trigger sources never convert (only the software trigger does);
// - jumpers (bipolar/current D/A outputs, which software cannot see), analog settling, noise,
//   input impedance, the multiplexer's crosstalk, calibration errors.
//
// Choices where the manual is silent:
// - power-on state: every range entry 0 (+/-5 V single-ended), mux start = stop = 0, control 0,
//   FIFO empty, D/A codes and reference control 0;
// - the input is sampled (and the channel logged and conversions() counted) at the trigger,
//   like a sample-and-hold; the sample lands in the FIFO on the n-th status read after it
//   (n = set_conversion_polls, default 1, so the first poll already sees FE = 0; n = 0 lands it
//   at the trigger);
// - FF is 1 while the FIFO holds 1024 samples, and latches once a sample has been lost into
//   a full FIFO, until BASE+9 clears the FIFO; FH is 1 from 512 samples;
// - start > stop scans start..15, 0..stop (the advance is modulo 16);
// - an odd channel whose own range entry says differential converts as 0 and is a protocol
//   error; an odd channel converted single-ended is legal even when its even partner is
//   differential;
// - a 16-bit write to BASE+8 writes both bytes: clear interrupt and clear FIFO, no error;
// - reading an unknown offset or a write-only register returns 0xFFFF (a floating bus);
//   writes that are protocol errors have no other effect.
//
// Every PortIo call is allocation-free: protocol errors are kept as static text plus the
// offset and value in a fixed table (the first kErrorCapacity; error_count() counts them all)
// and formatted only by protocol_errors(); the channel log holds the first kLogCapacity
// conversions since clear_log().

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "pci1716/port_io.hpp"

namespace rig::pci1716::test {

// One A/D input range from the manual's code table (BASE+2, bits B/U and G2..G0).
struct AdcRange {
  double min_V;
  double max_V;
};

// The manual's range table; nullopt for a reserved code. `code` is the BASE+2 value (bits 2..0
// gain, bit 4 B/U; bit 5 S/D and the rest are ignored here).
[[nodiscard]] inline std::optional<AdcRange> adc_range(std::uint16_t code) noexcept {
  const unsigned gain = code & 0x7u;
  const bool unipolar = (code & 0x10u) != 0;
  if (unipolar) {
    if (gain > 3) return std::nullopt;
    return AdcRange{0.0, 10.0 / static_cast<double>(1u << gain)};
  }
  if (gain == 4) return AdcRange{-10.0, 10.0};
  if (gain > 4) return std::nullopt;
  const double full_scale = 5.0 / static_cast<double>(1u << gain);
  return AdcRange{-full_scale, full_scale};
}

// counts = round((V - min) / (max - min) * 65536), clamped to 0..65535 (the manual's A/D data).
[[nodiscard]] inline std::uint16_t adc_counts(double volts, AdcRange range) noexcept {
  const double counts = std::round((volts - range.min_V) / (range.max_V - range.min_V) * 65536.0);
  return static_cast<std::uint16_t>(std::clamp(counts, 0.0, 65535.0));
}

class CardModel final : public rig::pci1716::PortIo {
 public:
  // Register offsets from BASE (manual, Appendix C).
  static constexpr std::uint16_t kAdData = 0;       // R: FIFO pop; W: software trigger
  static constexpr std::uint16_t kAdRange = 2;      // W
  static constexpr std::uint16_t kMux = 4;          // W
  static constexpr std::uint16_t kControl = 6;      // R: status; W: control
  static constexpr std::uint16_t kClearIrq = 8;     // W byte
  static constexpr std::uint16_t kClearFifo = 9;    // W byte
  static constexpr std::uint16_t kDa0 = 10;         // W
  static constexpr std::uint16_t kDa1 = 12;         // W
  static constexpr std::uint16_t kDaRef = 14;       // W
  static constexpr std::uint16_t kDio = 16;         // R: DI; W: DO
  static constexpr std::uint16_t kBoardId = 20;     // R
  static constexpr std::uint16_t kCounter0 = 24;    // R/W; 26, 28 counters 1, 2
  static constexpr std::uint16_t kCounterCtl = 30;  // W

  // Control bits (BASE+6 write).
  static constexpr std::uint16_t kSw = 1u << 0;
  static constexpr std::uint16_t kPacer = 1u << 1;
  static constexpr std::uint16_t kExt = 1u << 2;
  static constexpr std::uint16_t kControlMask = 0x7F;
  // Status bits (BASE+6 read).
  static constexpr std::uint16_t kFe = 1u << 8;
  static constexpr std::uint16_t kFh = 1u << 9;
  static constexpr std::uint16_t kFf = 1u << 10;
  static constexpr std::uint16_t kIrq = 1u << 11;
  // Range entry bits (BASE+2).
  static constexpr std::uint16_t kUnipolar = 1u << 4;
  static constexpr std::uint16_t kDifferential = 1u << 5;
  static constexpr std::uint16_t kRangeMask = 0x37;

  static constexpr int kChannels = 16;
  static constexpr std::size_t kFifoCapacity = 1024;
  static constexpr std::size_t kErrorCapacity = 256;
  static constexpr std::size_t kLogCapacity = 1u << 16;
  static constexpr std::uint16_t kFloatingBus = 0xFFFF;

  CardModel() { log_.reserve(kLogCapacity); }

  // ---- PortIo (RT-safe, allocation-free) ----

  [[nodiscard]] bool read16(std::uint16_t offset, std::uint16_t& value) noexcept override {
    if (!begin_access()) return false;
    value = kFloatingBus;
    switch (offset) {
      case kAdData:
        value = pop_fifo();
        return true;
      case kControl:
        value = read_status();
        return true;
      case kDio:
        value = digital_inputs_;
        return true;
      case kBoardId:
        value = board_id_;
        return true;
      case kCounter0:
      case kCounter0 + 2:
      case kCounter0 + 4:
        value = counters_[counter_index(offset)];
        return true;
      case kAdRange:
      case kMux:
      case kClearIrq:
      case kDa0:
      case kDa1:
      case kDaRef:
      case kCounterCtl:
        record(offset, 0, "read of a write-only register");
        return true;
      default:
        record(offset, 0, "read16 at an offset not in the register map");
        return true;
    }
  }

  [[nodiscard]] bool write16(std::uint16_t offset, std::uint16_t value) noexcept override {
    if (!begin_access()) return false;
    switch (offset) {
      case kAdData:
        software_trigger();
        return true;
      case kAdRange:
        write_range(value);
        return true;
      case kMux:
        write_mux(value);
        return true;
      case kControl:
        write_control(value);
        return true;
      case kClearIrq:
        // Both bytes of the word: BASE+8 and BASE+9 (see the header comment).
        ++irq_clears_;
        clear_fifo();
        return true;
      case kDa0:
      case kDa1:
        dac_codes_[offset == kDa0 ? 0 : 1] = value;
        return true;
      case kDaRef:
        if ((value & ~0x000Fu) != 0)
          record(offset, value, "D/A reference control: undefined bits set");
        dac_reference_ = static_cast<std::uint16_t>(value & 0x000Fu);
        return true;
      case kDio:
        digital_outputs_ = value;
        return true;
      case kCounter0:
      case kCounter0 + 2:
      case kCounter0 + 4:
        counters_[counter_index(offset)] = value;
        return true;
      case kCounterCtl:
        counter_control_ = value;
        return true;
      case kBoardId:
        record(offset, value, "write to the read-only board ID register");
        return true;
      default:
        record(offset, value, "write16 at an offset not in the register map");
        return true;
    }
  }

  [[nodiscard]] bool write8(std::uint16_t offset, std::uint8_t value) noexcept override {
    if (!begin_access()) return false;
    switch (offset) {
      case kClearIrq:
        ++irq_clears_;
        return true;
      case kClearFifo:
        clear_fifo();
        return true;
      case kAdData:
      case kAdRange:
      case kMux:
      case kControl:
      case kDa0:
      case kDa1:
      case kDaRef:
      case kDio:
      case kBoardId:
      case kCounter0:
      case kCounter0 + 2:
      case kCounter0 + 4:
      case kCounterCtl:
        record(offset, value, "byte write to a word register");
        return true;
      default:
        record(offset, value, "write8 at an offset not in the register map");
        return true;
    }
  }

  // ---- the world outside the card (test side, may throw) ----

  // Single-ended voltage of input `channel` against analog ground.
  void set_input_V(int channel, double volts) {
    check_channel(channel);
    if (!std::isfinite(volts)) throw std::invalid_argument("CardModel: input voltage not finite");
    inputs_V_[static_cast<std::size_t>(channel)] = volts;
  }
  void set_digital_inputs(std::uint16_t bits) noexcept { digital_inputs_ = bits; }
  void set_board_id(int id) {
    if (id < 0 || id > 15) throw std::out_of_range("CardModel: board ID is a 4-bit DIP switch");
    board_id_ = static_cast<std::uint16_t>(id);
  }
  // The voltage on D/A channel `channel`'s external reference input (unknown until set).
  void set_external_reference_V(int channel, double volts) {
    check_dac(channel);
    external_ref_V_[static_cast<std::size_t>(channel)] = volts;
  }
  // Status reads from a trigger until its sample is in the FIFO (0: at the trigger).
  void set_conversion_polls(int polls) {
    if (polls < 0) throw std::invalid_argument("CardModel: conversion polls must be >= 0");
    conversion_polls_ = polls;
  }

  // ---- fault switches ----

  // The next n PortIo calls return false and have no effect (they still count in accesses()).
  void fail_next_accesses(int n) noexcept { failing_accesses_ = std::max(n, 0); }
  // A dead converter: triggers are accepted silently and nothing reaches the FIFO (FE stays 1);
  // a conversion in progress when it is set completes only after it is cleared again.
  void freeze_conversions(bool frozen) noexcept { frozen_ = frozen; }

  // ---- observation (test side) ----

  [[nodiscard]] std::vector<std::string> protocol_errors() const {
    std::vector<std::string> out;
    const std::size_t kept = std::min(error_count_, kErrorCapacity);
    for (std::size_t i = 0; i < kept; ++i) {
      std::array<char, 160> text{};
      std::snprintf(text.data(), text.size(), "BASE+%u: %s (value 0x%04X)",
                    static_cast<unsigned>(errors_[i].offset), errors_[i].what,
                    static_cast<unsigned>(errors_[i].value));
      out.emplace_back(text.data());
    }
    return out;
  }
  [[nodiscard]] std::size_t error_count() const noexcept { return error_count_; }
  void clear_protocol_errors() noexcept { error_count_ = 0; }

  [[nodiscard]] std::uint64_t accesses() const noexcept { return accesses_; }
  [[nodiscard]] std::uint64_t conversions() const noexcept { return conversions_; }
  [[nodiscard]] std::uint64_t lost_samples() const noexcept { return lost_samples_; }
  [[nodiscard]] std::uint64_t fifo_clears() const noexcept { return fifo_clears_; }
  [[nodiscard]] std::uint64_t irq_clears() const noexcept { return irq_clears_; }
  [[nodiscard]] const std::vector<int>& last_converted_channels() const noexcept { return log_; }
  void clear_log() noexcept { log_.clear(); }

  [[nodiscard]] std::uint16_t range_code(int channel) const {
    check_channel(channel);
    return range_ram_[static_cast<std::size_t>(channel)];
  }
  [[nodiscard]] int mux_start() const noexcept { return mux_start_; }
  [[nodiscard]] int mux_stop() const noexcept { return mux_stop_; }
  [[nodiscard]] int mux_current() const noexcept { return mux_current_; }
  [[nodiscard]] std::uint16_t control() const noexcept { return control_; }
  [[nodiscard]] std::size_t fifo_size() const noexcept { return fifo_count_; }
  [[nodiscard]] bool conversion_in_progress() const noexcept { return pending_; }

  [[nodiscard]] std::uint16_t dac_code(int channel) const {
    check_dac(channel);
    return dac_codes_[static_cast<std::size_t>(channel)];
  }
  [[nodiscard]] std::uint16_t dac_reference_control() const noexcept { return dac_reference_; }
  // V = code / 65536 * Vref; nullopt on the external reference while its voltage is unknown.
  [[nodiscard]] std::optional<double> dac_V(int channel) const {
    check_dac(channel);
    const auto c = static_cast<std::size_t>(channel);
    const bool external = ((dac_reference_ >> (2 * c + 1)) & 1u) != 0;
    const bool ten_volt = ((dac_reference_ >> (2 * c)) & 1u) != 0;
    const std::optional<double> ref = external ? external_ref_V_[c] : (ten_volt ? 10.0 : 5.0);
    if (!ref) return std::nullopt;
    return static_cast<double>(dac_codes_[c]) / 65536.0 * *ref;
  }
  [[nodiscard]] std::uint16_t digital_outputs() const noexcept { return digital_outputs_; }
  [[nodiscard]] std::uint16_t counter(int index) const {
    if (index < 0 || index > 2) throw std::out_of_range("CardModel: 82C54 counter 0..2");
    return counters_[static_cast<std::size_t>(index)];
  }
  [[nodiscard]] std::uint16_t counter_control() const noexcept { return counter_control_; }

 private:
  struct Error {
    const char* what;
    std::uint16_t offset;
    std::uint16_t value;
  };

  static void check_channel(int channel) {
    if (channel < 0 || channel >= kChannels)
      throw std::out_of_range("CardModel: A/D channel 0..15");
  }
  static void check_dac(int channel) {
    if (channel < 0 || channel > 1) throw std::out_of_range("CardModel: D/A channel 0..1");
  }
  static std::size_t counter_index(std::uint16_t offset) noexcept {
    return static_cast<std::size_t>((offset - kCounter0) / 2);
  }

  bool begin_access() noexcept {
    ++accesses_;
    if (failing_accesses_ > 0) {
      --failing_accesses_;
      return false;
    }
    return true;
  }

  void record(std::uint16_t offset, std::uint16_t value, const char* what) noexcept {
    if (error_count_ < kErrorCapacity) errors_[error_count_] = Error{what, offset, value};
    ++error_count_;
  }

  void write_range(std::uint16_t value) noexcept {
    if ((value & ~kRangeMask) != 0) record(kAdRange, value, "range control: undefined bits set");
    const auto code = static_cast<std::uint16_t>(value & kRangeMask);
    if (!adc_range(code)) record(kAdRange, value, "reserved range code");
    range_ram_[static_cast<std::size_t>(mux_start_)] = code;
  }

  void write_mux(std::uint16_t value) noexcept {
    const int start = value & 0xFF;
    const int stop = value >> 8;
    if (start >= kChannels || stop >= kChannels) {
      record(kMux, value, "multiplexer channel out of 0..15");
      return;
    }
    mux_start_ = start;
    mux_stop_ = stop;
    mux_current_ = start;
  }

  void write_control(std::uint16_t value) noexcept {
    if ((value & ~kControlMask) != 0) record(kControl, value, "control: undefined bits set");
    const unsigned sources =
        ((value & kSw) ? 1u : 0u) + ((value & kPacer) ? 1u : 0u) + ((value & kExt) ? 1u : 0u);
    if (sources > 1) record(kControl, value, "more than one of SW/PACER/EXT set");
    control_ = static_cast<std::uint16_t>(value & kControlMask);
  }

  void software_trigger() noexcept {
    if ((control_ & kSw) == 0) {
      record(kAdData, 0, "trigger with SW disabled");
      return;
    }
    if (frozen_) return;
    if (pending_) {
      record(kAdData, 0, "trigger while a conversion is in progress (lost)");
      return;
    }
    const int channel = mux_current_;
    pending_sample_ = convert(channel);
    ++conversions_;
    if (log_.size() < kLogCapacity) log_.push_back(channel);
    mux_current_ = channel == mux_stop_ ? mux_start_ : (channel + 1) % kChannels;
    pending_ = true;
    polls_left_ = conversion_polls_;
    if (polls_left_ == 0) complete_conversion();
  }

  std::uint16_t convert(int channel) noexcept {
    const auto c = static_cast<std::size_t>(channel);
    const std::uint16_t code = range_ram_[c];
    const auto range = adc_range(code);
    if (!range) return 0;  // recorded when the code was written
    if ((code & kDifferential) == 0) return adc_counts(inputs_V_[c], *range);
    if (c % 2 != 0) {
      record(kAdData, code, "odd channel converted as a differential input");
      return 0;
    }
    return adc_counts(inputs_V_[c] - inputs_V_[c + 1], *range);
  }

  void complete_conversion() noexcept {
    pending_ = false;
    if (fifo_count_ == kFifoCapacity) {
      overrun_ = true;
      ++lost_samples_;
      return;
    }
    fifo_[(fifo_head_ + fifo_count_) % kFifoCapacity] = pending_sample_;
    ++fifo_count_;
  }

  std::uint16_t read_status() noexcept {
    if (pending_ && !frozen_ && --polls_left_ <= 0) complete_conversion();
    std::uint16_t status = 0;
    if (fifo_count_ == 0) status |= kFe;
    if (fifo_count_ >= kFifoCapacity / 2) status |= kFh;
    if (fifo_count_ == kFifoCapacity || overrun_) status |= kFf;
    return status;
  }

  std::uint16_t pop_fifo() noexcept {
    if (fifo_count_ == 0) {
      record(kAdData, last_data_, "read of an empty FIFO");
      return last_data_;
    }
    last_data_ = fifo_[fifo_head_];
    fifo_head_ = (fifo_head_ + 1) % kFifoCapacity;
    --fifo_count_;
    return last_data_;
  }

  void clear_fifo() noexcept {
    ++fifo_clears_;
    fifo_head_ = 0;
    fifo_count_ = 0;
    overrun_ = false;
  }

  // Analog world.
  std::array<double, kChannels> inputs_V_{};
  std::array<std::optional<double>, 2> external_ref_V_{};
  std::uint16_t digital_inputs_ = 0;
  std::uint16_t board_id_ = 0;

  // Registers.
  std::array<std::uint16_t, kChannels> range_ram_{};
  int mux_start_ = 0;
  int mux_stop_ = 0;
  int mux_current_ = 0;
  std::uint16_t control_ = 0;
  std::array<std::uint16_t, 2> dac_codes_{};
  std::uint16_t dac_reference_ = 0;
  std::uint16_t digital_outputs_ = 0;
  std::array<std::uint16_t, 3> counters_{};
  std::uint16_t counter_control_ = 0;

  // Converter and FIFO.
  int conversion_polls_ = 1;
  bool pending_ = false;
  int polls_left_ = 0;
  std::uint16_t pending_sample_ = 0;
  std::array<std::uint16_t, kFifoCapacity> fifo_{};
  std::size_t fifo_head_ = 0;
  std::size_t fifo_count_ = 0;
  bool overrun_ = false;
  std::uint16_t last_data_ = 0;

  // Faults and observation.
  int failing_accesses_ = 0;
  bool frozen_ = false;
  std::array<Error, kErrorCapacity> errors_{};
  std::size_t error_count_ = 0;
  std::uint64_t accesses_ = 0;
  std::uint64_t conversions_ = 0;
  std::uint64_t lost_samples_ = 0;
  std::uint64_t fifo_clears_ = 0;
  std::uint64_t irq_clears_ = 0;
  std::vector<int> log_;
};

}  // namespace rig::pci1716::test
