// rigd's CiA 402 master (hal/socketcan DriveMaster) against the simulated CiA 402 drive
// (hal/sim Cia402Drive) on the in-process bus, lock-stepped: the whole start-up (NMT, SDO
// configuration and PDO mapping, mode check), the state machine walk to Operation Enabled,
// speed commands reaching the motor through RPDO1, the position actual coming back in TPDO2,
// quick stop on safe(), a fault latched when the drive stops answering, and the operator's way
// out of a drive fault: reset (fault-reset pulse, nothing enabled), then re-pressurise.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "canopen/in_process_bus.hpp"
#include "canopen/nmt.hpp"
#include "sim/cia402_drive.hpp"
#include "socketcan/drive_master.hpp"

namespace rig {
namespace {

using canopen::cia402::State;

sim::ServoDriveParams motor() {
  sim::ServoDriveParams p;
  p.inertia_kg_m2 = 2e-3;
  p.torque_limit_Nm = 20.0;
  p.speed_limit_radps = 300.0;
  p.overspeed_radps = 350.0;
  return p;
}

struct Rig {
  canopen::InProcessBus bus;
  canopen::InProcessBus::Endpoint& master_end = bus.attach();
  canopen::InProcessBus::Endpoint& drive_end = bus.attach();
  sim::InertiaLoad load{motor()};
  sim::Cia402Drive drive{drive_end, load, {}};
  socketcan::DriveMaster master{master_end, {}};
  double t_s = 0.0;
  bool power = true;  // the station's hydraulics, which the drive's power stage follows

