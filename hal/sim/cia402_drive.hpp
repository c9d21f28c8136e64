#pragma once
// A simulated CiA 402 servo drive as a CANopen node (issue 7): object dictionary, NMT slave,
// SDO server, RPDO1 / TPDO1-2, heartbeat producer, EMCY, and the CiA 402 power drive state
// machine, in front of a speed-loop motor model (sim/servo_drive_model.hpp) turning a
// MotorLoad (a bare inertia in tests, the EHA's pump in the rig sim).
//
// Lock-stepped: step(dt) drains the CanBus, acts on every frame in order, advances the motor
// and load by dt, then produces heartbeats and SDO timeouts. The first step sends the boot-up
// message (power on). Synchronous PDOs follow CiA 301 §7.2.2: an RPDO received between two
// SYNCs is applied at the next SYNC; TPDOs are sampled and sent at each SYNC (transmission type
// n: every n-th SYNC). PDOs are processed in NMT operational only; SDO and EMCY in
// pre-operational and operational; in stopped only NMT.
//
// CiA 402 state machine (IEC 61800-7-201 fig. 11; transition numbers in the comments): the
// controlword is evaluated on every write (SDO or RPDO), fault reset on the rising edge of
// bit 7 only. Operation enabled feeds the ramped speed target to the motor; quick stop active
// ramps the command to zero at 0x6085 and, for quick stop option codes 1 and 2, drops to switch
// on disabled at standstill (5 and 6 stay in quick stop active; 0 coasts at once). Every other
// state removes the torque (the motor coasts). A fault (over-speed of the motor model, lost
// SYNC, inject_fault) sends an EMCY with the error code and register, sets 0x603F/0x1001 and
// passes through fault reaction active (quick-stop ramp; coast for over-speed) into Fault.
//
// Wire units: velocity (0x606C, 0x60FF, 0x6083-0x6085) in rpm or encoder counts/s
// (manufacturer object 0x2100: 0 rpm, 1 counts/s; counts per motor revolution in 0x608F);
// position actual 0x6064 from an auxiliary linear encoder on the load, 0x2101 counts per metre.

#include <cstdint>
#include <string>

#include "canopen/can_bus.hpp"
#include "canopen/cia402.hpp"
#include "canopen/nmt.hpp"
#include "canopen/pdo.hpp"
#include "sim/object_dictionary.hpp"
#include "sim/servo_drive_model.hpp"

namespace rig::sim {

class EhaPlant;

// What the drive's motor turns. The drive commands the motor's speed loop and reads the load's
// position for its auxiliary encoder.
class MotorLoad {
 public:
  virtual ~MotorLoad() = default;
  [[nodiscard]] virtual ServoDriveModel& motor() noexcept = 0;
  // RT. Motor and load by dt_s; false when the load's integration failed.
  [[nodiscard]] virtual bool advance(double dt_s) noexcept = 0;
  // RT. Load position seen by the auxiliary linear encoder, m.
  [[nodiscard]] virtual double load_position_m() const noexcept = 0;
};

// The motor on its own inertia (no load torque), driving a screw of `lead_m_per_rad`: the load
// position is the motor angle times the lead. For tests and the standalone drive without a rig.
class InertiaLoad final : public MotorLoad {
 public:
  explicit InertiaLoad(const ServoDriveParams& params, double lead_m_per_rad = 1.0e-3) noexcept
      : motor_(params), lead_m_per_rad_(lead_m_per_rad) {}
  ServoDriveModel& motor() noexcept override { return motor_; }
  bool advance(double dt_s) noexcept override;
  double load_position_m() const noexcept override {
    return motor_.position_rad() * lead_m_per_rad_;
  }

 private:
  ServoDriveModel motor_;
  double lead_m_per_rad_;
};

// The pump-controlled EHA as the load: the plant carries the drive's motor; the encoder reads
// the piston position.
class EhaLoad final : public MotorLoad {
 public:
  explicit EhaLoad(EhaPlant& plant) noexcept;
  ServoDriveModel& motor() noexcept override;
  bool advance(double dt_s) noexcept override;
  double load_position_m() const noexcept override;

