#pragma once
// CANopen predefined connection set (CiA 301 §7.3.3): the 11-bit COB-ID is a 4-bit function code
// and a 7-bit node-ID. Header-only, RT-safe.

#include <cstdint>

namespace rig::canopen {

using NodeId = std::uint8_t;  // 1..127; 0 addresses every node in NMT commands

inline constexpr NodeId kMaxNodeId = 127;

namespace cob {
inline constexpr std::uint32_t kNmt = 0x000;
inline constexpr std::uint32_t kSync = 0x080;
inline constexpr std::uint32_t kEmcy = 0x080;  // + node (node 0 would be SYNC)
inline constexpr std::uint32_t kTpdo1 = 0x180;
inline constexpr std::uint32_t kRpdo1 = 0x200;
inline constexpr std::uint32_t kTpdo2 = 0x280;
inline constexpr std::uint32_t kRpdo2 = 0x300;
inline constexpr std::uint32_t kTpdo3 = 0x380;
inline constexpr std::uint32_t kRpdo3 = 0x400;
inline constexpr std::uint32_t kTpdo4 = 0x480;
inline constexpr std::uint32_t kRpdo4 = 0x500;
inline constexpr std::uint32_t kSdoTx = 0x580;  // server -> client (the drive answers)
inline constexpr std::uint32_t kSdoRx = 0x600;  // client -> server (the master asks)
inline constexpr std::uint32_t kHeartbeat = 0x700;
}  // namespace cob

// PDO numbers are 1..4 (the predefined set has four of each per node).
constexpr std::uint32_t tpdo_id(unsigned pdo, NodeId node) noexcept {
  return cob::kTpdo1 + 0x100u * (pdo - 1u) + node;
}
constexpr std::uint32_t rpdo_id(unsigned pdo, NodeId node) noexcept {
  return cob::kRpdo1 + 0x100u * (pdo - 1u) + node;
}
constexpr std::uint32_t emcy_id(NodeId node) noexcept {
  return cob::kEmcy + node;
}
constexpr std::uint32_t sdo_tx_id(NodeId node) noexcept {
  return cob::kSdoTx + node;
}
constexpr std::uint32_t sdo_rx_id(NodeId node) noexcept {
  return cob::kSdoRx + node;
}
constexpr std::uint32_t heartbeat_id(NodeId node) noexcept {
  return cob::kHeartbeat + node;
}

enum class Function : std::uint8_t {
  nmt,
  sync,
  emcy,
  tpdo,
  rpdo,
  sdo_tx,
  sdo_rx,
  heartbeat,
  unknown,
};

// What a received COB-ID is: its function, the node it concerns and, for PDOs, the PDO number.
struct CobInfo {
  Function function = Function::unknown;
  NodeId node = 0;
  unsigned pdo = 0;  // 1..4 for tpdo/rpdo, else 0
};

constexpr CobInfo classify(std::uint32_t id) noexcept {
  const auto node = static_cast<NodeId>(id & 0x7Fu);
  const std::uint32_t fc = id & 0x780u;
  if (id == cob::kNmt) return {Function::nmt, 0, 0};
  if (id == cob::kSync) return {Function::sync, 0, 0};
  if (node == 0 || id > 0x7FFu) return {};
  switch (fc) {
    case 0x080:
      return {Function::emcy, node, 0};
    case 0x180:
    case 0x280:
    case 0x380:
    case 0x480:
      return {Function::tpdo, node, (fc - cob::kTpdo1) / 0x100u + 1u};
    case 0x200:
    case 0x300:
    case 0x400:
    case 0x500:
      return {Function::rpdo, node, (fc - cob::kRpdo1) / 0x100u + 1u};
    case 0x580:
      return {Function::sdo_tx, node, 0};
    case 0x600:
      return {Function::sdo_rx, node, 0};
    case 0x700:
      return {Function::heartbeat, node, 0};
    default:
      return {};
  }
}

}  // namespace rig::canopen