  // One 1 ms cycle as the backend runs it: drain, update, SYNC + RPDO, then the drive answers.
  void cycle(double speed_radps) {
    canopen::CanFrame f;
    while (master_end.receive(f)) master.handle(f);
    master.update(t_s);
    ASSERT_TRUE(master_end.send(canopen::encode_sync()));
    ASSERT_TRUE(master.send_rpdo(speed_radps, power));
    drive.step(1e-3);
    t_s += 1e-3;
  }
  SetupResult start() {
    // The blocking start-up waits on virtual time; the drive runs while the master waits.
    const socketcan::Waiter waiter{[this] { return t_s; },
                                   [this] {
                                     drive.step(1e-4);
                                     t_s += 1e-4;
                                   }};
    return master.start(waiter);
  }
};

TEST(CanopenDrive, MasterBringsTheSimulatedDriveToOperationEnabledAndCommandsItsSpeed) {
  Rig rig;
  const auto started = rig.start();
  ASSERT_TRUE(started) << started.reason;
  // start() ends with NMT start on the bus; the drive takes it on its next step.
  for (int k = 0; k < 50 && !rig.master.operation_enabled(); ++k) rig.cycle(0.0);
  EXPECT_EQ(rig.drive.nmt_state(), canopen::NmtState::operational);
  ASSERT_TRUE(rig.master.operation_enabled());
  EXPECT_EQ(rig.drive.state(), State::operation_enabled);

  // 100 rad/s for 0.5 s: the motor follows, and the master sees its velocity and the load's
  // position (1 mm of travel per rad: 100 rad/s -> 0.1 m/s).
  const double x0 = rig.master.position_m();
  for (int k = 0; k < 500; ++k) rig.cycle(100.0);
  EXPECT_NEAR(rig.load.motor().speed_radps(), 100.0, 1.0);
  EXPECT_NEAR(rig.master.velocity_radps(), 100.0, 1.5) << "rpm on the wire, rad/s inside";
  const double travelled = rig.master.position_m() - x0;
  EXPECT_GT(travelled, 0.03);
  EXPECT_LT(travelled, 0.05 + 1e-3);

  // safe(): quick stop, the drive decelerates to standstill and leaves Operation Enabled.
  rig.master.quick_stop();
  for (int k = 0; k < 300; ++k) rig.cycle(100.0);  // the commanded speed is ignored now
  EXPECT_LT(std::abs(rig.load.motor().speed_radps()), 1.0);
  EXPECT_NE(rig.drive.state(), State::operation_enabled);
  EXPECT_EQ(rig.master.last_controlword() & 0x0F, 0x02) << "quick stop controlword";
}

TEST(CanopenDrive, SilentDriveIsAHeartbeatFaultWithinTheConsumerTime) {
  Rig rig;
  ASSERT_TRUE(rig.start());
  for (int k = 0; k < 50; ++k) rig.cycle(0.0);
  ASSERT_EQ(rig.master.fault(), socketcan::DriveFault::none);
  // The drive stops stepping (a dead node): no heartbeat, no TPDOs.
  canopen::CanFrame f;
  int cycles = 0;
  for (; cycles < 500 && rig.master.fault() == socketcan::DriveFault::none; ++cycles) {
    while (rig.master_end.receive(f)) rig.master.handle(f);
    rig.master.update(rig.t_s);
    rig.t_s += 1e-3;
  }
  EXPECT_EQ(rig.master.fault(), socketcan::DriveFault::heartbeat_lost);
  // Consumer 100 ms after the last heartbeat (producer 20 ms).
  EXPECT_LE(cycles, 125);
}

TEST(CanopenDrive, DriveFaultIsExplainedResetWithoutEnablingAndEnabledAgainOnRepressurising) {
  Rig rig;
  ASSERT_TRUE(rig.start());
  for (int k = 0; k < 50 && !rig.master.operation_enabled(); ++k) rig.cycle(0.0);
  ASSERT_TRUE(rig.master.operation_enabled());
  for (int k = 0; k < 100; ++k) rig.cycle(50.0);

  rig.drive.inject_fault(0x4310, canopen::error_register::kTemperature);
  // The loop's reaction: safe() (quick stop), the station FAULT with its hydraulics off.
  for (int k = 0; k < 3; ++k) rig.cycle(50.0);
  rig.master.quick_stop();
  rig.power = false;
  for (int k = 0; k < 500 && rig.drive.state() != State::fault; ++k) rig.cycle(50.0);
  ASSERT_EQ(rig.drive.state(), State::fault);
  rig.cycle(0.0);
  rig.cycle(0.0);
  EXPECT_EQ(rig.master.fault(), socketcan::DriveFault::emergency);
  // Register: temperature (0x08) plus the generic bit (0x01) every error sets. Statusword of
  // Fault: bit 3, plus bit 9 (remote) the drive always shows.
  EXPECT_EQ(rig.master.fault_detail(),
            "node 1: EMCY 0x4310 (register 0x09): excess temperature drive; "
            "node 1: drive in Fault (statusword 0x0208)");

  rig.master.reset_fault();
  for (int k = 0; k < 200; ++k) {
    rig.cycle(50.0);
    ASSERT_FALSE(rig.master.faulted()) << "cycle " << k << " after the reset";
    ASSERT_NE(rig.drive.state(), State::operation_enabled) << "cycle " << k;
  }
  EXPECT_EQ(rig.drive.state(), State::switch_on_disabled);
  EXPECT_EQ(rig.master.fault_detail(), "");

  rig.master.resume();  // hydraulics off -> on
  rig.power = true;
  for (int k = 0; k < 50 && !rig.master.operation_enabled(); ++k) rig.cycle(0.0);
  EXPECT_TRUE(rig.master.operation_enabled());
  EXPECT_EQ(rig.drive.state(), State::operation_enabled);
}

TEST(CanopenDrive, PowerOffHoldsTheDriveInReadyToSwitchOn) {
  Rig rig;
  ASSERT_TRUE(rig.start());
  rig.power = false;
  for (int k = 0; k < 100; ++k) rig.cycle(50.0);
  EXPECT_EQ(rig.drive.state(), State::ready_to_switch_on);
  EXPECT_EQ(rig.master.last_controlword(), 0x06);
  EXPECT_LT(std::abs(rig.load.motor().speed_radps()), 1e-9) << "no torque while powered off";
}

}  // namespace
}  // namespace rig
