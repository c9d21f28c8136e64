// The simulated CiA 402 drive as a CANopen node, driven by hand-written master frames whose byte
// patterns come from CiA 301 (SDO, NMT, SYNC, PDO) and CiA 402 (controlword, statusword).
#include "sim/cia402_drive.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <initializer_list>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "canopen/in_process_bus.hpp"

namespace rig::sim {
namespace {

using canopen::CanFrame;
using canopen::cia402::State;

constexpr double kDt = 1.0e-3;

CanFrame frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  CanFrame f;
  f.id = id;
  f.len = static_cast<std::uint8_t>(bytes.size());
  std::size_t i = 0;
  for (auto b : bytes) f.data[i++] = b;
  return f;
}

std::uint32_t u32_at(const CanFrame& f, std::size_t at) {
  return static_cast<std::uint32_t>(f.data[at]) | static_cast<std::uint32_t>(f.data[at + 1]) << 8 |
         static_cast<std::uint32_t>(f.data[at + 2]) << 16 |
         static_cast<std::uint32_t>(f.data[at + 3]) << 24;
}
std::uint16_t u16_at(const CanFrame& f, std::size_t at) {
  return static_cast<std::uint16_t>(f.data[at] | f.data[at + 1] << 8);
}

ServoDriveParams motor_params() {
  ServoDriveParams p;
  p.inertia_kg_m2 = 1.0e-3;
  p.torque_limit_Nm = 10.0;  // 10000 rad/s^2
  p.speed_limit_radps = 300.0;
  p.overspeed_radps = 330.0;
  return p;
}

struct Rig {
  canopen::InProcessBus bus_;
  canopen::InProcessBus::Endpoint& master_ = bus_.attach();
  canopen::InProcessBus::Endpoint& node_ = bus_.attach();
  InertiaLoad load_{motor_params()};
  Cia402Drive drive_{node_, load_, Cia402DriveConfig{}};
  std::vector<CanFrame> seen_;  // what the master received, since the last clear

