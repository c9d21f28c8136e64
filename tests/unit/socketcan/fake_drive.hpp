#pragma once
// A small scripted CiA 402 node for the master's tests: an object dictionary of byte strings,
// an SDO server (expedited and segmented, both ways), NMT, heartbeat, PDOs built from the
// mappings the master wrote into its dictionary, and the profile's state transitions for the
// commands it receives. Every SDO write is logged in order. Faults and aborts are injected.

#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "canopen/bytes.hpp"
#include "canopen/cia402.hpp"
#include "canopen/emcy.hpp"
#include "canopen/in_process_bus.hpp"
#include "canopen/nmt.hpp"
#include "canopen/pdo.hpp"
#include "canopen/sdo.hpp"

namespace rig::socketcan::testing {

namespace co = rig::canopen;
namespace od = co::cia402::od;
using co::cia402::State;

inline std::uint32_t key(co::Multiplexer m) {
  return (std::uint32_t{m.index} << 8) | m.sub;
}

class FakeDrive {
 public:
  FakeDrive(co::CanBus& bus, co::NodeId node) : bus_(bus), node_(node) {
    set<std::int8_t>({od::kModesOfOperationDisplay, 0}, 0);
    set<std::uint16_t>({od::kStatusword, 0}, 0);
  }

  template <class T>
  void set(co::Multiplexer m, T v) {
    std::vector<std::uint8_t> b(sizeof(T));
    co::put<T>(b.data(), v);
    od_[key(m)] = b;
  }
  void set_bytes(co::Multiplexer m, std::vector<std::uint8_t> b) { od_[key(m)] = std::move(b); }
  template <class T>
  T get(co::Multiplexer m) const {
    return co::get<T>(od_.at(key(m)).data());
  }
  const std::vector<std::uint8_t>& bytes(co::Multiplexer m) const { return od_.at(key(m)); }
  bool has(co::Multiplexer m) const { return od_.count(key(m)) != 0; }

  // Steps the node: answers every frame waiting for it; emits a heartbeat every heartbeat_ms.
  void step(double t_s) {
    co::CanFrame f;
    while (bus_.receive(f)) on_frame(f);
    if (heartbeats && nmt_ != co::NmtState::boot_up && booted_ &&
        t_s - last_hb_ >= 1e-3 * heartbeat_ms()) {
      last_hb_ = t_s;
      (void)bus_.send(co::encode_heartbeat(node_, nmt_));
    }
  }

  void inject_fault(std::uint16_t emcy_code) {
    state_ = State::fault;
    if (emcy_code != 0) {
      co::Emcy e;
      e.node = node_;
      e.error_code = emcy_code;
      e.error_register = co::error_register::kGeneric | co::error_register::kCurrent;
      (void)bus_.send(co::encode_emcy(e));
    }
  }

  State state_ = State::switch_on_disabled;
  bool heartbeats = true;
  bool answer_sdo = true;
  bool mode_supported = true;
  bool accept_fault_reset = true;  // false: the cause persists, the drive stays in Fault
  std::map<std::uint32_t, std::uint32_t> abort_on_write;  // key -> abort code
  std::vector<std::pair<co::Multiplexer, std::vector<std::uint8_t>>> writes;
  std::vector<std::uint16_t> controlwords;  // every RPDO's controlword
  std::vector<std::int32_t> target_velocities;
  int fault_reset_edges = 0;
  std::int32_t position_counts = 0;
  std::int32_t velocity_wire = 0;
  co::NmtState nmt() const { return nmt_; }

 private:
  std::uint16_t heartbeat_ms() const {
    return has({od::kProducerHeartbeat, 0}) ? get<std::uint16_t>({od::kProducerHeartbeat, 0})
                                            : 1000;
  }

  co::PdoMap mapping(std::uint16_t index) const {
    co::PdoMap m;
    if (!has({index, 0})) return m;
    m.count = get<std::uint8_t>({index, 0});
    for (std::size_t i = 0; i < m.count; ++i) {
      m.entries[i] =
          co::PdoEntry::decode(get<std::uint32_t>({index, static_cast<std::uint8_t>(i + 1)}));
    }
    return m;
  }
  bool pdo_valid(std::uint16_t comm, std::uint32_t cob) const {
    return has({comm, 1}) && get<std::uint32_t>({comm, 1}) == cob;
  }

  void on_frame(const co::CanFrame& f) {
    if (const auto n = co::decode_nmt(f); n && (n->node == 0 || n->node == node_)) {
      switch (n->command) {
        case co::NmtCommand::reset_communication:
        case co::NmtCommand::reset_node:
          booted_ = true;
          nmt_ = co::NmtState::pre_operational;
          (void)bus_.send(co::encode_heartbeat(node_, co::NmtState::boot_up));
          break;
        case co::NmtCommand::start:
          nmt_ = co::NmtState::operational;
          break;
        case co::NmtCommand::stop:
          nmt_ = co::NmtState::stopped;
          break;
        case co::NmtCommand::enter_pre_operational:
          nmt_ = co::NmtState::pre_operational;
          break;
      }
      return;
    }
    if (f.id == co::sdo_rx_id(node_)) {
      if (answer_sdo) on_sdo(f);
      return;
    }
    if (co::is_sync(f) && nmt_ == co::NmtState::operational) {
      on_sync();
      return;
    }
    if (f.id == co::rpdo_id(1, node_) && nmt_ == co::NmtState::operational) on_rpdo(f);
  }

