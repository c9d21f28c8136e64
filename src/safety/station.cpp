#include "safety/station.hpp"

namespace rig::safety {

Hydraulics hydraulics_of(StationState s) noexcept {
  switch (s) {
    case StationState::hydraulics_low:
      return Hydraulics::low;
    case StationState::hydraulics_high:
    case StationState::running:
    case StationState::stopping:
      return Hydraulics::high;
    case StationState::safe:
    case StationState::fault:
      break;
  }
  return Hydraulics::off;
}

bool loop_closed(StationState s) noexcept {
  return hydraulics_of(s) != Hydraulics::off;
}

namespace {

Decision accept(StationState next) noexcept {
  return {true, next, {}};
}
Decision refuse(StationState state, std::string_view why) noexcept {
  return {false, state, why};
}

// Pressurising needs what MTS 793 asks for: the e-stop chain closed and every feedback the
// controllers close the loop on valid (hydraulics on an open loop would drive the piston into its
// end stop).
Decision pressurise(StationState state, StationState next, const Conditions& c) noexcept {
  if (!c.estop_closed) return refuse(state, "the e-stop chain is open");
  if (!c.feedbacks_valid) return refuse(state, "a feedback the controller uses is invalid");
  if (!c.trip_conditions_clear) return refuse(state, "a trip condition is still present");
  return accept(next);
}

}  // namespace

Decision decide(StationState state, Command command, const Conditions& c) noexcept {
  if (state == StationState::fault) {
    if (command != Command::reset) return refuse(state, "the station is faulted: reset first");
    if (!c.estop_closed) return refuse(state, "the e-stop chain is open");
    if (!c.trip_conditions_clear) return refuse(state, "a trip condition is still present");
    return accept(StationState::safe);
  }
  switch (command) {
    case Command::reset:
      return refuse(state, "nothing to reset: the station is not faulted");
    case Command::hydraulics_off:
      return accept(StationState::safe);
    case Command::hydraulics_low:
      if (state == StationState::safe || state == StationState::hydraulics_high) {
        return pressurise(state, StationState::hydraulics_low, c);
      }
      if (state == StationState::hydraulics_low) return refuse(state, "hydraulics are already low");
      return refuse(state, "stop the test before lowering the pressure");
    case Command::hydraulics_high:
      if (state == StationState::hydraulics_low) {
        return pressurise(state, StationState::hydraulics_high, c);
      }
      if (state == StationState::safe) return refuse(state, "switch hydraulics to low first");
      return refuse(state, "hydraulics are already high");
    case Command::start:
      if (state != StationState::hydraulics_high) return refuse(state, "hydraulics must be high");
      if (!c.estop_closed) return refuse(state, "the e-stop chain is open");
      if (!c.feedbacks_valid) return refuse(state, "a feedback the controller uses is invalid");
      if (!c.trip_conditions_clear) return refuse(state, "a trip condition is still present");
      return accept(StationState::running);
    case Command::hold:
      if (state != StationState::running) return refuse(state, "no test is running");
      if (c.held) return refuse(state, "the test is already held");
      return accept(StationState::running);
    case Command::resume:
      if (state != StationState::running) return refuse(state, "no test is running");
      if (!c.held) return refuse(state, "the test is not held");
      return accept(StationState::running);
    case Command::stop:
      if (state == StationState::stopping) return refuse(state, "the test is already stopping");
      if (state != StationState::running) return refuse(state, "no test is running");
      return accept(StationState::stopping);
  }
  return refuse(state, "unknown command");
}

}  // namespace rig::safety
