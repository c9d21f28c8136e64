#include "pci1716/sysfs_port.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace rig::pci1716 {

std::string describe_access_error(int error, const std::string& file) {
  std::string why = file + ": " + std::strerror(error);
  if (error == EACCES)
    why +=
        " (the resource file is root-only: run rigd as root, or chown it to the rigd user "
        "with a udev rule, see hal/pci1716/README.md)";
  else if (error == EPERM)
    why += " (kernel lockdown forbids PCI resource access, or the process lacks CAP_SYS_ADMIN)";
  else if (error == ENOENT)
    why += " (no such BAR file: is this the card's slot?)";
  return why;
}

std::unique_ptr<SysfsPort> SysfsPort::open(const std::filesystem::path& resource_file,
                                           std::uint64_t length, std::string& error) {
  const int fd = ::open(resource_file.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) {
    error = describe_access_error(errno, resource_file.string());
    return nullptr;
  }
  return std::unique_ptr<SysfsPort>(new SysfsPort(fd, length));
}

SysfsPort::~SysfsPort() {
  ::close(fd_);
}

bool SysfsPort::transfer(void* data, std::size_t size, std::uint16_t offset, bool write) noexcept {
  if (offset + size > length_) {
    last_error_.store(EINVAL, std::memory_order_relaxed);
    return false;
  }
  const int saved_errno = errno;
  ssize_t done = 0;
  do {
    done = write ? ::pwrite(fd_, data, size, offset) : ::pread(fd_, data, size, offset);
  } while (done < 0 && errno == EINTR);
  const bool ok = done == static_cast<ssize_t>(size);
  // A short transfer would mean the kernel did not do the one access asked for.
  if (!ok) last_error_.store(done < 0 ? errno : EIO, std::memory_order_relaxed);
  errno = saved_errno;
  return ok;
}

bool SysfsPort::read16(std::uint16_t offset, std::uint16_t& value) noexcept {
  // pci-sysfs stores the inw() result in host byte order, as the word itself.
  std::uint16_t word = 0;
  if (!transfer(&word, sizeof word, offset, false)) return false;
  value = word;
  return true;
}

bool SysfsPort::write16(std::uint16_t offset, std::uint16_t value) noexcept {
  return transfer(&value, sizeof value, offset, true);
}

bool SysfsPort::write8(std::uint16_t offset, std::uint8_t value) noexcept {
  return transfer(&value, sizeof value, offset, true);
}

int SysfsPort::last_error() const noexcept {
  return last_error_.load(std::memory_order_relaxed);
}

}  // namespace rig::pci1716
