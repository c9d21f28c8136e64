#pragma once
// The master's side of one CiA 402 servo drive (issue 7). start() (non-RT) configures it over
// SDO: heartbeat producer, the PDO layout of canopen/profile.hpp, communication cycle, mode of
// operation (verified through 0x6061), then NMT start. Per cycle (RT): handle() each received
// frame, update() with the loop time (heartbeat consumer), then send_rpdo() with the target
// speed and whether the drive's power stage may be on.
//
// The controlword comes from the CiA 402 state machine driver, in this order of precedence:
//   - a latched fault (drive Fault state, EMCY, heartbeat lost, left OPERATIONAL) or quick stop
//     (quick_stop(), i.e. the backend's safe()): quick stop 0x02, zero speed. A fault latches
//     until the operator's reset (reset_fault(): one fault-reset pulse, bit 7 rising, for a
//     drive in Fault); the quick stop until resume(), which the backend calls when the station
//     re-pressurises. Neither a reset nor a resume alone enables the drive.
//   - power off (the station's hydraulics are off): shutdown 0x06, the drive waits in Ready to
//     switch on (transitions 2, 6, 8; from Quick stop active through Switch on disabled, 12),
//     zero speed.
//   - otherwise shutdown -> switch on -> enable operation, and the target speed once the
//     statusword shows Operation enabled.
//
// Units are converted here and nowhere else: rad/s inside; rpm or counts/s on the wire
// (velocity_unit), counts of position actual per metre of piston travel.
//
// RPDOs and TPDOs are synchronous (transmission type 1): a TPDO read in cycle k answers the SYNC
// of cycle k-1, and an RPDO sent in cycle k is applied at the SYNC of cycle k+1.

#include <atomic>
#include <cstdint>
#include <string>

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

// Cycles after a reset request in which a drive still showing Fault is given time to answer
// the pulse: the pulse is held kResetPulseCycles, the drive takes the edge at the SYNC after
// the RPDO and its statusword comes back in the TPDO one cycle later; the rest is margin for a
// lost frame. A drive still in Fault after this is faulted again.
inline constexpr int kResetPulseCycles = 4;
inline constexpr int kResetGraceCycles = kResetPulseCycles + 16;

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
  // converted; non-finite -> 0). power_on: the drive may be enabled (the station's hydraulics
  // are on); false walks it to Ready to switch on. False when the bus refused the frame.
  [[nodiscard]] bool send_rpdo(double target_radps, bool power_on) noexcept;

  // Async-signal-safe: sends the prebuilt quick-stop RPDO (controlword 0x02, velocity 0) and
  // a SYNC, and keeps later cycles at quick stop.
  void quick_stop() noexcept;
  // Non-RT: disable voltage (RPDO + SYNC).
  void disable() noexcept;

  // RT, on the thread that runs handle()/update()/send_rpdo(): the operator's reset. Clears the
  // latched fault (and the EMCY and heartbeat silence it reported), restarts the heartbeat
  // consumer, and gives a drive in Fault one fault-reset pulse with the next RPDOs. A drive
  // still showing Fault is not faulted() for kResetGraceCycles RPDOs, the time its answer to
  // the pulse takes to come back. Leaves the quick stop latched.
  void reset_fault() noexcept;
  // Leaves quick stop: the backend calls it when the station's hydraulics go from off to on.
  void resume() noexcept { stop_.store(false); }

  [[nodiscard]] canopen::NodeId node() const noexcept { return config_.node; }
  [[nodiscard]] canopen::cia402::State state() const noexcept { return state_; }
  [[nodiscard]] std::uint16_t statusword() const noexcept { return statusword_; }
  [[nodiscard]] std::uint16_t last_controlword() const noexcept { return controlword_; }
  [[nodiscard]] DriveFault fault() const noexcept { return fault_; }
  // A latched fault, or the drive in Fault / Fault reaction active (outside a reset's grace).
  [[nodiscard]] bool faulted() const noexcept;
  // Non-RT, only once the RT thread stopped calling this master: why it is faulted, e.g.
  // "node 1: heartbeat lost (none for 0.58 s, limit 0.50 s)"; several causes joined by "; ";
  // empty when not faulted.
  [[nodiscard]] std::string fault_detail() const;
  // The longest heartbeat silence the consumer saw since start() or the last reset, s.
  [[nodiscard]] double heartbeat_silence_s() const noexcept { return silence_s_; }
  // The NMT state of the last heartbeat (boot_up before the first).
  [[nodiscard]] canopen::NmtState heartbeat_state() const noexcept { return nmt_state_; }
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
  int reset_grace_ = 0;            // cycles left in which a Fault statusword is not a fault
  double silence_s_ = 0.0;
  canopen::NmtState nmt_state_ = canopen::NmtState::boot_up;
  std::atomic<bool> stop_{false};
};

}  // namespace rig::socketcan
