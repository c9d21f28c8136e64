// Named test profiles through the real Cycle: a start with a plan.tests index follows that
// profile's trajectories (channels it leaves out keep their own), a start without one the
// channels' own, a profile's duration ends its test with the normal stop, and an index the plan
// does not have starts nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fakes.hpp"
#include "rt/cycle.hpp"

namespace rig::rt {
namespace {

using safety::Command;
using safety::StationState;
using testing::ConstantTrajectory;

constexpr double kDt = 1e-3;

class Sine final : public Trajectory {
 public:
  Sine(double amplitude, double frequency_Hz)
      : a_(amplitude), w_(2.0 * std::numbers::pi * frequency_Hz) {}
  Derivatives at(double t) const noexcept override {
    return {a_ * std::sin(w_ * t), a_ * w_ * std::cos(w_ * t), 0.0, 0.0};
  }

 private:
  double a_, w_;
};

Channel channel(const char* name, std::unique_ptr<Trajectory> reference) {
  Channel c;
  c.name = name;
  c.controller = std::make_unique<testing::ScriptedController>();
  c.reference = std::move(reference);
  c.safety.used_signals = control::signal_bit(Signal::force);
  return c;
}

// Two channels on their own references (a 300 N 1 Hz sine, a constant 40 N) and one profile
// that gives channel 0 a 500 N 2 Hz sine and a far-end position, and leaves channel 1 alone.
struct Rig {
  testing::ScriptedBackend hal;
  std::vector<Channel> channels;
  RunPlan plan;
  std::uint64_t k = 0;
  std::unique_ptr<Cycle> cycle;

  explicit Rig(double duration_s = std::numeric_limits<double>::infinity()) {
    channels.push_back(channel("force", std::make_unique<Sine>(300.0, 1.0)));
    channels.push_back(channel("other", std::make_unique<ConstantTrajectory>(40.0)));
    plan.fade_s = 0.0;  // no blend: the reference is the trajectory from the start's cycle
    plan.period_s = kDt;
    auto tests = std::make_shared<std::vector<TestProfile>>(1);
    TestProfile& p = (*tests)[0];
    p.name = "sine_500N";
    p.duration_s = duration_s;
    p.reference[0] = std::make_unique<Sine>(500.0, 2.0);
    p.far_end[0] = std::make_unique<ConstantTrajectory>(0.01);
    plan.tests = tests;
  }
  void step(Cycle& c) {
    ++k;
    (void)c.step(static_cast<double>(k) * kDt, k, 0, 0.0);
  }
  void pressurise(Cycle& c) {
    for (const auto cmd : {Command::hydraulics_low, Command::hydraulics_high}) {
      c.command(cmd);
      step(c);
    }
    ASSERT_EQ(c.state(), StationState::hydraulics_high);
  }
  // A cycle over this rig, armed at t = 0 and pressurised to HYDRAULICS_HIGH.
  Cycle& pressurised() {
    cycle =
        std::make_unique<Cycle>(hal, channels, CycleIo{}, plan, std::vector<telemetry::Window>{});
    cycle->arm(0.0);
    pressurise(*cycle);
    return *cycle;
  }
  // Steps until the station leaves `state` (at most n cycles).
  void step_while(Cycle& c, StationState state, int n) {
    for (int i = 0; i < n && c.state() == state; ++i) step(c);
  }
};

TEST(CycleTestProfile, StartWithATestIndexFollowsTheProfileAndUnnamedChannelsTheirOwn) {
  Rig rig;
  Cycle& cycle = rig.pressurised();
  cycle.command(Command::start, 0);
  const Sine profile(500.0, 2.0);  // the profile's trajectory, evaluated independently
  for (int i = 0; i < 400; ++i) {
    rig.step(cycle);
    ASSERT_EQ(cycle.state(), StationState::running);
    const double tau = static_cast<double>(i) * kDt;  // program time starts at 0 with the start
    ASSERT_NEAR(cycle.last_reference().ch[0].target.value, profile.at(tau).value, 1e-9) << i;
    ASSERT_NEAR(cycle.last_reference().ch[0].far_end.value, 0.01, 1e-12) << i;
    ASSERT_DOUBLE_EQ(cycle.last_reference().ch[1].target.value, 40.0) << i;
  }
  EXPECT_EQ(cycle.test(), 0u);
}

TEST(CycleTestProfile, StartWithoutATestFollowsTheChannelsOwnReferencesAfterAProfileRan) {
  Rig rig;
  Cycle& cycle = rig.pressurised();
  cycle.command(Command::start, 0);
  for (int i = 0; i < 100; ++i) rig.step(cycle);
  cycle.command(Command::stop);
  rig.step(cycle);
  rig.step_while(cycle, StationState::stopping, 1000);
  ASSERT_EQ(cycle.state(), StationState::hydraulics_high);

  cycle.command(Command::start);
  const Sine own(300.0, 1.0);
  for (int i = 0; i < 400; ++i) {
    rig.step(cycle);
    const double tau = static_cast<double>(i) * kDt;
    ASSERT_NEAR(cycle.last_reference().ch[0].target.value, own.at(tau).value, 1e-9) << i;
    ASSERT_DOUBLE_EQ(cycle.last_reference().ch[1].target.value, 40.0) << i;
  }
  EXPECT_EQ(cycle.test(), Cycle::kChannelReferences);
}

TEST(CycleTestProfile, ATestsDurationEndsItWithTheNormalStopAndAHoldDoesNotUseItUp) {
  constexpr double kDuration_s = 0.2;
  Rig rig(kDuration_s);
  rig.channels[0].stop_target = 25.0;
  rig.channels[0].stop_rate = 1000.0;  // N/s: a ramp of some cycles, so STOPPING is seen
  Cycle& cycle = rig.pressurised();
  cycle.command(Command::start, 0);
  for (int i = 0; i < 50; ++i) rig.step(cycle);
  cycle.command(Command::hold);
  for (int i = 0; i < 300; ++i) rig.step(cycle);  // longer than the whole duration, on hold
  ASSERT_EQ(cycle.state(), StationState::running) << "a held test's clock stands still";
  cycle.command(Command::resume);
  int running = 0;
  for (int i = 0; i < 1000 && cycle.state() == StationState::running; ++i) {
    rig.step(cycle);
    ++running;
  }
  ASSERT_EQ(cycle.state(), StationState::stopping);
  // The trajectory was followed at program times 0, dt, ..., duration_s: 50 of them before the
  // hold (0..49 ms), the rest after the resume, from the 50 ms the hold froze; the last of the
  // `running` cycles is the stop's. The one-shot run counts its duration the same way.
  const int followed = 50 + (running - 1);
  EXPECT_EQ(followed, static_cast<int>(std::lround(kDuration_s / kDt)) + 1);
  rig.step_while(cycle, StationState::stopping, 1000);
  EXPECT_EQ(cycle.state(), StationState::hydraulics_high) << "the stop ramp finished";
  rig.step(cycle);
  EXPECT_NEAR(cycle.last_reference().ch[0].target.value, 25.0, 1e-9) << "at the stop target";
}

TEST(CycleTestProfile, AnIndexThePlanDoesNotHaveStartsNothing) {
  Rig rig;
  Cycle& cycle = rig.pressurised();
  cycle.command(Command::start, 1);
  for (int i = 0; i < 10; ++i) rig.step(cycle);
  EXPECT_EQ(cycle.state(), StationState::hydraulics_high);
  EXPECT_EQ(cycle.test(), Cycle::kChannelReferences);
}

}  // namespace
}  // namespace rig::rt
