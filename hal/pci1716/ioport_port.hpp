#pragma once
// PortIo through x86 port instructions: ioperm(base, 32, 1) once, then inw/outw/outb. Faster
// than sysfs (no syscall per access) but:
// - it needs CAP_SYS_RAWIO (root, or `setcap cap_sys_rawio+ep rigd`), and it is refused under
//   kernel lockdown;
// - the permission is per thread: ioperm() grants it to the calling thread and to threads it
//   creates afterwards. open() must therefore run before the RT thread, the watchdog and any
//   thread that may call safe() are started (a port instruction without permission is a
//   SIGSEGV). rigd opens the HAL in main() before starting them; sysfs has no such constraint
//   and is the default.
// - x86 only; elsewhere open() fails.
//
// RT-safe and async-signal-safe: each access is one instruction.

#include <cstdint>
#include <memory>
#include <string>

#include "pci1716/port_io.hpp"

namespace rig::pci1716 {

class IoportPort final : public PortIo {
 public:
  // Non-RT. Grants this thread access to [base, base + length) (length >= 32).
  [[nodiscard]] static std::unique_ptr<IoportPort> open(std::uint64_t base, std::uint64_t length,
                                                        std::string& error);
  ~IoportPort() override;
  IoportPort(const IoportPort&) = delete;
  IoportPort& operator=(const IoportPort&) = delete;

  [[nodiscard]] bool read16(std::uint16_t offset, std::uint16_t& value) noexcept override;
  [[nodiscard]] bool write16(std::uint16_t offset, std::uint16_t value) noexcept override;
  [[nodiscard]] bool write8(std::uint16_t offset, std::uint8_t value) noexcept override;

 private:
  IoportPort(std::uint16_t base, std::uint16_t length) noexcept : base_(base), length_(length) {}

  const std::uint16_t base_;
  const std::uint16_t length_;
};

}  // namespace rig::pci1716
