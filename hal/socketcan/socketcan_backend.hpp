#pragma once
// rig::hal::Backend "socketcan": CiA 402 servo drives (pump motors of paper 002's EHA) on one
// CAN interface, one drive per channel. YAML (hal.socketcan):
//   interface: can0
//   drives:
//     - {node: 1, channel: 0, mode: csv | pv, velocity_unit: rpm | counts_per_s,
//        counts_per_rev: 10000, position_counts_per_m: 1.0e6, heartbeat_timeout_ms: 100,
//        heartbeat_producer_ms: 20, sync: true}
// read(): drains the bus (TPDOs, EMCY, heartbeats), fills channel.position_m from position
// actual (stale when no fresh TPDO2 for position_stale_s) and marks every other signal
// missing; error while any drive is faulted (fault_detail() says why). write(): one SYNC, then
// one RPDO per drive with drive_speed_radps. close(): disable voltage.
//
// The drive's power stage is its actuator's hydraulics: write() enables a drive (Operation
// enabled) only while command.station.hydraulics is low or high, and otherwise holds it in
// Ready to switch on (shutdown, zero speed). safe() quick-stops every drive, and the quick stop
// holds through later writes, hydraulics or not, until write() sees the station's hydraulics go
// from off to on -- the operator's next hydraulics_low after the station went SAFE (the station
// is SAFE or FAULT, hydraulics off, after every safe() the loop makes). reset_faults() (the
// operator's reset) clears the latched drive faults and pulses fault reset for a drive in Fault,
// and enables nothing. So a run's drive sequence is: SAFE -> Ready to switch on; hydraulics
// low -> Operation enabled; fault -> quick stop; reset -> Switch on disabled (quick stop held);
// hydraulics low -> Operation enabled.

#include <memory>
#include <string>
#include <vector>

#include "rig/config.hpp"
#include "rig/hal/backend.hpp"
#include "socketcan/drive_master.hpp"
#include "socketcan/socketcan_bus.hpp"

namespace rig::socketcan {

struct DriveEntry {
  DriveConfig drive;
  std::size_t channel = 0;
};

struct SocketCanConfig {
  std::string interface = "can0";
  std::vector<DriveEntry> drives;
  // A fresh position is expected every cycle; after this many cycles without one it is stale
  // (YAML position_stale_s, default 3 periods: a busy bus or a late wake can skip one).
  std::uint64_t stale_cycles = 3;
};

// Reads hal.socketcan (calls r.done()). Errors land in the reader's context.
[[nodiscard]] SocketCanConfig read_config(config::Reader& r, std::size_t channels, double period_s);

class SocketCanBackend final : public hal::Backend {
 public:
  // bus == nullptr: a SocketCanBus on config.interface, opened by open(). Otherwise the given
  // transport (tests: an InProcessBus endpoint), which must outlive the backend.
  explicit SocketCanBackend(SocketCanConfig config, canopen::CanBus* bus = nullptr,
                            Waiter waiter = real_time_waiter());

  [[nodiscard]] SetupResult open() override;
  void close() noexcept override;
  [[nodiscard]] StepStatus read(Sample& sample) noexcept override;
  [[nodiscard]] StepStatus write(const CommandSet& command) noexcept override;
  void safe() noexcept override;
  void reset_faults() noexcept override;
  // One line per faulted drive, "; "-separated: the latched cause, then any EMCY or Fault
  // statusword the drive reported besides. Only after the loop thread was joined.
  [[nodiscard]] std::string fault_detail() const override;
  [[nodiscard]] std::string_view name() const noexcept override { return "socketcan"; }
  [[nodiscard]] std::size_t drives() const noexcept { return drives_.size(); }
  [[nodiscard]] const DriveMaster& drive(std::size_t i) const noexcept { return *drives_[i]; }

 private:
  SocketCanConfig config_;
  SocketCanBus socket_;
  canopen::CanBus* bus_;
  [[nodiscard]] SetupResult prime_positions();

  Waiter waiter_;
  std::vector<std::unique_ptr<DriveMaster>> drives_;
  std::vector<std::uint64_t> seen_updates_;
  std::vector<std::uint64_t> quiet_cycles_;
  canopen::CanFrame sync_frame_{};
  bool any_sync_ = false;
  bool powered_ = false;  // the station's hydraulics were on at the last write()
};

[[nodiscard]] std::unique_ptr<hal::Backend> make_backend(config::Reader& r, std::size_t channels,
                                                         double period_s);

}  // namespace rig::socketcan
