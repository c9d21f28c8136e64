#pragma once
// A data-acquisition device (rig/hal/daq.hpp) on a comedi board through comedilib: any board a
// comedi kernel driver supports (adv_pci1723, comedi_test, ...). configure() resolves the plan to
// subdevices, channels, range indices and arefs and pre-builds three instruction lists: the
// inputs (one INSN_READ per analog input, one INSN_BITS per 32-line bank of digital inputs), the
// outputs (one INSN_WRITE per analog output, one INSN_BITS with a mask per bank of digital
// outputs) and the safe outputs. read() and write() then issue exactly one COMEDI_INSNLIST each;
// safe() issues the safe list with a bare ioctl on the device's file descriptor.

#include <comedilib.h>

#include <array>
#include <atomic>
#include <memory>
#include <string>
#include <string_view>

#include "comedi/comedi_api.hpp"
#include "comedi/comedi_settings.hpp"
#include "comedi/insn_batch.hpp"
#include "rig/config.hpp"
#include "rig/hal/daq.hpp"

namespace rig::comedi {

class ConverterSource;

class ComediDevice final : public hal::daq::Device {
 public:
  ComediDevice(std::string name, ComediSettings settings, std::unique_ptr<ComediApi> api);
  ~ComediDevice() override;
  ComediDevice(const ComediDevice&) = delete;
  ComediDevice& operator=(const ComediDevice&) = delete;

  [[nodiscard]] SetupResult open() override;
  [[nodiscard]] hal::daq::DeviceInfo describe() const override;
  [[nodiscard]] SetupResult configure(const hal::daq::IoPlan& plan,
                                      hal::daq::Resolved& resolved) override;
  [[nodiscard]] SetupResult write_safe() override;

  // RT. Non-finite output values are replaced by the line's safe value and reported as error.
  [[nodiscard]] StepStatus read(hal::daq::InputFrame& frame) noexcept override;
  [[nodiscard]] StepStatus write(const hal::daq::OutputFrame& frame) noexcept override;
  void safe() noexcept override;

  void close() noexcept override;
  [[nodiscard]] std::string_view name() const noexcept override { return name_; }

  [[nodiscard]] const ComediSettings& settings() const noexcept { return settings_; }

 private:
  // Where a digital line's bit sits: instruction `insn` of its batch, bit `shift` of data[1].
  struct DigitalSlot {
    std::uint8_t insn = 0;
    std::uint8_t shift = 0;
  };

  SetupResult find_subdevice(int requested, hal::daq::SubdeviceKind want, const std::string& line,
                             unsigned& out) const;
  SetupResult check_channel(unsigned subdevice, unsigned channel, const std::string& line) const;
  SetupResult resolve_analog(const hal::daq::AnalogLine& a, bool output, const std::string& line,
                             ConverterSource& converters, hal::daq::ResolvedAnalog& out,
                             unsigned& chanspec) const;
  SetupResult configure_digital(const hal::daq::IoPlan& plan);

  std::string name_;
  ComediSettings settings_;
  std::unique_ptr<ComediApi> api_;
  comedi_t* dev_ = nullptr;
  // Read by safe() from any thread: the descriptor, and whether safe_ holds a complete list.
  std::atomic<int> fd_{-1};
  std::atomic<bool> safe_ready_{false};
  bool configured_ = false;

  std::size_t n_ai_ = 0;
  std::size_t n_ao_ = 0;
  std::size_t n_di_ = 0;
  std::size_t n_do_ = 0;
  std::size_t n_do_banks_ = 0;  // the INSN_BITS of outputs_ follow its n_ao_ INSN_WRITEs
  std::array<hal::daq::Polynomial, hal::daq::kMaxAnalogLines> ai_conversion_{};
  std::array<hal::daq::Polynomial, hal::daq::kMaxAnalogLines> ao_conversion_{};
  std::array<lsampl_t, hal::daq::kMaxAnalogLines> ao_maxdata_{};
  std::array<lsampl_t, hal::daq::kMaxAnalogLines> ao_safe_counts_{};
  std::array<DigitalSlot, hal::daq::kMaxDigitalLines> di_slot_{};
  std::array<DigitalSlot, hal::daq::kMaxDigitalLines> do_slot_{};
  std::array<lsampl_t, hal::daq::kMaxDigitalLines> do_bank_mask_{};

  InsnBatch inputs_;   // read() only
  InsnBatch outputs_;  // write() only
  InsnBatch safe_;     // constant after configure(): safe() and write_safe() issue copies
};

// The `driver: comedi` entry of hal/daq's device table: reads `file`, `calibration` and
// `calibration_file` (the caller has read `name` and `driver` from the same map), calls
// r.done() and returns the device on libcomedi. Configuration errors land in r's context.
[[nodiscard]] std::unique_ptr<hal::daq::Device> make_comedi_device(std::string name,
                                                                   config::Reader& r);

}  // namespace rig::comedi