  void on_rpdo(const co::CanFrame& f) {
    const co::PdoMap m = mapping(od::kRpdoMapping);
    std::uint64_t cw = 0, v = 0;
    if (!co::unpack(m, f, 0, cw) || !co::unpack(m, f, 1, v)) return;
    const auto c = static_cast<std::uint16_t>(cw);
    controlwords.push_back(c);
    target_velocities.push_back(static_cast<std::int32_t>(co::sign_extend(v, 32)));
    const bool edge = (c & 0x80) && !(last_cw_ & 0x80);
    last_cw_ = c;
    using co::cia402::Command;
    const Command cmd = co::cia402::decode_controlword(c);
    if (state_ == State::fault) {
      if (edge) {
        ++fault_reset_edges;
        if (accept_fault_reset) state_ = State::switch_on_disabled;
      }
      return;
    }
    switch (cmd) {
      case Command::disable_voltage:
        state_ = State::switch_on_disabled;
        break;
      case Command::quick_stop:
        state_ = state_ == State::operation_enabled || state_ == State::quick_stop_active
                     ? State::quick_stop_active
                     : State::switch_on_disabled;
        break;
      case Command::shutdown:
        if (state_ == State::switch_on_disabled || state_ == State::switched_on ||
            state_ == State::operation_enabled) {
          state_ = State::ready_to_switch_on;
        }
        break;
      case Command::switch_on:
        if (state_ == State::ready_to_switch_on || state_ == State::operation_enabled) {
          state_ = State::switched_on;
        }
        break;
      case Command::enable_operation:
        if (state_ == State::switched_on) state_ = State::operation_enabled;
        break;
      case Command::fault_reset:
        break;
    }
  }

  void on_sync() {
    const std::uint64_t sw = co::cia402::statusword_bits(state_) | co::cia402::sw::kVoltageEnabled;
    const std::uint64_t values1[] = {sw, static_cast<std::uint32_t>(velocity_wire)};
    if (pdo_valid(od::kTpdoCommunication, co::tpdo_id(1, node_))) {
      co::CanFrame f;
      f.id = co::tpdo_id(1, node_);
      co::pack(mapping(od::kTpdoMapping), values1, f);
      (void)bus_.send(f);
    }
    if (pdo_valid(od::kTpdoCommunication + 1, co::tpdo_id(2, node_))) {
      const std::uint64_t values2[] = {static_cast<std::uint32_t>(position_counts)};
      co::CanFrame f;
      f.id = co::tpdo_id(2, node_);
      co::pack(mapping(od::kTpdoMapping + 1), values2, f);
      (void)bus_.send(f);
    }
  }

  void write(co::Multiplexer m, std::vector<std::uint8_t> b) {
    writes.emplace_back(m, b);
    if (m.index == od::kModesOfOperation && mode_supported) {
      set_bytes({od::kModesOfOperationDisplay, 0}, b);
    }
    od_[key(m)] = std::move(b);
  }

  void on_sdo(const co::CanFrame& f) {
    const auto r = co::decode_sdo_request(f);
    if (!r) return;
    using T = co::SdoRequestType;
    switch (r->type) {
      case T::download_initiate: {
        if (auto a = abort_on_write.find(key(r->mux)); a != abort_on_write.end()) {
          (void)bus_.send(co::sdo_server_abort(node_, r->mux, a->second));
          return;
        }
        if (r->expedited) {
          write(r->mux, {r->data.begin(), r->data.begin() + static_cast<long>(r->data_len)});
        } else {
          seg_mux_ = r->mux;
          seg_buf_.clear();
          toggle_ = false;
        }
        (void)bus_.send(co::sdo_download_initiate_response(node_, r->mux));
        return;
      }
      case T::download_segment:
        if (r->toggle != toggle_) {
          (void)bus_.send(
              co::sdo_server_abort(node_, seg_mux_, co::sdo_abort::kToggleNotAlternated));
          return;
        }
        seg_buf_.insert(seg_buf_.end(), r->data.begin(),
                        r->data.begin() + static_cast<long>(r->data_len));
        (void)bus_.send(co::sdo_download_segment_response(node_, toggle_));
        toggle_ = !toggle_;
        if (r->last) write(seg_mux_, seg_buf_);
        return;
      case T::upload_initiate: {
        if (!has(r->mux)) {
          (void)bus_.send(co::sdo_server_abort(node_, r->mux, co::sdo_abort::kNoObject));
          return;
        }
        const auto& b = bytes(r->mux);
        if (b.size() <= 4) {
          (void)bus_.send(co::sdo_upload_expedited_response(node_, r->mux, b.data(), b.size()));
        } else {
          seg_mux_ = r->mux;
          seg_buf_ = b;
          seg_at_ = 0;
          toggle_ = false;
          (void)bus_.send(co::sdo_upload_initiate_response(node_, r->mux,
                                                           static_cast<std::uint32_t>(b.size())));
        }
        return;
      }
      case T::upload_segment: {
        const bool t = break_toggle ? !r->toggle : r->toggle;
        const std::size_t n = std::min<std::size_t>(7, seg_buf_.size() - seg_at_);
        const bool last = seg_at_ + n >= seg_buf_.size();
        (void)bus_.send(
            co::sdo_upload_segment_response(node_, t, seg_buf_.data() + seg_at_, n, last));
        seg_at_ += n;
        return;
      }
      case T::abort:
        client_aborts.push_back(r->abort_code);
        return;
    }
  }

 public:
  bool break_toggle = false;
  std::vector<std::uint32_t> client_aborts;

 private:
  co::CanBus& bus_;
  co::NodeId node_;
  std::map<std::uint32_t, std::vector<std::uint8_t>> od_;
  co::NmtState nmt_ = co::NmtState::boot_up;
  bool booted_ = false;
  double last_hb_ = -1e9;
  std::uint16_t last_cw_ = 0;
  co::Multiplexer seg_mux_;
  std::vector<std::uint8_t> seg_buf_;
  std::size_t seg_at_ = 0;
  bool toggle_ = false;
};

}  // namespace rig::socketcan::testing
