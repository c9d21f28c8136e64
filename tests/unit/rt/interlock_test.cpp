// First-cut interlocks through the real Cycle and Loop: each trip latches a fault and nulls the
// valve in the same cycle it is detected, and the latch holds.
#include <gtest/gtest.h>

#include <limits>

#include "fakes.hpp"
#include "rt/cycle.hpp"
#include "rt/loop.hpp"

namespace rig::rt {
namespace {

using safety::FaultCode;
using testing::ConstantTrajectory;
using testing::ScriptedBackend;
using testing::ScriptedController;

struct Harness {
  ScriptedBackend hal;
  ScriptedController* controller = nullptr;
  std::vector<Channel> channels;
  RunPlan plan;

  Harness() {
    Channel c;
    c.name = "force";
    auto ctl = std::make_unique<ScriptedController>();
    controller = ctl.get();
    c.controller = std::move(ctl);
    c.reference = std::make_unique<ConstantTrajectory>(1000.0);
    c.limits.force_N = {-5000.0, 5000.0};
    c.valve_limit_V = 10.0;
    channels.push_back(std::move(c));
    plan.duration_s = 1.0;
    plan.fade_s = 0.0;
    plan.post_fault_s = 0.01;
    plan.period_s = 1e-3;
  }
};

TEST(Interlock, TripsWhenForceExceedsUpperLimitAndNullsTheValveInTheSameCycle) {
  Harness h;
  int cycle = 0;
  h.hal.script = [&](Sample& s) { s.ch[0].force_N = cycle >= 20 ? 5000.5 : 100.0; };
  Cycle c(h.hal, h.channels, nullptr, h.plan, {});
  c.arm(0.0);
  for (; cycle < 20; ++cycle) {
    ASSERT_EQ(c.step(cycle * 1e-3, cycle, 0, 0.0), Phase::running);
    ASSERT_DOUBLE_EQ(h.hal.written.ch[0].valve_V, 1.0);
  }
  const int writes_before = h.hal.writes;
  EXPECT_EQ(c.step(0.020, 20, 0, 0.0), Phase::fault);
  EXPECT_EQ(c.interlock().first_trip().code, FaultCode::limit);
  EXPECT_DOUBLE_EQ(c.interlock().first_trip().value, 5000.5);
  EXPECT_DOUBLE_EQ(c.interlock().first_trip().limit, 5000.0);
  // The breaching cycle wrote no command; it drove the outputs safe instead.
  EXPECT_EQ(h.hal.writes, writes_before);
  EXPECT_GE(h.hal.safe_calls, 1);
  EXPECT_DOUBLE_EQ(h.hal.written.ch[0].valve_V, 0.0);
  EXPECT_DOUBLE_EQ(c.last_command().ch[0].valve_V, 0.0);
}

TEST(Interlock, TripsWhenForceFallsBelowLowerLimit) {
  Harness h;
  h.hal.script = [&](Sample& s) { s.ch[0].force_N = -6000.0; };
  Cycle c(h.hal, h.channels, nullptr, h.plan, {});
  c.arm(0.0);
  EXPECT_EQ(c.step(0.0, 0, 0, 0.0), Phase::fault);
  EXPECT_EQ(c.interlock().first_trip().code, FaultCode::limit);
  EXPECT_DOUBLE_EQ(c.interlock().first_trip().limit, -5000.0);
}

TEST(Interlock, NonFiniteControllerOutputLatchesAndNullsTheValve) {
  Harness h;
  int cycle = 0;
  h.controller->law = [&](const control::StepInput&) {
    return cycle == 5 ? std::numeric_limits<double>::quiet_NaN() : 2.0;
  };
  Cycle c(h.hal, h.channels, nullptr, h.plan, {});
  c.arm(0.0);
  for (; cycle < 5; ++cycle) ASSERT_EQ(c.step(cycle * 1e-3, cycle, 0, 0.0), Phase::running);
  EXPECT_EQ(c.step(0.005, 5, 0, 0.0), Phase::fault);
  EXPECT_EQ(c.interlock().first_trip().code, FaultCode::non_finite_command);
  EXPECT_DOUBLE_EQ(h.hal.written.ch[0].valve_V, 0.0);
}

TEST(Interlock, FaultStaysLatchedWhenTheCauseGoesAway) {
  Harness h;
  int cycle = 0;
  h.hal.script = [&](Sample& s) { s.ch[0].force_N = cycle == 3 ? 9000.0 : 0.0; };
  Cycle c(h.hal, h.channels, nullptr, h.plan, {});
  c.arm(0.0);
  Phase p = Phase::running;
  for (; cycle < 8; ++cycle) p = c.step(cycle * 1e-3, cycle, 0, 0.0);
  EXPECT_EQ(p, Phase::fault);
  EXPECT_EQ(c.interlock().first_trip().code, FaultCode::limit);
  EXPECT_EQ(h.hal.writes, 3);  // cycles 0, 1, 2 only
  EXPECT_DOUBLE_EQ(c.last_command().ch[0].valve_V, 0.0);
}

TEST(Interlock, InvalidControlledFeedbackIsAFault) {
  Harness h;
  h.hal.script = [&](Sample& s) { s.ch[0].mark(Signal::force, Fault::below_range); };
  Cycle c(h.hal, h.channels, nullptr, h.plan, {});
  c.arm(0.0);
  EXPECT_EQ(c.step(0.0, 0, 0, 0.0), Phase::fault);
  EXPECT_EQ(c.interlock().first_trip().code, FaultCode::invalid_feedback);
}

TEST(Interlock, ValveCommandIsAlwaysSaturated) {
  Harness h;
  h.controller->law = [](const control::StepInput&) { return 25.0; };
  Cycle c(h.hal, h.channels, nullptr, h.plan, {});
  c.arm(0.0);
  ASSERT_EQ(c.step(0.0, 0, 0, 0.0), Phase::running);
  EXPECT_DOUBLE_EQ(h.hal.written.ch[0].valve_V, 10.0);
}

TEST(Interlock, HalReadFailureDrivesOutputsSafe) {
  Harness h;
  Cycle c(h.hal, h.channels, nullptr, h.plan, {});
  c.arm(0.0);
  h.hal.fail_read = true;
  EXPECT_EQ(c.step(0.0, 0, 0, 0.0), Phase::fault);
  EXPECT_EQ(c.interlock().first_trip().code, FaultCode::hal_read);
  EXPECT_EQ(h.hal.writes, 0);
}

TEST(Interlock, RunEndsAfterPostFaultTimeWithOutputsSafe) {
  Harness h;
  h.plan.post_fault_s = 0.005;
  h.hal.script = [&](Sample& s) { s.ch[0].force_N = s.t_s > 0.0095 ? 1e6 : 0.0; };
  Cycle c(h.hal, h.channels, nullptr, h.plan, {});
  VirtualClock clock;
  LoopConfig config;
  Loop loop(config, clock, c);
  loop.run();
  EXPECT_EQ(c.interlock().first_trip().code, FaultCode::limit);
  EXPECT_NEAR(c.interlock().first_trip().t_s, 0.010, 1e-9);
  EXPECT_EQ(loop.stats().cycles, 16u);  // 0..10 ms running, then 5 ms of post-fault record
  EXPECT_DOUBLE_EQ(h.hal.written.ch[0].valve_V, 0.0);
}

TEST(Loop, ConsecutiveOverrunsBeyondTheBudgetLatchAFault) {
  Harness h;
  Cycle c(h.hal, h.channels, nullptr, h.plan, {});
  testing::SlowClock clock;
  clock.compute_ns = 1'500'000;  // 1.5 ms of work in a 1 ms period
  LoopConfig config;
  config.max_consecutive_overruns = 4;
  Loop loop(config, clock, c);
  loop.run();
  EXPECT_EQ(c.interlock().first_trip().code, FaultCode::overruns);
  EXPECT_GE(loop.stats().overruns, 4u);
  EXPECT_GT(loop.stats().skipped_ticks, 0u);
  EXPECT_DOUBLE_EQ(h.hal.written.ch[0].valve_V, 0.0);
}

TEST(Loop, OverrunsBelowTheBudgetDoNotFault) {
  Harness h;
  h.plan.duration_s = 0.05;
  Cycle c(h.hal, h.channels, nullptr, h.plan, {});
  testing::SlowClock clock;
  clock.compute_ns = 400'000;  // 0.4 ms of work: on time
  LoopConfig config;
  Loop loop(config, clock, c);
  loop.run();
  EXPECT_EQ(c.interlock().first_trip().code, FaultCode::none);
  EXPECT_EQ(loop.stats().overruns, 0u);
  EXPECT_EQ(loop.stats().cycles, 51u);
}

TEST(Loop, VirtualClockRunsTheWholePlanAndEndsSafe) {
  Harness h;
  h.plan.duration_s = 0.1;
  h.plan.fade_s = 0.02;
  Cycle c(h.hal, h.channels, nullptr, h.plan, {});
  VirtualClock clock;
  Loop loop(LoopConfig{}, clock, c);
  loop.run();
  EXPECT_EQ(c.interlock().first_trip().code, FaultCode::none);
  EXPECT_EQ(loop.stats().cycles, 121u);  // t = 0 .. 0.120 s inclusive
  EXPECT_EQ(h.controller->resets, 1);
  EXPECT_GE(h.hal.safe_calls, 1);
  EXPECT_DOUBLE_EQ(h.hal.written.ch[0].valve_V, 0.0);
}

}  // namespace
}  // namespace rig::rt
