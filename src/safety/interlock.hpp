#pragma once
// The fault latch: every condition that must end in FAULT (an interlock-grade limit, an invalid
// feedback, a non-finite or failed controller step, overruns, HAL errors, the e-stop chain, an
// RT stall) trips it. The latch keeps the first trip (the cause; later trips are consequences)
// and stays set until reset(): like LinuxCNC's estop_latch, a fault never clears itself.

#include <array>
#include <cstdint>
#include <string_view>

#include "rig/signals.hpp"
#include "safety/action.hpp"
#include "safety/quantity.hpp"

namespace rig::safety {

enum class FaultCode : std::uint8_t {
  none = 0,
  limit,               // a limit detector with action interlock or power_off (see Trip::quantity)
  invalid_feedback,    // a signal the active controller uses is invalid
  non_finite_command,  // the controller produced NaN or infinity
  controller_error,    // the controller's step reported an error
  overruns,            // too many consecutive deadline overruns
  overrun_budget,      // too many deadline overruns within one second
  hal_read,
  hal_write,
  operator_abort,  // a second SIGINT/SIGTERM, or an abort request
  estop_open,      // the external e-stop chain opened
  rt_stall,        // the RT heartbeat stopped: the non-RT watchdog drove the outputs safe
};

// A sentence for people ("force limit") and the identifier for files ("force_limit").
[[nodiscard]] std::string_view describe(FaultCode code) noexcept;
[[nodiscard]] std::string_view code_name(FaultCode code) noexcept;

struct Trip {
  FaultCode code = FaultCode::none;
  std::uint8_t channel = 0;
  double t_s = 0.0;
  double value = 0.0;                   // the offending value (NaN for non-finite commands)
  double limit = 0.0;                   // the limit it crossed (0 where none applies)
  Quantity quantity = Quantity::force;  // for FaultCode::limit and invalid_feedback
  Action action = Action::interlock;    // interlock or power_off
};

class Interlock {
 public:
  // RT. Latches the first trip; later calls while faulted are ignored.
  void trip(const Trip& t) noexcept {
    if (!faulted()) first_ = t;
  }
  [[nodiscard]] bool faulted() const noexcept { return first_.code != FaultCode::none; }
  [[nodiscard]] const Trip& first_trip() const noexcept { return first_; }
  // Non-RT: an operator reset. The caller checks that the cause is gone first.
  void reset() noexcept { first_ = {}; }

 private:
  Trip first_;
};

}  // namespace rig::safety
