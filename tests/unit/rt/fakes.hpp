#pragma once
// Test doubles for the loop: a backend whose measurements the test scripts, a controller that
// returns whatever the test wants, and a clock whose cycles take a chosen compute time.

#include <cmath>
#include <functional>
#include <string_view>

#include "rig/control/controller.hpp"
#include "rig/hal/backend.hpp"
#include "rig/trajectory.hpp"
#include "rt/clock.hpp"

namespace rig::testing {

class ScriptedBackend final : public hal::Backend {
 public:
  std::function<void(Sample&)> script = [](Sample&) {};
  CommandSet written;
  int writes = 0;
  int safe_calls = 0;
  bool fail_read = false;  // a fault the HAL latches: read() fails until reset_faults()
  int resets = 0;

  SetupResult open() override { return SetupResult::success(); }
  void close() noexcept override {}
  StepStatus read(Sample& s) noexcept override {
    script(s);
    return fail_read ? StepStatus::error : StepStatus::ok;
  }
  StepStatus write(const CommandSet& c) noexcept override {
    written = c;
    ++writes;
    return StepStatus::ok;
  }
  void safe() noexcept override {
    ++safe_calls;
    for (auto& ch : written.ch) ch.valve_V = 0.0;
    written.station.hydraulics = Hydraulics::off;
  }
  void reset_faults() noexcept override {
    ++resets;
    fail_read = false;
  }
  std::string_view name() const noexcept override { return "scripted"; }
};

class ScriptedController final : public control::Controller {
 public:
  std::function<double(const control::StepInput&)> law = [](const control::StepInput&) {
    return 1.0;
  };
  int resets = 0;
  std::string_view type() const noexcept override { return "scripted"; }
  void reset(const ChannelSample&) noexcept override { ++resets; }
  StepStatus step(const control::StepInput& in, ChannelCommand& out) noexcept override {
    out.valve_V = law(in);
    return StepStatus::ok;
  }
};

class ConstantTrajectory final : public Trajectory {
 public:
  explicit ConstantTrajectory(double v) : v_(v) {}
  Derivatives at(double) const noexcept override { return {v_, 0, 0, 0}; }

 private:
  double v_;
};

// A simulated "real" clock on which every cycle's work takes `compute_ns`: the loop reads the
// clock twice per cycle (at wake and after the work), and each read lets half of it pass.
class SlowClock final : public rt::Clock {
 public:
  std::int64_t compute_ns = 0;
  std::int64_t now_ns() noexcept override {
    now_ += compute_ns / 2;
    return now_;
  }
  void sleep_until(std::int64_t deadline) noexcept override {
    if (deadline > now_) now_ = deadline;
  }
  bool is_virtual() const noexcept override { return false; }

 private:
  std::int64_t now_ = 0;
};

}  // namespace rig::testing