 private:
  EhaPlant& plant_;
  double max_step_s_;
};

enum class DriveVelocityUnit : std::uint8_t { rpm = 0, counts_per_s = 1 };

struct Cia402DriveConfig {
  canopen::NodeId node = 1;
  std::string device_name = "rigd simulated CiA 402 drive";  // 0x1008
  std::uint32_t vendor_id = 0;                               // 0x1018
  std::uint32_t product_code = 0x402;
  std::uint32_t revision = 0x00010000;
  std::uint32_t serial = 1;
  DriveVelocityUnit velocity_unit = DriveVelocityUnit::rpm;
  std::uint32_t counts_per_rev = 10000;           // 0x608F: motor encoder increments per rev
  std::uint32_t position_counts_per_m = 1000000;  // 0x2101: auxiliary encoder
  std::int8_t mode = 9;                           // 0x6060 initial
  std::uint32_t quick_stop_decel = 60000;         // 0x6085, velocity units/s (rpm/s by default)
  std::uint32_t profile_accel = 60000;            // 0x6083 / 0x6084 (profile velocity mode)
  std::int16_t quick_stop_option = 2;             // 0x605A
  std::uint16_t heartbeat_ms = 0;                 // 0x1017 default (the master configures it)
  std::uint32_t sync_loss_periods = 3;            // 0x2102: N x 0x1006 without SYNC -> fault
  double sdo_timeout_s = 1.0;
  double standstill_radps = 0.05;  // quick stop / fault reaction done below this speed
};

// EMCY error codes the drive produces (CiA 301 table 21, CiA 402 annex).
namespace drive_error {
inline constexpr std::uint16_t kOverSpeed = 0x8400;    // velocity speed controller
inline constexpr std::uint16_t kSyncLost = 0x8100;     // communication (SYNC missing)
inline constexpr std::uint16_t kPdoLength = 0x8210;    // PDO not processed, length error
inline constexpr std::uint16_t kLoadFailure = 0xFF00;  // manufacturer: load model diverged
}  // namespace drive_error

class Cia402Drive final : private OdHook {
 public:
  // Non-RT. `bus` and `load` must outlive the drive.
  Cia402Drive(canopen::CanBus& bus, MotorLoad& load, const Cia402DriveConfig& config);
  Cia402Drive(const Cia402Drive&) = delete;
  Cia402Drive& operator=(const Cia402Drive&) = delete;

  // RT. One lock-stepped period.
  void step(double dt_s) noexcept;
  // RT. A fault from outside (the sim's fault injection): EMCY, fault reaction, Fault.
  void inject_fault(std::uint16_t error_code, std::uint8_t error_register) noexcept;

  [[nodiscard]] canopen::NmtState nmt_state() const noexcept { return nmt_; }
  [[nodiscard]] canopen::cia402::State state() const noexcept { return state_; }
  [[nodiscard]] std::uint16_t statusword() const noexcept;
  [[nodiscard]] double time_s() const noexcept { return now_s_; }
  [[nodiscard]] double speed_command_radps() const noexcept { return ramp_radps_; }
  [[nodiscard]] MotorLoad& load() noexcept { return load_; }
  [[nodiscard]] ObjectDictionary& dictionary() noexcept { return od_; }
  [[nodiscard]] const Cia402DriveConfig& config() const noexcept { return config_; }

  // Wire <-> SI for the configured velocity unit (0x2100, 0x608F).
  [[nodiscard]] double velocity_from_wire(double v) const noexcept;
  [[nodiscard]] double velocity_to_wire(double radps) const noexcept;

