#pragma once
// One control cycle's data flow (ARCHITECTURE.md): read -> estimate -> reference -> interlocks ->
// controller -> shape -> write -> telemetry. Timing lives in Loop; this class does the work of
// one tick so benchmarks and tests can drive it directly.

#include <array>
#include <cstdint>
#include <vector>

#include "rig/estimate.hpp"
#include "rig/hal/backend.hpp"
#include "rt/channel.hpp"
#include "safety/interlock.hpp"
#include "telemetry/metrics.hpp"
#include "telemetry/record.hpp"
#include "telemetry/writer.hpp"

namespace rig::rt {

// The shape of one test run, in test time (s since arm).
struct RunPlan {
  double duration_s = 10.0;   // follow the reference this long
  double fade_s = 0.5;        // then fade the reference (and far-end motion) to zero
  double post_fault_s = 0.1;  // after a fault, keep recording (outputs safe) this long
  double period_s = 1e-3;
};

enum class Phase : std::uint8_t { running = 1, fading = 2, done = 3, fault = 4 };

class Cycle {
 public:
  // Non-RT. `channels` and `telemetry` must outlive the cycle; telemetry may be null.
  Cycle(hal::Backend& hal, std::vector<Channel>& channels, telemetry::Writer* telemetry,
        const RunPlan& plan, const std::vector<telemetry::Window>& metric_windows);

  // RT. Reads a first sample at t_s and resets estimators and controllers from it (bumpless
  // start). Faults if the read fails.
  void arm(double t_s) noexcept;
  // RT. One cycle at loop time t_s. wake_mono_ns is the real CLOCK_MONOTONIC time the cycle
  // began (compute time is measured from it even on virtual time). Returns the phase after it.
  Phase step(double t_s, std::uint64_t cycle, std::int64_t wake_mono_ns,
             double latency_us) noexcept;
  // RT. Latches a fault raised outside the cycle (e.g. the loop's overrun budget).
  void trip(const safety::Trip& t) noexcept { interlock_.trip(t); }

  [[nodiscard]] Phase phase() const noexcept { return phase_; }
  [[nodiscard]] const safety::Interlock& interlock() const noexcept { return interlock_; }
  [[nodiscard]] const telemetry::MetricsAccumulator& metrics(std::size_t ch) const noexcept {
    return metrics_[ch];
  }
  [[nodiscard]] const Sample& last_sample() const noexcept { return sample_; }
  [[nodiscard]] const CommandSet& last_command() const noexcept { return command_; }
  [[nodiscard]] double last_compute_us() const noexcept { return record_.compute_us; }

 private:
  void compute_commands(double tau_s) noexcept;
  void go_safe() noexcept;
  void fill_record(double t_s, std::uint64_t cycle, double latency_us) noexcept;

  hal::Backend& hal_;
  std::vector<Channel>& channels_;
  telemetry::Writer* telemetry_;
  RunPlan plan_;
  std::array<estimate::ChannelEstimator, kMaxChannels> estimators_{};
  std::array<telemetry::MetricsAccumulator, kMaxChannels> metrics_{};
  safety::Interlock interlock_;
  Sample sample_;
  ReferenceSet reference_;
  CommandSet command_;
  telemetry::Record record_;
  double arm_t_s_ = 0.0;
  double fault_t_s_ = 0.0;
  Phase phase_ = Phase::running;
};

}  // namespace rig::rt
