#include "canopen/cia402.hpp"

namespace rig::canopen::cia402 {
namespace {
constexpr std::uint16_t kMaskShort = 0x004F;  // bits 0-3, 6
constexpr std::uint16_t kMaskLong = 0x006F;   // bits 0-3, 5, 6
}  // namespace

State decode_statusword(std::uint16_t s) noexcept {
  switch (s & kMaskShort) {
    case 0x0000:
      return State::not_ready_to_switch_on;
    case 0x0040:
      return State::switch_on_disabled;
    case 0x000F:
      return State::fault_reaction_active;
    case 0x0008:
      return State::fault;
    default:
      break;
  }
  switch (s & kMaskLong) {
    case 0x0021:
      return State::ready_to_switch_on;
    case 0x0023:
      return State::switched_on;
    case 0x0027:
      return State::operation_enabled;
    case 0x0007:
      return State::quick_stop_active;
    default:
      return State::unknown;
  }
}

std::uint16_t statusword_bits(State state) noexcept {
  switch (state) {
    case State::not_ready_to_switch_on:
      return 0x0000;
    case State::switch_on_disabled:
      return 0x0040;
    case State::ready_to_switch_on:
      return 0x0021;
    case State::switched_on:
      return 0x0023;
    case State::operation_enabled:
      return 0x0027;
    case State::quick_stop_active:
      return 0x0007;
    case State::fault_reaction_active:
      return 0x000F;
    case State::fault:
      return 0x0008;
    case State::unknown:
      break;
  }
  return 0x0000;
}

const char* state_name(State state) noexcept {
  switch (state) {
    case State::not_ready_to_switch_on:
      return "not ready to switch on";
    case State::switch_on_disabled:
      return "switch on disabled";
    case State::ready_to_switch_on:
      return "ready to switch on";
    case State::switched_on:
      return "switched on";
    case State::operation_enabled:
      return "operation enabled";
    case State::quick_stop_active:
      return "quick stop active";
    case State::fault_reaction_active:
      return "fault reaction active";
    case State::fault:
      return "fault";
    case State::unknown:
      break;
  }
  return "unknown";
}

Command decode_controlword(std::uint16_t c) noexcept {
  // Priority as in the profile's command table: fault reset, then disable voltage (bit 1 = 0),
  // then quick stop (bit 2 = 0), then the enable bits.
  if (c & cw::kFaultReset) return Command::fault_reset;
  if ((c & 0x0002) == 0) return Command::disable_voltage;
  if ((c & 0x0004) == 0) return Command::quick_stop;
  if ((c & 0x0001) == 0) return Command::shutdown;
  if ((c & 0x0008) == 0) return Command::switch_on;
  return Command::enable_operation;
}

std::uint16_t master_controlword(State state, Goal goal, bool fault_reset) noexcept {
  if (state == State::fault) return fault_reset ? cw::kFaultReset : cw::kDisableVoltage;
  if (state == State::fault_reaction_active) return cw::kDisableVoltage;
  switch (goal) {
    case Goal::disabled:
      return cw::kDisableVoltage;
    case Goal::stopped:
      // From operation enabled this decelerates on the quick-stop ramp (transition 11); from
      // ready/switched on it drops to switch on disabled (7, 10); elsewhere it holds.
      return cw::kQuickStop;
    case Goal::enabled:
      break;
  }
  switch (state) {
    case State::switch_on_disabled:
      return cw::kShutdown;  // transition 2
    case State::ready_to_switch_on:
      return cw::kSwitchOn;  // 3
    case State::switched_on:
    case State::operation_enabled:
      return cw::kEnableOperation;  // 4, then hold
    case State::quick_stop_active:
      // Back through switch on disabled (12) rather than 16, which drives need not support.
      return cw::kDisableVoltage;
    default:
      return cw::kDisableVoltage;  // not ready: the drive leaves it on its own
  }
}

}  // namespace rig::canopen::cia402
