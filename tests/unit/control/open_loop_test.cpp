// `type: open_loop`: the waveform is played from its own t = 0 at arm time, clamped.

#include "control/open_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "unit/control/loop_fixture.hpp"

namespace rig::control {
namespace {

// u(t) = offset + slope * t, independent of rig::reference so the test checks OpenLoop only.
class Line final : public Trajectory {
 public:
  Line(double offset, double slope) : offset_(offset), slope_(slope) {}
  [[nodiscard]] Derivatives at(double t_s) const noexcept override {
    return {offset_ + slope_ * t_s, slope_, 0.0, 0.0};
  }

 private:
  double offset_;
  double slope_;
};

class NotANumber final : public Trajectory {
 public:
  [[nodiscard]] Derivatives at(double) const noexcept override {
    return {std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0, 0.0};
  }
};

TEST(OpenLoop, PlaysWaveformFromArmTime) {
  OpenLoop c(std::make_unique<Line>(0.5, 2.0), 10.0);
  testing::Loop loop;
  loop.t_s = 7.25;  // armed long after the loop started
  c.reset(loop.y);
  for (int n = 0; n < 100; ++n) {
    ASSERT_EQ(loop.step(c), StepStatus::ok);
    EXPECT_NEAR(loop.out.valve_V, 0.5 + 2.0 * n * loop.dt_s, 1e-9) << "step " << n;
    EXPECT_NEAR(testing::internal(c, "waveform_V"), loop.out.valve_V, 1e-12);
  }
}

TEST(OpenLoop, RearmRestartsTheWaveform) {
  OpenLoop c(std::make_unique<Line>(0.0, 1.0), 10.0);
  testing::Loop loop;
  c.reset(loop.y);
  for (int n = 0; n < 500; ++n) ASSERT_EQ(loop.step(c), StepStatus::ok);
  EXPECT_NEAR(loop.out.valve_V, 0.499, 1e-9);
  c.reset(loop.y);
  ASSERT_EQ(loop.step(c), StepStatus::ok);
  EXPECT_EQ(loop.out.valve_V, 0.0);
}

TEST(OpenLoop, ClampsToOutputLimitButReportsTheWaveform) {
  OpenLoop c(std::make_unique<Line>(-4.0, 0.0), 2.5);
  testing::Loop loop;
  c.reset(loop.y);
  ASSERT_EQ(loop.step(c), StepStatus::ok);
  EXPECT_EQ(loop.out.valve_V, -2.5);
  EXPECT_EQ(testing::internal(c, "waveform_V"), -4.0);
}

TEST(OpenLoop, IgnoresFailedSensors) {
  OpenLoop c(std::make_unique<Line>(1.0, 0.0), 10.0);
  testing::Loop loop;
  loop.y.force_N = std::numeric_limits<double>::quiet_NaN();
  loop.y.mark(Signal::force, Fault::below_range);
  c.reset(loop.y);
  ASSERT_EQ(loop.step(c), StepStatus::ok);
  EXPECT_EQ(loop.out.valve_V, 1.0);
}

TEST(OpenLoop, NonFiniteWaveformIsAnError) {
  OpenLoop c(std::make_unique<NotANumber>(), 10.0);
  testing::Loop loop;
  c.reset(loop.y);
  EXPECT_EQ(loop.step(c), StepStatus::error);
}

}  // namespace
}  // namespace rig::control
