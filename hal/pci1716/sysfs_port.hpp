#pragma once
// PortIo through the kernel's sysfs resource file of the I/O BAR,
// /sys/bus/pci/devices/<slot>/resource2: each access is one pread/pwrite of exactly 1 or 2
// bytes at the register's offset, which pci-sysfs turns into one inb/inw/outb/outw (it accepts
// 1-, 2- and 4-byte transfers on I/O BARs, naturally aligned). No kernel driver is needed.
//
// Permissions: the file is mode 0600 root. Run rigd as root, or give the rigd user the file
// (a udev rule: SUBSYSTEM=="pci", ATTR{vendor}=="0x13fe", ATTR{device}=="0x1716",
// RUN+="/bin/chown rigd /sys%p/resource2"). Under kernel lockdown (Secure Boot,
// LOCKDOWN_PCI_ACCESS) the kernel refuses writes with EPERM even to root.
//
// RT-safe and async-signal-safe: one syscall per access, restarted on EINTR, errno preserved
// (a signal handler's safe() must not clobber the interrupted code's errno); the descriptor is
// fixed for the object's lifetime, so concurrent calls from several threads are race-free.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "pci1716/port_io.hpp"

namespace rig::pci1716 {

class SysfsPort final : public PortIo {
 public:
  // Non-RT. Opens `resource_file` O_RDWR | O_CLOEXEC; `length` bounds the offsets. On failure
  // returns null and says why (permission denied comes with the fix).
  [[nodiscard]] static std::unique_ptr<SysfsPort> open(const std::filesystem::path& resource_file,
                                                       std::uint64_t length, std::string& error);
  ~SysfsPort() override;
  SysfsPort(const SysfsPort&) = delete;
  SysfsPort& operator=(const SysfsPort&) = delete;

  [[nodiscard]] bool read16(std::uint16_t offset, std::uint16_t& value) noexcept override;
  [[nodiscard]] bool write16(std::uint16_t offset, std::uint16_t value) noexcept override;
  [[nodiscard]] bool write8(std::uint16_t offset, std::uint8_t value) noexcept override;
  [[nodiscard]] int last_error() const noexcept override;

 private:
  SysfsPort(int fd, std::uint64_t length) noexcept : fd_(fd), length_(length) {}
  bool transfer(void* data, std::size_t size, std::uint16_t offset, bool write) noexcept;

  const int fd_;
  const std::uint64_t length_;
  std::atomic<int> last_error_{0};  // safe() may fail on another thread at the same time
};

// The sentence for an errno from opening or accessing a resource file (EACCES, EPERM, ...).
[[nodiscard]] std::string describe_access_error(int error, const std::string& file);

}  // namespace rig::pci1716
