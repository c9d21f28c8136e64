#pragma once
// The RT loop's sign of life: the RT thread beat()s once per cycle, the heartbeat monitor (a
// non-RT thread) watches the count advance. On its own cache line so that the monitor's reads
// never share a line with the RT thread's other hot data.
//
// Memory ordering: beat() stores the time, then the count with release; read() loads the
// count with acquire, then the time. The time read is therefore that beat's or a later one's
// (never an earlier one): a monitor that sees the count stop also sees the last beat's time.
// Only the RT thread writes, so the count is a plain load + store, not a read-modify-write.

#include <atomic>
#include <cstdint>

#include "telemetry/spsc_ring.hpp"

namespace rig::safety {

struct Beat {
  std::uint64_t count = 0;  // beats so far; 0 = the loop has not started beating
  std::int64_t t_ns = 0;    // CLOCK_MONOTONIC time the RT thread passed with the latest beat
};

class alignas(telemetry::kCacheLineBytes) Heartbeat {
  static_assert(std::atomic<std::uint64_t>::is_always_lock_free &&
                std::atomic<std::int64_t>::is_always_lock_free);

 public:
  // RT thread only, once per cycle.
  void beat(std::int64_t now_ns) noexcept {
    t_ns_.store(now_ns, std::memory_order_relaxed);
    count_.store(count_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
  }

  // Any thread.
  [[nodiscard]] Beat read() const noexcept {
    Beat b;
    b.count = count_.load(std::memory_order_acquire);
    b.t_ns = t_ns_.load(std::memory_order_relaxed);
    return b;
  }

 private:
  std::atomic<std::uint64_t> count_{0};
  std::atomic<std::int64_t> t_ns_{0};
};

}  // namespace rig::safety
