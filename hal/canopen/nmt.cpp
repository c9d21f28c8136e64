#include "canopen/nmt.hpp"

namespace rig::canopen {

CanFrame encode_nmt(NmtCommand command, NodeId node) noexcept {
  CanFrame f;
  f.id = cob::kNmt;
  f.len = 2;
  f.data[0] = static_cast<std::uint8_t>(command);
  f.data[1] = node;
  return f;
}

std::optional<NmtMessage> decode_nmt(const CanFrame& frame) noexcept {
  if (frame.id != cob::kNmt || frame.rtr || frame.len != 2 || frame.data[1] > kMaxNodeId) {
    return std::nullopt;
  }
  const auto c = static_cast<NmtCommand>(frame.data[0]);
  switch (c) {
    case NmtCommand::start:
    case NmtCommand::stop:
    case NmtCommand::enter_pre_operational:
    case NmtCommand::reset_node:
    case NmtCommand::reset_communication:
      return NmtMessage{c, frame.data[1]};
  }
  return std::nullopt;
}

CanFrame encode_sync() noexcept {
  CanFrame f;
  f.id = cob::kSync;
  f.len = 0;
  return f;
}

bool is_sync(const CanFrame& frame) noexcept {
  return frame.id == cob::kSync && !frame.rtr;
}

CanFrame encode_heartbeat(NodeId node, NmtState state) noexcept {
  CanFrame f;
  f.id = heartbeat_id(node);
  f.len = 1;
  f.data[0] = static_cast<std::uint8_t>(state);
  return f;
}

std::optional<Heartbeat> decode_heartbeat(const CanFrame& frame) noexcept {
  const CobInfo info = classify(frame.id);
  if (info.function != Function::heartbeat || frame.rtr || frame.len < 1) return std::nullopt;
  const auto s = static_cast<NmtState>(frame.data[0] & 0x7Fu);
  switch (s) {
    case NmtState::boot_up:
    case NmtState::stopped:
    case NmtState::operational:
    case NmtState::pre_operational:
      return Heartbeat{info.node, s};
  }
  return std::nullopt;
}

const char* nmt_state_name(NmtState state) noexcept {
  switch (state) {
    case NmtState::boot_up:
      return "boot-up";
    case NmtState::stopped:
      return "stopped";
    case NmtState::operational:
      return "operational";
    case NmtState::pre_operational:
      return "pre-operational";
  }
  return "unknown";
}

}  // namespace rig::canopen
