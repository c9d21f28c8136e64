#pragma once
// CanBus over a Linux raw CAN socket (socket(PF_CAN, SOCK_RAW, CAN_RAW)) bound to one interface,
// non-blocking, receiving every identifier (filter {0, 0}; an empty filter list would receive
// nothing). send/receive are one write()/read() each: RT-safe and async-signal-safe, so the
// backend's safe() can send its quick-stop frame from a signal handler.
//
// The bitrate belongs to the interface, not to rigd:
//   ip link set can0 type can bitrate 1000000 && ip link set up can0
// and for tests a virtual bus: ip link add dev vcan0 type vcan && ip link set up vcan0.

#include <string>

#include "canopen/can_bus.hpp"
#include "rig/status.hpp"

namespace rig::socketcan {

class SocketCanBus final : public canopen::CanBus {
 public:
  SocketCanBus() = default;
  ~SocketCanBus() override;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  // Non-RT. Errors say what is missing: no AF_CAN in the kernel, no such interface, not up.
  [[nodiscard]] SetupResult open(const std::string& interface);
  void close() noexcept;
  [[nodiscard]] bool is_open() const noexcept { return fd_ >= 0; }

  bool send(const canopen::CanFrame& frame) noexcept override;
  bool receive(canopen::CanFrame& frame) noexcept override;

 private:
  int fd_ = -1;
};

}  // namespace rig::socketcan
