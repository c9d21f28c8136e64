// The raised-cosine blend of rt/blend.hpp: the weight against its closed form
//   w(s) = w_a + (w_b - w_a) (1 - cos(pi s / T)) / 2,
// its derivatives against central differences, and blend()'s derivatives (the product rule)
// against central differences of the blended value.
#include "rt/blend.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace rig::rt {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(BlendWeight, StartsAtWaAndEndsAtWbWithZeroDerivatives) {
  for (const double s : {-1.0, -1e-9, 0.0}) {
    const Weight w = blend_weight(0.25, 0.75, s, 2.0);
    EXPECT_EQ(w.w0, 0.25) << s;
    EXPECT_EQ(w.w1, 0.0);
    EXPECT_EQ(w.w2, 0.0);
    EXPECT_EQ(w.w3, 0.0);
  }
  for (const double s : {2.0, 2.0 + 1e-9, 50.0}) {
    const Weight w = blend_weight(0.25, 0.75, s, 2.0);
    EXPECT_EQ(w.w0, 0.75) << s;
    EXPECT_EQ(w.w1, 0.0);
    EXPECT_EQ(w.w2, 0.0);
    EXPECT_EQ(w.w3, 0.0);
  }
}

TEST(BlendWeight, AZeroLengthBlendIsAJumpToWb) {
  for (const double s : {-1.0, 0.0, 1.0}) {
    const Weight w = blend_weight(1.0, 0.0, s, 0.0);
    EXPECT_EQ(w.w0, 0.0) << s;
    EXPECT_EQ(w.w1, 0.0);
  }
}

TEST(BlendWeight, FollowsTheRaisedCosine) {
  // cos(pi/2) = 0: half way; cos(pi/3) = 1/2: a quarter of the way; cos(2 pi/3) = -1/2: 3/4.
  constexpr double kT = 0.6;
  EXPECT_NEAR(blend_weight(0.0, 1.0, kT / 2, kT).w0, 0.5, 1e-15);
  EXPECT_NEAR(blend_weight(0.0, 1.0, kT / 3, kT).w0, 0.25, 1e-15);
  EXPECT_NEAR(blend_weight(0.0, 1.0, 2 * kT / 3, kT).w0, 0.75, 1e-15);
  EXPECT_NEAR(blend_weight(1.0, 0.0, kT / 3, kT).w0, 0.75, 1e-15);
  EXPECT_NEAR(blend_weight(0.2, -0.6, kT / 2, kT).w0, -0.2, 1e-15);
  // The steepest slope, mid-way: pi (w_b - w_a) / (2 T).
  EXPECT_NEAR(blend_weight(0.0, 1.0, kT / 2, kT).w1, kPi / (2 * kT), 1e-12);
}

TEST(BlendWeight, MovesMonotonicallyFromWaToWb) {
  double previous = 1.0;
  for (int i = 0; i <= 1000; ++i) {
    const double w = blend_weight(1.0, 0.0, 1e-3 * i, 1.0).w0;
    EXPECT_LE(w, previous + 1e-15) << i;
    EXPECT_GE(w, 0.0);
    EXPECT_LE(w, 1.0);
    previous = w;
  }
}

TEST(BlendWeight, DerivativesMatchCentralDifferences) {
  constexpr double kT = 0.8;
  constexpr double kH = 1e-5;
  for (const double s : {0.01, 0.1, 0.25, 0.4, 0.55, 0.79}) {
    const auto at = [&](double x) { return blend_weight(0.3, -1.2, x, kT); };
    const Weight w = at(s);
    const Weight lo = at(s - kH);
    const Weight hi = at(s + kH);
    // Central differences are O(h^2): with |w'''| ~ (pi/T)^3 ~ 60 the error is ~1e-9.
    EXPECT_NEAR(w.w1, (hi.w0 - lo.w0) / (2 * kH), 1e-6) << s;
    EXPECT_NEAR(w.w2, (hi.w1 - lo.w1) / (2 * kH), 1e-5) << s;
    EXPECT_NEAR(w.w2, (hi.w0 - 2 * w.w0 + lo.w0) / (kH * kH), 1e-3) << s;
    EXPECT_NEAR(w.w3, (hi.w2 - lo.w2) / (2 * kH), 1e-4) << s;
  }
}

TEST(BlendWeight, ValueAndSlopeAreContinuousAtBothEnds) {
  constexpr double kT = 0.5;
  constexpr double kEps = 1e-7;
  const Weight start = blend_weight(1.0, 0.0, kEps, kT);
  EXPECT_NEAR(start.w0, 1.0, 1e-12);
  EXPECT_NEAR(start.w1, 0.0, 1e-5);  // w'(eps) = (pi/T)^2 eps / 2 * (w_b - w_a)
  const Weight end = blend_weight(1.0, 0.0, kT - kEps, kT);
  EXPECT_NEAR(end.w0, 0.0, 1e-12);
  EXPECT_NEAR(end.w1, 0.0, 1e-5);
}

// A sine trajectory with its analytic derivatives.
Derivatives sine(double t) {
  constexpr double kA = 800.0, kW = 2 * kPi * 1.7, kB = 150.0;
  return {kB + kA * std::sin(kW * t), kA * kW * std::cos(kW * t), -kA * kW * kW * std::sin(kW * t),
          -kA * kW * kW * kW * std::cos(kW * t)};
}

