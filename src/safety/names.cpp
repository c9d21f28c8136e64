// Identifiers and sentences of the safety vocabulary. Kept in one file so a new enumerator
// meets all its names in one place (the switches have no default: -Wswitch flags a missing one).

#include "safety/event.hpp"

namespace rig::safety {

std::string_view describe(FaultCode code) noexcept {
  switch (code) {
    case FaultCode::none:
      return "none";
    case FaultCode::limit:
      return "limit exceeded";
    case FaultCode::invalid_feedback:
      return "invalid feedback used by the controller";
    case FaultCode::non_finite_command:
      return "non-finite controller output";
    case FaultCode::controller_error:
      return "controller step failed";
    case FaultCode::overruns:
      return "consecutive deadline overruns";
    case FaultCode::overrun_budget:
      return "deadline overrun budget per second exceeded";
    case FaultCode::hal_read:
      return "HAL read failed";
    case FaultCode::hal_write:
      return "HAL write failed";
    case FaultCode::operator_abort:
      return "aborted by the operator";
    case FaultCode::estop_open:
      return "e-stop chain open";
    case FaultCode::rt_stall:
      return "real-time loop stalled (heartbeat watchdog)";
  }
  return "unknown";
}

std::string_view code_name(FaultCode code) noexcept {
  switch (code) {
    case FaultCode::none:
      return "none";
    case FaultCode::limit:
      return "limit";
    case FaultCode::invalid_feedback:
      return "invalid_feedback";
    case FaultCode::non_finite_command:
      return "non_finite_command";
    case FaultCode::controller_error:
      return "controller_error";
    case FaultCode::overruns:
      return "overruns";
    case FaultCode::overrun_budget:
      return "overrun_budget";
    case FaultCode::hal_read:
      return "hal_read";
    case FaultCode::hal_write:
      return "hal_write";
    case FaultCode::operator_abort:
      return "operator_abort";
    case FaultCode::estop_open:
      return "estop_open";
    case FaultCode::rt_stall:
      return "rt_stall";
  }
  return "unknown";
}

std::string_view name(Action a) noexcept {
  switch (a) {
    case Action::none:
      return "none";
    case Action::indicate:
      return "indicate";
    case Action::hold:
      return "hold";
    case Action::stop:
      return "stop";
    case Action::interlock:
      return "interlock";
    case Action::power_off:
      return "power_off";
  }
  return "unknown";
}

std::string_view limit_key(Quantity q) noexcept {
  switch (q) {
    case Quantity::force:
      return "force_N";
    case Quantity::position:
      return "position_m";
    case Quantity::pressure_a:
      return "pressure_a_Pa";
    case Quantity::pressure_b:
      return "pressure_b_Pa";
    case Quantity::supply:
      return "supply_Pa";
    case Quantity::return_line:
      return "return_Pa";
    case Quantity::far_end_position:
      return "far_end_position_m";
    case Quantity::velocity:
      return "velocity_mps";
    case Quantity::tracking_error:
      return "tracking_error";
    case Quantity::valve_command:
      return "valve_V";
    case Quantity::drive_speed:
      return "drive_speed_radps";
    case Quantity::count:
      break;
  }
  return "unknown";
}

std::string_view name(Quantity q) noexcept {
  switch (q) {
    case Quantity::force:
      return "force";
    case Quantity::position:
      return "position";
    case Quantity::pressure_a:
      return "pressure_a";
    case Quantity::pressure_b:
      return "pressure_b";
    case Quantity::supply:
      return "supply";
    case Quantity::return_line:
      return "return_line";
    case Quantity::far_end_position:
      return "far_end_position";
    case Quantity::velocity:
      return "velocity";
    case Quantity::tracking_error:
      return "tracking_error";
    case Quantity::valve_command:
      return "valve_command";
    case Quantity::drive_speed:
      return "drive_speed";
    case Quantity::count:
      break;
  }
  return "unknown";
}

std::string_view name(Fault f) noexcept {
  switch (f) {
    case Fault::none:
      return "none";
    case Fault::below_range:
      return "below_range";
    case Fault::above_range:
      return "above_range";
    case Fault::saturated:
      return "saturated";
    case Fault::stale:
      return "stale";
    case Fault::non_finite:
      return "non_finite";
    case Fault::missing:
      return "missing";
    case Fault::stuck:
      return "stuck";
    case Fault::implausible_rate:
      return "implausible_rate";
    case Fault::disagrees:
      return "disagrees";
  }
  return "unknown";
}

std::string_view name(StationState s) noexcept {
  switch (s) {
    case StationState::safe:
      return "SAFE";
    case StationState::hydraulics_low:
      return "HYDRAULICS_LOW";
    case StationState::hydraulics_high:
      return "HYDRAULICS_HIGH";
    case StationState::running:
      return "RUNNING";
    case StationState::stopping:
      return "STOPPING";
    case StationState::fault:
      return "FAULT";
  }
  return "unknown";
}

std::string_view name(Command c) noexcept {
  switch (c) {
    case Command::hydraulics_off:
      return "hydraulics_off";
    case Command::hydraulics_low:
      return "hydraulics_low";
    case Command::hydraulics_high:
      return "hydraulics_high";
    case Command::start:
      return "start";
    case Command::hold:
      return "hold";
    case Command::resume:
      return "resume";
    case Command::stop:
      return "stop";
    case Command::reset:
      return "reset";
  }
  return "unknown";
}

std::string_view name(EventKind k) noexcept {
  switch (k) {
    case EventKind::limit_tripped:
      return "limit_tripped";
    case EventKind::limit_rearmed:
      return "limit_rearmed";
    case EventKind::signal_invalid:
      return "signal_invalid";
    case EventKind::signal_valid:
      return "signal_valid";
    case EventKind::fault_latched:
      return "fault_latched";
    case EventKind::state_changed:
      return "state_changed";
    case EventKind::command_accepted:
      return "command_accepted";
    case EventKind::command_refused:
      return "command_refused";
  }
  return "unknown";
}

}  // namespace rig::safety
