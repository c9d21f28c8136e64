#pragma once
// Where the loop's time comes from. MonotonicClock sleeps to absolute CLOCK_MONOTONIC deadlines
// with clock_nanosleep (no drift: each deadline is start + k * period, not "now + period").
// VirtualClock lock-steps the simulation: "sleeping" jumps virtual time to the deadline, so the
// same loop code runs as fast as the CPU allows and is deterministic for a given seed.

#include <cstdint>

namespace rig::rt {

class Clock {
 public:
  virtual ~Clock() = default;
  // RT. Current time, ns.
  [[nodiscard]] virtual std::int64_t now_ns() noexcept = 0;
  // RT. Returns at (or after) the absolute deadline.
  virtual void sleep_until(std::int64_t deadline_ns) noexcept = 0;
  [[nodiscard]] virtual bool is_virtual() const noexcept = 0;
};

class MonotonicClock final : public Clock {
 public:
  std::int64_t now_ns() noexcept override;
  void sleep_until(std::int64_t deadline_ns) noexcept override;
  bool is_virtual() const noexcept override { return false; }
};

class VirtualClock final : public Clock {
 public:
  std::int64_t now_ns() noexcept override { return now_ns_; }
  void sleep_until(std::int64_t deadline_ns) noexcept override {
    if (deadline_ns > now_ns_) now_ns_ = deadline_ns;
  }
  bool is_virtual() const noexcept override { return true; }

 private:
  std::int64_t now_ns_ = 0;
};

// RT. CLOCK_MONOTONIC in ns, also used to time the compute part of a virtual-time cycle.
std::int64_t monotonic_ns() noexcept;

}  // namespace rig::rt
