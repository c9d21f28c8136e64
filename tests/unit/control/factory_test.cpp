// The controller registry: YAML `type` -> controller, with file:line:column errors.

#include "rig/control/factory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "build_controller.hpp"
#include "unit/control/loop_fixture.hpp"

namespace rig::control {
namespace {

using testing::build;
using testing::Built;

TEST(ControllerFactory, ListsEveryRegisteredTypeOnce) {
  const auto t = types();
  for (const char* expected : {"pid", "open_loop", "tvcrc", "nlc", "lsfi"}) {
    EXPECT_EQ(std::count(t.begin(), t.end(), expected), 1) << expected;
  }
}

TEST(ControllerFactory, BuildsPidFromItsYamlGains) {
  const Built b = build(
      "controller:\n"
      "  type: pid\n"
      "  kp: 0.002\n"
      "  ki: 0.02\n"
      "  output_limit_V: 5\n");
  ASSERT_NE(b.controller, nullptr) << b.errors();
  EXPECT_EQ(b.controller->type(), "pid");
  testing::Loop loop;
  loop.y.force_N = 0.0;
  b.controller->reset(loop.y);
  loop.r.target.value = 1000.0;
  ASSERT_EQ(loop.step(*b.controller), StepStatus::ok);
  EXPECT_NEAR(loop.out.valve_V, 0.002 * 1000.0 + 0.02 * 1000.0 * 1e-3, 1e-12);
  loop.r.target.value = 1e6;  // saturates at the configured 5 V, not the channel's 10 V
  ASSERT_EQ(loop.step(*b.controller), StepStatus::ok);
  EXPECT_EQ(loop.out.valve_V, 5.0);
}

TEST(ControllerFactory, RejectsUnknownTypeNamingTheChoicesAndPosition) {
  const Built b = build(
      "controller:\n"
      "  type: pdi\n"
      "  kp: 1\n");
  EXPECT_EQ(b.controller, nullptr);
  ASSERT_EQ(b.doc.context->errors.size(), 1U) << b.errors();
  const config::Error& e = b.doc.context->errors.front();
  EXPECT_EQ(e.where, "test.yaml:2:9");
  EXPECT_EQ(e.key, "controller.type");
  EXPECT_NE(e.message.find("expected one of {"), std::string::npos) << e.message;
  for (const auto& type : types()) {
    EXPECT_NE(e.message.find(type), std::string::npos) << type << " missing in: " << e.message;
  }
}

TEST(ControllerFactory, RejectsMissingType) {
  const Built b = build("controller:\n  kp: 1\n");
  EXPECT_EQ(b.controller, nullptr);
  EXPECT_FALSE(b.doc.context->errors.empty());
}

TEST(ControllerFactory, RejectsNegativeGainAtItsPosition) {
  const Built b = build(
      "controller:\n"
      "  type: pid\n"
      "  kp: 0.001\n"
      "  ki: -0.5\n");
  EXPECT_EQ(b.controller, nullptr);
  ASSERT_EQ(b.doc.context->errors.size(), 1U) << b.errors();
  EXPECT_EQ(b.doc.context->errors.front().where, "test.yaml:4:7");
  EXPECT_EQ(b.doc.context->errors.front().key, "controller.ki");
}

TEST(ControllerFactory, RejectsUnknownPidKey) {
  const Built b = build(
      "controller:\n"
      "  type: pid\n"
      "  kp: 0.001\n"
      "  k_i: 0.5\n");
  EXPECT_EQ(b.controller, nullptr);
  ASSERT_EQ(b.doc.context->errors.size(), 1U) << b.errors();
  EXPECT_EQ(b.doc.context->errors.front().where, "test.yaml:4:3");
  EXPECT_NE(b.doc.context->errors.front().message.find("unknown key"), std::string::npos);
}

TEST(ControllerFactory, RejectsOutputLimitAboveTheChannelValveLimit) {
  ChannelContext channel;
  channel.valve_limit_V = 8.0;
  const Built b = build("controller:\n  type: pid\n  output_limit_V: 9\n", channel);
  EXPECT_EQ(b.controller, nullptr);
  ASSERT_EQ(b.doc.context->errors.size(), 1U) << b.errors();
  EXPECT_EQ(b.doc.context->errors.front().key, "controller.output_limit_V");
}

TEST(ControllerFactory, RejectsAntiWindupFasterThanOneSample) {
  // Kt * T = 2000 / s * 1 ms = 2 > 1 would overshoot the back-calculation.
  const Built b = build("controller:\n  type: pid\n  anti_windup_gain: 2000\n");
  EXPECT_EQ(b.controller, nullptr);
  EXPECT_EQ(b.doc.context->errors.size(), 1U) << b.errors();
}

TEST(ControllerFactory, ControlledVariableComesFromTheChannel) {
  ChannelContext channel;
  channel.controlled = ControlledVariable::position;
  const Built b = build("controller:\n  type: pid\n  kp: 100\n", channel);
  ASSERT_NE(b.controller, nullptr) << b.errors();
  testing::Loop loop;
  loop.y.force_N = 1e4;
  b.controller->reset(loop.y);
  loop.r.target.value = 0.01;  // m
  ASSERT_EQ(loop.step(*b.controller), StepStatus::ok);
  EXPECT_NEAR(loop.out.valve_V, 1.0, 1e-12);
}

TEST(ControllerFactory, BuildsOpenLoopPlayingItsWaveformFromArmTime) {
  const Built b = build(
      "controller:\n"
      "  type: open_loop\n"
      "  output_limit_V: 1.5\n"
      "  waveform: {type: sine, amplitude: 2, frequency_Hz: 1}\n");
  ASSERT_NE(b.controller, nullptr) << b.errors();
  EXPECT_EQ(b.controller->type(), "open_loop");
  testing::Loop loop;
  loop.t_s = 3.1;
  b.controller->reset(loop.y);
  for (int n = 0; n <= 250; ++n) {
    ASSERT_EQ(loop.step(*b.controller), StepStatus::ok);
    const double u = 2.0 * std::sin(2.0 * std::numbers::pi * n * loop.dt_s);
    EXPECT_NEAR(testing::internal(*b.controller, "waveform_V"), u, 1e-9) << "step " << n;
    EXPECT_NEAR(loop.out.valve_V, std::clamp(u, -1.5, 1.5), 1e-9) << "step " << n;
  }
}

TEST(ControllerFactory, OpenLoopRequiresAWaveform) {
  const Built b = build("controller:\n  type: open_loop\n");
  EXPECT_EQ(b.controller, nullptr);
  EXPECT_FALSE(b.doc.context->errors.empty());
}

}  // namespace
}  // namespace rig::control
