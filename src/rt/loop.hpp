#pragma once
// The loop's timing around Cycle: absolute deadlines start + k*period on the configured clock,
// wake-up latency and compute-time histograms, the overrun policy and the consecutive-overrun
// interlock. Progress is published through relaxed atomics for the non-RT status line.

#include <atomic>
#include <cstdint>
#include <vector>

#include "rig/config.hpp"
#include "rt/clock.hpp"
#include "rt/cycle.hpp"
#include "rt/realtime.hpp"
#include "telemetry/histogram.hpp"

namespace rig::rt {

enum class OverrunPolicy : std::uint8_t {
  skip,      // missed ticks are dropped: the next deadline is the first one still in the future
  catch_up,  // missed ticks run back to back until the loop is on schedule again
};

struct LoopConfig {
  double period_s = 1e-3;
  RealtimeRequest realtime;
  OverrunPolicy overrun = OverrunPolicy::skip;
  std::uint32_t max_consecutive_overruns = 10;  // this many in a row latch a fault
  // More than this many overruns within any one second latch a fault (0 = no budget): scattered
  // overruns that never come in a row still mean the rig is not being controlled at its rate.
  std::uint32_t max_overruns_per_s = 50;
};

// Reads the `loop:` map: {period_s, priority, cpu, realtime: enforce|ignore, stack_prefault_kB,
// overrun: {policy: skip|catch_up, max_consecutive, max_per_second}}.
LoopConfig read_loop_config(config::Reader& r);

struct LoopStats {
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;       // cycles whose work ended after the next deadline
  std::uint64_t skipped_ticks = 0;  // deadlines dropped by OverrunPolicy::skip
  telemetry::Histogram latency_us;  // wake-up minus deadline
  telemetry::Histogram compute_us;  // wake-up to end of the cycle's work
};

class Loop {
 public:
  Loop(const LoopConfig& config, Clock& clock, Cycle& cycle);

  // RT (call on the RT thread, after apply_realtime). Arms and runs cycles until the run is done.
  // Deadline overruns count against two watchdogs: max_consecutive in a row and
  // max_overruns_per_s within any sliding second; either latches a fault.
  void run() noexcept;
  // Any thread: ask the loop to fault the rig and finish (operator abort, SIGINT).
  void request_abort() noexcept { abort_.store(true, std::memory_order_relaxed); }

  [[nodiscard]] const LoopStats& stats() const noexcept { return stats_; }
  // Any thread, relaxed: progress for a status line.
  [[nodiscard]] double progress_t_s() const noexcept {
    return progress_t_s_.load(std::memory_order_relaxed);
  }

 private:
  LoopConfig config_;
  Clock& clock_;
  Cycle& cycle_;
  LoopStats stats_;
  // The last second of cycles, one flag per cycle: was it an overrun? (sliding budget window)
  std::vector<std::uint8_t> overrun_window_;
  std::atomic<bool> abort_{false};
  std::atomic<double> progress_t_s_{0.0};
};

}  // namespace rig::rt
