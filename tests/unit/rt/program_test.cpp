// The test program (rt/program.hpp) stepped cycle by cycle: the setpoint held while the
// hydraulics come on, the start blend into the trajectory, hold, resume and the stop ramp, with
// r and r' checked against what the transitions promise.
#include "rt/program.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "fakes.hpp"

namespace rig::rt {
namespace {

using testing::ConstantTrajectory;

constexpr double kDt = 1e-3;
constexpr double kPi = std::numbers::pi;

class SineTrajectory final : public Trajectory {
 public:
  SineTrajectory(double offset, double amplitude, double frequency_Hz)
      : b_(offset), a_(amplitude), w_(2 * kPi * frequency_Hz) {}
  Derivatives at(double t) const noexcept override {
    const double s = std::sin(w_ * t), c = std::cos(w_ * t);
    return {b_ + a_ * s, a_ * w_ * c, -a_ * w_ * w_ * s, -a_ * w_ * w_ * w_ * c};
  }

 private:
  double b_, a_, w_;
};

// A channel has no controller here: the program only reads the reference and the stop settings.
Channel channel(std::unique_ptr<Trajectory> reference, ControlledVariable v,
                double stop_target = 0.0,
                double stop_rate = std::numeric_limits<double>::infinity()) {
  Channel c;
  c.controlled = v;
  c.reference = std::move(reference);
  c.stop_target = stop_target;
  c.stop_rate = stop_rate;
  return c;
}

std::vector<Channel> one(std::unique_ptr<Trajectory> reference, double stop_target = 0.0,
                         double stop_rate = std::numeric_limits<double>::infinity()) {
  std::vector<Channel> v;
  v.push_back(channel(std::move(reference), ControlledVariable::force, stop_target, stop_rate));
  return v;
}

Sample measured_force(double f) {
  Sample y{};
  y.ch[0].force_N = f;
  y.ch[0].position_m = -0.123;  // not the controlled variable: must not be held
  return y;
}

// Steps the program and keeps the channel-0 references.
struct Runner {
  Program& p;
  std::vector<Derivatives> r;
  std::vector<double> tau;
  Derivatives step() {
    ReferenceSet out{};
    p.evaluate(kDt, out);
    r.push_back(out.ch[0].target);
    tau.push_back(p.time_s());
    return out.ch[0].target;
  }
  void steps(int n) {
    for (int i = 0; i < n; ++i) (void)step();
  }
  // Largest |r_k - r_{k-1}| / dt over the references from index `from` on.
  [[nodiscard]] double max_slope(std::size_t from) const {
    double m = 0.0;
    for (std::size_t k = from + 1; k < r.size(); ++k) {
      m = std::max(m, std::abs(r[k].value - r[k - 1].value) / kDt);
    }
    return m;
  }
  // r' is the derivative of r: each step of r is the trapezoid integral of r' over the cycle.
  // For r in C1 with |r''| <= M the trapezoid is off by at most M dt^2 (r' moves by at most
  // M dt within a cycle), at the kinks of r'' at the blend ends too; a jump of r or r' is not.
  void expect_integrates(std::size_t from, double max_r2) const {
    for (std::size_t k = from; k + 1 < r.size(); ++k) {
      const double trapezoid = 0.5 * (r[k].d1 + r[k + 1].d1) * kDt;
      EXPECT_NEAR(r[k + 1].value - r[k].value, trapezoid, max_r2 * kDt * kDt) << "cycle " << k;
    }
  }
};

TEST(Program, HoldAtMeasuredHoldsTheMeasuredControlledValue) {
  auto channels = one(std::make_unique<SineTrajectory>(0.0, 1000.0, 1.0));
  channels.push_back(
      channel(std::make_unique<ConstantTrajectory>(0.05), ControlledVariable::position));
  Program p(channels, 0.2);
  Sample y = measured_force(321.5);
  y.ch[1].force_N = 99.0;
  y.ch[1].position_m = 0.0125;
  p.hold_at_measured(y);
  for (int i = 0; i < 500; ++i) {
    ReferenceSet out{};
    p.evaluate(kDt, out);
    EXPECT_EQ(out.ch[0].target.value, 321.5);
    EXPECT_EQ(out.ch[0].target.d1, 0.0);
    EXPECT_EQ(out.ch[1].target.value, 0.0125);
    EXPECT_EQ(p.time_s(), 0.0);  // program time does not run before the start
  }
  EXPECT_TRUE(p.settled());
  EXPECT_FALSE(p.on_trajectory());
}

TEST(Program, StartBlendsFromTheHeldValueIntoTheTrajectoryOverBlendS) {
  constexpr double kBlend = 0.2;
  const SineTrajectory traj(100.0, 1000.0, 1.0);
  auto channels = one(std::make_unique<SineTrajectory>(100.0, 1000.0, 1.0));
  Program program(channels, kBlend);
  program.hold_at_measured(measured_force(-400.0));
  Runner run{program, {}, {}};
  run.steps(10);
  program.start();
  EXPECT_FALSE(program.settled());
  const std::size_t s0 = run.r.size();
  run.steps(400);
  // The first reference after start is still the held value, at program time 0.
  EXPECT_EQ(run.r[s0].value, -400.0);
  EXPECT_EQ(run.tau[s0], 0.0);
  // Program time runs from 0 in steps of dt.
  for (std::size_t k = s0; k < run.r.size(); ++k) {
    EXPECT_NEAR(run.tau[k], static_cast<double>(k - s0) * kDt, 1e-9);
  }
  // Past blend_s the reference is the trajectory at the program time.
  const auto after = s0 + static_cast<std::size_t>(kBlend / kDt) + 2;
  for (std::size_t k = after; k < run.r.size(); ++k) {
    const Derivatives expected = traj.at(run.tau[k]);
    EXPECT_NEAR(run.r[k].value, expected.value, 1e-9);
    EXPECT_NEAR(run.r[k].d1, expected.d1, 1e-9);
  }
  EXPECT_TRUE(program.settled());
  EXPECT_TRUE(program.on_trajectory());
  // Half way the weight is 1/2 (raised cosine): r = (traj + C) / 2.
  const auto half = s0 + static_cast<std::size_t>(kBlend / (2 * kDt));
  EXPECT_NEAR(run.r[half].value, 0.5 * (traj.at(run.tau[half]).value - 400.0), 1e-6);
  // |r''| <= |w''| |traj - C| + 2 |w'| |traj'| + |traj''|
  //       <= (pi/T)^2/2 * 1900 + 2 * pi/(2T) * 2 pi 1000 + (2 pi)^2 1000 ~ 3.7e5.
  run.expect_integrates(0, 3.7e5);
}

TEST(Program, HoldConvergesToTheValueTheReferenceHadAndStopsTheProgramTime) {
  constexpr double kBlend = 0.1;
  auto channels = one(std::make_unique<SineTrajectory>(0.0, 500.0, 2.0));
  Program p(channels, kBlend);
  p.hold_at_measured(measured_force(0.0));
  p.start();
  Runner run{p, {}, {}};
  run.steps(300);
  const double had = run.r.back().value;
  const double tau_at_hold = run.tau.back();
  p.hold();
  EXPECT_FALSE(p.settled());
  run.steps(300);
  const std::size_t settled_from = 300 + static_cast<std::size_t>(kBlend / kDt) + 2;
  for (std::size_t k = settled_from; k < run.r.size(); ++k) {
    EXPECT_NEAR(run.r[k].value, had, 1e-9) << k;
    EXPECT_NEAR(run.r[k].d1, 0.0, 1e-9) << k;
    EXPECT_EQ(run.tau[k], run.tau[settled_from]) << k;  // program time stands still
  }
  // It ran during the blend out of the trajectory and no longer than that.
  EXPECT_NEAR(run.tau[settled_from] - tau_at_hold, kBlend, 3 * kDt);
  EXPECT_TRUE(p.settled());
  EXPECT_FALSE(p.on_trajectory());
  // |r''| <= (pi/T)^2/2 * 1000 + 2 * pi/(2T) * 4 pi 500 + (4 pi)^2 500 ~ 7.7e5.
  run.expect_integrates(250, 7.7e5);
}

TEST(Program, ResumeContinuesTheTrajectoryFromTheFrozenTime) {
  constexpr double kBlend = 0.05;
  const SineTrajectory traj(0.0, 500.0, 2.0);
  auto channels = one(std::make_unique<SineTrajectory>(0.0, 500.0, 2.0));
  Program p(channels, kBlend);
  p.hold_at_measured(measured_force(0.0));
  p.start();
  Runner run{p, {}, {}};
  run.steps(200);
  p.hold();
  run.steps(500);
  const double frozen = run.tau.back();
  const double held_value = run.r.back().value;
  p.resume();
  const std::size_t r0 = run.r.size();
  run.steps(300);
  EXPECT_EQ(run.tau[r0], frozen);
  EXPECT_EQ(run.r[r0].value, held_value);
  for (std::size_t k = r0; k < run.r.size(); ++k) {
    EXPECT_NEAR(run.tau[k], frozen + static_cast<double>(k - r0) * kDt, 1e-9);
  }
  for (std::size_t k = r0 + static_cast<std::size_t>(kBlend / kDt) + 2; k < run.r.size(); ++k) {
    EXPECT_NEAR(run.r[k].value, traj.at(run.tau[k]).value, 1e-9);
  }
  EXPECT_TRUE(p.on_trajectory());
  // |r''| <= (pi/T)^2/2 * 1000 + 2 * pi/(2T) * 4 pi 500 + (4 pi)^2 500 ~ 2.5e6.
  run.expect_integrates(r0 - 50, 2.5e6);
}

TEST(Program, StopRampsToTheStopTargetWithinTheConfiguredRate) {
  // D = 1000 N at 500 N/s: T = pi D / (2 rate) = pi s, much longer than blend_s.
  constexpr double kRate = 500.0, kLevel = 1000.0, kTarget = 0.0, kBlend = 0.2;
  auto channels = one(std::make_unique<ConstantTrajectory>(kLevel), kTarget, kRate);
  Program p(channels, kBlend);
  p.hold_at_measured(measured_force(kLevel));
  p.start();
  Runner run{p, {}, {}};
  run.steps(300);
  ASSERT_TRUE(p.on_trajectory());
  p.stop();
  const std::size_t s0 = run.r.size();
  const double length = kPi * kLevel / (2 * kRate);
  int cycles = 0;
  while (!p.settled() && cycles < 100000) {
    (void)run.step();
    ++cycles;
  }
  EXPECT_NEAR(cycles * kDt, length, 2 * kDt);
  run.steps(10);
  EXPECT_NEAR(run.r.back().value, kTarget, 1e-9);
  EXPECT_NEAR(run.r.back().d1, 0.0, 1e-9);
  // The slope stays within the rate and reaches it mid-way (the ramp is not needlessly slow).
  const double slope = run.max_slope(s0 - 1);
  EXPECT_LE(slope, kRate * (1 + 1e-6));
  EXPECT_GE(slope, 0.99 * kRate);
  for (std::size_t k = s0; k < run.r.size(); ++k) EXPECT_LE(std::abs(run.r[k].d1), kRate + 1e-6);
  EXPECT_FALSE(p.on_trajectory());
  // |r''| <= (pi/T)^2/2 * D = 500 with T = pi.
  run.expect_integrates(s0 - 5, 500.0);
}

TEST(Program, AShortStopTakesBlendS) {
  // D = 10 N at 500 N/s would take pi/100 s: blend_s = 0.2 s is longer and wins.
  constexpr double kBlend = 0.2;
  auto channels = one(std::make_unique<ConstantTrajectory>(10.0), 0.0, 500.0);
  Program p(channels, kBlend);
  p.hold_at_measured(measured_force(10.0));
  p.start();
  Runner run{p, {}, {}};
  run.steps(300);
  p.stop();
  int cycles = 0;
  while (!p.settled() && cycles < 100000) {
    (void)run.step();
    ++cycles;
  }
  EXPECT_NEAR(cycles * kDt, kBlend, 2 * kDt);
  EXPECT_NEAR(run.step().value, 0.0, 1e-12);
}

TEST(Program, TheSlowestChannelSetsTheStopLength) {
  std::vector<Channel> channels;
  channels.push_back(channel(std::make_unique<ConstantTrajectory>(100.0), ControlledVariable::force,
                             0.0, 1000.0));  // pi/20 s
  channels.push_back(channel(std::make_unique<ConstantTrajectory>(0.02),
                             ControlledVariable::position, 0.0, 0.01));  // pi s
  Program p(channels, 0.0);
  Sample y{};
  y.ch[0].force_N = 100.0;
  y.ch[1].position_m = 0.02;
  p.hold_at_measured(y);
  p.start();
  ReferenceSet out{};
  for (int i = 0; i < 10; ++i) p.evaluate(kDt, out);
  p.stop();
  int cycles = 0;
  double max_slope_1 = 0.0, previous = out.ch[1].target.value;
  while (!p.settled() && cycles < 100000) {
    p.evaluate(kDt, out);
    max_slope_1 = std::max(max_slope_1, std::abs(out.ch[1].target.value - previous) / kDt);
    previous = out.ch[1].target.value;
    ++cycles;
  }
  EXPECT_NEAR(cycles * kDt, kPi * 0.02 / (2 * 0.01), 2 * kDt);
  EXPECT_LE(max_slope_1, 0.01 * (1 + 1e-6));
}

TEST(Program, StopWithoutARateTakesBlendS) {
  auto channels = one(std::make_unique<ConstantTrajectory>(5000.0), 200.0);
  Program p(channels, 0.3);
  p.hold_at_measured(measured_force(5000.0));
  p.start();
  Runner run{p, {}, {}};
  run.steps(400);
  p.stop();
  int cycles = 0;
  while (!p.settled() && cycles < 100000) {
    (void)run.step();
    ++cycles;
  }
  EXPECT_NEAR(cycles * kDt, 0.3, 2 * kDt);
  EXPECT_NEAR(run.step().value, 200.0, 1e-9);
}

// Stop is accepted while the test is held. The reference is then on its held constant, and the
// header promises r stays continuous through any transition.
TEST(Program, StopWhileHeldRampsFromTheHeldValueWithoutAJump) {
  constexpr double kRate = 500.0, kLevel = 1000.0;
  auto channels = one(std::make_unique<ConstantTrajectory>(kLevel), 0.0, kRate);
  Program p(channels, 0.1);
  p.hold_at_measured(measured_force(kLevel));
  p.start();
  Runner run{p, {}, {}};
  run.steps(200);
  p.hold();
  run.steps(200);
  ASSERT_NEAR(run.r.back().value, kLevel, 1e-9);
  p.stop();
  const std::size_t s0 = run.r.size();
  run.steps(4000);
  EXPECT_NEAR(run.r[s0].value, kLevel, kRate * kDt) << "the reference jumped at the stop";
  EXPECT_LE(run.max_slope(s0 - 1), kRate * (1 + 1e-6));
  EXPECT_NEAR(run.r.back().value, 0.0, 1e-9);
}

// The header: "a transition that interrupts another one mid-way keeps r continuous". A hold half
// way through the start blend: r = w traj + (1 - w) C must not jump when C becomes the held value.
TEST(Program, AHoldDuringTheStartBlendKeepsTheReferenceContinuous) {
  constexpr double kBlend = 0.2, kLevel = 1000.0, kMeasured = -400.0;
  auto channels = one(std::make_unique<ConstantTrajectory>(kLevel));
  Program p(channels, kBlend);
  p.hold_at_measured(measured_force(kMeasured));
  p.start();
  Runner run{p, {}, {}};
  run.steps(100);  // half way: w = 1/2
  p.hold();
  const std::size_t h0 = run.r.size();
  run.steps(400);
  // The start's own steepest slope: pi (K - C) / (2 T) = pi 1400 / 0.4 ~ 1.1e4 N/s.
  const double start_slope = kPi * (kLevel - kMeasured) / (2 * kBlend);
  EXPECT_LE(std::abs(run.r[h0].value - run.r[h0 - 1].value), start_slope * kDt * (1 + 1e-6))
      << "the reference jumped from " << run.r[h0 - 1].value << " to " << run.r[h0].value;
  EXPECT_TRUE(p.settled());
}

// A stop half way through a hold blend: C changes from the held value to the stop target.
TEST(Program, AStopDuringAHoldBlendKeepsTheReferenceContinuous) {
  constexpr double kRate = 500.0;
  auto channels = one(std::make_unique<SineTrajectory>(0.0, 500.0, 2.0), 0.0, kRate);
  Program p(channels, 0.2);
  p.hold_at_measured(measured_force(0.0));
  p.start();
  Runner run{p, {}, {}};
  run.steps(330);  // on the trajectory, near a trough (sin(2 pi 2 0.33) ~ -0.84)
  p.hold();
  run.steps(100);  // half way into the hold
  p.stop();
  const std::size_t s0 = run.r.size();
  run.steps(5000);
  // Before the stop r moves at most |traj'| + |w'| |traj - C| <= 2 pi 2 500 + pi/0.4 1000.
  const double bound = 4 * kPi * 500.0 + kPi / 0.4 * 1000.0;
  EXPECT_LE(std::abs(run.r[s0].value - run.r[s0 - 1].value), bound * kDt)
      << "the reference jumped from " << run.r[s0 - 1].value << " to " << run.r[s0].value;
  EXPECT_NEAR(run.r.back().value, 0.0, 1e-9);
}

TEST(Program, FarEndMotionFollowsItsTrajectoryOnceStarted) {
  auto channels = one(std::make_unique<ConstantTrajectory>(0.0));
  channels[0].far_end = std::make_unique<SineTrajectory>(0.01, 0.002, 1.0);
  const SineTrajectory far(0.01, 0.002, 1.0);
  Program p(channels, 0.05);
  p.hold_at_measured(measured_force(0.0));
  ReferenceSet out{};
  p.evaluate(kDt, out);
  EXPECT_EQ(out.ch[0].far_end.value, far.at(0.0).value);  // held where it starts
  p.start();
  for (int i = 0; i < 200; ++i) p.evaluate(kDt, out);
  EXPECT_NEAR(out.ch[0].far_end.value, far.at(p.time_s()).value, 1e-12);
  EXPECT_NEAR(out.ch[0].far_end.d1, far.at(p.time_s()).d1, 1e-12);
}

}  // namespace
}  // namespace rig::rt
