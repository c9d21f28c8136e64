// The operator's reset reaches the HAL: Cycle calls Backend::reset_faults() once for each reset
// command the supervisor accepts, never for a refused one, and the write after it still has the
// hydraulics off (a reset does not re-pressurise).
#include <gtest/gtest.h>

#include "fakes.hpp"
#include "rt/cycle.hpp"
#include "safety/output_gate.hpp"

namespace rig::rt {
namespace {

using safety::Command;
using safety::FaultCode;
using safety::StationState;

struct Harness {
  // Its read failure stands for a fault of the HAL's own (a drive's lost heartbeat, say):
  // latched, and only reset_faults() clears it.
  testing::ScriptedBackend hal;
  std::vector<Channel> channels;
  RunPlan plan;
  std::uint64_t k = 0;

  Harness() {
    Channel c;
    c.name = "force";
    c.controller = std::make_unique<testing::ScriptedController>();
    c.reference = std::make_unique<testing::ConstantTrajectory>(0.0);
    c.valve_limit_V = 10.0;
    channels.push_back(std::move(c));
    plan.duration_s = 1.0;
    plan.fade_s = 0.0;
    plan.period_s = 1e-3;
  }
  void step(Cycle& c, std::optional<Command> cmd = std::nullopt) {
    if (cmd) c.command(*cmd);
    c.step(static_cast<double>(k) * 1e-3, k, 0, 0.0);
    ++k;
  }
};

TEST(CycleReset, AnAcceptedResetClearsTheHalsLatchedFaultOnceAndLeavesHydraulicsOff) {
  Harness h;
  Cycle c(h.hal, h.channels, {}, h.plan, {});
  c.arm(0.0);
  h.step(c, Command::hydraulics_low);
  ASSERT_EQ(c.state(), StationState::hydraulics_low);
  h.hal.fail_read = true;
  h.step(c);
  ASSERT_EQ(c.state(), StationState::fault);
  ASSERT_EQ(c.interlock().first_trip().code, FaultCode::hal_read);
  for (int i = 0; i < 3; ++i) h.step(c);
  EXPECT_EQ(h.hal.resets, 0) << "the HAL's fault is only reset by the operator";
  h.step(c, Command::reset);
  EXPECT_EQ(h.hal.resets, 1);
  EXPECT_EQ(c.state(), StationState::safe);
  EXPECT_EQ(h.hal.written.station.hydraulics, Hydraulics::off);
  // The HAL reads again, so the next pressurisation is accepted.
  h.step(c);
  h.step(c, Command::hydraulics_low);
  EXPECT_EQ(c.state(), StationState::hydraulics_low);
  EXPECT_EQ(h.hal.resets, 1);
}

TEST(CycleReset, ARefusedResetDoesNotReachTheHal) {
  Harness h;
  safety::OutputGate gate;
  CycleIo io;
  io.gate = &gate;
  Cycle c(h.hal, h.channels, io, h.plan, {});
  c.arm(0.0);
  h.step(c, Command::reset);  // nothing to reset: the station is not faulted
  EXPECT_EQ(h.hal.resets, 0);
  h.step(c, Command::hydraulics_low);
  gate.revoke(h.hal);
  h.step(c);
  ASSERT_EQ(c.state(), StationState::fault);
  h.step(c, Command::reset);  // refused while the watchdog holds the outputs
  EXPECT_EQ(c.state(), StationState::fault);
  EXPECT_EQ(h.hal.resets, 0);
  gate.restore();
  h.step(c, Command::reset);
  EXPECT_EQ(c.state(), StationState::safe);
  EXPECT_EQ(h.hal.resets, 1);
}

}  // namespace
}  // namespace rig::rt
