#include "socketcan/socketcan_bus.hpp"

#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace rig::socketcan {

SocketCanBus::~SocketCanBus() {
  close();
}

SetupResult SocketCanBus::open(const std::string& interface) {
  close();
  if (interface.empty() || interface.size() >= IFNAMSIZ) {
    return SetupResult::failure("SocketCAN: invalid interface name '" + interface + "'");
  }
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    const int e = errno;
    if (e == EAFNOSUPPORT || e == EPROTONOSUPPORT) {
      return SetupResult::failure(
          "this kernel has no SocketCAN (AF_CAN); load can, can-raw (and can-dev with the "
          "interface's driver, or vcan) with modprobe");
    }
    return SetupResult::failure(std::string("SocketCAN: socket(PF_CAN, SOCK_RAW, CAN_RAW): ") +
                                std::strerror(e));
  }
  ifreq ifr{};
  std::memcpy(ifr.ifr_name, interface.c_str(), interface.size() + 1);
  if (::ioctl(fd, SIOCGIFINDEX, &ifr) < 0) {
    const int e = errno;
    ::close(fd);
    return SetupResult::failure("SocketCAN: no interface '" + interface + "' (" + std::strerror(e) +
                                "); create it, e.g. ip link set can0 type can bitrate 1000000 "
                                "&& ip link set up can0");
  }
  const can_filter all{0, 0};
  (void)::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, &all, sizeof all);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) < 0) {
    const int e = errno;
    ::close(fd);
    return SetupResult::failure("SocketCAN: bind to '" + interface + "': " + std::strerror(e));
  }
  fd_ = fd;
  return SetupResult::success();
}

void SocketCanBus::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool SocketCanBus::send(const canopen::CanFrame& frame) noexcept {
  if (fd_ < 0) return false;
  can_frame f{};
  f.can_id = (frame.id & CAN_SFF_MASK) | (frame.rtr ? CAN_RTR_FLAG : 0u);
  f.can_dlc = frame.len > 8 ? 8 : frame.len;
  std::memcpy(f.data, frame.data.data(), 8);
  return ::write(fd_, &f, sizeof f) == static_cast<ssize_t>(sizeof f);
}

bool SocketCanBus::receive(canopen::CanFrame& frame) noexcept {
  if (fd_ < 0) return false;
  for (;;) {
    can_frame f{};
    if (::read(fd_, &f, sizeof f) != static_cast<ssize_t>(sizeof f)) return false;
    // Error frames and 29-bit identifiers are not CANopen's predefined set: skip them.
    if (f.can_id & (CAN_ERR_FLAG | CAN_EFF_FLAG)) continue;
    frame.id = f.can_id & CAN_SFF_MASK;
    frame.rtr = (f.can_id & CAN_RTR_FLAG) != 0;
    frame.len = f.can_dlc > 8 ? 8 : f.can_dlc;
    std::memcpy(frame.data.data(), f.data, 8);
    return true;
  }
}

}  // namespace rig::socketcan
