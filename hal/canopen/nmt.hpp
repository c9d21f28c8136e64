#pragma once
// NMT (CiA 301 §7.2.8): the master's node-control commands on COB-ID 0, SYNC, and the
// heartbeat each node produces (its NMT state; a boot-up message is a heartbeat with state 0).
// Pure codecs, RT-safe.

#include <cstdint>
#include <optional>

#include "canopen/can_bus.hpp"
#include "canopen/cob_id.hpp"

namespace rig::canopen {

enum class NmtCommand : std::uint8_t {
  start = 0x01,
  stop = 0x02,
  enter_pre_operational = 0x80,
  reset_node = 0x81,
  reset_communication = 0x82,
};

enum class NmtState : std::uint8_t {
  boot_up = 0x00,
  stopped = 0x04,
  operational = 0x05,
  pre_operational = 0x7F,
};

struct NmtMessage {
  NmtCommand command = NmtCommand::start;
  NodeId node = 0;  // 0 = every node
};

struct Heartbeat {
  NodeId node = 0;
  NmtState state = NmtState::boot_up;
};

// NMT command frame: COB-ID 0, two bytes {command, node}.
[[nodiscard]] CanFrame encode_nmt(NmtCommand command, NodeId node) noexcept;
// Empty when the frame is not a well-formed NMT command.
[[nodiscard]] std::optional<NmtMessage> decode_nmt(const CanFrame& frame) noexcept;

// SYNC without counter: COB-ID 0x80, no data.
[[nodiscard]] CanFrame encode_sync() noexcept;
[[nodiscard]] bool is_sync(const CanFrame& frame) noexcept;

// Heartbeat (and boot-up): COB-ID 0x700 + node, one byte state.
[[nodiscard]] CanFrame encode_heartbeat(NodeId node, NmtState state) noexcept;
// Empty when the frame is not a heartbeat or names no NMT state. Bit 7 (the node-guarding
// toggle) is ignored.
[[nodiscard]] std::optional<Heartbeat> decode_heartbeat(const CanFrame& frame) noexcept;

[[nodiscard]] const char* nmt_state_name(NmtState state) noexcept;

}  // namespace rig::canopen
