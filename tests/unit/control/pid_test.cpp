// Behaviour of `type: pid`; every expected value is computed here from the discrete law
// documented in src/control/pid.hpp.

#include "control/pid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "unit/control/loop_fixture.hpp"

namespace rig::control {
namespace {

using testing::internal;
using testing::Loop;

constexpr double kDt = 1e-3;

PidGains gains(double kp, double ki = 0.0, double kd = 0.0) {
  PidGains g;
  g.kp = kp;
  g.ki = ki;
  g.kd = kd;
  g.anti_windup_gain = 1.0 / kDt;
  return g;
}

TEST(Pid, ProportionalTermIsKpTimesForceError) {
  Pid pid(gains(0.002), ControlledVariable::force);
  Loop loop;
  loop.y.force_N = 400.0;
  pid.reset(loop.y);
  loop.r.target.value = 1000.0;
  ASSERT_EQ(loop.step(pid), StepStatus::ok);
  EXPECT_NEAR(loop.out.valve_V, 0.002 * 600.0, 1e-12);
  EXPECT_NEAR(internal(pid, "p_V"), 1.2, 1e-12);
}

TEST(Pid, PositionLoopUsesPositionNotForce) {
  Pid pid(gains(200.0), ControlledVariable::position);  // V/m
  Loop loop;
  loop.y.force_N = 1e6;  // would saturate a force loop
  loop.y.position_m = 0.010;
  pid.reset(loop.y);
  loop.r.target.value = 0.012;
  ASSERT_EQ(loop.step(pid), StepStatus::ok);
  EXPECT_NEAR(loop.out.valve_V, 200.0 * 0.002, 1e-12);
}

TEST(Pid, IntegratorAccumulatesKiTimesErrorTimesDt) {
  Pid pid(gains(0.0, 0.02), ControlledVariable::force);
  Loop loop;
  pid.reset(loop.y);
  loop.r.target.value = 100.0;
  for (int n = 1; n <= 50; ++n) {
    ASSERT_EQ(loop.step(pid), StepStatus::ok);
    const double expected = n * 0.02 * 100.0 * kDt;  // backward Euler: e_k enters at step k
    EXPECT_NEAR(internal(pid, "i_V"), expected, 1e-12) << "step " << n;
    EXPECT_NEAR(loop.out.valve_V, expected, 1e-12) << "step " << n;
  }
}

TEST(Pid, DerivativeOnMeasurementGivesNoKickOnReferenceStep) {
  Pid pid(gains(0.0, 0.0, 0.01), ControlledVariable::force);
  Loop loop;
  loop.y.force_N = 250.0;
  pid.reset(loop.y);
  for (int n = 0; n < 20; ++n) {
    loop.r.target.value = n < 10 ? 0.0 : 5000.0;  // a 5 kN reference step at n = 10
    ASSERT_EQ(loop.step(pid), StepStatus::ok);
    // On the error this step would put kd * 5000 / (tau + T) = 19 V into one sample.
    EXPECT_EQ(loop.out.valve_V, 0.0) << "step " << n;
  }
}

TEST(Pid, FilteredDerivativeOfRampConvergesToKdTimesSlope) {
  const double kd = 1e-3;
  const double slope = 2000.0;  // N/s
  PidGains g = gains(0.0, 0.0, kd);
  g.derivative_filter_Hz = 50.0;
  Pid pid(g, ControlledVariable::force);
  Loop loop;
  pid.reset(loop.y);
  const double tau = 1.0 / (2.0 * std::numbers::pi * 50.0);
  double d = 0.0;  // hand recursion of D_k = tau/(tau+T) D_{k-1} + dy/(tau+T)
  for (int n = 1; n <= 300; ++n) {
    loop.y.force_N = slope * n * kDt;
    ASSERT_EQ(loop.step(pid), StepStatus::ok);
    d = tau / (tau + kDt) * d + slope * kDt / (tau + kDt);
    EXPECT_NEAR(internal(pid, "d_V"), -kd * d, 1e-12) << "step " << n;
  }
  // 300 steps = 94 time constants: the filter has settled on the ramp's slope.
  EXPECT_NEAR(loop.out.valve_V, -kd * slope, 1e-9);
}

struct WindupRun {
  double integrator_during_saturation_V = 0.0;
  double valve_before_reversal_V = 0.0;
  double valve_after_reversal_V = 0.0;
  int steps_to_leave_saturation = -1;
};

// 2 s with e = +5000 N (p = 5 V, the integrator alone would reach 100 V), then e = -1000 N.
WindupRun run_windup(double anti_windup_gain, double integrator_limit_V) {
  PidGains g = gains(0.001, 0.01);
  g.output_limit_V = 10.0;
  g.anti_windup_gain = anti_windup_gain;
  g.integrator_limit_V = integrator_limit_V;
  Pid pid(g, ControlledVariable::force);
  Loop loop;
  pid.reset(loop.y);
  WindupRun run;
  loop.r.target.value = 5000.0;
  for (int n = 0; n < 2000; ++n) {
    EXPECT_EQ(loop.step(pid), StepStatus::ok);
    run.integrator_during_saturation_V =
        std::max(run.integrator_during_saturation_V, pid.integrator_V());
  }
  run.valve_before_reversal_V = loop.out.valve_V;
  loop.r.target.value = -1000.0;
  for (int n = 1; n <= 20000; ++n) {
    EXPECT_EQ(loop.step(pid), StepStatus::ok);
    if (n == 1) run.valve_after_reversal_V = loop.out.valve_V;
    if (loop.out.valve_V < 10.0) {
      run.steps_to_leave_saturation = n;
      break;
    }
  }
  return run;
}

TEST(Pid, BackCalculationKeepsIntegratorBoundedAndLeavesSaturationPromptly) {
  const WindupRun with = run_windup(1.0 / kDt, 1e9);
  EXPECT_EQ(with.valve_before_reversal_V, 10.0);
  // Kt T = 1 re-seats the integrator where p + I equals the limit: I = 10 - 5 = 5 V.
  EXPECT_NEAR(with.integrator_during_saturation_V, 5.0, 1e-9);
  // First reversed step: I = 5 + 0.01 * (-1000) * T = 4.99 V, p = -1 V.
  EXPECT_NEAR(with.valve_after_reversal_V, 3.99, 1e-9);
  EXPECT_EQ(with.steps_to_leave_saturation, 1);

  const WindupRun without = run_windup(0.0, 1e9);
  // Without anti-windup the integrator reaches 0.01 * 5000 * 2 s = 100 V and must unwind from
  // 100 V to below 11 V (p = -1 V) at 0.01 V per step: 8900 steps still saturated after the
  // error reversed.
  EXPECT_EQ(without.valve_before_reversal_V, 10.0);
  EXPECT_NEAR(without.integrator_during_saturation_V, 100.0, 1e-6);
  EXPECT_GE(without.steps_to_leave_saturation, 8900);
  EXPECT_LE(without.steps_to_leave_saturation, 8902);
}

TEST(Pid, IntegratorLimitBoundsIntegratorEvenWithoutBackCalculation) {
  const WindupRun clamped = run_windup(0.0, 2.0);
  EXPECT_NEAR(clamped.integrator_during_saturation_V, 2.0, 1e-12);
  // p = -1 V plus I = 2 - 0.01 = 1.99 V.
  EXPECT_NEAR(clamped.valve_after_reversal_V, 0.99, 1e-9);
}

TEST(Pid, OutputSaturatesAtConfiguredLimitInBothDirections) {
  PidGains g = gains(1.0);
  g.output_limit_V = 3.0;
  Pid pid(g, ControlledVariable::force);
  Loop loop;
  pid.reset(loop.y);
  loop.r.target.value = 50.0;
  ASSERT_EQ(loop.step(pid), StepStatus::ok);
  EXPECT_EQ(loop.out.valve_V, 3.0);
  EXPECT_NEAR(internal(pid, "unsaturated_V"), 50.0, 1e-12);
  loop.r.target.value = -50.0;
  ASSERT_EQ(loop.step(pid), StepStatus::ok);
  EXPECT_EQ(loop.out.valve_V, -3.0);
}

TEST(Pid, VelocityFeedForwardAddsExactlyGainTimesFarEndVelocity) {
  PidGains g = gains(0.002);
  g.velocity_ff = 25.7;  // A_p / K_q of paper 000's rig, V/(m/s)
  Pid pid(g, ControlledVariable::force);
  Loop loop;
  loop.y.force_N = 900.0;
  pid.reset(loop.y);
  loop.r.target.value = 1000.0;
  loop.r.far_end.d1 = 0.05;
  loop.r.far_end.value = 0.3;  // only the velocity is fed forward
  ASSERT_EQ(loop.step(pid), StepStatus::ok);
  EXPECT_NEAR(internal(pid, "ff_V"), 25.7 * 0.05, 1e-12);
  EXPECT_NEAR(loop.out.valve_V, 0.002 * 100.0 + 25.7 * 0.05, 1e-12);
}

TEST(Pid, ReferenceFeedForwardAddsKffTimesReferenceRate) {
  PidGains g = gains(0.0);
  g.kff = 1.3e-6;  // V/(N/s)
  Pid pid(g, ControlledVariable::force);
  Loop loop;
  pid.reset(loop.y);
  loop.r.target.d1 = 4e5;  // N/s
  ASSERT_EQ(loop.step(pid), StepStatus::ok);
  EXPECT_NEAR(loop.out.valve_V, 1.3e-6 * 4e5, 1e-12);
}

TEST(Pid, StaticDeltaPFeedbackSubtractsGainTimesLoadPressure) {
  PidGains g = gains(0.0);
  g.delta_p_gain = 2.5e-7;  // V/Pa
  Pid pid(g, ControlledVariable::force);
  Loop loop;
  loop.y.pressure_a_Pa = 5e6;
  loop.y.pressure_b_Pa = 1e6;
  pid.reset(loop.y);
  for (int n = 0; n < 100; ++n) {
    ASSERT_EQ(loop.step(pid), StepStatus::ok);
    EXPECT_NEAR(loop.out.valve_V, -2.5e-7 * 4e6, 1e-12);
  }
  EXPECT_NEAR(internal(pid, "dp_V"), 1.0, 1e-12);
}

TEST(Pid, DeltaPHighpassRemovesConstantLoadPressure) {
  PidGains g = gains(0.0);
  g.delta_p_gain = 2.5e-7;
  g.delta_p_highpass_Hz = 5.0;
  Pid pid(g, ControlledVariable::force);
  Loop loop;
  pid.reset(loop.y);           // P_L = 0 at arm
  loop.y.pressure_a_Pa = 4e6;  // then a 4 MPa step that stays
  const double tau = 1.0 / (2.0 * std::numbers::pi * 5.0);
  const double a = tau / (tau + kDt);
  double expected = 0.0;
  for (int n = 1; n <= 2000; ++n) {
    ASSERT_EQ(loop.step(pid), StepStatus::ok);
    expected = a * (expected + (n == 1 ? 4e6 : 0.0));
    EXPECT_NEAR(internal(pid, "dp_V"), 2.5e-7 * expected, 1e-12) << "step " << n;
  }
  // 2 s = 63 time constants: the steady 4 MPa (1 V static) no longer reaches the valve.
  EXPECT_LT(std::abs(loop.out.valve_V), 1e-12);
}

TEST(Pid, ResetIsBumplessAfterWindupAndMotion) {
  PidGains g = gains(0.001, 0.5, 1e-4);
  Pid pid(g, ControlledVariable::force);
  Loop loop;
  pid.reset(loop.y);
  loop.r.target.value = 3000.0;
  for (int n = 0; n < 500; ++n) {  // wind the integrator, move the derivative filter
    loop.y.force_N = 10.0 * n;
    ASSERT_EQ(loop.step(pid), StepStatus::ok);
  }
  ASSERT_GT(std::abs(pid.integrator_V()), 1.0);
  loop.y.force_N = 2800.0;
  pid.reset(loop.y);
  EXPECT_EQ(pid.integrator_V(), 0.0);
  ASSERT_EQ(loop.step(pid), StepStatus::ok);
  EXPECT_EQ(internal(pid, "d_V"), 0.0);  // the filter starts at the measured value
  const double e = 200.0;
  EXPECT_NEAR(internal(pid, "i_V"), 0.5 * e * kDt, 1e-12);
  EXPECT_NEAR(loop.out.valve_V, 0.001 * e + 0.5 * e * kDt, 1e-12);
}

TEST(Pid, NonFiniteOrInvalidInputReturnsErrorWithoutPoisoningState) {
  PidGains g = gains(0.0, 0.02, 1e-4);
  Pid pid(g, ControlledVariable::force);
  Loop loop;
  pid.reset(loop.y);
  loop.r.target.value = 100.0;
  ASSERT_EQ(loop.step(pid), StepStatus::ok);

  loop.y.force_N = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(loop.step(pid), StepStatus::error);
  loop.y.force_N = 0.0;
  loop.y.mark(Signal::force, Fault::below_range);
  EXPECT_EQ(loop.step(pid), StepStatus::error);
  loop.y.mark(Signal::force, Fault::none);
  loop.r.target.value = std::numeric_limits<double>::infinity();
  EXPECT_EQ(loop.step(pid), StepStatus::error);
  loop.r.target.value = 100.0;

  ASSERT_EQ(loop.step(pid), StepStatus::ok);
  // Only the two good steps integrated; the derivative saw no jump (y was 0 on both).
  EXPECT_NEAR(loop.out.valve_V, 2 * 0.02 * 100.0 * kDt, 1e-12);
  EXPECT_EQ(internal(pid, "d_V"), 0.0);
}

TEST(Pid, UnusedInputsDoNotFaultTheStep) {
  Pid pid(gains(0.002), ControlledVariable::force);  // no delta-P, no feed-forward
  Loop loop;
  pid.reset(loop.y);
  loop.y.pressure_a_Pa = std::numeric_limits<double>::quiet_NaN();
  loop.y.mark(Signal::pressure_a, Fault::missing);
  loop.y.position_m = std::numeric_limits<double>::quiet_NaN();
  loop.r.far_end.d1 = std::numeric_limits<double>::quiet_NaN();
  loop.r.target.value = 10.0;
  ASSERT_EQ(loop.step(pid), StepStatus::ok);
  EXPECT_NEAR(loop.out.valve_V, 0.02, 1e-12);
}

TEST(Pid, DeltaPFeedbackNeedsValidChamberPressures) {
  PidGains g = gains(0.002);
  g.delta_p_gain = 1e-7;
  Pid pid(g, ControlledVariable::force);
  Loop loop;
  pid.reset(loop.y);
  loop.y.mark(Signal::pressure_b, Fault::stale);
  EXPECT_EQ(loop.step(pid), StepStatus::error);
}

TEST(Pid, NamesItsInternalsWithUnits) {
  Pid pid(gains(1.0), ControlledVariable::force);
  const auto names = pid.internal_names();
  ASSERT_EQ(names.size(), 6U);
  EXPECT_EQ(names[0], "p_V");
  EXPECT_EQ(names[5], "unsaturated_V");
  EXPECT_LE(names.size(), kMaxInternals);
}

}  // namespace
}  // namespace rig::control