  void step(int n = 1) {
    for (int i = 0; i < n; ++i) {
      drive_.step(kDt);
      CanFrame f;
      while (master_.receive(f)) seen_.push_back(f);
    }
  }
  void send(const CanFrame& f) { ASSERT_TRUE(master_.send(f)); }
  std::vector<CanFrame> with_id(std::uint32_t id) const {
    std::vector<CanFrame> out;
    for (const auto& f : seen_) {
      if (f.id == id) out.push_back(f);
    }
    return out;
  }
  // One SDO request to node 1 and the drive's answer on 0x581.
  CanFrame sdo(std::initializer_list<std::uint8_t> request) {
    seen_.clear();
    send(frame(0x601, request));
    step();
    const auto r = with_id(0x581);
    EXPECT_EQ(r.size(), 1u);
    return r.empty() ? CanFrame{} : r.front();
  }
  // Expedited download with size indicated (CiA 301: 0x2F/0x2B/0x23 for 1/2/4 bytes).
  CanFrame write(std::uint16_t index, std::uint8_t sub, std::uint32_t value, int bytes) {
    const std::uint8_t cmd = bytes == 1 ? 0x2F : bytes == 2 ? 0x2B : 0x23;
    return sdo({cmd, static_cast<std::uint8_t>(index), static_cast<std::uint8_t>(index >> 8), sub,
                static_cast<std::uint8_t>(value), static_cast<std::uint8_t>(value >> 8),
                static_cast<std::uint8_t>(value >> 16), static_cast<std::uint8_t>(value >> 24)});
  }
  CanFrame read(std::uint16_t index, std::uint8_t sub) {
    return sdo({0x40, static_cast<std::uint8_t>(index), static_cast<std::uint8_t>(index >> 8), sub,
                0, 0, 0, 0});
  }
  void expect_ok(const CanFrame& r) { EXPECT_EQ(r.data[0], 0x60) << std::hex << u32_at(r, 4); }
  void expect_abort(const CanFrame& r, std::uint32_t code) {
    EXPECT_EQ(r.data[0], 0x80);
    EXPECT_EQ(u32_at(r, 4), code) << std::hex << u32_at(r, 4);
  }
  void controlword(std::uint16_t cw) { expect_ok(write(0x6040, 0, cw, 2)); }
  void boot() {
    step();
    seen_.clear();
  }
  void enable() {
    controlword(0x06);
    controlword(0x0F);
    ASSERT_EQ(drive_.state(), State::operation_enabled);
  }
  void target_rpm(std::int32_t rpm) {
    expect_ok(write(0x60FF, 0, static_cast<std::uint32_t>(rpm), 4));
  }
  void nmt(std::uint8_t command, std::uint8_t node = 1) { send(frame(0x000, {command, node})); }
  // Brings a fresh drive into `s` through the standard's transitions.
  void reach(State s) {
    boot();
    switch (s) {
      case State::switch_on_disabled:
        break;
      case State::ready_to_switch_on:
        controlword(0x06);
        break;
      case State::switched_on:
        controlword(0x06);
        controlword(0x07);
        break;
      case State::operation_enabled:
        // Moving, so that a quick stop has a ramp to run (at standstill it ends at once).
        enable();
        target_rpm(1000);
        step(200);
        break;
      case State::quick_stop_active:
        expect_ok(write(0x605A, 0, 6, 2));  // stay in quick stop active
        enable();
        controlword(0x02);
        break;
      case State::fault_reaction_active:
        enable();
        target_rpm(1000);
        step(200);
        drive_.inject_fault(0x1000, 0);
        break;
      case State::fault:
        drive_.inject_fault(0x1000, 0);
        step();
        break;
      default:
        FAIL();
    }
    ASSERT_EQ(drive_.state(), s);
  }
};

class Drive : public ::testing::Test, protected Rig {};

constexpr double kRpm = 2.0 * std::numbers::pi / 60.0;

// ---- NMT ----

TEST_F(Drive, SendsBootUpMessageOnPowerOnAndEntersPreOperational) {
  step();
  const auto boot = with_id(0x701);
  ASSERT_EQ(boot.size(), 1u);
  EXPECT_EQ(boot[0].len, 1);
  EXPECT_EQ(boot[0].data[0], 0x00);
  EXPECT_EQ(drive_.nmt_state(), canopen::NmtState::pre_operational);
  EXPECT_EQ(drive_.state(), State::switch_on_disabled);  // transition 1 done on its own
}

TEST_F(Drive, FollowsNmtCommandsForItsNodeAndBroadcastOnly) {
  boot();
  nmt(0x01);
  step();
  EXPECT_EQ(drive_.nmt_state(), canopen::NmtState::operational);
  nmt(0x80, 2);  // another node
  step();
  EXPECT_EQ(drive_.nmt_state(), canopen::NmtState::operational);
  nmt(0x02, 0);  // broadcast stop
  step();
  EXPECT_EQ(drive_.nmt_state(), canopen::NmtState::stopped);
  // Stopped: SDO gets no answer.
  seen_.clear();
  send(frame(0x601, {0x40, 0x00, 0x10, 0x00, 0, 0, 0, 0}));
  step();
  EXPECT_TRUE(with_id(0x581).empty());
  nmt(0x80);
  step();
  EXPECT_EQ(drive_.nmt_state(), canopen::NmtState::pre_operational);
}

TEST_F(Drive, ResetCommunicationRestoresCommunicationObjectsAndSendsBootUp) {
  boot();
  expect_ok(write(0x1017, 0, 50, 2));
  expect_ok(write(0x6060, 0, 3, 1));  // application object: survives reset communication
  nmt(0x01);
  step();
  nmt(0x82);
  step();
  ASSERT_EQ(with_id(0x701).size(), 1u);
  EXPECT_EQ(with_id(0x701)[0].data[0], 0x00);
  EXPECT_EQ(drive_.nmt_state(), canopen::NmtState::pre_operational);
  EXPECT_EQ(u16_at(read(0x1017, 0), 4), 0);
  EXPECT_EQ(read(0x6060, 0).data[4], 3);
  nmt(0x81);  // reset node: the application objects too
  step();
  EXPECT_EQ(read(0x6060, 0).data[4], 9);
}

// ---- SDO ----

TEST_F(Drive, AnswersExpeditedUploadOfDeviceType) {
  boot();
  const auto r = read(0x1000, 0);
  // 0x43: upload response, expedited, size indicated, 4 bytes; 0x00020192 LE.
  const std::array<std::uint8_t, 8> expected{0x43, 0x00, 0x10, 0x00, 0x92, 0x01, 0x02, 0x00};
  EXPECT_EQ(r.data, expected);
}

TEST_F(Drive, ExpeditedDownloadIsStoredAndReadBack) {
  boot();
  const auto r = write(0x1017, 0, 20, 2);
  const std::array<std::uint8_t, 8> ack{0x60, 0x17, 0x10, 0x00, 0, 0, 0, 0};
  EXPECT_EQ(r.data, ack);
  const auto back = read(0x1017, 0);
  EXPECT_EQ(back.data[0], 0x4B);  // 2 bytes: n = 2
  EXPECT_EQ(u16_at(back, 4), 20);
}

TEST_F(Drive, SegmentedUploadOfDeviceNameAlternatesToggle) {
  boot();
  const std::string name = Cia402DriveConfig{}.device_name;
  const auto init = read(0x1008, 0);
  EXPECT_EQ(init.data[0], 0x41);  // segmented, size indicated
  ASSERT_EQ(u32_at(init, 4), name.size());
  std::string got;
  bool toggle = false;
  for (int i = 0; i < 10; ++i) {
    const auto seg =
        sdo({static_cast<std::uint8_t>(0x60 | (toggle ? 0x10 : 0)), 0, 0, 0, 0, 0, 0, 0});
    EXPECT_EQ((seg.data[0] & 0x10) != 0, toggle);
    const int unused = (seg.data[0] >> 1) & 0x07;
    got.append(reinterpret_cast<const char*>(&seg.data[1]), static_cast<std::size_t>(7 - unused));
    toggle = !toggle;
    if (seg.data[0] & 0x01) break;
  }
  EXPECT_EQ(got, name);
}

TEST_F(Drive, SegmentedDownloadOfAStringIsStored) {
  boot();
  expect_ok(sdo({0x21, 0x00, 0x20, 0x00, 10, 0, 0, 0}));  // initiate, size 10
  auto r = sdo({0x00, 'a', 'x', 'i', 's', '-', '1', '0'});
  EXPECT_EQ(r.data[0], 0x20);  // segment response, toggle 0
  // Last segment: toggle 1, n = 7 - 3 = 4 (bits 3..1), c = 1: 0x10 | 0x08 | 0x01.
  r = sdo({0x19, ' ', 'k', 'N', 0, 0, 0, 0});
  EXPECT_EQ(r.data[0], 0x30);
  const auto init = read(0x2000, 0);
  ASSERT_EQ(init.data[0], 0x41);
  EXPECT_EQ(u32_at(init, 4), 10u);
  const auto s1 = sdo({0x60, 0, 0, 0, 0, 0, 0, 0});
  const auto s2 = sdo({0x70, 0, 0, 0, 0, 0, 0, 0});
  std::string got(reinterpret_cast<const char*>(&s1.data[1]), 7);
  got.append(reinterpret_cast<const char*>(&s2.data[1]), 3);
  EXPECT_EQ(got, "axis-10 kN");
  EXPECT_EQ(s2.data[0], 0x10 | (4 << 1) | 0x01);
}

TEST_F(Drive, AbortsEveryInvalidAccessWithItsCiA301Code) {
  boot();
  expect_abort(read(0x2FFF, 0), 0x06020000);                            // no object
  expect_abort(read(0x1018, 9), 0x06090011);                            // no sub-index
  expect_abort(write(0x1000, 0, 1, 4), 0x06010002);                     // read only
  expect_abort(write(0x1017, 0, 1, 4), 0x06070012);                     // too long
  expect_abort(write(0x1006, 0, 1, 1), 0x06070013);                     // too short
  expect_abort(write(0x6060, 0, 1, 1), 0x06090030);                     // mode 1 unsupported
  expect_abort(write(0x605A, 0, 3, 2), 0x06090030);                     // quick stop option 3
  expect_abort(sdo({0xC0, 0x00, 0x10, 0x00, 0, 0, 0, 0}), 0x05040001);  // block upload
  expect_abort(sdo({0x60, 0, 0, 0, 0, 0, 0, 0}), 0x05040001);           // segment, no transfer
  expect_abort(write(0x1A00, 1, 0x60410010, 4), 0x06010000);            // mapping of a valid PDO
  expect_abort(write(0x1800, 1, 0x00000190, 4), 0x06090030);            // COB-ID while valid
  expect_abort(write(0x1800, 2, 245, 1), 0x06090030);                   // reserved type
  // The value of the refused writes did not change anything.
  EXPECT_EQ(read(0x6060, 0).data[4], 9);
  EXPECT_EQ(u32_at(read(0x1A00, 1), 4), 0x60410010u);
}

TEST_F(Drive, AbortsAToggleErrorInASegmentedDownload) {
  boot();
  expect_ok(sdo({0x21, 0x00, 0x20, 0x00, 10, 0, 0, 0}));
  expect_abort(sdo({0x10, 'a', 'b', 'c', 'd', 'e', 'f', 'g'}), 0x05030000);  // toggle 1 first
  // The transfer is over: the next segment is not part of any.
  expect_abort(sdo({0x00, 'a', 'b', 'c', 'd', 'e', 'f', 'g'}), 0x05040001);
}

TEST_F(Drive, AbortsASegmentedTransferThatWaitsPastTheTimeout) {
  boot();
  expect_ok(sdo({0x21, 0x00, 0x20, 0x00, 10, 0, 0, 0}));
  seen_.clear();
  step(900);
  EXPECT_TRUE(with_id(0x581).empty());  // 0.9 s < 1 s
  step(200);
  const auto r = with_id(0x581);
  ASSERT_EQ(r.size(), 1u);
  expect_abort(r[0], 0x05040000);
}

TEST_F(Drive, RefusesMappingsThatCannotBeMapped) {
  boot();
  expect_ok(write(0x1800, 1, 0x80000181, 4));  // invalidate TPDO1
  expect_ok(write(0x1A00, 0, 0, 1));
  expect_abort(write(0x1A00, 1, 0x10000020, 4), 0x06040041);  // device type: not mappable
  expect_abort(write(0x1A00, 1, 0x60640010, 4), 0x06040041);  // 16 bits of an INTEGER32
  expect_abort(write(0x1A00, 1, 0x2FFF0020, 4), 0x06020000);  // no such object
  expect_ok(write(0x1A00, 1, 0x60640020, 4));
  expect_ok(write(0x1A00, 2, 0x606C0020, 4));
  expect_ok(write(0x1A00, 3, 0x60410010, 4));
  expect_abort(write(0x1A00, 0, 3, 1), 0x06040042);  // 80 bits > 64
  expect_abort(write(0x1A00, 0, 9, 1), 0x06040042);  // more than 8 entries
  // RPDO: a read-only object cannot be received.
  expect_ok(write(0x1400, 1, 0x80000201, 4));
  expect_ok(write(0x1600, 0, 0, 1));
  expect_abort(write(0x1600, 1, 0x60410010, 4), 0x06040041);
}

// ---- PDOs ----

TEST_F(Drive, TransmitsTheTpdoMappingWrittenOverSdoAtEachSync) {
  load_.motor().reset({0.0, 5.0, 0.0});  // 5 rad x 1 mm/rad = 5 mm -> 5000 counts
  boot();
  // CiA 301 §7.5.2.36 order: invalidate, count 0, entries, count, validate.
  expect_ok(write(0x1801, 1, 0x80000281, 4));
  expect_ok(write(0x1A01, 0, 0, 1));
  expect_ok(write(0x1A01, 1, 0x60410010, 4));
  expect_ok(write(0x1A01, 2, 0x60640020, 4));
  expect_ok(write(0x1A01, 3, 0x60610008, 4));
  expect_ok(write(0x1A01, 0, 3, 1));
  expect_ok(write(0x1801, 1, 0x00000281, 4));
  // Pre-operational: no PDOs.
  seen_.clear();
  send(frame(0x080, {}));
  step();
  EXPECT_TRUE(with_id(0x281).empty());
  nmt(0x01);
  step();
  seen_.clear();
  send(frame(0x080, {}));
  step();
  const auto t = with_id(0x281);
  ASSERT_EQ(t.size(), 1u);
  ASSERT_EQ(t[0].len, 7);
  EXPECT_EQ(u16_at(t[0], 0), 0x0240);  // switch on disabled 0x40 + remote 0x200
  EXPECT_EQ(static_cast<std::int32_t>(u32_at(t[0], 2)), 5000);
  EXPECT_EQ(t[0].data[6], 9);  // modes display: CSV
}

TEST_F(Drive, AppliesASynchronousRpdoAtTheNextSyncAndReportsItInTpdo1) {
  boot();
  nmt(0x01);
  step();
  // RPDO1: controlword 0x0006 (shutdown), target velocity 0.
  send(frame(0x201, {0x06, 0x00, 0, 0, 0, 0}));
  step();
  EXPECT_EQ(drive_.state(), State::switch_on_disabled);  // waits for the SYNC
  seen_.clear();
  send(frame(0x080, {}));
  step();
  EXPECT_EQ(drive_.state(), State::ready_to_switch_on);
  const auto t = with_id(0x181);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].len, 6);
  // Ready to switch on 0x21, voltage enabled 0x10, remote 0x200.
  EXPECT_EQ(u16_at(t[0], 0), 0x0231);
}

