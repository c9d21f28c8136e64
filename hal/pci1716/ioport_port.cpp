#include "pci1716/ioport_port.hpp"

#include <cerrno>
#include <cstring>

#include "pci1716/registers.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <sys/io.h>
#define RIG_PCI1716_HAVE_IOPORT 1
#endif

namespace rig::pci1716 {

std::unique_ptr<IoportPort> IoportPort::open(std::uint64_t base, std::uint64_t length,
                                             std::string& error) {
#ifdef RIG_PCI1716_HAVE_IOPORT
  if (length < kIoLength || base + kIoLength > 0x10000) {
    error = "I/O BAR at " + std::to_string(base) + " (" + std::to_string(length) +
            " bytes) is not a 32-byte window in the 64 KiB port space";
    return nullptr;
  }
  if (::ioperm(static_cast<unsigned long>(base), kIoLength, 1) != 0) {
    const int e = errno;
    error = std::string("ioperm: ") + std::strerror(e);
    if (e == EPERM)
      error +=
          " (access: ioport needs CAP_SYS_RAWIO -- root or setcap cap_sys_rawio+ep -- and "
          "no kernel lockdown; access: sysfs is the alternative)";
    return nullptr;
  }
  return std::unique_ptr<IoportPort>(
      new IoportPort(static_cast<std::uint16_t>(base), static_cast<std::uint16_t>(kIoLength)));
#else
  (void)base;
  (void)length;
  error = "access: ioport needs x86 port instructions; use access: sysfs";
  return nullptr;
#endif
}

IoportPort::~IoportPort() {
#ifdef RIG_PCI1716_HAVE_IOPORT
  (void)::ioperm(base_, length_, 0);
#endif
}

bool IoportPort::read16(std::uint16_t offset, std::uint16_t& value) noexcept {
  if (offset + 2u > length_) return false;
#ifdef RIG_PCI1716_HAVE_IOPORT
  value = ::inw(static_cast<std::uint16_t>(base_ + offset));
  return true;
#else
  (void)value;
  return false;
#endif
}

bool IoportPort::write16(std::uint16_t offset, std::uint16_t value) noexcept {
  if (offset + 2u > length_) return false;
#ifdef RIG_PCI1716_HAVE_IOPORT
  ::outw(value, static_cast<std::uint16_t>(base_ + offset));
  return true;
#else
  (void)value;
  return false;
#endif
}

bool IoportPort::write8(std::uint16_t offset, std::uint8_t value) noexcept {
  if (offset + 1u > length_) return false;
#ifdef RIG_PCI1716_HAVE_IOPORT
  ::outb(value, static_cast<std::uint16_t>(base_ + offset));
  return true;
#else
  (void)value;
  return false;
#endif
}

}  // namespace rig::pci1716
