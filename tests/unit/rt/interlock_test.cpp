// Interlocks through the real Cycle and Loop: each trip latches a fault and drives the outputs
// safe in the same cycle it is detected, the latch holds, and the station sequence of a run
// (SAFE -> HYDRAULICS_LOW -> HIGH -> RUNNING -> STOPPING -> ... -> SAFE) frames every test.
#include <gtest/gtest.h>

#include <limits>

#include "fakes.hpp"
#include "rt/cycle.hpp"
#include "rt/loop.hpp"

namespace rig::rt {
namespace {

using safety::Action;
using safety::Command;
using safety::FaultCode;
using safety::StationState;
using testing::ConstantTrajectory;
using testing::ScriptedBackend;
using testing::ScriptedController;

struct Harness {
  ScriptedBackend hal;
  ScriptedController* controller = nullptr;
  std::vector<Channel> channels;
  RunPlan plan;
  std::uint64_t k = 0;

  Harness() {
    Channel c;
    c.name = "force";
    auto ctl = std::make_unique<ScriptedController>();
    controller = ctl.get();
    c.controller = std::move(ctl);
    c.reference = std::make_unique<ConstantTrajectory>(1000.0);
    safety::LimitSpec force;
    force.lower = -5000.0;
    force.upper = 5000.0;
    c.safety.limits.push_back(force);
    c.safety.used_signals = control::signal_bit(Signal::force);
    c.valve_limit_V = 10.0;
    channels.push_back(std::move(c));
    plan.duration_s = 1.0;
    plan.fade_s = 0.0;
    plan.post_fault_s = 0.01;
    plan.period_s = 1e-3;
    plan.low_s = 0.0;
    plan.high_s = 0.0;
  }
  bool step(Cycle& c) {
    const bool done = c.step(static_cast<double>(k) * 1e-3, k, 0, 0.0);
    ++k;
    return done;
  }
  // Operator: hydraulics low, high, start; one cycle each.
  void start(Cycle& c) {
    for (const auto cmd : {Command::hydraulics_low, Command::hydraulics_high, Command::start}) {
      c.command(cmd);
      step(c);
    }
    ASSERT_EQ(c.state(), StationState::running);
  }
};

TEST(Interlock, TripsWhenForceExceedsUpperLimitAndNullsTheValveInTheSameCycle) {
  Harness h;
  bool breach = false;
  h.hal.script = [&](Sample& s) { s.ch[0].force_N = breach ? 5000.5 : 100.0; };
  Cycle c(h.hal, h.channels, {}, h.plan, {});
  c.arm(0.0);
  h.start(c);
  for (int i = 0; i < 20; ++i) {
    h.step(c);
    ASSERT_DOUBLE_EQ(h.hal.written.ch[0].valve_V, 1.0);
    ASSERT_EQ(h.hal.written.station.hydraulics, Hydraulics::high);
  }
  breach = true;
  const int safe_before = h.hal.safe_calls;
  h.step(c);
  EXPECT_EQ(c.state(), StationState::fault);
  EXPECT_EQ(c.interlock().first_trip().code, FaultCode::limit);
  EXPECT_EQ(c.interlock().first_trip().quantity, safety::Quantity::force);
  EXPECT_DOUBLE_EQ(c.interlock().first_trip().value, 5000.5);
  EXPECT_DOUBLE_EQ(c.interlock().first_trip().limit, 5000.0);
  // The breaching cycle drove the outputs safe and wrote no controller command.
  EXPECT_GT(h.hal.safe_calls, safe_before);
  EXPECT_DOUBLE_EQ(h.hal.written.ch[0].valve_V, 0.0);
  EXPECT_EQ(h.hal.written.station.hydraulics, Hydraulics::off);
  EXPECT_DOUBLE_EQ(c.last_command().ch[0].valve_V, 0.0);
}

TEST(Interlock, TripsWhenForceFallsBelowLowerLimitEvenInSafe) {
  Harness h;
  h.hal.script = [&](Sample& s) { s.ch[0].force_N = -6000.0; };
  Cycle c(h.hal, h.channels, {}, h.plan, {});
  c.arm(0.0);
  h.step(c);
  EXPECT_EQ(c.state(), StationState::fault);
  EXPECT_EQ(c.interlock().first_trip().code, FaultCode::limit);
  EXPECT_DOUBLE_EQ(c.interlock().first_trip().limit, -5000.0);
}

TEST(Interlock, NonFiniteControllerOutputLatchesAndNullsTheValve) {
  Harness h;
  bool bad = false;
  h.controller->law = [&](const control::StepInput&) {
    return bad ? std::numeric_limits<double>::quiet_NaN() : 2.0;
  };
  Cycle c(h.hal, h.channels, {}, h.plan, {});
  c.arm(0.0);
  h.start(c);
  bad = true;
  h.step(c);
  EXPECT_EQ(c.state(), StationState::fault);
  EXPECT_EQ(c.interlock().first_trip().code, FaultCode::non_finite_command);
  EXPECT_DOUBLE_EQ(h.hal.written.ch[0].valve_V, 0.0);
}

TEST(Interlock, FaultStaysLatchedWhenTheCauseGoesAwayUntilAnOperatorReset) {
  Harness h;
  bool breach = false;
  h.hal.script = [&](Sample& s) { s.ch[0].force_N = breach ? 9000.0 : 0.0; };
  Cycle c(h.hal, h.channels, {}, h.plan, {});
  c.arm(0.0);
  h.start(c);
  breach = true;
  h.step(c);
  breach = false;
  for (int i = 0; i < 5; ++i) h.step(c);
  EXPECT_EQ(c.state(), StationState::fault);
  EXPECT_EQ(c.interlock().first_trip().code, FaultCode::limit);
  EXPECT_DOUBLE_EQ(c.last_command().ch[0].valve_V, 0.0);
  // Never straight back to a pressurised state: reset lands in SAFE, then re-arm works.
  c.command(Command::hydraulics_low);
  h.step(c);
  EXPECT_EQ(c.state(), StationState::fault);
  c.command(Command::reset);
  h.step(c);
  EXPECT_EQ(c.state(), StationState::safe);
  EXPECT_FALSE(c.interlock().faulted());
  h.start(c);
  h.step(c);
  EXPECT_DOUBLE_EQ(h.hal.written.ch[0].valve_V, 1.0);
}

TEST(Interlock, InvalidControlledFeedbackIsAFaultOnceTheLoopIsClosed) {
  Harness h;
  bool broken = false;
  h.hal.script = [&](Sample& s) {
    if (broken) s.ch[0].mark(Signal::force, Fault::below_range);
  };
  Cycle c(h.hal, h.channels, {}, h.plan, {});
  c.arm(0.0);
  h.start(c);
  broken = true;
  h.step(c);
  EXPECT_EQ(c.state(), StationState::fault);
  EXPECT_EQ(c.interlock().first_trip().code, FaultCode::invalid_feedback);
  EXPECT_DOUBLE_EQ(h.hal.written.ch[0].valve_V, 0.0);
}

TEST(Interlock, HydraulicsAreRefusedWhileTheFeedbackIsInvalid) {
  Harness h;
  h.hal.script = [&](Sample& s) { s.ch[0].mark(Signal::force, Fault::below_range); };
  Cycle c(h.hal, h.channels, {}, h.plan, {});
  c.arm(0.0);
  c.command(Command::hydraulics_low);
  h.step(c);
  EXPECT_EQ(c.state(), StationState::safe);
  EXPECT_FALSE(c.interlock().faulted());
  EXPECT_EQ(h.hal.written.station.hydraulics, Hydraulics::off);
}

TEST(Interlock, ValveCommandIsAlwaysSaturated) {
  Harness h;
  h.controller->law = [](const control::StepInput&) { return 25.0; };
  Cycle c(h.hal, h.channels, {}, h.plan, {});
  c.arm(0.0);
  h.start(c);
  EXPECT_DOUBLE_EQ(h.hal.written.ch[0].valve_V, 10.0);
}

TEST(Interlock, NoControllerCommandReachesTheValveInSafe) {
  Harness h;
  h.controller->law = [](const control::StepInput&) { return 5.0; };
  Cycle c(h.hal, h.channels, {}, h.plan, {});
  c.arm(0.0);
  for (int i = 0; i < 5; ++i) h.step(c);
  EXPECT_EQ(c.state(), StationState::safe);
  EXPECT_DOUBLE_EQ(h.hal.written.ch[0].valve_V, 0.0);
  EXPECT_EQ(h.hal.written.station.hydraulics, Hydraulics::off);
}

TEST(Interlock, WatchdogOutputTogglesWhileHealthyAndStopsAfterAPowerOffTrip) {
  Harness h;
  bool estop_open = false;
  h.hal.script = [&](Sample& s) { s.inputs.estop_closed = !estop_open; };
  Cycle c(h.hal, h.channels, {}, h.plan, {});
  c.arm(0.0);
  h.step(c);
  const bool first = h.hal.written.station.watchdog_toggle;
  h.step(c);
  EXPECT_NE(h.hal.written.station.watchdog_toggle, first);
  estop_open = true;
  h.step(c);
  EXPECT_EQ(c.interlock().first_trip().code, FaultCode::estop_open);
  EXPECT_EQ(c.interlock().first_trip().action, Action::power_off);
  const int writes = h.hal.writes;
  for (int i = 0; i < 5; ++i) h.step(c);
  EXPECT_EQ(h.hal.writes, writes);  // only safe() from now on: the toggle has stopped
}

TEST(Interlock, HalReadFailureDrivesOutputsSafe) {
  Harness h;
  Cycle c(h.hal, h.channels, {}, h.plan, {});
  c.arm(0.0);
  h.start(c);
  h.hal.fail_read = true;
  h.step(c);
  EXPECT_EQ(c.interlock().first_trip().code, FaultCode::hal_read);
  EXPECT_DOUBLE_EQ(h.hal.written.ch[0].valve_V, 0.0);
}

TEST(Interlock, ARevokedGateIsAnRtStallAndNothingButSafeReachesTheHal) {
  Harness h;
  safety::OutputGate gate;
  CycleIo io;
  io.gate = &gate;
  Cycle c(h.hal, h.channels, io, h.plan, {});
  c.arm(0.0);
  h.start(c);
  gate.revoke(h.hal);
  const int writes = h.hal.writes;
  for (int i = 0; i < 3; ++i) h.step(c);
  EXPECT_EQ(c.interlock().first_trip().code, FaultCode::rt_stall);
  EXPECT_EQ(h.hal.writes, writes);
  // Reset is refused while the watchdog holds the outputs, accepted once they are handed back.
  c.command(Command::reset);
  h.step(c);
  EXPECT_EQ(c.state(), StationState::fault);
  gate.restore();
  c.command(Command::reset);
  h.step(c);
  EXPECT_EQ(c.state(), StationState::safe);
}

TEST(Interlock, RunEndsAfterPostFaultTimeWithOutputsSafe) {
  Harness h;
  h.plan.post_fault_s = 0.005;
  h.hal.script = [&](Sample& s) { s.ch[0].force_N = s.t_s > 0.0095 ? 1e6 : 0.0; };
  RunSequence sequence(sequence_plan(h.plan));
  CycleIo io;
  io.sequence = &sequence;
  Cycle c(h.hal, h.channels, io, h.plan, {});
  VirtualClock clock;
  LoopConfig config;
  Loop loop(config, clock, c);
  loop.run();
  EXPECT_EQ(c.interlock().first_trip().code, FaultCode::limit);
  // The test starts in cycle 2 (low at 0, high and start on the next cycles).
  EXPECT_NEAR(c.interlock().first_trip().t_s, 0.010 - 0.002, 1e-9);
  // 0..10 ms; the sequence sees the fault on the next cycle (11 ms) and records 5 ms from there.
  EXPECT_EQ(loop.stats().cycles, 17u);
  EXPECT_DOUBLE_EQ(h.hal.written.ch[0].valve_V, 0.0);
}

struct LoopRun {
  Harness h;
  RunSequence sequence;
  CycleIo io;
  testing::SlowClock clock;
  LoopConfig config;
  explicit LoopRun(std::int64_t compute_ns) : sequence({0.0, 0.0, 0.05, 0.01, 1.0}) {
    io.sequence = &sequence;
    clock.compute_ns = compute_ns;
  }
  void run() {
    Cycle c(h.hal, h.channels, io, h.plan, {});
    Loop loop(config, clock, c);
    loop.run();
    trip = c.interlock().first_trip();
    stats = loop.stats();
    final_state = c.state();
  }
  safety::Trip trip;
  LoopStats stats;
  StationState final_state = StationState::safe;
};

TEST(Loop, ConsecutiveOverrunsBeyondTheLimitLatchAFault) {
  LoopRun r(1'500'000);  // 1.5 ms of work in a 1 ms period
  r.config.max_consecutive_overruns = 4;
  r.config.max_overruns_per_s = 0;
  r.run();
  EXPECT_EQ(r.trip.code, FaultCode::overruns);
  EXPECT_GE(r.stats.overruns, 4u);
  EXPECT_GT(r.stats.skipped_ticks, 0u);
  EXPECT_DOUBLE_EQ(r.h.hal.written.ch[0].valve_V, 0.0);
}

TEST(Loop, OverrunsBeyondThePerSecondBudgetLatchAFaultEvenWhenNeverConsecutive) {
  // Every cycle overruns, but the consecutive limit is out of reach: the budget trips after
  // max_per_second + 1 overruns within the sliding second.
  LoopRun r(1'500'000);
  r.config.max_consecutive_overruns = 1000000;
  r.config.max_overruns_per_s = 20;
  r.run();
  EXPECT_EQ(r.trip.code, FaultCode::overrun_budget);
  EXPECT_DOUBLE_EQ(r.trip.value, 21.0);
  EXPECT_DOUBLE_EQ(r.trip.limit, 20.0);
}

TEST(Loop, OnTimeCyclesRunTheWholeSequenceAndEndInSafe) {
  LoopRun r(400'000);  // 0.4 ms of work: on time
  r.run();
  EXPECT_EQ(r.trip.code, FaultCode::none);
  EXPECT_EQ(r.stats.overruns, 0u);
  EXPECT_EQ(r.final_state, StationState::safe);
  EXPECT_GT(r.stats.cycles, 50u);  // the 50 ms test plus its pressurise/depressurise cycles
  EXPECT_EQ(r.h.controller->resets, 1);
  EXPECT_EQ(r.h.hal.written.station.hydraulics, Hydraulics::off);
  EXPECT_DOUBLE_EQ(r.h.hal.written.ch[0].valve_V, 0.0);
}

}  // namespace
}  // namespace rig::rt