TEST_F(Drive, RunsTheMotorAtThePdoTargetInOperationEnabled) {
  boot();
  nmt(0x01);
  step();
  const std::int32_t rpm = 1000;
  const auto v = static_cast<std::uint32_t>(rpm);
  for (const std::uint8_t cw : {std::uint8_t{0x06}, std::uint8_t{0x0F}, std::uint8_t{0x0F}}) {
    send(frame(0x201, {cw, 0x00, static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v >> 8),
                       static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 24)}));
    send(frame(0x080, {}));
    step();
  }
  for (int i = 0; i < 300; ++i) {
    send(frame(0x080, {}));
    step();
  }
  EXPECT_EQ(drive_.state(), State::operation_enabled);
  EXPECT_NEAR(load_.motor().speed_radps(), rpm * kRpm, 0.5);
  seen_.clear();
  send(frame(0x080, {}));
  step();
  const auto t = with_id(0x181);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(u16_at(t[0], 0) & 0x06F, 0x027);  // operation enabled
  EXPECT_NE(u16_at(t[0], 0) & 0x0400, 0);     // target reached (within 20 rpm)
  EXPECT_NEAR(static_cast<std::int32_t>(u32_at(t[0], 2)), rpm, 5);
}

TEST_F(Drive, ShortRpdoIsDroppedWithAnEmcy) {
  boot();
  nmt(0x01);
  step();
  seen_.clear();
  send(frame(0x201, {0x06, 0x00}));
  send(frame(0x080, {}));
  step();
  EXPECT_EQ(drive_.state(), State::switch_on_disabled);
  const auto e = with_id(0x081);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(u16_at(e[0], 0), 0x8210);
}

