// `type: pid` in position mode on a pump drive channel with paper 002's baseline gains
// (sec. IV-B: K_P = 0.25, K_I = 0.05, K_D = 0.01).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "build_controller.hpp"
#include "unit/control/loop_fixture.hpp"

namespace rig::control {
namespace {

ChannelContext drive_channel() {
  ChannelContext c;
  c.controlled = ControlledVariable::position;
  c.actuator = Actuator::drive;
  c.drive_speed_limit_radps = 300.0;
  return c;
}

const std::string kYaml = "controller:\n  type: pid\n  kp: 0.25\n  ki: 0.05\n  kd: 0.01\n";

TEST(PidPosition, CommandsDriveSpeedFromPositionErrorWithPaper002Gains) {
  auto b = testing::build(kYaml, drive_channel());
  ASSERT_TRUE(b.controller) << b.errors();
  testing::Loop loop;
  loop.y.position_m = 0.02;
  loop.y.force_N = 5e3;  // must not matter in a position loop
  b.controller->reset(loop.y);
  loop.r.target.value = 0.05;
  ASSERT_EQ(loop.step(*b.controller), StepStatus::ok);
  // P 0.25 x 0.03, I 0.05 x 0.03 x 1 ms, no D (measurement unchanged since reset).
  EXPECT_NEAR(loop.out.drive_speed_radps, 0.25 * 0.03 + 0.05 * 0.03 * 1e-3, 1e-12);
  EXPECT_EQ(loop.out.valve_V, 0.0);
}

TEST(PidPosition, ClosesAStableLoopOnAnIntegratingDrivePlant) {
  auto b = testing::build(kYaml, drive_channel());
  ASSERT_TRUE(b.controller) << b.errors();
  testing::Loop loop;
  b.controller->reset(loop.y);
  // y' = c w; c = 20 (m/s per rad/s, a stand-in gain): s^2 + c kp s + c ki = s^2 + 5 s + 1,
  // poles -0.21 and -4.79: settles with the 4.8 s tail of the integral zero.
  const double c = 20.0;
  double y = 0.0;
  loop.r.target.value = 0.1;
  double peak = 0.0;
  while (loop.t_s < 40.0) {
    loop.y.position_m = y;
    ASSERT_EQ(loop.step(*b.controller), StepStatus::ok);
    y += loop.dt_s * c * loop.out.drive_speed_radps;
    peak = std::max(peak, y);
  }
  EXPECT_NEAR(y, 0.1, 1e-4);
  EXPECT_LT(peak, 0.1 * 1.05);
}

TEST(PidPosition, OutputLimitKeyIsInRadPerSecondOnADriveChannel) {
  auto ok = testing::build(kYaml + "  output_limit_radps: 100\n", drive_channel());
  EXPECT_TRUE(ok.controller) << ok.errors();
  auto too_high = testing::build(kYaml + "  output_limit_radps: 400\n", drive_channel());
  EXPECT_FALSE(too_high.controller);
  EXPECT_NE(too_high.errors().find("drive speed limit"), std::string::npos) << too_high.errors();
}

}  // namespace
}  // namespace rig::control
