#pragma once
// The Advantech PCI-1716 as a rig::hal::daq::Device, programmed register by register through a
// PortIo (sysfs resource file or ioperm), with no kernel driver: mainline comedi's adv_pci1710
// does not know the PCI id 13fe:1716 (issue 6). Register map: registers.hpp.
//
// Subdevices (describe()): 0 AI 16 ch (9 ranges, ground | differential), 1 AO 2 ch (0..5 V,
// 0..10 V), 2 DI 16, 3 DO 16, 4 the 82C54 counters (other, unused).
//
// Acquisition: one software trigger per conversion, polled. Why not the pacer and the FIFO:
// a paced scan would have to be started, drained and kept aligned with the 1 kHz loop (a
// sample lost or added once shifts every channel for good, and the FIFO content at the start
// of a cycle depends on jitter); a triggered conversion is deterministic: every read() starts
// from an empty FIFO and a multiplexer pointed at a known channel, so a channel's value can
// never come from another channel or another cycle. The cost is paid in port accesses, per
// converted channel: 1 trigger write + n status polls + 1 data read, plus the 4 us conversion
// the polls wait out. Per cycle with 7 contiguous inputs, DI, DO and 2 outputs: 28 accesses
// with one poll per conversion (bench_pci1716_io: ~0.1 us of driver software; a pread/pwrite
// costs ~1.9 us on the development VM, so ~55 us of syscalls). Through sysfs each access adds
// the ~0.5-1 us non-posted PCI I/O cycle and the polls cover the 4 us conversions (~2 polls
// each): expect ~80-100 us per cycle, ~12 us per input channel; through ioperm ~1 us per
// access, ~30-40 us per cycle. Either fits a 1 kHz cycle; sparse or differential plans use
// one more access per channel (below).
//
// Scan sequencing (resolved once by configure()):
// - single-ended channels: the multiplexer scans lowest..highest used channel and every
//   channel in that span is converted, the unused ones discarded (Appendix C: each conversion
//   samples the current channel and advances by one). MUX is rewritten at the start of every
//   read() so the scan is re-aligned each cycle.
// - when the plan has a differential input, or when the span has more unused channels than it
//   saves, each conversion is preceded by MUX start = stop = channel instead. Why: the manual
//   does not say whether the scan visits the odd channel of a differential pair (it says the
//   scan advances by one; comedi-style drivers treat a differential scan as stepping by two).
//   Addressing each conversion makes the result the same either way (safe choice; the
//   alternative would be a silently shifted channel on a card that behaves the other way).
//
// Calibration: nominal (the card's trimmers are hardware). Inputs: V = min + counts *
// (max - min) / 65536 (the manual's data convention, one LSB from daq::nominal_to_physical's
// division by maxdata); outputs: code = V / Vref * 65536, clamped to 0..65535.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "pci1716/port_io.hpp"
#include "pci1716/registers.hpp"
#include "rig/config.hpp"
#include "rig/hal/daq.hpp"

namespace rig::pci1716 {

enum class Access : std::uint8_t { sysfs, ioport };

// Subdevice indices of describe().
inline constexpr unsigned kSubdeviceAi = 0;
inline constexpr unsigned kSubdeviceAo = 1;
inline constexpr unsigned kSubdeviceDi = 2;
inline constexpr unsigned kSubdeviceDo = 3;
inline constexpr unsigned kSubdeviceCounter = 4;

// The device's YAML map (after name and driver): slot, board_id, access, sysfs_root,
// poll_limit. See hal/pci1716/README.md.
struct Settings {
  std::string slot;                  // "0000:03:00.0" or "03:00.0"; empty = the only card
  std::optional<unsigned> board_id;  // the DIP switch (BASE+20), when several cards are fitted
  Access access = Access::sysfs;
  std::string sysfs_root = "/sys";
  unsigned poll_limit = 200;  // status polls per conversion before read() reports an error
};

// Non-RT. Reads the keys above and calls r.done().
[[nodiscard]] Settings read_settings(config::Reader& r);

// Why the last read() or write() returned StepStatus::error.
enum class IoFault : std::uint8_t {
  none,
  port,           // a PortIo access failed
  timeout,        // FE stayed set for poll_limit status reads after a trigger
  overrun,        // FF: the FIFO overflowed, samples were lost
  extra_samples,  // the FIFO was not empty after the scan: something else triggered
  not_finite,     // an output value was NaN or infinite (its safe value was written)
};

class Pci1716Device final : public hal::daq::Device {
 public:
  // Production: open() finds the card under settings.sysfs_root and opens its I/O BAR.
  Pci1716Device(std::string name, Settings settings);
  // Tests and benchmarks: open() uses `port` as the card's registers.
  Pci1716Device(std::string name, Settings settings, std::unique_ptr<PortIo> port);
  ~Pci1716Device() override;