TEST_F(Drive, ProducesHeartbeatsAtThePeriodOf0x1017) {
  boot();
  expect_ok(write(0x1017, 0, 20, 2));
  seen_.clear();
  std::vector<int> at;
  for (int k = 1; k <= 100; ++k) {
    const auto before = with_id(0x701).size();
    step();
    if (with_id(0x701).size() > before) at.push_back(k);
  }
  ASSERT_EQ(at.size(), 5u);
  for (std::size_t i = 1; i < at.size(); ++i) EXPECT_EQ(at[i] - at[i - 1], 20);
  EXPECT_EQ(with_id(0x701)[0].data[0], 0x7F);  // pre-operational
}

// ---- CiA 402 state machine ----

enum Cmd { kDv, kQs, kSh, kSo, kEn, kRst };
constexpr std::uint16_t kCw[] = {0x00, 0x02, 0x06, 0x07, 0x0F, 0x80};

TEST(Cia402StateMachine, EveryCommandFromEveryStateLeadsWhereCiA402Says) {
  using S = State;
  // Rows: disable voltage, quick stop, shutdown, switch on, enable operation, 0x80 (fault reset
  // edge; elsewhere bits 0-3 = 0 read as disable voltage). IEC 61800-7-201 fig. 11.
  struct Row {
    S from;
    S to[6];
  };
  const S sod = S::switch_on_disabled, rts = S::ready_to_switch_on, so = S::switched_on,
          oe = S::operation_enabled, qsa = S::quick_stop_active, fra = S::fault_reaction_active,
          flt = S::fault;
  const Row table[] = {
      {sod, {sod, sod, rts, sod, sod, sod}},  // 2
      {rts, {sod, sod, rts, so, oe, sod}},    // 7, 3, 3+4
      {so, {sod, sod, rts, so, oe, sod}},     // 10, 6, 4
      {oe, {sod, qsa, rts, so, oe, sod}},     // 9, 11, 8, 5
      {qsa, {sod, qsa, qsa, qsa, oe, sod}},   // 12, 16 (option 6)
      {fra, {fra, fra, fra, fra, fra, fra}},  // commands ignored
      {flt, {flt, flt, flt, flt, flt, sod}},  // 15 on the edge only
  };
  for (const auto& row : table) {
    for (int c = kDv; c <= kRst; ++c) {
      auto rig = std::make_unique<Rig>();  // a fresh drive for each pair
      rig->reach(row.from);
      rig->expect_ok(rig->write(0x6040, 0, kCw[c], 2));
      EXPECT_EQ(rig->drive_.state(), row.to[c])
          << canopen::cia402::state_name(row.from) << " + controlword 0x" << std::hex << kCw[c];
    }
  }
}