// The blended reference t seconds after a blend of length T started at t = 0, with the
// trajectory running on its own clock t + t0.
Derivatives blended(double t, double t0, double constant, double w_a, double w_b, double T,
                    bool constant_trajectory) {
  const Derivatives traj = constant_trajectory ? Derivatives{-40.0, 0, 0, 0} : sine(t + t0);
  return blend(traj, constant, blend_weight(w_a, w_b, t, T));
}

TEST(Blend, DerivativesOfASineBlendMatchCentralDifferences) {
  constexpr double kT = 0.4;
  constexpr double kH = 1e-6;
  for (const auto& [w_a, w_b] : {std::pair{0.0, 1.0}, std::pair{1.0, 0.0}, {0.3, 0.9}}) {
    for (const double t : {0.02, 0.1, 0.2, 0.33, 0.39}) {
      const auto r = [&](double x) { return blended(x, 0.7, 500.0, w_a, w_b, kT, false); };
      const Derivatives mid = r(t), lo = r(t - kH), hi = r(t + kH);
      // Scales: r ~ 1e3, r' ~ 1e4, r'' ~ 1e5, r''' ~ 1e6: relative tolerances ~1e-6.
      EXPECT_NEAR(mid.d1, (hi.value - lo.value) / (2 * kH), 1e-2) << w_a << " " << t;
      EXPECT_NEAR(mid.d2, (hi.d1 - lo.d1) / (2 * kH), 1e-1) << w_a << " " << t;
      EXPECT_NEAR(mid.d3, (hi.d2 - lo.d2) / (2 * kH), 1.0) << w_a << " " << t;
    }
  }
}

TEST(Blend, DerivativesOfAConstantBlendMatchCentralDifferences) {
  constexpr double kT = 0.25;
  constexpr double kH = 1e-6;
  for (const double t : {0.01, 0.07, 0.125, 0.2, 0.24}) {
    const auto r = [&](double x) { return blended(x, 0.0, 60.0, 1.0, 0.0, kT, true); };
    const Derivatives mid = r(t), lo = r(t - kH), hi = r(t + kH);
    // r = w K + (1 - w) C, so r' = w' (K - C): here |K - C| = 100, |r'| <= 100 pi / (2 T).
    EXPECT_NEAR(mid.d1, (hi.value - lo.value) / (2 * kH), 1e-4) << t;
    EXPECT_NEAR(mid.d2, (hi.d1 - lo.d1) / (2 * kH), 1e-2) << t;
    EXPECT_NEAR(mid.d3, (hi.d2 - lo.d2) / (2 * kH), 1.0) << t;
    EXPECT_NEAR(mid.d1, blend_weight(1.0, 0.0, t, kT).w1 * (-40.0 - 60.0), 1e-9) << t;
  }
}

TEST(Blend, ValueAndSlopeAreContinuousAtBothEndsOfASineBlend) {
  constexpr double kT = 0.3;
  constexpr double kEps = 1e-8;
  constexpr double kC = -250.0;
  // Start: from the constant (w = 0) into the sine. Just before, r = C and r' = 0.
  const Derivatives after_start = blended(kEps, 0.0, kC, 0.0, 1.0, kT, false);
  EXPECT_NEAR(after_start.value, kC, 1e-4);
  EXPECT_NEAR(after_start.d1, 0.0, 1e-2);
  // End: just after, r = sine and r' = sine'.
  const Derivatives before_end = blended(kT - kEps, 0.0, kC, 0.0, 1.0, kT, false);
  const Derivatives traj_end = sine(kT);
  EXPECT_NEAR(before_end.value, traj_end.value, 1e-3);
  EXPECT_NEAR(before_end.d1, traj_end.d1, 1e-2);
  const Derivatives after_end = blended(kT, 0.0, kC, 0.0, 1.0, kT, false);
  EXPECT_EQ(after_end.value, traj_end.value);
  EXPECT_EQ(after_end.d1, traj_end.d1);
  // Leaving the sine for the constant: r and r' start where the sine was.
  const Derivatives leave = blended(kEps, 0.4, kC, 1.0, 0.0, kT, false);
  EXPECT_NEAR(leave.value, sine(0.4).value, 1e-3);
  EXPECT_NEAR(leave.d1, sine(0.4).d1, 1e-2);
}

TEST(Blend, FullWeightIsTheTrajectoryAndZeroWeightTheConstant) {
  const Derivatives traj = sine(0.123);
  const Derivatives on = blend(traj, 9.0, Weight{1.0, 0.0, 0.0, 0.0});
  EXPECT_EQ(on.value, traj.value);
  EXPECT_EQ(on.d1, traj.d1);
  EXPECT_EQ(on.d2, traj.d2);
  EXPECT_EQ(on.d3, traj.d3);
  const Derivatives off = blend(traj, 9.0, Weight{0.0, 0.0, 0.0, 0.0});
  EXPECT_EQ(off.value, 9.0);
  EXPECT_EQ(off.d1, 0.0);
  EXPECT_EQ(off.d2, 0.0);
  EXPECT_EQ(off.d3, 0.0);
}

}  // namespace
}  // namespace rig::rt
