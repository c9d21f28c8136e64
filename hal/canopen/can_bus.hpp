#pragma once
// The transport seam under rigd's CANopen code (issue 7): classic CAN frames sent and received
// without blocking. SocketCAN implements it over a raw CAN socket (hal/socketcan); the unit tests
// and the simulated drive use InProcessBus (in_process_bus.hpp). Both the master
// (hal/socketcan) and the simulated CiA 402 drive (hal/sim) speak CANopen through it.

#include <array>
#include <cstdint>

namespace rig::canopen {

// A classic CAN 2.0A frame (11-bit identifier), as CANopen uses it.
struct CanFrame {
  std::uint32_t id = 0;  // 11-bit COB-ID
  std::uint8_t len = 0;  // 0..8
  bool rtr = false;
  std::array<std::uint8_t, 8> data{};
};

class CanBus {
 public:
  virtual ~CanBus() = default;
  // RT-safe, non-blocking: false when the frame could not be queued (bus full, interface down).
  [[nodiscard]] virtual bool send(const CanFrame& frame) noexcept = 0;
  // RT-safe, non-blocking: true and fills `frame` when one was waiting; false when none is.
  [[nodiscard]] virtual bool receive(CanFrame& frame) noexcept = 0;
};

}  // namespace rig::canopen