TEST_F(Drive, FaultResetActsOnlyOnTheRisingEdgeOfBit7) {
  boot();
  drive_.inject_fault(0x1000, 0);
  step();
  ASSERT_EQ(drive_.state(), State::fault);
  seen_.clear();
  controlword(0x80);
  EXPECT_EQ(drive_.state(), State::switch_on_disabled);
  const auto e = with_id(0x081);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(u16_at(e[0], 0), 0x0000);  // EMCY error reset
  drive_.inject_fault(0x1000, 0);
  step();
  ASSERT_EQ(drive_.state(), State::fault);
  controlword(0x80);  // bit 7 still high from before: no edge
  EXPECT_EQ(drive_.state(), State::fault);
  controlword(0x8F);
  EXPECT_EQ(drive_.state(), State::fault);
  controlword(0x00);
  EXPECT_EQ(drive_.state(), State::fault);
  controlword(0x80);
  EXPECT_EQ(drive_.state(), State::switch_on_disabled);
}

TEST_F(Drive, QuickStopDeceleratesAtTheQuickStopRateThenDisables) {
  boot();
  expect_ok(write(0x6085, 0, 600, 4));  // 600 rpm/s = 62.8 rad/s^2
  enable();
  target_rpm(1000);
  step(300);
  const double v0 = load_.motor().speed_radps();
  ASSERT_NEAR(v0, 1000 * kRpm, 0.5);
  controlword(0x02);
  EXPECT_EQ(drive_.state(), State::quick_stop_active);
  step(500);
  // Ramp by hand: v0 - a t, with the speed loop lagging by a / (2 pi Kv) = 0.25 rad/s.
  const double a = 600 * kRpm;
  EXPECT_NEAR(load_.motor().speed_radps(), v0 - a * 0.501, 1.0);
  EXPECT_EQ(drive_.state(), State::quick_stop_active);
  EXPECT_EQ(drive_.statusword() & 0x0020, 0);  // bit 5 low: quick stop in progress
  step(1100);                                  // v0 / a = 1.67 s in all
  EXPECT_EQ(drive_.state(), State::quick_stop_active);
  step(300);
  EXPECT_EQ(drive_.state(), State::switch_on_disabled);  // option 2: then disabled
  EXPECT_NEAR(load_.motor().speed_radps(), 0.0, 0.5);
}

