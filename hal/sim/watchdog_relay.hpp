#pragma once
// The station's external watchdog relay: it holds the hydraulics enabled only while the loop's
// watchdog output keeps toggling. If the output has not changed for timeout_s, the relay drops
// and the HPU is unloaded whatever the loop commands, until the output moves again.
//
// Fail-safe like a safety relay's pulse input: the relay starts de-energised and first picks up
// on a change of the toggle, so a loop that never toggles never gets pressure.

#include <limits>

#include "rig/config.hpp"

namespace rig::sim {

class WatchdogRelay {
 public:
  // timeout_s <= 0: no relay fitted (always energised).
  explicit WatchdogRelay(double timeout_s) noexcept : timeout_s_(timeout_s) {}

  // RT. The toggle output as last written; `written_at_s` is when that write happened (the sim
  // learns of it at the next read, so the caller passes the previous read's time).
  void observe(bool toggle, double written_at_s) noexcept {
    if (toggle != last_) {
      last_ = toggle;
      last_change_s_ = written_at_s;
    }
  }
  // RT. Whether the relay holds the hydraulics enabled at time t_s.
  [[nodiscard]] bool energised(double t_s) const noexcept {
    return timeout_s_ <= 0.0 || t_s - last_change_s_ < timeout_s_;
  }
  [[nodiscard]] bool fitted() const noexcept { return timeout_s_ > 0.0; }

 private:
  double timeout_s_;
  bool last_ = false;  // StationOutputs' default
  double last_change_s_ = -std::numeric_limits<double>::infinity();
};

// Keys of hal.sim.watchdog_relay: timeout_s (> 0). Calls r.done().
double read_watchdog_relay_timeout_s(config::Reader& r);

}  // namespace rig::sim
