#include <gtest/gtest.h>

#include <cmath>

#include "reference_test_support.hpp"

namespace rig::reference {
namespace {

using test::expect_derivatives_match;
using test::from_yaml;
using test::from_yaml_ok;
using test::random_times;

TEST(Constant, HoldsItsValueWithZeroDerivatives) {
  auto b = from_yaml_ok("ref: {type: constant, value: -1200}\n");
  const auto y = b.trajectory->at(3.0);
  EXPECT_EQ(y.value, -1200.0);
  EXPECT_EQ(y.d1, 0.0);
  EXPECT_EQ(y.d3, 0.0);
  EXPECT_EQ(b.trajectory->period_s(), 0.0);
}

TEST(TanhStep, RisesFromOffsetToOffsetPlusAmplitudeThroughTheMidpointAtStart) {
  auto b = from_yaml_ok(
      "ref: {type: tanh_step, amplitude: 4000, offset: 1000, start_s: 2, tau_s: 0.05}\n");
  EXPECT_NEAR(b.trajectory->at(0.0).value, 1000.0, 1e-6);
  EXPECT_DOUBLE_EQ(b.trajectory->at(2.0).value, 3000.0);
  EXPECT_NEAR(b.trajectory->at(2.0 + 5 * 0.05).value, 5000.0, 1e-4 * 4000);
  EXPECT_NEAR(b.trajectory->at(10.0).value, 5000.0, 1e-9);
  // Peak slope A / (2 tau) at the centre; 10 % and 90 % at -+ atanh(0.8) tau.
  EXPECT_NEAR(b.trajectory->at(2.0).d1, 4000.0 / (2 * 0.05), 1e-9);
  EXPECT_NEAR(b.trajectory->at(2.0 - std::atanh(0.8) * 0.05).value, 1400.0, 1e-9);
  EXPECT_NEAR(b.trajectory->at(2.0 + std::atanh(0.8) * 0.05).value, 4600.0, 1e-9);
}

TEST(TanhStep, DerivativesMatchDifferencesAroundTheCentre) {
  auto b = from_yaml_ok("ref: {type: tanh_step, amplitude: -2, start_s: 1, tau_s: 0.1}\n");
  std::vector<double> ts = random_times(0.5, 1.5, 200);
  for (double t : {1.0, 1.0 - 1e-3, 1.0 + 1e-3, 1.05, 0.95}) ts.push_back(t);
  expect_derivatives_match(*b.trajectory, ts, 1e-6);
}

TEST(TanhStep, PulseAppliesAndRemovesTheStep) {
  auto b =
      from_yaml_ok("ref: {type: tanh_step, amplitude: 500, start_s: 1, end_s: 3, tau_s: 0.02}\n");
  EXPECT_NEAR(b.trajectory->at(0.5).value, 0.0, 1e-6);
  EXPECT_NEAR(b.trajectory->at(2.0).value, 500.0, 1e-6);
  EXPECT_NEAR(b.trajectory->at(3.0).value, 250.0, 1e-6);
  EXPECT_NEAR(b.trajectory->at(4.0).value, 0.0, 1e-6);
  expect_derivatives_match(*b.trajectory, random_times(0.8, 3.2, 300), 1e-7);
}

TEST(Ramps, SharpCornersFollowTheSegmentsAndHoldOutside) {
  auto b = from_yaml_ok(
      "ref:\n  type: ramps\n  points:\n    - {t_s: 1, value: 0}\n    - {t_s: 2, value: 10}\n"
      "    - {t_s: 4, value: 6}\n");
  EXPECT_EQ(b.trajectory->at(0.0).value, 0.0);
  EXPECT_EQ(b.trajectory->at(0.0).d1, 0.0);
  EXPECT_DOUBLE_EQ(b.trajectory->at(1.5).value, 5.0);
  EXPECT_DOUBLE_EQ(b.trajectory->at(1.5).d1, 10.0);
  EXPECT_DOUBLE_EQ(b.trajectory->at(3.0).value, 8.0);
  EXPECT_DOUBLE_EQ(b.trajectory->at(3.0).d1, -2.0);
  EXPECT_EQ(b.trajectory->at(3.0).d2, 0.0);
  EXPECT_EQ(b.trajectory->at(9.0).value, 6.0);
  EXPECT_EQ(b.trajectory->at(9.0).d1, 0.0);
}

constexpr const char* kBlendedRamps =
    "ref:\n  type: ramps\n  blend_s: 0.4\n  points:\n    - {t_s: 1, value: 0}\n"
    "    - {t_s: 2, value: 10}\n    - {t_s: 4, value: 6}\n    - {t_s: 4.4, value: 6}\n";

TEST(Ramps, BlendedCornersHaveDerivativesMatchingDifferences) {
  auto b = from_yaml_ok(kBlendedRamps);
  std::vector<double> ts = random_times(0.0, 5.0, 400);
  for (double corner : {1.0, 2.0, 4.0, 4.4}) {
    for (double dt : {-0.2001, -0.1999, -0.1, -1e-3, 0.0, 1e-3, 0.1, 0.1999, 0.2001}) {
      ts.push_back(corner + dt);
    }
  }
  expect_derivatives_match(*b.trajectory, ts, 1e-6);
}

TEST(Ramps, BlendsAreContinuousToThirdOrderAtTheWindowEdges) {
  auto b = from_yaml_ok(kBlendedRamps);
  for (double edge : {0.8, 1.2, 1.8, 2.2, 3.8, 4.2, 4.6}) {
    const auto lo = b.trajectory->at(edge - 1e-9), hi = b.trajectory->at(edge + 1e-9);
    EXPECT_NEAR(lo.value, hi.value, 1e-7) << edge;
    EXPECT_NEAR(lo.d1, hi.d1, 1e-6) << edge;
    EXPECT_NEAR(lo.d2, hi.d2, 1e-4) << edge;
    EXPECT_NEAR(lo.d3, hi.d3, 1e-2) << edge;
  }
  // Outside the windows the straight segments are untouched; at a corner the blend cuts it by
  // 5/64 ds b (ds = -2 - 10 at t = 2).
  EXPECT_DOUBLE_EQ(b.trajectory->at(1.5).value, 5.0);
  EXPECT_DOUBLE_EQ(b.trajectory->at(3.0).d1, -2.0);
  EXPECT_NEAR(b.trajectory->at(2.0).value, 10.0 + 5.0 / 64.0 * (-12.0) * 0.4, 1e-12);
  EXPECT_NEAR(b.trajectory->at(2.0).d1, 4.0, 1e-12);  // midway between the slopes
  EXPECT_EQ(b.trajectory->at(5.0).value, 6.0);
}

TEST(Ramps, RejectsBlendLongerThanASegmentAndTimesThatGoBack) {
  auto b = from_yaml(
      "ref:\n  type: ramps\n  blend_s: 0.5\n  points:\n    - {t_s: 0, value: 0}\n"
      "    - {t_s: 0.3, value: 1}\n    - {t_s: 0.2, value: 2}\n");
  ASSERT_EQ(b.context->errors.size(), 2u) << b.errors();
  EXPECT_EQ(b.context->errors[0].where, "test.yaml:7:13");
  EXPECT_EQ(b.context->errors[0].key, "ref.points[2].t_s");
  EXPECT_EQ(b.context->errors[1].where, "test.yaml:3:12");
  EXPECT_EQ(b.context->errors[1].key, "ref.blend_s");
}

}  // namespace
}  // namespace rig::reference
