#pragma once
// The rig seen through data-acquisition boards (rig/hal/daq.hpp devices: comedilib boards, the
// PCI-1716 register driver): each cycle every device does one batched read, the counts become
// SI values through the engineering scaling of rig/hal/scaling.hpp (linear, or 4-20 mA with
// NAMUR NE 43 fault ranges; A/D range ends = saturated), the e-stop chain is read from its
// digital lines; then the valve volts (command + null offset, limited) and the station's
// digital outputs (hydraulics enable, high pressure, watchdog toggle) go out in one batched
// write per device.
//
// Safe outputs: open() writes every device's safe values right after configuring it, before
// anything else; close() and safe() write them again. safe() is async-signal-safe because each
// device's is (rig/hal/daq.hpp).

#include <array>
#include <atomic>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "daq/daq_config.hpp"
#include "rig/hal/backend.hpp"
#include "rig/hal/daq.hpp"

namespace rig::daq {

// One configured analog line as hwcheck shows it.
struct LineReading {
  std::string role;  // "ch0.force", "ch0.valve", "loopback.input"
  std::size_t device = 0;
  bool output = false;
  hal::daq::AnalogLine line;
  hal::daq::ResolvedAnalog resolved;
  std::uint32_t counts = 0;  // inputs: as read
  double value = 0.0;        // inputs: calibrated volts; outputs: volts last written
  hal::Reading si;           // inputs: the scaled value and its fault
};

// One station role's digital line as hwcheck shows it.
struct DigitalReading {
  std::string role;  // "estop[0]", "hydraulics_enable", "high_pressure", "watchdog"
  std::size_t device = 0;
  bool output = false;
  hal::daq::DigitalLine line;
  bool level = false;   // inputs: as read; outputs: as last written
  bool active = false;  // inputs: healthy; outputs: on
};

class DaqBackend final : public hal::Backend {
 public:
  explicit DaqBackend(DaqConfig config);
  ~DaqBackend() override;

  // Non-RT. Opens and configures every device, then writes its safe values. An error names the
  // YAML key of the line the device refused (file:line:column) and the device's reason; the
  // devices that did open are left open and safe (close() releases them).
  [[nodiscard]] SetupResult open() override;
  void close() noexcept override;
  // RT. Error when any device's read fails; that device's signals are then marked stale.
  [[nodiscard]] StepStatus read(Sample& sample) noexcept override;
  // RT. Error when any device's write fails or a valve command is not finite (that valve is
  // written at its null).
  [[nodiscard]] StepStatus write(const CommandSet& command) noexcept override;
  void safe() noexcept override;
  // Which device failed and how often since open(), e.g. "device io (fake): 3 of 1200 reads
  // failed; channel 0: 1 non-finite valve command(s), written at null". After the loop joined.
  [[nodiscard]] std::string fault_detail() const override;
  [[nodiscard]] std::string_view name() const noexcept override { return "daq"; }

  // Commissioning (rigd hwcheck), non-RT, after open().
  [[nodiscard]] std::size_t devices() const noexcept { return config_.devices.size(); }
  [[nodiscard]] const DeviceEntry& device(std::size_t i) const noexcept {
    return config_.devices[i];
  }
  [[nodiscard]] const hal::daq::Resolved& resolved(std::size_t i) const noexcept {
    return resolved_[i];
  }
  // One read of every device; every configured analog line with its raw, calibrated and
  // scaled value.
  [[nodiscard]] std::vector<LineReading> probe();
  // The station's digital roles as of the last probe() (inputs) and write (outputs).
  [[nodiscard]] std::vector<DigitalReading> probe_digital() const;
  // Writes `volts` on analog output `line` of device `device` (every other output at its safe
  // value) without the loop. For the loopback test.
  [[nodiscard]] bool write_analog(std::size_t device, std::size_t line, double volts);
  // Reads analog input `line` of device `device`, calibrated volts; NaN on a failed read.
  [[nodiscard]] double read_analog(std::size_t device, std::size_t line);

  // Before open(): adds an analog output and an analog input line that the loop never uses (a
  // loopback cable for hwcheck). Returns their references.
  std::pair<LineRef, LineRef> add_loopback(std::size_t out_device, hal::daq::AnalogLine out,
                                           std::size_t in_device, hal::daq::AnalogLine in);

 private:
  void fill_safe_frame(std::size_t device);

  DaqConfig config_;
  std::vector<hal::daq::Resolved> resolved_;
  std::vector<hal::daq::InputFrame> in_;
  std::vector<hal::daq::OutputFrame> out_;
  std::vector<hal::daq::OutputFrame> safe_out_;
  std::array<bool, kMaxDevices> read_ok_{};
  // Failures since open(), for fault_detail() (RT thread only).
  struct Failures {
    std::uint64_t reads = 0;
    std::uint64_t writes = 0;
  };
  std::array<Failures, kMaxDevices> failures_{};
  std::uint64_t reads_ = 0;  // read() and write() calls since open()
  std::uint64_t writes_ = 0;
  std::array<std::uint64_t, kMaxChannels> non_finite_valve_{};
  std::array<std::atomic<bool>, kMaxDevices> open_{};  // safe() may read it from any thread
};

// Non-RT. Builds the backend from the reader of hal.daq; errors land in its context.
std::unique_ptr<hal::Backend> make_backend(config::Reader& daq, std::size_t channels,
                                           const DeviceDrivers& drivers);

}  // namespace rig::daq