TEST_F(Drive, OtherStatesRemoveTheTorqueAndTheMotorCoasts) {
  boot();
  enable();
  target_rpm(1000);
  step(300);
  const double v0 = load_.motor().speed_radps();
  controlword(0x07);  // disable operation (5)
  EXPECT_EQ(drive_.state(), State::switched_on);
  step(100);
  EXPECT_FALSE(load_.motor().enabled());
  EXPECT_NEAR(load_.motor().speed_radps(), v0, 1e-6);  // frictionless inertia: no braking
}

TEST_F(Drive, OverSpeedSendsEmcyAndFaults) {
  boot();
  enable();
  load_.motor().reset({340.0, 0.0, 0.0});  // back-driven past 330 rad/s
  seen_.clear();
  step(3);
  EXPECT_EQ(drive_.state(), State::fault);
  const auto e = with_id(0x081);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].len, 8);
  EXPECT_EQ(u16_at(e[0], 0), 0x8400);
  EXPECT_EQ(e[0].data[2], 0x01);  // error register: generic
  EXPECT_EQ(u16_at(read(0x603F, 0), 4), 0x8400);
  EXPECT_EQ(read(0x1001, 0).data[4], 0x01);
  EXPECT_FALSE(load_.motor().enabled());
}

TEST_F(Drive, LostSyncInOperationEnabledFaults) {
  boot();
  expect_ok(write(0x1006, 0, 1000, 4));  // 1 ms; fault after 3 periods (0x2102)
  nmt(0x01);
  step();
  enable();
  for (int i = 0; i < 10; ++i) {
    send(frame(0x080, {}));
    step();
  }
  seen_.clear();
  step(2);
  EXPECT_EQ(drive_.state(), State::operation_enabled);
  step(3);
  EXPECT_NE(drive_.state(), State::operation_enabled);
  const auto e = with_id(0x081);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(u16_at(e[0], 0), 0x8100);
  EXPECT_EQ(e[0].data[2], 0x11);  // generic + communication
  step(5);
  EXPECT_EQ(drive_.state(), State::fault);  // at standstill: fault reaction done at once
}

TEST_F(Drive, VelocityInCountsPerSecondUsesTheEncoderResolution) {
  boot();
  expect_ok(write(0x2100, 0, 1, 1));     // counts/s
  expect_ok(write(0x608F, 1, 4096, 4));  // 4096 counts per rev
  enable();
  target_rpm(4096 * 5);  // 5 rev/s
  step(300);
  EXPECT_NEAR(load_.motor().speed_radps(), 5 * 2 * std::numbers::pi, 0.1);
  EXPECT_NEAR(static_cast<std::int32_t>(u32_at(read(0x606C, 0), 4)), 4096 * 5, 20);
}

}  // namespace
}  // namespace rig::sim
