#include "rt/loop.hpp"

#include <algorithm>
#include <cmath>

namespace rig::rt {

LoopConfig read_loop_config(config::Reader& r) {
  using config::Range;
  LoopConfig c;
  c.period_s = r.number("period_s", Range::closed(1e-4, 0.1), 1e-3);
  c.realtime.priority = static_cast<int>(r.integer("priority", 1, 99, 80));
  c.realtime.cpu = static_cast<int>(r.integer("cpu", -1, 1023, -1));
  c.realtime.policy = r.choice<RealtimePolicy>(
      "realtime", {{"enforce", RealtimePolicy::enforce}, {"ignore", RealtimePolicy::ignore}},
      RealtimePolicy::ignore);
  c.realtime.stack_prefault_bytes =
      static_cast<std::size_t>(r.integer("stack_prefault_kB", 16, 8192, 256)) * 1024;
  if (auto o = r.optional_child("overrun")) {
    c.overrun = o->choice<OverrunPolicy>(
        "policy", {{"skip", OverrunPolicy::skip}, {"catch_up", OverrunPolicy::catch_up}},
        OverrunPolicy::skip);
    c.max_consecutive_overruns =
        static_cast<std::uint32_t>(o->integer("max_consecutive", 1, 1000000, 10));
    c.max_overruns_per_s = static_cast<std::uint32_t>(o->integer("max_per_second", 0, 1000000, 50));
    o->done();
  }
  r.done();
  return c;
}

Loop::Loop(const LoopConfig& config, Clock& clock, Cycle& cycle)
    : config_(config),
      clock_(clock),
      cycle_(cycle),
      overrun_window_(static_cast<std::size_t>(std::max(1.0, std::round(1.0 / config.period_s)))) {}

void Loop::run() noexcept {
  const auto period_ns = static_cast<std::int64_t>(std::llround(config_.period_s * 1e9));
  const std::int64_t start = clock_.now_ns();
  std::int64_t deadline = start;
  std::uint32_t consecutive = 0;
  std::uint32_t in_window = 0;  // overruns among the last overrun_window_.size() cycles
  cycle_.arm(0.0);

  for (std::uint64_t k = 0;; ++k) {
    clock_.sleep_until(deadline);
    const std::int64_t wake_mono = monotonic_ns();
    const std::int64_t wake = clock_.is_virtual() ? deadline : clock_.now_ns();
    const double latency_us = 1e-3 * static_cast<double>(wake - deadline);
    // Sample time is the wake time: on the real clock a late wake really samples late.
    const double t_s = 1e-9 * static_cast<double>(wake - start);

    if (abort_.load(std::memory_order_relaxed)) {
      cycle_.trip({safety::FaultCode::operator_abort, 0, t_s, 0.0, 0.0});
    }
    const bool done = cycle_.step(t_s, k, wake_mono, latency_us);

    stats_.cycles = k + 1;
    stats_.latency_us.record(latency_us);
    stats_.compute_us.record(cycle_.last_compute_us());
    progress_t_s_.store(t_s, std::memory_order_relaxed);
    if (done) break;

    deadline += period_ns;
    const std::int64_t end = clock_.is_virtual() ? wake : clock_.now_ns();
    const bool overrun = end > deadline;
    std::uint8_t& slot = overrun_window_[k % overrun_window_.size()];
    in_window = in_window - slot + (overrun ? 1u : 0u);
    slot = overrun ? 1 : 0;
    if (config_.max_overruns_per_s > 0 && in_window > config_.max_overruns_per_s) {
      cycle_.trip({safety::FaultCode::overrun_budget, 0, t_s, static_cast<double>(in_window),
                   static_cast<double>(config_.max_overruns_per_s)});
    }
    if (overrun) {
      ++stats_.overruns;
      if (++consecutive >= config_.max_consecutive_overruns) {
        cycle_.trip({safety::FaultCode::overruns, 0, t_s, static_cast<double>(consecutive),
                     static_cast<double>(config_.max_consecutive_overruns)});
      }
      if (config_.overrun == OverrunPolicy::skip) {
        const std::int64_t missed = (end - deadline) / period_ns + 1;
        stats_.skipped_ticks += static_cast<std::uint64_t>(missed);
        deadline += missed * period_ns;
      }
    } else {
      consecutive = 0;
    }
  }
}

}  // namespace rig::rt