 private:
  struct Pdo {
    OdEntry* cob = nullptr;
    OdEntry* type = nullptr;
    OdEntry* count = nullptr;
    OdEntry* entries[canopen::kPdoMaxEntries] = {};
    bool receive = false;
    canopen::PdoMap map;
    OdEntry* targets[canopen::kPdoMaxEntries] = {};  // the mapped objects
    unsigned syncs = 0;                              // SYNCs since the last transmission
    canopen::CanFrame pending{};                     // RPDO waiting for the next SYNC
    bool has_pending = false;
    canopen::CanFrame last_sent{};
    bool sent_once = false;
  };

  void build_dictionary();
  void add_pdo(Pdo& pdo, std::uint16_t comm, std::uint16_t mapping, std::uint32_t cob,
               std::uint8_t type, const canopen::PdoMap& map, bool receive);
  std::uint32_t check_write(const OdEntry& e, std::uint64_t value) noexcept override;
  void written(const OdEntry& e) noexcept override;
  std::uint32_t check_mapping_entry(const Pdo& pdo, std::uint32_t entry) const noexcept;
  Pdo* pdo_of(std::uint16_t index) noexcept;
  void rebuild_map(Pdo& pdo) noexcept;

  void handle(const canopen::CanFrame& f) noexcept;
  void handle_nmt(const canopen::CanFrame& f) noexcept;
  void on_sync() noexcept;
  void apply_rpdo(Pdo& pdo, const canopen::CanFrame& f) noexcept;
  void send_tpdo(Pdo& pdo) noexcept;
  [[nodiscard]] bool pdo_valid(const Pdo& pdo) const noexcept;
  void boot(bool application) noexcept;
  void send_emcy(std::uint16_t code) noexcept;

  void on_controlword(std::uint16_t cw) noexcept;
  void enter(canopen::cia402::State s) noexcept;
  void fault(std::uint16_t code, std::uint8_t error_register, bool coast) noexcept;
  void reset_fault() noexcept;
  void run_motor(double dt_s) noexcept;
  void refresh_actuals() noexcept;
  [[nodiscard]] double ramp_towards(double target, double rate, double dt_s) const noexcept;

  canopen::CanBus& bus_;
  MotorLoad& load_;
  Cia402DriveConfig config_;
  ObjectDictionary od_;
  SdoServer sdo_;

  canopen::NmtState nmt_ = canopen::NmtState::boot_up;
  bool powered_ = false;
  double now_s_ = 0.0;
  double next_heartbeat_s_ = 0.0;
  double last_sync_s_ = 0.0;

  canopen::cia402::State state_ = canopen::cia402::State::not_ready_to_switch_on;
  std::uint16_t last_controlword_ = 0;
  double ramp_radps_ = 0.0;
  bool reaction_coast_ = false;
  bool motor_enabled_ = false;

  Pdo rpdo1_, tpdo1_, tpdo2_;
  // Hot objects, resolved once.
  OdEntry* error_register_ = nullptr;
  OdEntry* error_code_ = nullptr;
  OdEntry* statusword_ = nullptr;
  OdEntry* controlword_ = nullptr;
  OdEntry* mode_ = nullptr;
  OdEntry* mode_display_ = nullptr;
  OdEntry* position_actual_ = nullptr;
  OdEntry* velocity_actual_ = nullptr;
  OdEntry* target_velocity_ = nullptr;
  OdEntry* cycle_us_ = nullptr;
  OdEntry* heartbeat_ms_ = nullptr;
  OdEntry* quick_stop_option_ = nullptr;
  OdEntry* quick_stop_decel_ = nullptr;
  OdEntry* profile_accel_ = nullptr;
  OdEntry* profile_decel_ = nullptr;
  OdEntry* velocity_window_ = nullptr;
  OdEntry* counts_per_rev_ = nullptr;
  OdEntry* motor_revs_ = nullptr;
  OdEntry* velocity_unit_ = nullptr;
  OdEntry* position_counts_per_m_ = nullptr;
  OdEntry* sync_loss_periods_ = nullptr;
};

}  // namespace rig::sim
