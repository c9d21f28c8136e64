#pragma once
// The station state machine (MTS 793's station states, LinuxCNC's estop_latch):
//
//   SAFE --hydraulics_low--> HYDRAULICS_LOW --hydraulics_high--> HYDRAULICS_HIGH --start-->
//   RUNNING --stop (or the test's end)--> STOPPING --reference reached its target-->
//   HYDRAULICS_HIGH --hydraulics_low--> HYDRAULICS_LOW --hydraulics_off--> SAFE
//
// plus FAULT, entered from any state by an interlock or power-off action: outputs safe, latched.
// Only `reset` leaves FAULT, only when every trip condition has cleared, and only to SAFE --
// never straight back into a pressurised or running state. hold/resume freeze and release the
// reference inside RUNNING. hydraulics_off is always accepted outside FAULT (the operator may
// always depressurise), hydraulics_low steps HIGH down to LOW.
//
// The machine is a pure function of (state, command, conditions): allocation-free, so the RT
// cycle applies commands itself, and tests drive it without a loop.

#include <cstdint>
#include <string_view>

#include "rig/signals.hpp"

namespace rig::safety {

enum class StationState : std::uint8_t {
  safe = 0,
  hydraulics_low,
  hydraulics_high,
  running,
  stopping,
  fault,
};

enum class Command : std::uint8_t {
  hydraulics_off,
  hydraulics_low,
  hydraulics_high,
  start,
  hold,
  resume,
  stop,
  reset,
};

[[nodiscard]] std::string_view name(StationState s) noexcept;  // "SAFE", "HYDRAULICS_LOW", ...
[[nodiscard]] std::string_view name(Command c) noexcept;       // "hydraulics_low", "start", ...

// The hydraulic power each state commands.
[[nodiscard]] Hydraulics hydraulics_of(StationState s) noexcept;
// True in the states where the controller closes the loop (hydraulics on and not faulted).
[[nodiscard]] bool loop_closed(StationState s) noexcept;

// What the supervisor knows when a command arrives.
struct Conditions {
  bool estop_closed = true;
  bool feedbacks_valid = true;        // every signal an active controller uses is valid
  bool trip_conditions_clear = true;  // no detector is outside its limits, no watchdog tripped
  bool held = false;                  // the reference is frozen (RUNNING only)
};

struct Decision {
  bool accepted = false;
  StationState next = StationState::safe;
  std::string_view reason;  // why it was refused (a static string), empty when accepted
};

// The transition `command` asks for from `state`, or the reason it is refused.
[[nodiscard]] Decision decide(StationState state, Command command, const Conditions& c) noexcept;

}  // namespace rig::safety
