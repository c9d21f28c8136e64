#pragma once
// Who may drive the HAL's outputs. The RT thread owns read()/write(); a non-RT watchdog (the
// heartbeat monitor) or a signal handler (the second SIGTERM) may revoke that ownership when
// the loop stalls, and from then on the outputs stay safe until restore().
//
// Protocol, with one seq_cst atomic<bool> revoked_:
//   RT writer:  if (revoked) { safe(); blocked }   write(cmd);   if (revoked) safe();
//   revoker:    revoked = true;   safe();
// Why the last thing the outputs see is always safe():
//   - the RT's pre-check reads true: it never writes, it drives safe itself;
//   - the post-check reads true: the RT re-drives safe after its own write, so whatever order
//     its write and the revoker's safe() took, a safe() comes last on both threads;
//   - the post-check reads false: in the single total order of seq_cst operations that load
//     precedes the revoker's store, so the write (sequenced before the load) finished before
//     the store and therefore before the revoker's safe() (sequenced after it). For a backend
//     whose outputs are atomics (the sim, the test doubles) this is exactly the C++ guarantee:
//     write's stores, the post-check, the revoke store and safe's stores are one chain in the
//     seq_cst order; for hardware it is the same chain, each write()/safe() being syscalls that
//     completed (ioctl returned, CAN frame queued) before the next statement ran.
// A revoke that lands while the RT is inside write() is the case the watchdog exists for (the
// loop stalled in the driver): the revoker's safe() goes out at once, and if the stuck write
// ever completes, the post-check puts safe() back right after it -- the stale command is on
// the outputs only between that write returning and the next instruction (no sleep, no lock).
// Backend::safe() is contracted to be race-free against a concurrent write() (backend.hpp).
//
// revoke() is async-signal-safe: one lock-free atomic store and Backend::safe(), which the HAL
// contract makes async-signal-safe.

#include <atomic>
#include <cstdint>

#include "rig/hal/backend.hpp"
#include "rig/signals.hpp"
#include "safety/interlock.hpp"

namespace rig::safety {

enum class GatedWrite : std::uint8_t {
  written,  // the command reached the HAL and the gate was open before and after
  failed,   // the gate was open but hal.write() reported an error
  blocked,  // the gate was revoked (before or during the write): the outputs are safe now
};

class OutputGate {
  static_assert(std::atomic<bool>::is_always_lock_free &&
                    std::atomic<FaultCode>::is_always_lock_free,
                "revoke() is called from signal handlers: flag and reason must be lock-free");

 public:
  // RT thread only. Writes `command` unless the gate is revoked; see the protocol above. A
  // revocation takes precedence over a write error (the outputs are safe either way).
  [[nodiscard]] GatedWrite write_through(hal::Backend& hal, const CommandSet& command) noexcept {
    if (revoked()) {
      hal.safe();
      return GatedWrite::blocked;
    }
    const StepStatus status = hal.write(command);
    if (revoked()) {
      hal.safe();
      return GatedWrite::blocked;
    }
    return status == StepStatus::ok ? GatedWrite::written : GatedWrite::failed;
  }

  // Any thread, signal handlers included. Takes the outputs away from the RT thread and drives
  // them safe. Idempotent.
  // `why` is the fault the RT side latches when it finds the gate revoked (the heartbeat
  // monitor's rt_stall, the second signal's operator_abort); it is stored before the flag, so
  // whoever sees the flag sees the reason.
  void revoke(hal::Backend& hal, FaultCode why = FaultCode::rt_stall) noexcept {
    reason_.store(why, std::memory_order_seq_cst);
    revoked_.store(true, std::memory_order_seq_cst);
    hal.safe();
  }

  // Any thread, signal handlers included.
  [[nodiscard]] bool revoked() const noexcept { return revoked_.load(std::memory_order_seq_cst); }
  [[nodiscard]] FaultCode reason() const noexcept {
    return reason_.load(std::memory_order_seq_cst);
  }

  // Non-RT. Hands the outputs back to the RT thread. Call only once the RT side has
  // acknowledged the fault (the supervisor latched rt_stall and is in FAULT, so its next
  // writes are the safe commands of FAULT) and an operator reset was accepted; restoring while
  // the loop is still stalled or still commanding the pre-stall output would undo the watchdog.
  void restore() noexcept { revoked_.store(false, std::memory_order_seq_cst); }

 private:
  std::atomic<bool> revoked_{false};
  std::atomic<FaultCode> reason_{FaultCode::rt_stall};
};

}  // namespace rig::safety
