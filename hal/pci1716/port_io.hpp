#pragma once
// The narrow seam under the PCI-1716 driver: byte and 16-bit word access to the card's I/O
// BAR, offsets in bytes from BASE. Production implementations go through the sysfs resource
// file (pread/pwrite on /sys/bus/pci/devices/<slot>/resourceN) or ioperm + inw/outw; the unit
// tests put a register-level model of the card behind it (tests/unit/pci1716).
//
// Every call is RT-safe and async-signal-safe in the production implementations (one syscall
// or one port instruction), so the driver's safe() can use it from any thread.

#include <cstdint>

namespace rig::pci1716 {

class PortIo {
 public:
  virtual ~PortIo() = default;
  // false when the access failed (the sysfs file returned an error or a short transfer).
  [[nodiscard]] virtual bool read16(std::uint16_t offset, std::uint16_t& value) noexcept = 0;
  [[nodiscard]] virtual bool write16(std::uint16_t offset, std::uint16_t value) noexcept = 0;
  [[nodiscard]] virtual bool write8(std::uint16_t offset, std::uint8_t value) noexcept = 0;
  // The errno of the last failed access (0 = none or not known), for non-RT error messages.
  [[nodiscard]] virtual int last_error() const noexcept { return 0; }
};

}  // namespace rig::pci1716
