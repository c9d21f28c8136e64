// Bumpless gain change: a controller built from edited gains takes over a running loop through
// ControllerHandoff without a step in the valve command. The loop is closed around a leaky
// integrating force plant, dF/dt = Kv u - a F (the below-resonance model of a force loop, see
// pid.hpp's tuning notes, plus a leak so that steady tracking needs a non-zero integrator).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "control/controller_handoff.hpp"
#include "control/pid.hpp"
#include "unit/control/build_controller.hpp"

namespace rig::control {
namespace {

constexpr double kDt = 1e-3;
constexpr double kKv = 1e5;     // N/(V s)
constexpr double kLeak = 20.0;  // 1/s: holding F needs u = kLeak F / kKv, 1 V at 5 kN
constexpr int kSwapCycle = 2000;
constexpr int kCycles = 3000;

std::unique_ptr<Controller> pid_from_yaml(double kp, double ki) {
  auto built = testing::build("controller: {type: pid, kp: " + std::to_string(kp) +
                              ", ki: " + std::to_string(ki) + "}\n");
  EXPECT_TRUE(built.controller) << built.errors();
  return std::move(built.controller);
}

enum class Swap { bumpless, naive };

struct Trace {
  std::vector<double> u;  // saturated valve command per cycle
  std::vector<double> e;  // force error per cycle
};

// Tracks 5 kN + 1 kN sin(2 pi 0.5 t) with kp 1e-4 V/N, ki 2e-3 V/(N s); at kSwapCycle a
// controller built from the file's edited gains (kp x2, ki x0.5) takes over.
Trace run(Swap swap) {
  constexpr double kp = 1e-4, ki = 2e-3;
  std::unique_ptr<Controller> active = pid_from_yaml(kp, ki);
  ControllerHandoff handoff;
  Trace trace;
  ChannelSample y;
  y.force_N = 0.0;
  active->reset(y);
  double force_N = 0.0;
  double u_last = 0.0;
  for (int k = 0; k < kCycles; ++k) {
    const double t = k * kDt;
    y.force_N = force_N;
    ChannelReference ref;
    ref.target.value = 5000.0 + 1000.0 * std::sin(2.0 * std::numbers::pi * 0.5 * t);
    ref.target.d1 = 1000.0 * 2.0 * std::numbers::pi * 0.5 * std::cos(std::numbers::pi * t);
    if (k == kSwapCycle - 1) {
      // Built off the RT thread a cycle ahead, as a reload would.
      auto next = pid_from_yaml(2.0 * kp, 0.5 * ki);
      if (swap == Swap::bumpless) {
        EXPECT_TRUE(handoff.offer(next));
      } else {
        next->reset(y);  // what a reload without bumpless_from does: an arm mid-run
        active = std::move(next);
      }
    }
    const bool swapped = handoff.take(active, u_last, y, ref);
    EXPECT_EQ(swapped, swap == Swap::bumpless && k == kSwapCycle - 1);
    ChannelCommand out;
    EXPECT_EQ(active->step(StepInput{y, ref, t, kDt}, out), StepStatus::ok);
    const double u = std::clamp(out.valve_V, -10.0, 10.0);
    trace.u.push_back(u);
    trace.e.push_back(ref.target.value - force_N);
    force_N += kDt * (kKv * u - kLeak * force_N);  // explicit Euler of the plant
    u_last = u;
  }
  EXPECT_EQ(handoff.collect() != nullptr, swap == Swap::bumpless);
  return trace;
}

// The documented bound on the command step at the swap: the largest cycle-to-cycle |du| of the
// 100 cycles before it (what the running loop does anyway) plus the proportional gain's change
// times the error's one-cycle change (the part of du a new kp legitimately adds).
double step_bound(const Trace& tr, int swap_cycle) {
  double du_max = 0.0;
  for (int k = swap_cycle - 100; k < swap_cycle; ++k) {
    du_max = std::max(du_max, std::abs(tr.u[k] - tr.u[k - 1]));
  }
  const double dkp = 1e-4;  // 2 kp - kp
  return du_max + dkp * std::abs(tr.e[swap_cycle] - tr.e[swap_cycle - 1]);
}

TEST(BumplessGainChange, ValveCommandDoesNotStepWhenPidGainsChangeMidRun) {
  const Trace tr = run(Swap::bumpless);
  const int s = kSwapCycle - 1;  // the first cycle the new controller steps
  // Steady tracking before the swap: the integrator carries most of the ~1 V holding command.
  ASSERT_GT(tr.u[s - 1], 0.5);
  // (the error of tracking a 3.1 kN/s sine at crossover kp Kv = 10 rad/s is ~300 N)
  ASSERT_LT(std::abs(tr.e[s - 1]), 400.0);
  const double bound = step_bound(tr, s);
  EXPECT_LE(std::abs(tr.u[s] - tr.u[s - 1]), bound);
  // Nor a delayed bump: the next cycles move no faster than the bound either (the new kp
  // doubles the proportional share of du, which the bound's second term covers at the swap
  // cycle; allow that share for every cycle after).
  for (int k = s + 1; k < s + 20; ++k) {
    const double allowed = bound + 2e-4 * std::abs(tr.e[k] - tr.e[k - 1]);
    EXPECT_LE(std::abs(tr.u[k] - tr.u[k - 1]), allowed) << "cycle " << k;
  }
  // And the retuned loop stays stable: its error stays of the order of the error before (halving
  // ki slows the leak's compensation, so it is not necessarily smaller).
  double e_before = 0.0, e_after = 0.0;
  for (int k = s - 1000; k < s; ++k) e_before = std::max(e_before, std::abs(tr.e[k]));
  for (int k = kCycles - 1000; k < kCycles; ++k) e_after = std::max(e_after, std::abs(tr.e[k]));
  EXPECT_LT(e_after, 2.0 * e_before);
}

TEST(BumplessGainChange, NaiveSwapWithoutBumplessFromStepsTheCommand) {
  const Trace tr = run(Swap::naive);
  const int s = kSwapCycle - 1;
  // The fresh integrator starts at 0, so the command drops by about the integrator's share of
  // the holding command: far beyond the bound (this is what the bumpless test guards against).
  EXPECT_GT(std::abs(tr.u[s] - tr.u[s - 1]), 10.0 * step_bound(tr, s));
}

TEST(BumplessGainChange, PidContinuesLastOutputOnItsFirstStep) {
  // Hand computation: kp 1e-3, e = 200 N, so P = 0.2 V; continuing 1.5 V needs I = 1.3 V.
  PidGains g;
  g.kp = 1e-3;
  g.ki = 0.5;
  Pid pid(g, ControlledVariable::force);
  ChannelSample y;
  y.force_N = 800.0;
  ChannelReference ref;
  ref.target.value = 1000.0;
  pid.bumpless_from(1.5, y, ref);
  ChannelCommand out;
  ASSERT_EQ(pid.step(StepInput{y, ref, 0.0, kDt}, out), StepStatus::ok);
  EXPECT_NEAR(out.valve_V, 1.5, 1e-12);
  EXPECT_NEAR(pid.integrator_V(), 1.3, 1e-12);
  // Then the ordinary law: I += ki e T.
  ASSERT_EQ(pid.step(StepInput{y, ref, kDt, kDt}, out), StepStatus::ok);
  EXPECT_NEAR(out.valve_V, 0.2 + 1.3 + 0.5 * 200.0 * kDt, 1e-12);
}

TEST(BumplessGainChange, BackCalculatedIntegratorRespectsItsLimit) {
  PidGains g;
  g.kp = 1e-3;
  g.integrator_limit_V = 1.0;
  Pid pid(g, ControlledVariable::force);
  ChannelSample y;
  ChannelReference ref;  // e = 0: the whole 4 V would have to come from the integrator
  pid.bumpless_from(4.0, y, ref);
  ChannelCommand out;
  ASSERT_EQ(pid.step(StepInput{y, ref, 0.0, kDt}, out), StepStatus::ok);
  EXPECT_NEAR(out.valve_V, 1.0, 1e-12);
}

TEST(BumplessGainChange, FuzzyPidContinuesLastOutputOnItsFirstStep) {
  auto built = testing::build(
      "controller: {type: fuzzy_pid, kp: 0.002, ki: 0.01, kd: 0, e_scale: 0.01, de_scale: 0.001,"
      " dkp_scale: 0.0005, dki_scale: 0.001, dkd_scale: 0}\n");
  ASSERT_TRUE(built.controller) << built.errors();
  ASSERT_TRUE(built.controller->bumpless_capable());
  ChannelSample y;
  y.force_N = 700.0;
  ChannelReference ref;
  ref.target.value = 1000.0;
  built.controller->bumpless_from(-2.5, y, ref);
  ChannelCommand out;
  ASSERT_EQ(built.controller->step(StepInput{y, ref, 0.0, kDt}, out), StepStatus::ok);
  EXPECT_NEAR(out.valve_V, -2.5, 1e-12);
}

TEST(ControllerHandoff, RefusesASecondOfferUntilTheFirstSwapIsCollected) {
  ControllerHandoff handoff;
  std::unique_ptr<Controller> active = pid_from_yaml(1e-4, 0.0);
  const Controller* original = active.get();
  auto a = pid_from_yaml(2e-4, 0.0);
  auto b = pid_from_yaml(3e-4, 0.0);
  const Controller* offered = a.get();
  ASSERT_TRUE(handoff.offer(a));
  EXPECT_FALSE(a);
  EXPECT_TRUE(handoff.pending());
  EXPECT_FALSE(handoff.offer(b));  // one in flight
  EXPECT_TRUE(b);                  // and b stays with the caller
  const ChannelSample y;
  const ChannelReference ref;
  ASSERT_TRUE(handoff.take(active, 0.0, y, ref));
  EXPECT_EQ(active.get(), offered);
  EXPECT_FALSE(handoff.take(active, 0.0, y, ref));  // nothing new
  EXPECT_FALSE(handoff.offer(b));                   // the retired one is not collected yet
  auto retired = handoff.collect();
  EXPECT_EQ(retired.get(), original);
  EXPECT_TRUE(handoff.offer(b));
}

TEST(ControllerHandoff, OnlyPidAndFuzzyPidAreBumplessCapable) {
  EXPECT_TRUE(pid_from_yaml(1e-4, 0.0)->bumpless_capable());
  auto open =
      testing::build("controller: {type: open_loop, waveform: {type: constant, value: 0}}\n");
  ASSERT_TRUE(open.controller) << open.errors();
  EXPECT_FALSE(open.controller->bumpless_capable());
}

}  // namespace
}  // namespace rig::control
