#pragma once
// CiA 402 (IEC 61800-7-201) drive profile: the power drive state machine read from the
// statusword (0x6041), the controlword (0x6040) commands that move it, modes of operation, and
// the object indices rigd uses. Both ends use it: the master decodes states and picks commands,
// the simulated drive decodes commands and reports states. Pure functions, RT-safe.

#include <cstdint>

namespace rig::canopen::cia402 {

// Object dictionary indices.
namespace od {
inline constexpr std::uint16_t kDeviceType = 0x1000;
inline constexpr std::uint16_t kErrorRegister = 0x1001;
inline constexpr std::uint16_t kCommunicationCycle = 0x1006;  // UNSIGNED32, us (SYNC period)
inline constexpr std::uint16_t kConsumerHeartbeat = 0x1016;
inline constexpr std::uint16_t kProducerHeartbeat = 0x1017;  // UNSIGNED16, ms
inline constexpr std::uint16_t kRpdoCommunication = 0x1400;  // + PDO number - 1
inline constexpr std::uint16_t kRpdoMapping = 0x1600;
inline constexpr std::uint16_t kTpdoCommunication = 0x1800;
inline constexpr std::uint16_t kTpdoMapping = 0x1A00;
inline constexpr std::uint16_t kErrorCode = 0x603F;
inline constexpr std::uint16_t kControlword = 0x6040;              // UNSIGNED16
inline constexpr std::uint16_t kStatusword = 0x6041;               // UNSIGNED16
inline constexpr std::uint16_t kModesOfOperation = 0x6060;         // INTEGER8
inline constexpr std::uint16_t kModesOfOperationDisplay = 0x6061;  // INTEGER8
inline constexpr std::uint16_t kPositionActual = 0x6064;           // INTEGER32, counts
inline constexpr std::uint16_t kVelocityActual = 0x606C;           // INTEGER32
inline constexpr std::uint16_t kTargetVelocity = 0x60FF;           // INTEGER32
}  // namespace od

// PDO communication parameter sub-indices and values (CiA 301 §7.5.2.35).
namespace pdo_comm {
inline constexpr std::uint8_t kCobId = 1;
inline constexpr std::uint8_t kTransmissionType = 2;
inline constexpr std::uint32_t kInvalid = 0x80000000u;  // COB-ID bit 31: PDO does not exist
inline constexpr std::uint8_t kSynchronousEverySync = 1;
inline constexpr std::uint8_t kEventDriven = 0xFF;
}  // namespace pdo_comm

// A mapping entry of objects 0x1600.. / 0x1A00..: index, sub-index and length in bits.
constexpr std::uint32_t mapping_entry(std::uint16_t index, std::uint8_t sub,
                                      std::uint8_t bits) noexcept {
  return (static_cast<std::uint32_t>(index) << 16) | (static_cast<std::uint32_t>(sub) << 8) | bits;
}

enum class State : std::uint8_t {
  not_ready_to_switch_on,
  switch_on_disabled,
  ready_to_switch_on,
  switched_on,
  operation_enabled,
  quick_stop_active,
  fault_reaction_active,
  fault,
  unknown,  // a bit pattern the profile does not define
};

// Statusword bits.
namespace sw {
inline constexpr std::uint16_t kReadyToSwitchOn = 0x0001;
inline constexpr std::uint16_t kSwitchedOn = 0x0002;
inline constexpr std::uint16_t kOperationEnabled = 0x0004;
inline constexpr std::uint16_t kFault = 0x0008;
inline constexpr std::uint16_t kVoltageEnabled = 0x0010;
inline constexpr std::uint16_t kQuickStop = 0x0020;  // active low: 0 = quick stop in progress
inline constexpr std::uint16_t kSwitchOnDisabled = 0x0040;
inline constexpr std::uint16_t kWarning = 0x0080;
inline constexpr std::uint16_t kRemote = 0x0200;
inline constexpr std::uint16_t kTargetReached = 0x0400;
}  // namespace sw

// Controlword commands (bits 0 switch on, 1 enable voltage, 2 quick stop (active low),
// 3 enable operation, 7 fault reset).
namespace cw {
inline constexpr std::uint16_t kShutdown = 0x0006;
inline constexpr std::uint16_t kSwitchOn = 0x0007;
inline constexpr std::uint16_t kDisableOperation = 0x0007;
inline constexpr std::uint16_t kEnableOperation = 0x000F;
inline constexpr std::uint16_t kDisableVoltage = 0x0000;
inline constexpr std::uint16_t kQuickStop = 0x0002;
inline constexpr std::uint16_t kFaultReset = 0x0080;  // acts on the rising edge of bit 7
}  // namespace cw

// The state of the statusword, by the profile's masks: 0x4F for the states that ignore bit 5
// (not ready, switch on disabled, fault reaction active, fault), 0x6F for the others.
[[nodiscard]] State decode_statusword(std::uint16_t statusword) noexcept;
// The canonical statusword bits of a state (bits 0-3, 5, 6; voltage-enabled and the
// manufacturer bits are the drive's to add). For the simulated drive and tests.
[[nodiscard]] std::uint16_t statusword_bits(State state) noexcept;
[[nodiscard]] const char* state_name(State state) noexcept;

// The command a controlword carries, as the drive decodes it (bits 7, 3..0). fault_reset is
// reported while bit 7 is set; the drive acts on its rising edge only.
enum class Command : std::uint8_t {
  disable_voltage,
  quick_stop,
  shutdown,
  switch_on,  // also "disable operation" from operation enabled
  enable_operation,
  fault_reset,
};
[[nodiscard]] Command decode_controlword(std::uint16_t controlword) noexcept;

enum class Mode : std::int8_t {
  profile_velocity = 3,
  cyclic_synchronous_velocity = 9,
};

// What the master wants of the drive this cycle.
enum class Goal : std::uint8_t {
  enabled,   // walk up to operation enabled and stay
  stopped,   // quick stop (from operation enabled) and hold, or drop to switch on disabled
  disabled,  // disable voltage
};

// The controlword the master sends to move the drive from `state` towards `goal`.
// fault_reset: the operator asked for a reset this cycle; only then does a drive in Fault get
// the reset bit (the caller pulses it once so that the drive sees one rising edge).
[[nodiscard]] std::uint16_t master_controlword(State state, Goal goal, bool fault_reset) noexcept;

}  // namespace rig::canopen::cia402
