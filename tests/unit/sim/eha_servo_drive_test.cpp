// The servo drive's speed loop against hand computations.
#include <gtest/gtest.h>

#include <cmath>

#include "eha_test_util.hpp"
#include "sim/servo_drive_model.hpp"

namespace rig::sim {
namespace {

ServoDriveParams drive_params() {
  return testing::load_eha().drive;
}

TEST(ServoDrive, SettlesOnTheCommandWithoutSteadyErrorUnderALoadTorque) {
  ServoDriveModel d(drive_params());
  d.set_speed_command_radps(100.0);
  d.advance(0.5, 10.0, 1.0e-5);
  EXPECT_NEAR(d.speed_radps(), 100.0, 1.0e-6);
  // The integral carries the load torque: ki I = T_load at zero error.
  EXPECT_NEAR(d.torque_Nm(), 10.0, 1.0e-4);
}

TEST(ServoDrive, AcceleratesAtTheTorqueLimitOverLoadWhileSaturated) {
  const auto p = drive_params();
  ServoDriveModel d(p);
  d.set_speed_command_radps(300.0);
  const double t = 0.01, load = 10.0;
  d.advance(t, load, 1.0e-5);
  // kp e stays far above the limit over these 10 ms (kp = 2 pi 40 J = 1.95 N m s/rad).
  const double by_hand = (p.torque_limit_Nm - load) / p.inertia_kg_m2 * t;
  EXPECT_NEAR(d.speed_radps(), by_hand, 1.0e-9 * by_hand);
  EXPECT_NEAR(d.position_rad(), 0.5 * by_hand * t, 1.0e-9 * by_hand * t);
}

TEST(ServoDrive, IntegratorDoesNotWindUpDuringTorqueSaturation) {
  ServoDriveModel d(drive_params());
  d.set_speed_command_radps(300.0);
  double peak = 0.0;
  for (int k = 1; k <= 500; ++k) {
    d.advance(1.0e-3, 0.0, 1.0e-5);
    peak = std::max(peak, d.speed_radps());
  }
  // Integrating the ~35 ms of saturated error would store ~500 N m and overshoot by far more.
  EXPECT_LT(peak, 300.0 * 1.05);
  EXPECT_NEAR(d.speed_radps(), 300.0, 1e-3);
}

TEST(ServoDrive, ClampsTheCommandToTheSpeedLimit) {
  const auto p = drive_params();
  ServoDriveModel d(p);
  d.set_speed_command_radps(10.0 * p.speed_limit_radps);
  EXPECT_EQ(d.speed_command_radps(), p.speed_limit_radps);
  d.set_speed_command_radps(-10.0 * p.speed_limit_radps);
  EXPECT_EQ(d.speed_command_radps(), -p.speed_limit_radps);
  d.set_speed_command_radps(std::nan(""));
  EXPECT_EQ(d.speed_command_radps(), 0.0);
}

TEST(ServoDrive, OverrunningLoadLatchesOverSpeedAndRemovesTorque) {
  const auto p = drive_params();
  ServoDriveModel d(p);
  const double load = -2.0 * p.torque_limit_Nm;  // drives the motor backwards past the limit
  int k = 0;
  while (!d.overspeed() && k++ < 10000) d.advance(1.0e-4, load, 1.0e-5);
  ASSERT_TRUE(d.overspeed());
  EXPECT_GT(std::abs(d.speed_radps()), p.overspeed_radps);
  EXPECT_EQ(d.torque_Nm(), 0.0);
  // Coasting: only the load acts, -load / J.
  const double w0 = d.speed_radps();
  d.advance(1.0e-3, load, 1.0e-5);
  EXPECT_NEAR(d.speed_radps() - w0, -load / p.inertia_kg_m2 * 1.0e-3, 1e-9);
  d.clear_fault();
  d.advance(1.0e-4, load, 1.0e-5);
  EXPECT_TRUE(d.overspeed()) << "still over speed: latches again";
}

TEST(ServoDrive, DisabledDriveCoastsUnderTheLoad) {
  const auto p = drive_params();
  ServoDriveModel d(p);
  d.set_speed_command_radps(100.0);
  d.set_enabled(false);
  d.advance(0.01, 5.0, 1.0e-5);
  EXPECT_NEAR(d.speed_radps(), -5.0 / p.inertia_kg_m2 * 0.01, 1e-9);
}

TEST(ServoDrive, MotorAngleIsTheIntegralOfSpeed) {
  ServoDriveModel d(drive_params());
  d.set_speed_command_radps(-150.0);
  d.advance(0.5, 3.0, 1.0e-5);
  const double th0 = d.position_rad();
  d.advance(0.25, 3.0, 1.0e-5);
  EXPECT_NEAR(d.position_rad() - th0, -150.0 * 0.25, 1e-6);
}

TEST(ServoDrive, RejectsAnOverSpeedThresholdBelowTheSpeedLimit) {
  auto doc = config::load_text(
      "{inertia_kg_m2: 1e-3, torque_limit_Nm: 10, speed_limit_radps: 300, overspeed_radps: 200}",
      "test.yaml", {});
  read_servo_drive(*doc.root);
  EXPECT_NE(config::report(*doc.context).find("overspeed_radps"), std::string::npos);
}

}  // namespace
}  // namespace rig::sim
