#pragma once
// An in-memory rig::hal::daq::Device for the daq backend's tests: one AI subdevice (16 ch,
// 16-bit, 0..10 V and +/-10 V), one AO subdevice (4 ch, 16-bit, +/-10 V) and a DIO subdevice
// (16 lines). It checks plans as a board would, converts with the nominal polynomials and
// records every call, so a test sees what reached "the board".

#include <cmath>
#include <string>
#include <vector>

#include "rig/config.hpp"
#include "rig/hal/daq.hpp"

namespace rig::daq::test {

struct FakeBoard {
  // Inputs as the board's pins see them.
  std::array<double, 16> input_V{};
  std::uint32_t digital_in = 0;
  // Outputs as last written.
  std::array<double, 4> output_V{};
  std::uint32_t digital_out = 0;
  std::vector<std::string> calls;  // "open", "configure", "write_safe", "read", "write", "safe"
  bool fail_open = false;
  bool fail_read = false;
  std::string refuse;  // configure() fails with this reason when not empty
};

class FakeDevice final : public hal::daq::Device {
 public:
  FakeDevice(std::string name, FakeBoard& board) : name_(std::move(name)), board_(board) {}

  SetupResult open() override {
    board_.calls.push_back("open");
    return board_.fail_open ? SetupResult::failure("cannot open /dev/fake") : SetupResult{};
  }
  hal::daq::DeviceInfo describe() const override {
    using namespace hal::daq;
    return {
        "fake",
        "fake board",
        "memory",
        {{0, SubdeviceKind::analog_input, 16, 65535, {{0, 10}, {-10, 10}}, aref_bit(Aref::ground)},
         {1, SubdeviceKind::analog_output, 4, 65535, {{-10, 10}}, 0},
         {2, SubdeviceKind::digital_io, 16, 1, {}, 0}}};
  }
  SetupResult configure(const hal::daq::IoPlan& plan, hal::daq::Resolved& resolved) override {
    board_.calls.push_back("configure");
    if (!board_.refuse.empty()) return SetupResult::failure(board_.refuse);
    plan_ = plan;
    resolved = {};
    for (const auto& l : plan.analog_inputs) {
      resolved.analog_inputs.push_back({0, 0, 65535, hal::daq::Calibration::nominal,
                                        hal::daq::nominal_to_physical(l.range, 65535)});
    }
    for (const auto& l : plan.analog_outputs) {
      resolved.analog_outputs.push_back({1, 0, 65535, hal::daq::Calibration::nominal,
                                         hal::daq::nominal_from_physical(l.range, 65535)});
    }
    resolved_ = resolved;
    return {};
  }
  SetupResult write_safe() override {
    board_.calls.push_back("write_safe");
    for (std::size_t i = 0; i < plan_.analog_outputs.size(); ++i) {
      board_.output_V[plan_.analog_outputs[i].channel] = plan_.analog_outputs[i].safe_value;
    }
    for (std::size_t i = 0; i < plan_.digital_outputs.size(); ++i) {
      set_out(plan_.digital_outputs[i].channel, plan_.digital_outputs[i].safe_level);
    }
    return {};
  }
  StepStatus read(hal::daq::InputFrame& f) noexcept override {
    if (board_.fail_read) return StepStatus::error;
    for (std::size_t i = 0; i < plan_.analog_inputs.size(); ++i) {
      const auto& l = plan_.analog_inputs[i];
      // An ideal converter: volts -> counts over the range, clamped at its ends.
      const double x = (board_.input_V[l.channel] - l.range.min) / (l.range.max - l.range.min);
      const double c = std::clamp(std::round(x * 65535.0), 0.0, 65535.0);
      f.counts[i] = static_cast<std::uint32_t>(c);
      f.value[i] = hal::daq::evaluate(resolved_.analog_inputs[i].conversion, c);
    }
    f.digital = 0;
    for (std::size_t i = 0; i < plan_.digital_inputs.size(); ++i) {
      if ((board_.digital_in >> plan_.digital_inputs[i].channel) & 1u) f.digital |= 1u << i;
    }
    return StepStatus::ok;
  }
  StepStatus write(const hal::daq::OutputFrame& f) noexcept override {
    for (std::size_t i = 0; i < plan_.analog_outputs.size(); ++i) {
      board_.output_V[plan_.analog_outputs[i].channel] = f.value[i];
    }
    for (std::size_t i = 0; i < plan_.digital_outputs.size(); ++i) {
      set_out(plan_.digital_outputs[i].channel, ((f.digital >> i) & 1u) != 0);
    }
    writes_++;
    return StepStatus::ok;
  }
  void safe() noexcept override {
    safes_++;
    (void)write_safe();
  }
  void close() noexcept override { board_.calls.push_back("close"); }
  std::string_view name() const noexcept override { return name_; }

  int writes_ = 0;
  int safes_ = 0;

 private:
  void set_out(unsigned ch, bool on) {
    if (on) {
      board_.digital_out |= 1u << ch;
    } else {
      board_.digital_out &= ~(1u << ch);
    }
  }
  std::string name_;
  FakeBoard& board_;
  hal::daq::IoPlan plan_;
  hal::daq::Resolved resolved_;
};

}  // namespace rig::daq::test
