#pragma once
// The RT-stall watchdog: a non-RT thread that polls the RT loop's Heartbeat.
//
// Each poll: if the heartbeat advanced since the previous poll, the systemd watchdog is petted
// (when systemd enabled it for this process) -- so WATCHDOG=1 only ever leaves while the RT loop
// is alive, and a stalled loop gets the service restarted by systemd. If the heartbeat has not
// advanced for timeout_s (CLOCK_MONOTONIC) and the loop has beaten at least once, the monitor
// revokes the OutputGate (which drives the HAL safe, see output_gate.hpp), latches the stall
// (time, last beat) and stops petting systemd for good. Before the first beat nothing trips:
// configuring the rig may take longer than the timeout (systemd's own WatchdogSec still bounds
// that, so start beating within it).
//
// A poll that itself runs late (a noisy machine) cannot trip falsely: a stall is "no advance
// between two polls that are timeout_s apart", so a late monitor just sees the advance.
//
// YAML (the `watchdog` map):
//   watchdog:
//     heartbeat_timeout_s: 0.1   # RT silence that counts as a stall
//     poll_s: 0.025              # default heartbeat_timeout_s / 4; at most half the timeout

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

#include "rig/config.hpp"
#include "rig/hal/backend.hpp"
#include "rig/status.hpp"
#include "safety/heartbeat.hpp"
#include "safety/output_gate.hpp"

namespace rig::safety {

struct MonitorConfig {
  double timeout_s = 0.1;
  double poll_s = 0.0;  // 0 = timeout_s / 4
  [[nodiscard]] double poll_period_s() const noexcept {
    return poll_s > 0.0 ? poll_s : timeout_s / 4.0;
  }
};

// Non-RT. `r` is the watchdog map; calls r.done().
MonitorConfig read_monitor_config(config::Reader& r);

struct StallInfo {
  std::int64_t detected_ns = 0;   // CLOCK_MONOTONIC time the monitor revoked the gate
  double silent_s = 0.0;          // how long it had seen no advance by then
  std::uint64_t last_count = 0;   // the heartbeat count that stopped advancing
  std::int64_t last_beat_ns = 0;  // the time the RT thread passed with that beat
};

class HeartbeatMonitor {
 public:
  // Runs on the monitor thread, once, right after the gate was revoked (e.g. to log).
  using StallCallback = std::function<void(const StallInfo&)>;

  HeartbeatMonitor() = default;
  ~HeartbeatMonitor();
  HeartbeatMonitor(const HeartbeatMonitor&) = delete;
  HeartbeatMonitor& operator=(const HeartbeatMonitor&) = delete;

  // Non-RT. Starts the thread; the referenced objects must outlive stop(). Fails when already
  // running, for a non-positive timeout, or when systemd's WatchdogSec is shorter than two polls
  // (it could not be petted in time).
  SetupResult start(Heartbeat& heartbeat, OutputGate& gate, hal::Backend& backend,
                    const MonitorConfig& config, StallCallback on_stall = {});
  // Non-RT. Joins the thread (within one poll). Idempotent. A latched stall stays readable.
  void stop();

  // Any thread.
  [[nodiscard]] bool stalled() const noexcept { return stalled_.load(std::memory_order_acquire); }
  [[nodiscard]] std::optional<StallInfo> stall() const noexcept;
  [[nodiscard]] bool petting_systemd() const noexcept { return pet_systemd_; }
  [[nodiscard]] std::uint64_t watchdog_pings() const noexcept {
    return pings_.load(std::memory_order_relaxed);
  }
  [[nodiscard]] bool running() const noexcept { return thread_.joinable(); }

 private:
  void run();
  void poll(std::chrono::steady_clock::time_point now);

  Heartbeat* heartbeat_ = nullptr;
  OutputGate* gate_ = nullptr;
  hal::Backend* backend_ = nullptr;
  StallCallback on_stall_;
  std::chrono::nanoseconds timeout_{0};
  std::chrono::nanoseconds poll_{0};
  bool pet_systemd_ = false;

  // Monitor thread only.
  std::uint64_t last_count_ = 0;
  std::chrono::steady_clock::time_point last_advance_;

  // Written once by the monitor thread before stalled_ is released.
  StallInfo stall_;
  std::atomic<bool> stalled_{false};
  std::atomic<std::uint64_t> pings_{0};

  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_requested_ = false;  // guarded by mutex_
  std::thread thread_;
};

}  // namespace rig::safety
