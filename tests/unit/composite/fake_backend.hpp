#pragma once
// A scriptable rig::hal::Backend for the composite's tests: it reports the channel samples a
// test gives it, returns the statuses a test sets, and counts every call (counters only on the
// RT calls, so that they do not allocate; the non-RT calls also append to a shared event log so
// that a test sees their order across parts).

#include <string>
#include <vector>

#include "rig/hal/backend.hpp"

namespace rig::composite::test {

class FakeBackend final : public hal::Backend {
 public:
  FakeBackend(std::string tag, std::vector<std::string>& events)
      : tag_(std::move(tag)), events_(events) {
    for (auto& ch : out.ch) ch.fault.fill(Fault::missing);
  }

  // What read() reports, per channel (untouched channels are not written at all, as a CAN
  // master leaves the channels it has no drive on).
  Sample out;
  std::array<bool, kMaxChannels> touches{true, true, true, true};
  SetupResult open_result;
  StepStatus read_status = StepStatus::ok;
  StepStatus write_status = StepStatus::ok;
  std::string detail;

  int reads = 0, writes = 0, safes = 0, resets = 0, closes = 0;
  double last_t_s = -1.0;
  CommandSet last_command;

  // Sets signal s of channel c to `value` with fault f.
  void provide(std::size_t c, Signal s, double value, Fault f = Fault::none) {
    auto& ch = out.ch[c];
    ch.mark(s, f);
    switch (s) {
      case Signal::force:
        ch.force_N = value;
        break;
      case Signal::position:
        ch.position_m = value;
        ch.velocity_mps = 10.0 * value;  // an estimate that must travel with its position
        break;
      case Signal::pressure_a:
        ch.pressure_a_Pa = value;
        break;
      case Signal::pressure_b:
        ch.pressure_b_Pa = value;
        break;
      case Signal::supply:
        ch.supply_Pa = value;
        break;
      case Signal::return_line:
        ch.return_Pa = value;
        break;
      case Signal::far_end_position:
      case Signal::count:
        ch.far_end_position_m = value;
        break;
    }
  }

  SetupResult open() override {
    events_.push_back(tag_ + ".open");
    return open_result;
  }
  void close() noexcept override {
    ++closes;
    events_.push_back(tag_ + ".close");
  }
  StepStatus read(Sample& sample) noexcept override {
    ++reads;
    last_t_s = sample.t_s;
    for (std::size_t c = 0; c < kMaxChannels; ++c) {
      if (touches[c]) sample.ch[c] = out.ch[c];
    }
    sample.inputs = out.inputs;
    return read_status;
  }
  StepStatus write(const CommandSet& command) noexcept override {
    ++writes;
    last_command = command;
    return write_status;
  }
  void safe() noexcept override { ++safes; }
  void reset_faults() noexcept override { ++resets; }
  std::string fault_detail() const override { return detail; }
  std::string_view name() const noexcept override { return "fake"; }

 private:
  std::string tag_;
  std::vector<std::string>& events_;
};

}  // namespace rig::composite::test
