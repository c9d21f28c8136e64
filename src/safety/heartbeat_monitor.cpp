#include "safety/heartbeat_monitor.hpp"

#include <string>

#include "safety/systemd_notify.hpp"

namespace rig::safety {
namespace {

using Clock = std::chrono::steady_clock;  // CLOCK_MONOTONIC on Linux, as the RT loop's time

std::chrono::nanoseconds to_ns(double s) {
  return std::chrono::nanoseconds{static_cast<std::int64_t>(s * 1e9)};
}

}  // namespace

MonitorConfig read_monitor_config(config::Reader& r) {
  MonitorConfig c;
  c.timeout_s = r.number("heartbeat_timeout_s", config::Range::open_closed(0.0, 60.0), c.timeout_s);
  c.poll_s = r.number("poll_s", config::Range::positive(), c.timeout_s / 4.0);
  // Two polls must fit in the timeout, or a stall is seen only up to a poll late.
  if (c.poll_s > c.timeout_s / 2.0) {
    r.error("poll_s",
            "must be at most half of heartbeat_timeout_s (" + std::to_string(c.timeout_s) + " s)");
  }
  r.done();
  return c;
}

HeartbeatMonitor::~HeartbeatMonitor() {
  stop();
}

SetupResult HeartbeatMonitor::start(Heartbeat& heartbeat, OutputGate& gate, hal::Backend& backend,
                                    const MonitorConfig& config, StallCallback on_stall) {
  if (thread_.joinable()) return SetupResult::failure("heartbeat monitor already running");
  if (!(config.timeout_s > 0.0) || !(config.poll_period_s() > 0.0)) {
    return SetupResult::failure("heartbeat monitor: timeout and poll period must be positive");
  }
  const auto interval = systemd::watchdog_interval();
  poll_ = to_ns(config.poll_period_s());
  if (interval.count() > 0 && interval < 2 * poll_) {
    return SetupResult::failure("systemd WatchdogSec (" + std::to_string(interval.count()) +
                                " us) is shorter than two heartbeat polls");
  }
  heartbeat_ = &heartbeat;
  gate_ = &gate;
  backend_ = &backend;
  on_stall_ = std::move(on_stall);
  timeout_ = to_ns(config.timeout_s);
  pet_systemd_ = interval.count() > 0;
  last_count_ = heartbeat.read().count;
  last_advance_ = Clock::now();
  stall_ = {};
  stalled_.store(false, std::memory_order_relaxed);
  pings_.store(0, std::memory_order_relaxed);
  stop_requested_ = false;
  thread_ = std::thread([this] { run(); });
  return SetupResult::success();
}

void HeartbeatMonitor::stop() {
  if (!thread_.joinable()) return;
  {
    const std::lock_guard lock(mutex_);
    stop_requested_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

std::optional<StallInfo> HeartbeatMonitor::stall() const noexcept {
  if (!stalled()) return std::nullopt;
  return stall_;
}

void HeartbeatMonitor::run() {
  std::unique_lock lock(mutex_);
  auto next = Clock::now();
  for (;;) {
    next += poll_;
    if (wake_.wait_until(lock, next, [this] { return stop_requested_; })) break;
    const auto now = Clock::now();
    // After a long preemption of this thread, poll on from now instead of catching up.
    if (now - next > poll_) next = now;
    // Unlocked: stop() must not wait for an on_stall callback, nor the poll for stop().
    lock.unlock();
    poll(now);
    lock.lock();
  }
}

void HeartbeatMonitor::poll(Clock::time_point now) {
  const Beat beat = heartbeat_->read();
  if (beat.count != last_count_) {
    last_count_ = beat.count;
    last_advance_ = now;
    if (pet_systemd_ && !stalled() && systemd::notify_watchdog()) {
      pings_.fetch_add(1, std::memory_order_relaxed);
    }
    return;
  }
  if (beat.count == 0 || stalled() || now - last_advance_ < timeout_) return;
  gate_->revoke(*backend_);
  stall_.detected_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(now.time_since_epoch()).count();
  stall_.silent_s = std::chrono::duration<double>(now - last_advance_).count();
  stall_.last_count = beat.count;
  stall_.last_beat_ns = beat.t_ns;
  stalled_.store(true, std::memory_order_release);
  if (on_stall_) on_stall_(stall_);
}

}  // namespace rig::safety
