#include "socketcan/drive_master.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include "canopen/pdo.hpp"
#include "canopen/profile.hpp"
#include "socketcan/sdo_client.hpp"

namespace rig::socketcan {

using canopen::CanFrame;
using canopen::Multiplexer;
namespace od = canopen::cia402::od;
namespace cw = canopen::cia402::cw;
using canopen::cia402::State;

namespace {
using canopen::cia402::Goal;

// The fault-reset bit is held high kResetPulseCycles: the drive samples the controlword at each
// SYNC, so a few cycles make sure it sees the edge even if one RPDO is lost.

bool in_fault_state(State s) noexcept {
  return s == State::fault || s == State::fault_reaction_active;
}

// Power off: shutdown, whose target is Ready to switch on (CiA 402 transitions 2 from Switch on
// disabled, 6 from Switched on, 8 from Operation enabled). Quick stop active has no shutdown
// transition, so it leaves through Switch on disabled (12) and comes back with 2. The fault
// states answer as for any goal.
std::uint16_t power_off_controlword(State state, bool fault_reset) noexcept {
  if (in_fault_state(state)) {
    return canopen::cia402::master_controlword(state, Goal::disabled, fault_reset);
  }
  return state == State::quick_stop_active ? cw::kDisableVoltage : cw::kShutdown;
}

template <class... Args>
std::string format(const char* fmt, Args... args) {
  char buf[192];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

std::int32_t saturate_i32(double v) noexcept {
  if (!std::isfinite(v)) return 0;
  constexpr double lo = std::numeric_limits<std::int32_t>::min();
  constexpr double hi = std::numeric_limits<std::int32_t>::max();
  return static_cast<std::int32_t>(std::lround(std::fmin(std::fmax(v, lo), hi)));
}
}  // namespace

const char* drive_fault_name(DriveFault f) noexcept {
  switch (f) {
    case DriveFault::none:
      return "none";
    case DriveFault::drive_fault:
      return "drive in Fault state";
    case DriveFault::emergency:
      return "emergency message";
    case DriveFault::heartbeat_lost:
      return "heartbeat lost";
    case DriveFault::not_operational:
      return "drive left NMT operational";
  }
  return "unknown";
}

DriveMaster::DriveMaster(canopen::CanBus& bus, DriveConfig config) : bus_(bus), config_(config) {
  quick_stop_frame_ = rpdo(cw::kQuickStop, 0);
  disable_frame_ = rpdo(cw::kDisableVoltage, 0);
  sync_frame_ = canopen::encode_sync();
}

CanFrame DriveMaster::rpdo(std::uint16_t controlword, std::int32_t velocity) const noexcept {
  CanFrame f;
  f.id = canopen::rpdo_id(1, config_.node);
  const std::uint64_t values[] = {controlword, static_cast<std::uint32_t>(velocity)};
  canopen::pack(canopen::kRpdo1Map, values, f);
  return f;
}

std::int32_t DriveMaster::velocity_to_wire(double radps) const noexcept {
  // rpm = (rad/s) 60 / 2 pi; counts/s = (rad/s) counts_per_rev / 2 pi.
  const double per_rev = config_.velocity_unit == VelocityUnit::rpm ? 60.0 : config_.counts_per_rev;
  return saturate_i32(radps * per_rev / (2.0 * std::numbers::pi));
}

double DriveMaster::velocity_from_wire(std::int32_t v) const noexcept {
  const double per_rev = config_.velocity_unit == VelocityUnit::rpm ? 60.0 : config_.counts_per_rev;
  return static_cast<double>(v) * 2.0 * std::numbers::pi / per_rev;
}

SetupResult DriveMaster::start(const Waiter& waiter) {
  const auto node = config_.node;
  const std::string who = "node " + std::to_string(node);
  // Reset communication puts the node's PDO and heartbeat parameters back to their defaults and
  // ends in pre-operational with a boot-up message (CiA 301 §7.3.2.2).
  if (!bus_.send(canopen::encode_nmt(canopen::NmtCommand::reset_communication, node))) {
    return SetupResult::failure(who + ": NMT reset communication could not be sent");
  }
  bool booted = false;
  const double deadline = waiter.now_s() + config_.boot_timeout_s;
  CanFrame f;
  while (!booted) {
    while (bus_.receive(f)) {
      const auto hb = canopen::decode_heartbeat(f);
      if (hb && hb->node == node && hb->state == canopen::NmtState::boot_up) booted = true;
    }
    if (booted) break;
    if (waiter.now_s() >= deadline) {
      return SetupResult::failure(who + ": no boot-up message within " +
                                  std::to_string(static_cast<int>(config_.boot_timeout_s * 1e3)) +
                                  " ms of NMT reset communication (wrong node-ID, bitrate or "
                                  "interface, or the drive is off)");
    }
    waiter.idle();
  }
  if (!bus_.send(canopen::encode_nmt(canopen::NmtCommand::enter_pre_operational, node))) {
    return SetupResult::failure(who + ": NMT enter pre-operational could not be sent");
  }
  if (auto r = configure(waiter); !r) return r;
  if (!bus_.send(canopen::encode_nmt(canopen::NmtCommand::start, node))) {
    return SetupResult::failure(who + ": NMT start could not be sent");
  }
  state_ = State::unknown;
  fault_ = DriveFault::none;
  emcy_ = {};
  last_heartbeat_s_ = -1.0;
  silence_s_ = 0.0;
  operational_seen_ = false;
  reset_pulse_ = 0;
  reset_grace_ = 0;
  stop_.store(false);
  return SetupResult::success();
}

SetupResult DriveMaster::configure(const Waiter& waiter) {
  SdoClient sdo(bus_, config_.node, waiter, config_.sdo_timeout_s);
  const auto node = config_.node;
  if (auto r = sdo.write<std::uint16_t>({od::kProducerHeartbeat, 0}, config_.heartbeat_producer_ms);
      !r) {
    return r;
  }
  const std::uint8_t type = config_.sync ? canopen::cia402::pdo_comm::kSynchronousEverySync
                                         : canopen::cia402::pdo_comm::kEventDriven;
  // CiA 301 §7.5.2.36: a mapping may only be changed while the PDO is invalid and its entry
  // count is 0; write the entries, then the count, then make the PDO valid again.
  const auto map_pdo = [&](std::uint16_t comm, std::uint16_t mapping, std::uint32_t cob,
                           const canopen::PdoMap& map) -> SetupResult {
    using canopen::cia402::pdo_comm::kCobId;
    using canopen::cia402::pdo_comm::kInvalid;
    using canopen::cia402::pdo_comm::kTransmissionType;
    if (auto r = sdo.write<std::uint32_t>({comm, kCobId}, kInvalid | cob); !r) return r;
    if (auto r = sdo.write<std::uint8_t>({comm, kTransmissionType}, type); !r) return r;
    if (auto r = sdo.write<std::uint8_t>({mapping, 0}, 0); !r) return r;
    for (std::size_t i = 0; i < map.count; ++i) {
      if (auto r = sdo.write<std::uint32_t>({mapping, static_cast<std::uint8_t>(i + 1)},
                                            map.entries[i].encoded());
          !r) {
        return r;
      }
    }
    if (auto r = sdo.write<std::uint8_t>({mapping, 0}, static_cast<std::uint8_t>(map.count)); !r) {
      return r;
    }
    return sdo.write<std::uint32_t>({comm, kCobId}, cob);
  };
  if (auto r = map_pdo(od::kRpdoCommunication, od::kRpdoMapping, canopen::rpdo_id(1, node),
                       canopen::kRpdo1Map);
      !r) {
    return r;
  }
  if (auto r = map_pdo(od::kTpdoCommunication, od::kTpdoMapping, canopen::tpdo_id(1, node),
                       canopen::kTpdo1Map);
      !r) {
    return r;
  }
  if (auto r = map_pdo(od::kTpdoCommunication + 1, od::kTpdoMapping + 1, canopen::tpdo_id(2, node),
                       canopen::kTpdo2Map);
      !r) {
    return r;
  }
  if (config_.sync) {
    const auto cycle_us = static_cast<std::uint32_t>(std::lround(config_.period_s * 1e6));
    if (auto r = sdo.write<std::uint32_t>({od::kCommunicationCycle, 0}, cycle_us); !r) return r;
  }
  const auto mode = static_cast<std::int8_t>(config_.mode);
  if (auto r = sdo.write<std::int8_t>({od::kModesOfOperation, 0}, mode); !r) return r;
  std::int8_t shown = 0;
  if (auto r = sdo.read<std::int8_t>({od::kModesOfOperationDisplay, 0}, shown); !r) return r;
  if (shown != mode) {
    return SetupResult::failure("node " + std::to_string(node) + ": modes of operation 0x6060 = " +
                                std::to_string(mode) + " written, but 0x6061 displays " +
                                std::to_string(shown) + " (mode not supported by the drive?)");
  }
  return SetupResult::success();
}

void DriveMaster::latch(DriveFault f) noexcept {
  if (fault_ == DriveFault::none) fault_ = f;
}

void DriveMaster::handle(const CanFrame& f) noexcept {
  const canopen::CobInfo info = canopen::classify(f.id);
  if (info.node != config_.node) return;
  std::uint64_t raw = 0;
  switch (info.function) {
    case canopen::Function::tpdo:
      if (info.pdo == 1 && canopen::unpack(canopen::kTpdo1Map, f, 0, raw)) {
        statusword_ = static_cast<std::uint16_t>(raw);
        const State next = canopen::cia402::decode_statusword(statusword_);
        // Latch on entering Fault only, so that a reset that the drive accepts is not undone by
        // the statusword that still shows Fault during the pulse.
        if (in_fault_state(next) && !in_fault_state(state_)) latch(DriveFault::drive_fault);
        state_ = next;
        if (canopen::unpack(canopen::kTpdo1Map, f, 1, raw)) {
          velocity_radps_ =
              velocity_from_wire(static_cast<std::int32_t>(canopen::sign_extend(raw, 32)));
        }
      } else if (info.pdo == 2 && canopen::unpack(canopen::kTpdo2Map, f, 0, raw)) {
        position_m_ =
            static_cast<double>(canopen::sign_extend(raw, 32)) / config_.position_counts_per_m;
        position_seen_ = true;
        ++position_updates_;
      }
      break;
    case canopen::Function::emcy:
      if (const auto e = canopen::decode_emcy(f); e && !e->is_reset()) {
        emcy_ = *e;
        latch(DriveFault::emergency);
      }
      break;
    case canopen::Function::heartbeat:
      if (const auto hb = canopen::decode_heartbeat(f)) {
        heartbeat_seen_ = true;
        nmt_state_ = hb->state;
        // A node leaving OPERATIONAL is a fault; the pre-operational heartbeats it may still
        // send between our NMT start and taking it (one producer period) are not.
        if (hb->state == canopen::NmtState::operational) {
          operational_seen_ = true;
        } else if (operational_seen_) {
          latch(DriveFault::not_operational);
        }
      }
      break;
    default:
      break;
  }
}

void DriveMaster::update(double t_s) noexcept {
  now_s_ = t_s;
  if (last_heartbeat_s_ < 0.0 || heartbeat_seen_) last_heartbeat_s_ = t_s;
  heartbeat_seen_ = false;
  const double silence_s = t_s - last_heartbeat_s_;
  silence_s_ = std::fmax(silence_s_, silence_s);
  if (silence_s > config_.heartbeat_timeout_s) latch(DriveFault::heartbeat_lost);
}

bool DriveMaster::faulted() const noexcept {
  return fault_ != DriveFault::none || (in_fault_state(state_) && reset_grace_ == 0);
}

bool DriveMaster::send_rpdo(double target_radps, bool power_on) noexcept {
  if (reset_grace_ > 0) --reset_grace_;
  const bool stopped = stop_.load(std::memory_order_relaxed) || fault_ != DriveFault::none;
  const bool pulse = reset_pulse_ > 0;
  if (pulse) --reset_pulse_;
  if (stopped) {
    controlword_ = canopen::cia402::master_controlword(state_, Goal::stopped, pulse);
  } else if (!power_on) {
    controlword_ = power_off_controlword(state_, pulse);
  } else {
    controlword_ = canopen::cia402::master_controlword(state_, Goal::enabled, pulse);
  }
  const bool moving = !stopped && power_on && state_ == State::operation_enabled;
  return bus_.send(rpdo(controlword_, moving ? velocity_to_wire(target_radps) : 0));
}

std::string DriveMaster::fault_detail() const {
  if (!faulted()) return {};
  const std::string who = "node " + std::to_string(config_.node) + ": ";
  const auto emcy = [&] {
    return who + format("EMCY 0x%04X (register 0x%02X): %s", emcy_.error_code, emcy_.error_register,
                        canopen::emcy_text(emcy_.error_code));
  };
  const auto drive = [&] {
    if (!in_fault_state(state_)) {
      return who + format("drive went to Fault (statusword now 0x%04X, %s)", statusword_,
                          canopen::cia402::state_name(state_));
    }
    return who + format("drive in %s (statusword 0x%04X)",
                        state_ == State::fault ? "Fault" : "Fault reaction active", statusword_);
  };
  std::string out;
  const auto add = [&out](const std::string& part) { out += (out.empty() ? "" : "; ") + part; };
  switch (fault_) {
    case DriveFault::heartbeat_lost:
      add(who + format("heartbeat lost (none for %.2f s, limit %.2f s)", silence_s_,
                       config_.heartbeat_timeout_s));
      break;
    case DriveFault::emergency:
      add(emcy());
      break;
    case DriveFault::drive_fault:
      add(drive());
      break;
    case DriveFault::not_operational:
      add(who +
          format("left OPERATIONAL (heartbeat state %s)", canopen::nmt_state_name(nmt_state_)));
      break;
    case DriveFault::none:
      break;
  }
  // What else the drive said, after the first cause.
  if (fault_ != DriveFault::emergency && emcy_.error_code != 0) add(emcy());
  if (fault_ != DriveFault::drive_fault && in_fault_state(state_)) add(drive());
  return out;
}

void DriveMaster::quick_stop() noexcept {
  stop_.store(true);
  (void)bus_.send(quick_stop_frame_);
  (void)bus_.send(sync_frame_);
}

void DriveMaster::disable() noexcept {
  stop_.store(true);
  controlword_ = cw::kDisableVoltage;
  (void)bus_.send(disable_frame_);
  (void)bus_.send(sync_frame_);
}

void DriveMaster::reset_fault() noexcept {
  fault_ = DriveFault::none;
  emcy_ = {};
  silence_s_ = 0.0;
  last_heartbeat_s_ = now_s_;
  if (in_fault_state(state_)) {
    reset_pulse_ = kResetPulseCycles;
    reset_grace_ = kResetGraceCycles;
  }
}

}  // namespace rig::socketcan