  [[nodiscard]] SetupResult open() override;
  [[nodiscard]] hal::daq::DeviceInfo describe() const override;
  [[nodiscard]] SetupResult configure(const hal::daq::IoPlan& plan,
                                      hal::daq::Resolved& resolved) override;
  [[nodiscard]] SetupResult write_safe() override;
  [[nodiscard]] StepStatus read(hal::daq::InputFrame& frame) noexcept override;
  [[nodiscard]] StepStatus write(const hal::daq::OutputFrame& frame) noexcept override;
  void safe() noexcept override;
  void close() noexcept override;
  [[nodiscard]] std::string_view name() const noexcept override { return name_; }

  // RT. The cause of the last error returned by read() or write().
  [[nodiscard]] IoFault last_fault() const noexcept {
    return last_fault_.load(std::memory_order_relaxed);
  }
  // Non-RT, after configure(): conversions per read() (span or addressed channels).
  [[nodiscard]] std::size_t conversions_per_read() const noexcept { return step_count_; }

 private:
  // One conversion of read(): optionally point the multiplexer, trigger, poll, pop.
  struct Step {
    bool point_mux = false;
    std::uint16_t mux = 0;
    int line = -1;  // plan.analog_inputs index, -1 = discard
  };
  struct Output {
    unsigned channel = 0;
    double counts_per_volt = 0.0;
  };

  [[nodiscard]] StepStatus fail(IoFault fault) noexcept;
  [[nodiscard]] StepStatus convert(const Step& step, std::uint16_t& counts) noexcept;
  [[nodiscard]] SetupResult port_failure(const std::string& what) const;
  [[nodiscard]] bool write_safe_values() noexcept;
  [[nodiscard]] SetupResult discover();
  [[nodiscard]] SetupResult program_inputs();
  [[nodiscard]] SetupResult check_plan(const hal::daq::IoPlan& plan, hal::daq::Resolved& resolved);

  std::string name_;
  Settings settings_;
  std::unique_ptr<PortIo> port_;
  std::atomic<PortIo*> live_port_{nullptr};  // what safe() uses; null before open()
  std::string location_;
  unsigned board_id_ = 0;
  bool opened_ = false;
  bool configured_ = false;

  // The per-cycle batch, fixed by configure().
  std::array<Step, kAdChannels> steps_{};
  std::size_t step_count_ = 0;
  bool span_scan_ = false;      // else every step points the multiplexer itself
  std::uint16_t scan_mux_ = 0;  // span scan: written at the start of every read()
  // BASE+2 code of each channel whose range configure() writes (bit c of range_mask_).
  std::array<std::uint16_t, kAdChannels> range_code_{};
  std::uint32_t range_mask_ = 0;
  std::array<double, hal::daq::kMaxAnalogLines> input_offset_{};
  std::array<double, hal::daq::kMaxAnalogLines> input_gain_{};
  std::array<unsigned, hal::daq::kMaxDigitalLines> di_channel_{};
  std::size_t di_count_ = 0;
  std::array<Output, kDaChannels> outputs_{};
  std::size_t ao_count_ = 0;
  std::array<unsigned, hal::daq::kMaxDigitalLines> do_channel_{};
  std::size_t do_count_ = 0;
  std::uint16_t do_plan_mask_ = 0;

  // What safe() writes: atomics, so safe() from another thread or a signal handler never
  // races configure() or write().
  std::array<std::atomic<std::uint16_t>, kDaChannels> safe_code_{};
  std::atomic<std::uint8_t> safe_da_mask_{0};   // bit c: D/A channel c is in the plan
  std::atomic<std::uint16_t> da_reference_{0};  // BASE+14 for the plan's ranges
  std::atomic<bool> safe_do_enabled_{false};
  std::atomic<std::uint16_t> do_shadow_{0};  // every DO bit as last written
  std::atomic<std::uint16_t> safe_do_{0};
  std::atomic<bool> armed_{false};  // configure() succeeded: safe() has values to write
  std::atomic<IoFault> last_fault_{IoFault::none};
};

// Non-RT. The `driver: pci1716` factory (hal/daq's DeviceFactory): reads the keys after name and
// driver and calls r.done(); the card is found at open().
[[nodiscard]] std::unique_ptr<hal::daq::Device> make_pci1716_device(std::string name,
                                                                    config::Reader& r);

}  // namespace rig::pci1716
