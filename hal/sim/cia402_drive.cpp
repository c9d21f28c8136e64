#include "sim/cia402_drive.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "canopen/emcy.hpp"
#include "canopen/profile.hpp"
#include "sim/eha_plant.hpp"

namespace rig::sim {

using canopen::CanFrame;
using canopen::Multiplexer;
using canopen::cia402::Command;
using canopen::cia402::State;
namespace od = canopen::cia402::od;
namespace ab = canopen::sdo_abort;
namespace er = canopen::error_register;

namespace {

constexpr std::uint32_t kDeviceTypeServo = 0x00020192;  // CiA 402, servo drive (bit 17)
constexpr std::uint32_t kPdoInvalid = canopen::cia402::pdo_comm::kInvalid;
constexpr std::uint32_t kCobExtended = 0x20000000u;  // COB-ID bit 29: 29-bit identifier
constexpr std::uint16_t kUserLabel = 0x2000;         // VISIBLE_STRING, rw (segmented download)
constexpr std::uint16_t kVelocityUnit = 0x2100;
constexpr std::uint16_t kPositionCountsPerM = 0x2101;
constexpr std::uint16_t kSyncLossPeriods = 0x2102;
constexpr std::uint16_t kQuickStopOption = 0x605A;
constexpr std::uint16_t kVelocityWindow = 0x606D;
constexpr std::uint16_t kProfileAccel = 0x6083;
constexpr std::uint16_t kProfileDecel = 0x6084;
constexpr std::uint16_t kQuickStopDecel = 0x6085;
constexpr std::uint16_t kEncoderResolution = 0x608F;
constexpr std::uint16_t kSupportedModes = 0x6502;
// 0x6502 bit (mode - 1): pv (3) -> bit 2, csv (9) -> bit 8.
constexpr std::uint32_t kSupportedModeBits = (1u << 2) | (1u << 8);
constexpr std::int8_t kModePv = 3;
constexpr std::int8_t kModeCsv = 9;

std::int32_t saturate_i32(double v) noexcept {
  if (!std::isfinite(v)) return 0;
  constexpr double lo = std::numeric_limits<std::int32_t>::min();
  constexpr double hi = std::numeric_limits<std::int32_t>::max();
  return static_cast<std::int32_t>(std::lround(std::fmin(std::fmax(v, lo), hi)));
}

std::uint64_t raw_i32(std::int32_t v) noexcept {
  return static_cast<std::uint32_t>(v);
}

bool quick_stop_option_valid(std::int64_t o) noexcept {
  return o == 0 || o == 1 || o == 2 || o == 5 || o == 6;
}

}  // namespace

// ---- loads ----

bool InertiaLoad::advance(double dt_s) noexcept {
  motor_.advance(dt_s, 0.0, motor_.suggested_step_s());
  return std::isfinite(motor_.speed_radps());
}

EhaLoad::EhaLoad(EhaPlant& plant) noexcept
    : plant_(plant), max_step_s_(suggested_step_s(plant.params())) {}

ServoDriveModel& EhaLoad::motor() noexcept {
  return plant_.drive();
}

bool EhaLoad::advance(double dt_s) noexcept {
  return plant_.advance_to(plant_.time_s() + dt_s, max_step_s_);
}

double EhaLoad::load_position_m() const noexcept {
  return plant_.state().position_m;
}

// ---- construction ----

Cia402Drive::Cia402Drive(canopen::CanBus& bus, MotorLoad& load, const Cia402DriveConfig& config)
    : bus_(bus), load_(load), config_(config), sdo_(od_, config.node, config.sdo_timeout_s) {
  build_dictionary();
  od_.set_hook(this);
  load_.motor().set_enabled(false);
  refresh_actuals();
}

void Cia402Drive::add_pdo(Pdo& pdo, std::uint16_t comm, std::uint16_t mapping, std::uint32_t cob,
                          std::uint8_t type, const canopen::PdoMap& map, bool receive) {
  using canopen::cia402::pdo_comm::kCobId;
  using canopen::cia402::pdo_comm::kTransmissionType;
  od_.add({comm, 0}, OdType::u8, OdAccess::ro, 2);
  pdo.cob = &od_.add({comm, kCobId}, OdType::u32, OdAccess::rw, cob);
  pdo.type = &od_.add({comm, kTransmissionType}, OdType::u8, OdAccess::rw, type);
  pdo.count = &od_.add({mapping, 0}, OdType::u8, OdAccess::rw, map.count);
  for (std::size_t i = 0; i < canopen::kPdoMaxEntries; ++i) {
    const std::uint64_t initial = i < map.count ? map.entries[i].encoded() : 0;
    pdo.entries[i] =
        &od_.add({mapping, static_cast<std::uint8_t>(i + 1)}, OdType::u32, OdAccess::rw, initial);
  }
  pdo.receive = receive;
}

void Cia402Drive::build_dictionary() {
  const auto node = config_.node;
  const auto ro = OdAccess::ro;
  const auto rw = OdAccess::rw;
  od_.add({od::kDeviceType, 0}, OdType::u32, ro, kDeviceTypeServo);
  error_register_ = &od_.add({od::kErrorRegister, 0}, OdType::u8, ro, 0, true);
  cycle_us_ = &od_.add({od::kCommunicationCycle, 0}, OdType::u32, rw, 0);
  od_.add_string({0x1008, 0}, ro, config_.device_name);
  heartbeat_ms_ = &od_.add({od::kProducerHeartbeat, 0}, OdType::u16, rw, config_.heartbeat_ms);
  od_.add({0x1018, 0}, OdType::u8, ro, 4);
  od_.add({0x1018, 1}, OdType::u32, ro, config_.vendor_id);
  od_.add({0x1018, 2}, OdType::u32, ro, config_.product_code);
  od_.add({0x1018, 3}, OdType::u32, ro, config_.revision);
  od_.add({0x1018, 4}, OdType::u32, ro, config_.serial);
  constexpr std::uint8_t kEverySync = canopen::cia402::pdo_comm::kSynchronousEverySync;
  add_pdo(rpdo1_, od::kRpdoCommunication, od::kRpdoMapping, canopen::rpdo_id(1, node), kEverySync,
          canopen::kRpdo1Map, true);
  add_pdo(tpdo1_, od::kTpdoCommunication, od::kTpdoMapping, canopen::tpdo_id(1, node), kEverySync,
          canopen::kTpdo1Map, false);
  add_pdo(tpdo2_, od::kTpdoCommunication + 1, od::kTpdoMapping + 1, canopen::tpdo_id(2, node),
          kEverySync, canopen::kTpdo2Map, false);
  od_.add_string({kUserLabel, 0}, rw, "");
  velocity_unit_ = &od_.add({kVelocityUnit, 0}, OdType::u8, rw,
                            static_cast<std::uint8_t>(config_.velocity_unit));
  position_counts_per_m_ =
      &od_.add({kPositionCountsPerM, 0}, OdType::u32, rw, config_.position_counts_per_m);
  sync_loss_periods_ = &od_.add({kSyncLossPeriods, 0}, OdType::u32, rw, config_.sync_loss_periods);
  error_code_ = &od_.add({od::kErrorCode, 0}, OdType::u16, ro, 0, true);
  controlword_ = &od_.add({od::kControlword, 0}, OdType::u16, rw, 0, true);
  statusword_ = &od_.add({od::kStatusword, 0}, OdType::u16, ro, 0, true);
  quick_stop_option_ = &od_.add({kQuickStopOption, 0}, OdType::i16, rw,
                                static_cast<std::uint16_t>(config_.quick_stop_option));
  mode_ = &od_.add({od::kModesOfOperation, 0}, OdType::i8, rw,
                   static_cast<std::uint8_t>(config_.mode), true);
  mode_display_ = &od_.add({od::kModesOfOperationDisplay, 0}, OdType::i8, ro,
                           static_cast<std::uint8_t>(config_.mode), true);
  position_actual_ = &od_.add({od::kPositionActual, 0}, OdType::i32, ro, 0, true);
  velocity_actual_ = &od_.add({od::kVelocityActual, 0}, OdType::i32, ro, 0, true);
  velocity_window_ = &od_.add({kVelocityWindow, 0}, OdType::u16, rw, 20);
  profile_accel_ = &od_.add({kProfileAccel, 0}, OdType::u32, rw, config_.profile_accel, true);
  profile_decel_ = &od_.add({kProfileDecel, 0}, OdType::u32, rw, config_.profile_accel, true);
  quick_stop_decel_ =
      &od_.add({kQuickStopDecel, 0}, OdType::u32, rw, config_.quick_stop_decel, true);
  od_.add({kEncoderResolution, 0}, OdType::u8, ro, 2);
  counts_per_rev_ = &od_.add({kEncoderResolution, 1}, OdType::u32, rw, config_.counts_per_rev);
  motor_revs_ = &od_.add({kEncoderResolution, 2}, OdType::u32, rw, 1);
  target_velocity_ = &od_.add({od::kTargetVelocity, 0}, OdType::i32, rw, 0, true);
  od_.add({kSupportedModes, 0}, OdType::u32, ro, kSupportedModeBits);
  for (Pdo* p : {&rpdo1_, &tpdo1_, &tpdo2_}) rebuild_map(*p);
}

// ---- object dictionary hook ----

Cia402Drive::Pdo* Cia402Drive::pdo_of(std::uint16_t index) noexcept {
  switch (index) {
    case od::kRpdoCommunication:
    case od::kRpdoMapping:
      return &rpdo1_;
    case od::kTpdoCommunication:
    case od::kTpdoMapping:
      return &tpdo1_;
    case od::kTpdoCommunication + 1:
    case od::kTpdoMapping + 1:
      return &tpdo2_;
    default:
      return nullptr;
  }
}

bool Cia402Drive::pdo_valid(const Pdo& pdo) const noexcept {
  return (pdo.cob->value & kPdoInvalid) == 0;
}

std::uint32_t Cia402Drive::check_mapping_entry(const Pdo& pdo, std::uint32_t entry) const noexcept {
  const auto e = canopen::PdoEntry::decode(entry);
  const OdEntry* target = od_.find({e.index, e.sub});
  if (target == nullptr) return ab::kNoObject;
  // An RPDO writes its objects, so they must be writable; a TPDO only reads them.
  if (!target->mappable || (pdo.receive && !target->writable())) return ab::kCannotMap;
  if (e.bits != 8 * od_type_size(target->type)) return ab::kCannotMap;
  return 0;
}

std::uint32_t Cia402Drive::check_write(const OdEntry& e, std::uint64_t value) noexcept {
  const auto index = e.mux.index;
  switch (index) {
    case od::kModesOfOperation: {
      const auto m = canopen::sign_extend(value, 8);
      return m == kModePv || m == kModeCsv ? 0 : ab::kValueRange;
    }
    case kQuickStopOption:
      return quick_stop_option_valid(canopen::sign_extend(value, 16)) ? 0 : ab::kValueRange;
    case kVelocityUnit:
      return value <= 1 ? 0 : ab::kValueRange;
    case kEncoderResolution:
    case kPositionCountsPerM:
    case kSyncLossPeriods:
      return value == 0 ? ab::kValueTooLow : 0;
    default:
      break;
  }
  Pdo* pdo = pdo_of(index);
  if (pdo == nullptr) return 0;
  const bool comm =
      index < od::kRpdoMapping || (index >= od::kTpdoCommunication && index < od::kTpdoMapping);
  if (comm) {
    if (e.mux.sub == canopen::cia402::pdo_comm::kCobId) {
      // CiA 301 §7.5.2.35: bits 0-10 may change only while the PDO is invalid; 29-bit
      // identifiers and the reserved bits 11-28 are not supported here.
      const auto v = static_cast<std::uint32_t>(value);
      if ((v & kCobExtended) != 0 || (v & 0x1FFFF800u) != 0) return ab::kValueRange;
      const bool was_valid = pdo_valid(*pdo);
      const bool stays_valid = (v & kPdoInvalid) == 0;
      if (was_valid && stays_valid && (v & 0x7FFu) != (pdo->cob->value & 0x7FFu)) {
        return ab::kValueRange;
      }
      return 0;
    }
    // Transmission type: 0..240 synchronous, 254/255 event-driven; 241..253 not supported.
    return value <= 240 || value >= 254 ? 0 : ab::kValueRange;
  }
  // Mapping (CiA 301 §7.5.2.36): only while the PDO is invalid, entries only while the count
  // is 0; the count is checked against the entries it enables.
  if (pdo_valid(*pdo)) return ab::kUnsupportedAccess;
  if (e.mux.sub == 0) {
    if (value > canopen::kPdoMaxEntries) return ab::kPdoLengthExceeded;
    std::size_t bits = 0;
    for (std::size_t i = 0; i < value; ++i) {
      const auto entry = static_cast<std::uint32_t>(pdo->entries[i]->value);
      if (const auto code = check_mapping_entry(*pdo, entry)) return code;
      bits += entry & 0xFFu;
    }
    return bits > 8 * canopen::kPdoMaxBytes ? ab::kPdoLengthExceeded : 0;
  }
  if (pdo->count->value != 0) return ab::kUnsupportedAccess;
  return value == 0 ? 0 : check_mapping_entry(*pdo, static_cast<std::uint32_t>(value));
}

void Cia402Drive::written(const OdEntry& e) noexcept {
  if (&e == controlword_) {
    on_controlword(static_cast<std::uint16_t>(e.value));
  } else if (&e == heartbeat_ms_) {
    next_heartbeat_s_ = now_s_ + static_cast<double>(e.value) * 1e-3;
  } else if (&e == cycle_us_) {
    last_sync_s_ = now_s_;
  } else if (&e == mode_) {
    mode_display_->value = mode_->value;
  } else if (Pdo* pdo = pdo_of(e.mux.index)) {
    rebuild_map(*pdo);
  }
}

void Cia402Drive::rebuild_map(Pdo& pdo) noexcept {
  pdo.map.count = static_cast<std::size_t>(pdo.count->value);
  for (std::size_t i = 0; i < pdo.map.count; ++i) {
    pdo.map.entries[i] =
        canopen::PdoEntry::decode(static_cast<std::uint32_t>(pdo.entries[i]->value));
    pdo.targets[i] = od_.find({pdo.map.entries[i].index, pdo.map.entries[i].sub});
  }
  pdo.syncs = 0;
  pdo.has_pending = false;
  pdo.sent_once = false;
}

// ---- units ----

double Cia402Drive::velocity_from_wire(double v) const noexcept {
  // rpm: 2 pi / 60 rad/s each; counts/s: 2 pi / (increments per revolution) rad/s each.
  if (velocity_unit_->value == static_cast<std::uint8_t>(DriveVelocityUnit::rpm)) {
    return v * 2.0 * std::numbers::pi / 60.0;
  }
  const double per_rev =
      static_cast<double>(counts_per_rev_->value) / static_cast<double>(motor_revs_->value);
  return v * 2.0 * std::numbers::pi / per_rev;
}

double Cia402Drive::velocity_to_wire(double radps) const noexcept {
  return radps / velocity_from_wire(1.0);
}

// ---- cycle ----

void Cia402Drive::step(double dt_s) noexcept {
  if (!powered_) {
    powered_ = true;
    boot(true);
  }
  now_s_ += dt_s;
  CanFrame f;
  while (bus_.receive(f)) handle(f);
  run_motor(dt_s);
  refresh_actuals();
  if (nmt_ == canopen::NmtState::operational) {
    for (Pdo* p : {&tpdo1_, &tpdo2_}) {
      if (pdo_valid(*p) && p->type->value >= 254) send_tpdo(*p);
    }
  }
  const auto hb_ms = heartbeat_ms_->value;
  // The tolerance absorbs the rounding of summed dt (1 ms steps do not add to exact multiples).
  if (hb_ms > 0 && now_s_ + 1e-9 >= next_heartbeat_s_) {
    (void)bus_.send(canopen::encode_heartbeat(config_.node, nmt_));
    const double period = static_cast<double>(hb_ms) * 1e-3;
    next_heartbeat_s_ += period;
    if (next_heartbeat_s_ < now_s_) next_heartbeat_s_ = now_s_ + period;
  }
  if (sdo_.poll(now_s_, f)) (void)bus_.send(f);
}

void Cia402Drive::boot(bool application) noexcept {
  // Reset node restores the whole dictionary, reset communication 0x1000-0x1FFF only
  // (CiA 301 §7.3.2.2.1); either ends in pre-operational after a boot-up message.
  if (application) {
    od_.reset(0x0000, 0xFFFF);
    load_.motor().clear_fault();
    state_ = State::not_ready_to_switch_on;
    last_controlword_ = 0;
    enter(State::switch_on_disabled);  // transition 1: self-test done
  } else {
    od_.reset(0x1000, 0x1FFF);
  }
  for (Pdo* p : {&rpdo1_, &tpdo1_, &tpdo2_}) rebuild_map(*p);
  sdo_.reset();
  (void)bus_.send(canopen::encode_heartbeat(config_.node, canopen::NmtState::boot_up));
  nmt_ = canopen::NmtState::pre_operational;
  next_heartbeat_s_ = now_s_ + static_cast<double>(heartbeat_ms_->value) * 1e-3;
  last_sync_s_ = now_s_;
}

void Cia402Drive::handle(const CanFrame& f) noexcept {
  if (f.rtr) return;
  if (f.id == canopen::cob::kNmt) {
    handle_nmt(f);
    return;
  }
  if (nmt_ == canopen::NmtState::stopped) return;
  if (canopen::is_sync(f)) {
    on_sync();
    return;
  }
  if (f.id == canopen::sdo_rx_id(config_.node)) {
    CanFrame response;
    if (sdo_.handle(f, now_s_, response)) (void)bus_.send(response);
    return;
  }
  if (nmt_ != canopen::NmtState::operational || !pdo_valid(rpdo1_) ||
      f.id != (rpdo1_.cob->value & 0x7FFu)) {
    return;
  }
  if (f.len < rpdo1_.map.bytes()) {
    send_emcy(drive_error::kPdoLength);  // CiA 301: PDO not processed due to length error
    return;
  }
  if (rpdo1_.type->value <= 240) {
    rpdo1_.pending = f;
    rpdo1_.has_pending = true;
  } else {
    apply_rpdo(rpdo1_, f);
  }
}

void Cia402Drive::handle_nmt(const CanFrame& f) noexcept {
  const auto m = canopen::decode_nmt(f);
  if (!m || (m->node != 0 && m->node != config_.node)) return;
  using canopen::NmtCommand;
  using canopen::NmtState;
  switch (m->command) {
    case NmtCommand::start:
      nmt_ = NmtState::operational;
      break;
    case NmtCommand::stop:
      nmt_ = NmtState::stopped;
      sdo_.reset();
      break;
    case NmtCommand::enter_pre_operational:
      nmt_ = NmtState::pre_operational;
      break;
    case NmtCommand::reset_node:
      boot(true);
      break;
    case NmtCommand::reset_communication:
      boot(false);
      break;
  }
}

void Cia402Drive::on_sync() noexcept {
  last_sync_s_ = now_s_;
  if (nmt_ != canopen::NmtState::operational) return;
  if (rpdo1_.has_pending) {
    rpdo1_.has_pending = false;
    apply_rpdo(rpdo1_, rpdo1_.pending);
  }
  for (Pdo* p : {&tpdo1_, &tpdo2_}) {
    const auto type = p->type->value;
    if (!pdo_valid(*p) || type > 240) continue;
    // Type 0 (acyclic synchronous) is sent at every SYNC here: the values change every cycle.
    if (++p->syncs < type) continue;
    p->syncs = 0;
    refresh_actuals();
    send_tpdo(*p);
  }
}

void Cia402Drive::apply_rpdo(Pdo& pdo, const CanFrame& f) noexcept {
  for (std::size_t i = 0; i < pdo.map.count; ++i) {
    std::uint64_t raw = 0;
    if (pdo.targets[i] == nullptr || !canopen::unpack(pdo.map, f, i, raw)) continue;
    (void)od_.write_value(*pdo.targets[i], raw);  // a refused value is dropped, as by a drive
  }
}

void Cia402Drive::send_tpdo(Pdo& pdo) noexcept {
  std::uint64_t values[canopen::kPdoMaxEntries] = {};
  for (std::size_t i = 0; i < pdo.map.count; ++i) {
    values[i] = pdo.targets[i] != nullptr ? pdo.targets[i]->value : 0;
  }
  CanFrame f;
  f.id = static_cast<std::uint32_t>(pdo.cob->value & 0x7FFu);
  canopen::pack(pdo.map, values, f);
  // Event-driven TPDOs go out on change only.
  if (pdo.type->value >= 254 && pdo.sent_once && f.len == pdo.last_sent.len &&
      f.data == pdo.last_sent.data) {
    return;
  }
  pdo.last_sent = f;
  pdo.sent_once = true;
  (void)bus_.send(f);
}

void Cia402Drive::send_emcy(std::uint16_t code) noexcept {
  if (nmt_ != canopen::NmtState::pre_operational && nmt_ != canopen::NmtState::operational) {
    return;
  }
  canopen::Emcy e;
  e.node = config_.node;
  e.error_code = code;
  e.error_register = static_cast<std::uint8_t>(error_register_->value);
  (void)bus_.send(canopen::encode_emcy(e));
}

// ---- CiA 402 state machine ----

void Cia402Drive::on_controlword(std::uint16_t cw) noexcept {
  const bool reset_edge = (cw & 0x80u) != 0 && (last_controlword_ & 0x80u) == 0;
  last_controlword_ = cw;
  if (state_ == State::fault) {
    if (reset_edge) reset_fault();  // 15
    return;
  }
  const Command c = canopen::cia402::decode_controlword(static_cast<std::uint16_t>(cw & ~0x80u));
  const bool off = c == Command::disable_voltage || c == Command::quick_stop;
  switch (state_) {
    case State::switch_on_disabled:
      if (c == Command::shutdown) enter(State::ready_to_switch_on);  // 2
      break;
    case State::ready_to_switch_on:
      if (off) enter(State::switch_on_disabled);                            // 7
      if (c == Command::switch_on) enter(State::switched_on);               // 3
      if (c == Command::enable_operation) enter(State::operation_enabled);  // 3 + 4
      break;
    case State::switched_on:
      if (off) enter(State::switch_on_disabled);                            // 10
      if (c == Command::shutdown) enter(State::ready_to_switch_on);         // 6
      if (c == Command::enable_operation) enter(State::operation_enabled);  // 4
      break;
    case State::operation_enabled:
      if (c == Command::disable_voltage) enter(State::switch_on_disabled);  // 9
      if (c == Command::quick_stop) enter(State::quick_stop_active);        // 11
      if (c == Command::shutdown) enter(State::ready_to_switch_on);         // 8
      if (c == Command::switch_on) enter(State::switched_on);               // 5
      break;
    case State::quick_stop_active: {
      if (c == Command::disable_voltage) enter(State::switch_on_disabled);  // 12
      const auto option = canopen::sign_extend(quick_stop_option_->value, 16);
      if (c == Command::enable_operation && (option == 5 || option == 6)) {
        enter(State::operation_enabled);  // 16
      }
      break;
    }
    default:
      break;  // not ready, fault reaction active: commands are ignored
  }
}

void Cia402Drive::enter(State s) noexcept {
  if (s == State::operation_enabled && state_ != State::operation_enabled) {
    // Bumpless: the ramp starts at the motor's speed; the SYNC monitor starts afresh.
    ramp_radps_ = load_.motor().speed_radps();
    last_sync_s_ = now_s_;
  }
  state_ = s;
  statusword_->value = statusword();
}

void Cia402Drive::inject_fault(std::uint16_t error_code, std::uint8_t error_register) noexcept {
  fault(error_code, error_register, false);
}

void Cia402Drive::fault(std::uint16_t code, std::uint8_t error_register, bool coast) noexcept {
  if (state_ == State::fault || state_ == State::fault_reaction_active) return;
  error_code_->value = code;
  error_register_->value |= static_cast<std::uint8_t>(error_register | er::kGeneric);
  send_emcy(code);
  reaction_coast_ = coast;
  enter(State::fault_reaction_active);  // 13
}

void Cia402Drive::reset_fault() noexcept {
  load_.motor().clear_fault();
  error_code_->value = 0;
  error_register_->value = 0;
  send_emcy(0);  // "error reset / no error"
  enter(State::switch_on_disabled);
}

double Cia402Drive::ramp_towards(double target, double rate, double dt_s) const noexcept {
  if (!(rate > 0.0)) return target;
  const double max_step = rate * dt_s;
  const double diff = target - ramp_radps_;
  if (std::fabs(diff) <= max_step) return target;
  return ramp_radps_ + std::copysign(max_step, diff);
}

void Cia402Drive::run_motor(double dt_s) noexcept {
  ServoDriveModel& motor = load_.motor();
  if (motor.overspeed()) fault(drive_error::kOverSpeed, 0, true);
  const double cycle_s = static_cast<double>(cycle_us_->value) * 1e-6;
  if (state_ == State::operation_enabled && cycle_s > 0.0 &&
      now_s_ - last_sync_s_ > static_cast<double>(sync_loss_periods_->value) * cycle_s) {
    fault(drive_error::kSyncLost, er::kCommunication, false);
  }
  const double qs_rate = velocity_from_wire(static_cast<double>(quick_stop_decel_->value));
  const bool standstill = std::fabs(motor.speed_radps()) < config_.standstill_radps;
  bool enable = false;
  switch (state_) {
    case State::operation_enabled: {
      const double target = velocity_from_wire(
          static_cast<double>(canopen::sign_extend(target_velocity_->value, 32)));
      if (canopen::sign_extend(mode_->value, 8) == kModePv) {
        // Profile velocity: towards the target on the profile acceleration, slowing down on the
        // profile deceleration.
        const bool speeding_up = std::fabs(target) > std::fabs(ramp_radps_);
        const auto& rate = speeding_up ? *profile_accel_ : *profile_decel_;
        ramp_radps_ =
            ramp_towards(target, velocity_from_wire(static_cast<double>(rate.value)), dt_s);
      } else {
        ramp_radps_ = target;  // cyclic synchronous: the master's profile, per SYNC
      }
      enable = true;
      break;
    }
    case State::quick_stop_active: {
      const auto option = canopen::sign_extend(quick_stop_option_->value, 16);
      if (option == 0) {
        enter(State::switch_on_disabled);  // "disable drive function": coast
        break;
      }
      ramp_radps_ = ramp_towards(0.0, qs_rate, dt_s);
      enable = true;
      if (ramp_radps_ == 0.0 && standstill && (option == 1 || option == 2)) {
        enter(State::switch_on_disabled);  // 12, automatic at standstill
        enable = false;
      }
      break;
    }
    case State::fault_reaction_active:
      if (reaction_coast_) {
        enter(State::fault);  // 14: the torque is already off (over-speed)
        break;
      }
      ramp_radps_ = ramp_towards(0.0, qs_rate, dt_s);
      enable = true;
      if (ramp_radps_ == 0.0 && standstill) {
        enter(State::fault);  // 14
        enable = false;
      }
      break;
    default:
      break;
  }
  if (motor.enabled() != enable) motor.set_enabled(enable);
  if (!enable) ramp_radps_ = motor.speed_radps();
  motor.set_speed_command_radps(enable ? ramp_radps_ : 0.0);
  if (!load_.advance(dt_s)) fault(drive_error::kLoadFailure, er::kManufacturer, true);
}

std::uint16_t Cia402Drive::statusword() const noexcept {
  namespace sw = canopen::cia402::sw;
  auto bits = canopen::cia402::statusword_bits(state_);
  switch (state_) {
    case State::ready_to_switch_on:
    case State::switched_on:
    case State::operation_enabled:
    case State::quick_stop_active:
    case State::fault_reaction_active:
      bits |= sw::kVoltageEnabled;
      break;
    default:
      break;
  }
  bits |= sw::kRemote;  // the controlword comes over the network
  const double speed = load_.motor().speed_radps();
  bool reached = false;
  if (state_ == State::operation_enabled) {
    const double target =
        velocity_from_wire(static_cast<double>(canopen::sign_extend(target_velocity_->value, 32)));
    reached = std::fabs(speed - target) <=
              velocity_from_wire(static_cast<double>(velocity_window_->value));
  } else if (state_ == State::quick_stop_active) {
    reached = std::fabs(speed) < config_.standstill_radps;
  }
  if (reached) bits |= sw::kTargetReached;
  return static_cast<std::uint16_t>(bits);
}

void Cia402Drive::refresh_actuals() noexcept {
  statusword_->value = statusword();
  velocity_actual_->value = raw_i32(saturate_i32(velocity_to_wire(load_.motor().speed_radps())));
  position_actual_->value = raw_i32(
      saturate_i32(load_.load_position_m() * static_cast<double>(position_counts_per_m_->value)));
  mode_display_->value = mode_->value;
}

}  // namespace rig::sim
