#pragma once
// The master's side of one CiA 402 servo drive (issue 7). start() (non-RT) configures it over
// SDO: heartbeat producer, the PDO layout of canopen/profile.hpp, communication cycle, mode of
// operation (verified through 0x6061), then NMT start. Per cycle (RT): handle() each received
// frame, update() with the loop time (heartbeat consumer), then send_rpdo() with the target
// speed. The controlword comes from the CiA 402 state machine driver: shutdown -> switch on ->
// enable operation; a fault (drive Fault state, EMCY, heartbeat lost) latches until the
// operator calls request_fault_reset(), which also pulses the drive's fault-reset bit.
//
// Units are converted here and nowhere else: rad/s inside; rpm or counts/s on the wire
// (velocity_unit), counts of position actual per metre of piston travel.
//
// RPDOs and TPDOs are synchronous (transmission type 1): a TPDO read in cycle k answers the SYNC
// of cycle k-1, and an RPDO sent in cycle k is applied at the SYNC of cycle k+1.

#include <atomic>
#include <cstdint>

#include "canopen/can_bus.hpp"
#include "canopen/cia402.hpp"
#include "canopen/emcy.hpp"
#include "canopen/nmt.hpp"
#include "rig/status.hpp"
#include "socketcan/waiter.hpp"

namespace rig::socketcan {

enum class VelocityUnit : std::uint8_t { rpm, counts_per_s };

struct DriveConfig {
  canopen::NodeId node = 1;
  canopen::cia402::Mode mode = canopen::cia402::Mode::cyclic_synchronous_velocity;
  VelocityUnit velocity_unit = VelocityUnit::rpm;
  double counts_per_rev = 10000.0;       // velocity in counts/s: encoder counts per motor rev
  double position_counts_per_m = 1.0e6;  // position actual counts per metre of piston travel
  double heartbeat_timeout_s = 0.1;      // consumer: no heartbeat for this long -> fault
  std::uint16_t heartbeat_producer_ms = 20;
  bool sync = true;         // PDOs synchronous to the master's SYNC
  double period_s = 0.001;  // communication cycle period (0x1006)
  double sdo_timeout_s = 0.5;
  double boot_timeout_s = 2.0;  // NMT reset communication -> boot-up message
};

// Why the master holds the drive stopped.
enum class DriveFault : std::uint8_t {
  none,
  drive_fault,
  emergency,
  heartbeat_lost,
  not_operational
};
[[nodiscard]] const char* drive_fault_name(DriveFault f) noexcept;

class DriveMaster {
 public:
  DriveMaster(canopen::CanBus& bus, DriveConfig config);

  // Non-RT: the start-up sequence. Errors name the step and the SDO object/abort code.
  [[nodiscard]] SetupResult start(const Waiter& waiter);

  // RT. One received frame (the backend drains the bus and hands each frame to every drive).
  void handle(const canopen::CanFrame& frame) noexcept;
  // RT. Heartbeat consumer check against the loop time.
  void update(double t_s) noexcept;
  // RT. Sends the RPDO: controlword from the state machine driver, target speed (rad/s,
  // converted; non-finite -> 0). False when the bus refused the frame.
  [[nodiscard]] bool send_rpdo(double target_radps) noexcept;

  // Async-signal-safe: sends the prebuilt quick-stop RPDO (controlword 0x02, velocity 0) and
  // a SYNC, and keeps later cycles at quick stop.
  void quick_stop() noexcept;
  // Non-RT: disable voltage (RPDO + SYNC).
  void disable() noexcept;

  // Operator reset: clears the latched fault; a drive in Fault gets one fault-reset pulse.
  void request_fault_reset() noexcept;
  // Leaves quick stop (a new run after safe()).
  void resume() noexcept { stop_.store(false); }

  [[nodiscard]] canopen::NodeId node() const noexcept { return config_.node; }
  [[nodiscard]] canopen::cia402::State state() const noexcept { return state_; }
  [[nodiscard]] std::uint16_t statusword() const noexcept { return statusword_; }
  [[nodiscard]] std::uint16_t last_controlword() const noexcept { return controlword_; }
  [[nodiscard]] DriveFault fault() const noexcept { return fault_; }
  [[nodiscard]] const canopen::Emcy& last_emcy() const noexcept { return emcy_; }
  [[nodiscard]] bool has_position() const noexcept { return position_seen_; }
  [[nodiscard]] double position_m() const noexcept { return position_m_; }
  [[nodiscard]] double velocity_radps() const noexcept { return velocity_radps_; }
  // Number of TPDO2 (position) frames received so far (freshness for the backend).
  [[nodiscard]] std::uint64_t position_updates() const noexcept { return position_updates_; }
  [[nodiscard]] bool operation_enabled() const noexcept {
    return state_ == canopen::cia402::State::operation_enabled;
  }
  [[nodiscard]] const DriveConfig& config() const noexcept { return config_; }

  // Wire <-> SI, the one place units are converted.
  [[nodiscard]] std::int32_t velocity_to_wire(double radps) const noexcept;
  [[nodiscard]] double velocity_from_wire(std::int32_t v) const noexcept;

 private:
  [[nodiscard]] SetupResult configure(const Waiter& waiter);
  canopen::CanFrame rpdo(std::uint16_t controlword, std::int32_t velocity) const noexcept;
  void latch(DriveFault f) noexcept;

  canopen::CanBus& bus_;
  DriveConfig config_;
  canopen::CanFrame quick_stop_frame_{};
  canopen::CanFrame disable_frame_{};
  canopen::CanFrame sync_frame_{};

  canopen::cia402::State state_ = canopen::cia402::State::unknown;
  std::uint16_t statusword_ = 0;
  std::uint16_t controlword_ = 0;
  DriveFault fault_ = DriveFault::none;
  canopen::Emcy emcy_{};
  bool position_seen_ = false;
  double position_m_ = 0.0;
  double velocity_radps_ = 0.0;
  std::uint64_t position_updates_ = 0;
  double last_heartbeat_s_ = -1.0;  // < 0: no heartbeat yet (the consumer starts at the first)
  double now_s_ = 0.0;
  bool heartbeat_seen_ = false;
  bool operational_seen_ = false;  // a heartbeat said OPERATIONAL since start()
  int reset_pulse_ = 0;            // cycles left of the fault-reset bit
  std::atomic<bool> stop_{false};
  std::atomic<bool> reset_requested_{false};
};

}  // namespace rig::socketcan
