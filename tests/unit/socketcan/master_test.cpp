#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "canopen/profile.hpp"
#include "fake_drive.hpp"
#include "socketcan/sdo_client.hpp"
#include "socketcan/socketcan_backend.hpp"
#include "support/allocation_counter.hpp"

namespace rig::socketcan {
namespace {

using testing::FakeDrive;
namespace co = rig::canopen;
namespace od = co::cia402::od;
using co::cia402::State;

struct Rig {
  co::InProcessBus bus;
  co::InProcessBus::Endpoint& master = bus.attach();
  co::InProcessBus::Endpoint& drive_end = bus.attach();
  FakeDrive drive{drive_end, 1};
  double t = 0.0;
  Waiter waiter{[this] { return t; },
                [this] {
                  t += 1e-4;
                  drive.step(t);
                }};

  SocketCanConfig config(double hb_timeout_s = 0.1) const {
    DriveEntry e;
    e.drive.node = 1;
    e.drive.heartbeat_timeout_s = hb_timeout_s;
    e.drive.velocity_unit = VelocityUnit::rpm;
    e.drive.position_counts_per_m = 1.0e6;
    return {"vcan0", {e}};
  }
  // The station's hydraulics, which the backend's drives follow (off: Ready to switch on).
  Hydraulics hydraulics = Hydraulics::off;
  // One loop cycle of 1 ms: the drive answers what it received, then read, then write.
  StepStatus cycle(SocketCanBackend& b, Sample& s, double speed = 0.0) {
    t += 1e-3;
    drive.step(t);
    s.t_s = t;
    const StepStatus r = b.read(s);
    CommandSet c;
    c.ch[0].drive_speed_radps = speed;
    c.station.hydraulics = hydraulics;
    const StepStatus w = b.write(c);
    return r == StepStatus::ok && w == StepStatus::ok ? StepStatus::ok : StepStatus::error;
  }
};

TEST(SdoClient, ExpeditedWriteAndReadReachTheDictionary) {
  Rig rig;
  SdoClient sdo(rig.master, 1, rig.waiter);
  ASSERT_TRUE(sdo.write<std::uint16_t>({0x1017, 0}, 250));
  EXPECT_EQ(rig.drive.get<std::uint16_t>({0x1017, 0}), 250);
  std::uint16_t back = 0;
  ASSERT_TRUE(sdo.read<std::uint16_t>({0x1017, 0}, back));
  EXPECT_EQ(back, 250);
}

TEST(SdoClient, SegmentedTransfersCarryLongValuesBothWays) {
  Rig rig;
  SdoClient sdo(rig.master, 1, rig.waiter);
  const std::string name = "pump-drive EHA 002";  // 18 bytes: 3 segments, last with 4 bytes
  ASSERT_TRUE(
      sdo.download({0x1008, 0}, reinterpret_cast<const std::uint8_t*>(name.data()), name.size()));
  const auto& stored = rig.drive.bytes({0x1008, 0});
  EXPECT_EQ(std::string(stored.begin(), stored.end()), name);
  std::vector<std::uint8_t> out;
  ASSERT_TRUE(sdo.upload({0x1008, 0}, out));
  EXPECT_EQ(std::string(out.begin(), out.end()), name);
}

TEST(SdoClient, AbortIsReportedWithCodeAndMeaning) {
  Rig rig;
  rig.drive.abort_on_write[testing::key({0x6060, 0})] = co::sdo_abort::kValueRange;
  SdoClient sdo(rig.master, 1, rig.waiter);
  const auto r = sdo.write<std::int8_t>({0x6060, 0}, 9);
  ASSERT_FALSE(r);
  EXPECT_NE(r.reason.find("0x6060:00"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("0x06090030"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("value range"), std::string::npos) << r.reason;
  std::int32_t v = 0;
  const auto missing = sdo.read<std::int32_t>({0x2000, 1}, v);
  EXPECT_NE(missing.reason.find("does not exist"), std::string::npos) << missing.reason;
}

TEST(SdoClient, SilentServerTimesOutAndIsToldSo) {
  Rig rig;
  rig.drive.answer_sdo = false;
  SdoClient sdo(rig.master, 1, rig.waiter, 0.05);
  const double t0 = rig.t;
  const auto r = sdo.write<std::uint16_t>({0x1017, 0}, 20);
  ASSERT_FALSE(r);
  EXPECT_NE(r.reason.find("no response within 50 ms"), std::string::npos) << r.reason;
  EXPECT_NEAR(rig.t - t0, 0.05, 1e-3);
}

TEST(SdoClient, ToggleThatDoesNotAlternateAbortsTheUpload) {
  Rig rig;
  rig.drive.set_bytes({0x1008, 0}, std::vector<std::uint8_t>(12, 0x41));
  rig.drive.break_toggle = true;
  SdoClient sdo(rig.master, 1, rig.waiter);
  std::vector<std::uint8_t> out;
  const auto r = sdo.upload({0x1008, 0}, out);
  ASSERT_FALSE(r);
  EXPECT_NE(r.reason.find("toggle"), std::string::npos);
  rig.drive.step(rig.t);
  ASSERT_EQ(rig.drive.client_aborts.size(), 1u);
  EXPECT_EQ(rig.drive.client_aborts[0], co::sdo_abort::kToggleNotAlternated);
}

TEST(DriveMaster, StartUpWritesHeartbeatMappingsCycleAndModeThenStarts) {
  Rig rig;
  SocketCanBackend b(rig.config(), &rig.master, rig.waiter);
  ASSERT_TRUE(b.open()) << b.open().reason;
  auto& d = rig.drive;
  EXPECT_EQ(d.get<std::uint16_t>({od::kProducerHeartbeat, 0}), 20);
  EXPECT_EQ(d.get<std::uint32_t>({0x1400, 1}), 0x201u);
  EXPECT_EQ(d.get<std::uint8_t>({0x1600, 0}), 2);
  EXPECT_EQ(d.get<std::uint32_t>({0x1600, 1}), 0x60400010u);
  EXPECT_EQ(d.get<std::uint32_t>({0x1600, 2}), 0x60FF0020u);
  EXPECT_EQ(d.get<std::uint32_t>({0x1800, 1}), 0x181u);
  EXPECT_EQ(d.get<std::uint8_t>({0x1800, 2}), 1);
  EXPECT_EQ(d.get<std::uint32_t>({0x1A00, 1}), 0x60410010u);
  EXPECT_EQ(d.get<std::uint32_t>({0x1A00, 2}), 0x606C0020u);
  EXPECT_EQ(d.get<std::uint32_t>({0x1801, 1}), 0x281u);
  EXPECT_EQ(d.get<std::uint32_t>({0x1A01, 1}), 0x60640020u);
  EXPECT_EQ(d.get<std::uint32_t>({od::kCommunicationCycle, 0}), 1000u);
  EXPECT_EQ(d.get<std::int8_t>({od::kModesOfOperation, 0}), 9);
  d.step(rig.t);  // the NMT start is the last frame open() sent
  EXPECT_EQ(d.nmt(), co::NmtState::operational);
  // CiA 301 order for each mapping: invalidate, count 0, entries, count, validate.
  std::vector<std::uint32_t> order;
  for (const auto& [m, v] : d.writes) {
    if (m.index == 0x1600 || m.index == 0x1400) order.push_back(testing::key(m));
  }
  const std::vector<std::uint32_t> expected{testing::key({0x1400, 1}), testing::key({0x1400, 2}),
                                            testing::key({0x1600, 0}), testing::key({0x1600, 1}),
                                            testing::key({0x1600, 2}), testing::key({0x1600, 0}),
                                            testing::key({0x1400, 1})};
  EXPECT_EQ(order, expected);
}

TEST(DriveMaster, ModeTheDriveDoesNotDisplayFailsStartUp) {
  Rig rig;
  rig.drive.mode_supported = false;
  SocketCanBackend b(rig.config(), &rig.master, rig.waiter);
  const auto r = b.open();
  ASSERT_FALSE(r);
  EXPECT_NE(r.reason.find("0x6061 displays 0"), std::string::npos) << r.reason;
}

TEST(DriveMaster, NoBootUpIsAClearError) {
  Rig rig;
  co::InProcessBus lonely;
  auto& only = lonely.attach();
  auto cfg = rig.config();
  SocketCanBackend b(cfg, &only, rig.waiter);
  const auto r = b.open();
  ASSERT_FALSE(r);
  EXPECT_NE(r.reason.find("no boot-up"), std::string::npos) << r.reason;
}

struct Running : ::testing::Test {
  Rig rig;
  SocketCanBackend backend{rig.config(), &rig.master, rig.waiter};
  Sample s;
  void SetUp() override {
    ASSERT_TRUE(backend.open());
    rig.hydraulics = Hydraulics::low;  // the station pressurised: the drive may be enabled
    for (int i = 0; i < 10; ++i) (void)rig.cycle(backend, s);
  }
  // Cycles until the drive reports `state` (at most `limit`); the number taken.
  int cycles_until(State state, int limit = 50) {
    int n = 0;
    while (rig.drive.state_ != state && n < limit) {
      (void)rig.cycle(backend, s);
      ++n;
    }
    return n;
  }
  // The loop's reaction to a fault: safe(), then the station (FAULT) writes hydraulics off.
  void trip() {
    backend.safe();
    rig.hydraulics = Hydraulics::off;
  }
};

TEST_F(Running, WalksTheDriveToOperationEnabled) {
  EXPECT_EQ(rig.drive.state_, State::operation_enabled);
  EXPECT_TRUE(backend.drive(0).operation_enabled());
  const auto& cws = rig.drive.controlwords;
  // shutdown, switch on and enable operation each appear, in this order.
  const auto at = [&](std::uint16_t c) {
    return std::find(cws.begin(), cws.end(), c) - cws.begin();
  };
  EXPECT_LT(at(0x06), at(0x07));
  EXPECT_LT(at(0x07), at(0x0F));
  EXPECT_EQ(cws.back(), 0x0F);
}

TEST_F(Running, EachCycleSendsOneSyncAndOneRpdo) {
  rig.drive.heartbeats = false;  // count only the master's frames
  rig.t += 1e-3;
  rig.drive.step(rig.t);  // answers the last cycle: the drive's queue is now empty
  const std::size_t before = rig.bus.frames();
  s.t_s = rig.t;
  (void)backend.read(s);
  CommandSet c;
  (void)backend.write(c);
  EXPECT_EQ(rig.bus.frames() - before, 2u);
  co::CanFrame f;
  std::vector<std::uint32_t> ids;
  while (rig.drive_end.pending() > 0 && rig.drive_end.receive(f)) ids.push_back(f.id);
  EXPECT_EQ(ids, (std::vector<std::uint32_t>{0x080, 0x201}));
}

TEST_F(Running, SpeedGoesOutInRpmAndPositionComesBackInMetres) {
  rig.drive.position_counts = 12345;  // 12.345 mm at 1e6 counts/m
  const double radps = 100.0;
  (void)rig.cycle(backend, s, radps);
  (void)rig.cycle(backend, s, radps);
  const auto expected_rpm =
      static_cast<std::int32_t>(std::lround(radps * 60.0 / (2 * std::numbers::pi)));
  EXPECT_EQ(rig.drive.target_velocities.back(), expected_rpm);  // 955 rpm
  EXPECT_NEAR(s.ch[0].position_m, 0.012345, 1e-12);
  EXPECT_TRUE(s.ch[0].valid(Signal::position));
  EXPECT_EQ(s.ch[0].fault[static_cast<std::size_t>(Signal::force)], Fault::missing);
}

TEST_F(Running, HeartbeatSilenceBeyondTimeoutIsAFault) {
  rig.drive.heartbeats = false;
  StepStatus st = StepStatus::ok;
  int cycles = 0;
  while (st == StepStatus::ok && cycles < 500) {
    st = rig.cycle(backend, s);
    ++cycles;
  }
  EXPECT_EQ(st, StepStatus::error);
  EXPECT_EQ(backend.drive(0).fault(), DriveFault::heartbeat_lost);
  // Producer every 20 ms, consumer 100 ms: the fault comes after 100 ms of silence, not before.
  EXPECT_GE(cycles, 80);
  EXPECT_LE(cycles, 125);
  (void)rig.cycle(backend, s);
  EXPECT_EQ(rig.drive.controlwords.back(), 0x02);  // quick stop while faulted
}

TEST_F(Running, EmergencyIsAFaultWithItsCodeStored) {
  rig.drive.inject_fault(0x2310);
  (void)rig.cycle(backend, s);
  EXPECT_EQ(rig.cycle(backend, s), StepStatus::error);
  EXPECT_EQ(backend.drive(0).fault(), DriveFault::emergency);
  EXPECT_EQ(backend.drive(0).last_emcy().error_code, 0x2310);
  EXPECT_EQ(backend.drive(0).last_emcy().error_register, 0x03);
  EXPECT_EQ(backend.drive(0).state(), State::fault);
}

TEST_F(Running, FaultIsResetOnlyWhenTheOperatorAsks) {
  rig.drive.inject_fault(0);
  (void)rig.cycle(backend, s);
  trip();
  for (int i = 0; i < 200; ++i) (void)rig.cycle(backend, s);
  EXPECT_EQ(rig.drive.state_, State::fault);
  EXPECT_EQ(rig.drive.fault_reset_edges, 0);
  for (std::size_t i = rig.drive.controlwords.size() - 150; i < rig.drive.controlwords.size();
       ++i) {
    EXPECT_EQ(rig.drive.controlwords[i] & 0x80, 0);
  }
  backend.reset_faults();
  for (int i = 0; i < 20; ++i) EXPECT_EQ(rig.cycle(backend, s), StepStatus::ok) << "cycle " << i;
  EXPECT_EQ(rig.drive.fault_reset_edges, 1);
  // Out of Fault, but the reset enables nothing: the station's hydraulics are still off.
  EXPECT_EQ(rig.drive.state_, State::switch_on_disabled);
}

TEST_F(Running, SafeSendsQuickStopWithZeroSpeedAndHoldsIt) {
  (void)rig.cycle(backend, s, 50.0);
  backend.safe();
  rig.drive.step(rig.t);
  EXPECT_EQ(rig.drive.controlwords.back(), 0x02);
  EXPECT_EQ(rig.drive.target_velocities.back(), 0);
  EXPECT_EQ(rig.drive.state_, State::quick_stop_active);
  // Still pressurised: the quick stop is final all the same, whatever speed is asked for.
  const std::size_t from = rig.drive.controlwords.size();
  for (int i = 0; i < 200; ++i) (void)rig.cycle(backend, s, 50.0);
  rig.drive.step(rig.t);
  for (std::size_t i = from; i < rig.drive.controlwords.size(); ++i) {
    ASSERT_EQ(rig.drive.controlwords[i], 0x02) << "RPDO " << i;
    ASSERT_EQ(rig.drive.target_velocities[i], 0) << "RPDO " << i;
  }
  EXPECT_EQ(rig.drive.state_, State::quick_stop_active);
  backend.close();
  rig.drive.step(rig.t);
  EXPECT_EQ(rig.drive.controlwords.back(), 0x00);
  EXPECT_EQ(rig.drive.state_, State::switch_on_disabled);
}

TEST_F(Running, QuickStopEndsOnlyWhenTheHydraulicsGoFromOffToOn) {
  backend.safe();
  for (int i = 0; i < 20; ++i) (void)rig.cycle(backend, s, 50.0);
  ASSERT_EQ(rig.drive.state_, State::quick_stop_active);
  rig.hydraulics = Hydraulics::high;  // on -> on: no transition
  for (int i = 0; i < 20; ++i) (void)rig.cycle(backend, s, 50.0);
  EXPECT_EQ(rig.drive.state_, State::quick_stop_active);
  rig.hydraulics = Hydraulics::off;
  for (int i = 0; i < 20; ++i) (void)rig.cycle(backend, s, 50.0);
  EXPECT_NE(rig.drive.state_, State::operation_enabled);
  EXPECT_EQ(rig.drive.target_velocities.back(), 0);
  rig.hydraulics = Hydraulics::low;
  // Quick stop active -> switch on disabled (0x00) -> ready (0x06) -> switched on (0x07) ->
  // operation enabled (0x0F): each step an RPDO and a TPDO round trip of about two cycles.
  EXPECT_LT(cycles_until(State::operation_enabled), 15);
  ASSERT_EQ(rig.drive.state_, State::operation_enabled);
  (void)rig.cycle(backend, s, 50.0);
  (void)rig.cycle(backend, s, 50.0);
  EXPECT_EQ(rig.drive.controlwords.back(), 0x0F);
  EXPECT_EQ(rig.drive.target_velocities.back(),
            static_cast<std::int32_t>(std::lround(50.0 * 60.0 / (2 * std::numbers::pi))));
}

TEST_F(Running, HydraulicsOffShutsTheDriveDownToReadyToSwitchOn) {
  rig.hydraulics = Hydraulics::off;
  rig.drive.step(rig.t);  // takes the last RPDO sent with the hydraulics on
  const std::size_t from = rig.drive.controlwords.size();
  for (int i = 0; i < 20; ++i) (void)rig.cycle(backend, s, 50.0);
  rig.drive.step(rig.t);
  for (std::size_t i = from; i < rig.drive.controlwords.size(); ++i) {
    ASSERT_EQ(rig.drive.controlwords[i], 0x06) << "RPDO " << i;
    ASSERT_EQ(rig.drive.target_velocities[i], 0) << "RPDO " << i;
  }
  EXPECT_EQ(rig.drive.state_, State::ready_to_switch_on);
  EXPECT_EQ(rig.cycle(backend, s), StepStatus::ok) << "powered off is not a fault";
  rig.hydraulics = Hydraulics::low;
  EXPECT_LT(cycles_until(State::operation_enabled), 10);
}

TEST(DriveMaster, AStationThatNeverPressurisesLeavesTheDriveReadyToSwitchOn) {
  Rig rig;
  SocketCanBackend b(rig.config(), &rig.master, rig.waiter);
  ASSERT_TRUE(b.open());
  Sample s;
  for (int i = 0; i < 50; ++i) ASSERT_EQ(rig.cycle(b, s, 50.0), StepStatus::ok);
  ASSERT_FALSE(rig.drive.controlwords.empty());
  for (const auto c : rig.drive.controlwords) EXPECT_EQ(c, 0x06);
  for (const auto v : rig.drive.target_velocities) EXPECT_EQ(v, 0);
  EXPECT_EQ(rig.drive.state_, State::ready_to_switch_on);
}

TEST_F(Running, ResetClearsALostHeartbeatPulsesFaultResetAndEnablesOnlyAfterRepressurising) {
  rig.drive.heartbeats = false;
  int n = 0;
  while (backend.drive(0).fault() != DriveFault::heartbeat_lost && n < 500) {
    (void)rig.cycle(backend, s);
    ++n;
  }
  ASSERT_EQ(backend.drive(0).fault(), DriveFault::heartbeat_lost);
  trip();
  rig.drive.inject_fault(0);  // and the drive went to Fault as well
  for (int i = 0; i < 20; ++i) EXPECT_EQ(rig.cycle(backend, s), StepStatus::error);
  rig.drive.heartbeats = true;  // the node is back, but the latch holds until the reset
  for (int i = 0; i < 50; ++i) EXPECT_EQ(rig.cycle(backend, s), StepStatus::error);
  ASSERT_EQ(backend.drive(0).fault(), DriveFault::heartbeat_lost);
  ASSERT_EQ(rig.drive.state_, State::fault);
  rig.drive.step(rig.t);  // the drive has seen every RPDO so far
  const std::size_t before = rig.drive.controlwords.size();
  EXPECT_EQ(rig.drive.controlwords.back() & 0x80, 0);

  backend.reset_faults();
  EXPECT_EQ(rig.cycle(backend, s), StepStatus::ok);
  EXPECT_EQ(backend.drive(0).fault(), DriveFault::none);
  rig.drive.step(rig.t);
  EXPECT_EQ(rig.drive.controlwords.at(before), 0x80) << "the RPDO after the reset: the edge";
  for (int i = 0; i < 100; ++i) EXPECT_EQ(rig.cycle(backend, s), StepStatus::ok);
  EXPECT_EQ(rig.drive.fault_reset_edges, 1);
  EXPECT_EQ(rig.drive.state_, State::switch_on_disabled);
  for (std::size_t i = before; i < rig.drive.controlwords.size(); ++i) {
    EXPECT_NE(rig.drive.controlwords[i] & 0x0F, 0x0F) << "enable operation in RPDO " << i;
  }
  rig.hydraulics = Hydraulics::low;  // the operator's hydraulics_low after SAFE
  EXPECT_LT(cycles_until(State::operation_enabled), 10);
}

TEST_F(Running, ADriveThatStaysInFaultAfterTheResetIsFaultedAgain) {
  rig.drive.inject_fault(0);
  rig.drive.accept_fault_reset = false;
  (void)rig.cycle(backend, s);
  (void)rig.cycle(backend, s);
  trip();
  backend.reset_faults();
  int ok = 0;
  while (rig.cycle(backend, s) == StepStatus::ok && ok < 100) ++ok;
  EXPECT_EQ(rig.drive.fault_reset_edges, 1);
  // Given the reset's grace, no more: the drive answered with Fault, so it is faulted.
  EXPECT_GE(ok, kResetPulseCycles);
  EXPECT_LE(ok, kResetGraceCycles);
  EXPECT_NE(backend.fault_detail().find("drive in Fault"), std::string::npos);
}

// The number after `prefix` in `text`, NaN when absent.
double number_after(const std::string& text, const std::string& prefix) {
  const auto at = text.find(prefix);
  if (at == std::string::npos) return std::nan("");
  return std::stod(text.substr(at + prefix.size()));
}

TEST_F(Running, FaultDetailSaysHowLongTheHeartbeatWasSilent) {
  EXPECT_EQ(backend.fault_detail(), "");
  rig.drive.heartbeats = false;
  const double t_off = rig.t;
  for (int i = 0; i < 300; ++i) (void)rig.cycle(backend, s);
  const double t_end = rig.t;
  const std::string d = backend.fault_detail();
  EXPECT_EQ(d.rfind("node 1: heartbeat lost (none for ", 0), 0u) << d;
  EXPECT_NE(d.find(", limit 0.10 s)"), std::string::npos) << d;
  // The last heartbeat came at most one producer period (20 ms) before the drive fell silent.
  const double silence = number_after(d, "none for ");
  EXPECT_GE(silence, t_end - t_off - 0.005) << d;
  EXPECT_LE(silence, t_end - t_off + 0.020 + 0.005) << d;
}

TEST_F(Running, FaultDetailNamesTheEmergencyItsRegisterAndTheFaultState) {
  rig.drive.inject_fault(0x2310);  // register generic | current = 0x03
  (void)rig.cycle(backend, s);
  (void)rig.cycle(backend, s);
  // Statusword of Fault: bit 3 (fault) plus bit 4 (voltage enabled) the drive adds.
  EXPECT_EQ(backend.fault_detail(),
            "node 1: EMCY 0x2310 (register 0x03): continuous over-current; "
            "node 1: drive in Fault (statusword 0x0018)");
}

TEST_F(Running, FaultDetailOfADriveFaultWithoutEmergency) {
  rig.drive.inject_fault(0);
  (void)rig.cycle(backend, s);
  (void)rig.cycle(backend, s);
  EXPECT_EQ(backend.fault_detail(), "node 1: drive in Fault (statusword 0x0018)");
}

TEST_F(Running, FaultDetailOfANodeThatLeftOperational) {
  // Only after an OPERATIONAL heartbeat (producer 20 ms) does a pre-operational one count.
  for (int i = 0; i < 30; ++i) (void)rig.cycle(backend, s);
  ASSERT_TRUE(rig.master.send(co::encode_nmt(co::NmtCommand::enter_pre_operational, 1)));
  for (int i = 0; i < 50; ++i) (void)rig.cycle(backend, s);
  EXPECT_EQ(backend.drive(0).fault(), DriveFault::not_operational);
  EXPECT_EQ(backend.fault_detail(), "node 1: left OPERATIONAL (heartbeat state pre-operational)");
}

TEST_F(Running, CyclesAllocateNothing) {
  Sample sample;
  CommandSet c;
  c.ch[0].drive_speed_radps = 10.0;
  long allocations = 0;
  for (int i = 0; i < 100; ++i) {
    rig.t += 1e-3;
    rig.drive.step(rig.t);  // the fake drive allocates; only the backend's calls are counted
    sample.t_s = rig.t;
    rig::testing::CountAllocations counter;
    (void)backend.read(sample);
    (void)backend.write(c);
    allocations += counter.count();
  }
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace rig::socketcan
