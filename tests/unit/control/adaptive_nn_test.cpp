// adaptive_nn (paper 003): the law against a scalar transcription of the re-derived equations
// (src/control/adaptive_nn_law.hpp) written independently here, the discrete adaptation against
// the continuous laws, boundedness under adversarial errors, faults, reset and YAML errors.

#include "control/adaptive_nn.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "build_controller.hpp"

namespace rig::control {
namespace {

using testing::build;

const std::string kBounds =
    "  bounds:\n"
    "    kb1: {base: 400, transient: 100, transient_rate_per_s: 2, ripples: [{amplitude: 10, "
    "radps: 0.7853981634}]}\n"
    "    kb2: {base: 0.5, transient: 1, transient_rate_per_s: 5}\n"
    "    kb3: {base: 400, transient: 100, transient_rate_per_s: 2, ripples: [{amplitude: 10, "
    "radps: 0.7853981634}]}\n";

std::string yaml(const std::string& bounds = kBounds, const std::string& extra = "") {
  return "controller:\n"
         "  type: adaptive_nn\n"
         "  k: [100, 300, 400]\n"
         "  coupling: 0.3\n"
         "  o: [0.35, 0.3, 0.4]\n"
         "  gamma: [0.3, 0.3, 0.3]\n"
         "  a: [0.3, 0.5, 0.4]\n"
         "  f_gain: 2.5\n"
         "  gamma_gain: 1.5\n"
         "  initial_weights:\n"
         "    w1: 1.16\n"
         "    v1: [0.2, 0.2]\n"
         "    w2: 0.6\n"
         "    v2: [0.2, -0.15, 0.1, 0.1, 0.0001, 0.3, -0.002]\n"
         "    w3: 0.91\n"
         "    v3: [0.2, -0.15, 0.1, 0.1, 0.0001, 0.3, -0.002, 0.0002, 0.0002]\n" +
         bounds +
         "  model: {area_a_m2: 0.095115, area_b_m2: 0.069668, volume_a_m3: 0.035290,\n"
         "          volume_b_m3: 0.026384, bulk_modulus_Pa: 6.9e8, leakage_m3_per_s_Pa: 2.0e-15,\n"
         "          mass_kg: 300, viscous_Ns_per_m: 2000, stiffness_N_per_m: 1.0e8,\n"
         "          coulomb_N: 2000}\n"
         "  valve: {rated_flow_L_per_min: 100, rated_drop_Pa: 7.0e6, supply_Pa: 21.0e6,\n"
         "          return_Pa: 1.0e5}\n" +
         extra;
}

AdaptiveNn& nn(const testing::Built& b) {
  return dynamic_cast<AdaptiveNn&>(*b.controller);
}

double sig(double x) {
  return 1.0 / (1.0 + std::exp(-10.0 * x));
}

// One hidden neuron: W^T sigma(V^T z) and the robust magnitude, as scalars.
struct Neuron {
  double a, s, ds, out, robust;
};
template <std::size_t N>
Neuron neuron(double w, const std::array<double, N>& v, const std::array<double, N>& z) {
  Neuron n{};
  double zz = 0.0;
  for (std::size_t i = 0; i < N; ++i) {
    n.a += v[i] * z[i];
    zz += z[i] * z[i];
  }
  n.s = sig(n.a);
  n.ds = 10.0 * n.s * (1.0 - n.s);
  n.out = w * n.s;
  n.robust = zz * n.ds * n.ds * w * w + n.ds * n.ds * n.a * n.a;
  return n;
}

struct Fixture {
  ChannelSample y;
  ChannelReference r;
  Fixture() {
    y.force_N = 50.0e3;
    y.velocity_mps = 0.012;
    y.position_m = 0.05;
    y.pressure_a_Pa = 10.0e6;
    y.pressure_b_Pa = 12.9e6;
    r.target = {49.5e3, 70.0e3, -20.0e3, 0.0};
    r.far_end = {0.03, 0.01, 0.0, 0.0};
  }
};

TEST(AdaptiveNn, CommandMatchesAHandEvaluationOfEquations19_26_34) {
  auto b = build(yaml());
  ASSERT_TRUE(b.controller) << b.errors();
  Fixture f;
  b.controller->reset(f.y);
  ChannelCommand out;
  ASSERT_EQ(b.controller->step({f.y, f.r, 3.0, 1e-3}, out), StepStatus::ok);

  // Paper units: kN, m, s; t = 0 at the first step after arming.
  const double kb1 = 400 + 100 - 10, kb2 = 1.5, kb3 = kb1;
  const double K = 1e5, m = 0.3, B = 2.0, c = 0.3;
  const double A1 = 0.095115, A2 = 0.069668, beta = 6.9e8, cip = 2e-15;
  const double x1 = 50, x2 = 0.012, x3 = (A1 * 10e6 - A2 * 12.9e6) / 1e3;
  const double yd = 49.5, yd1 = 70, yd2 = -20, xr = 0.03, xr1 = 0.01;
  const double ff = 2.0 * std::tanh(0.012 / 1e-3);

  const double z1 = x1 - yd, phi1 = z1 / (kb1 * kb1 - z1 * z1);
  const Neuron n1 = neuron<2>(1.16, {0.2, 0.2}, {xr1, yd1});
  const double rho1 = n1.robust + 1 + 1 / (2 * 0.3);
  const double alpha1 = xr1 + (-100 * z1 + yd1 + n1.out - phi1 * rho1) / K;

  const double z2 = x2 - alpha1, phi2 = z2 / (kb2 * kb2 - z2 * z2);
  const Neuron n2 =
      neuron<7>(0.6, {0.2, -0.15, 0.1, 0.1, 0.0001, 0.3, -0.002}, {xr, yd, yd1, x2, x1, ff, 1.0});
  const double rho2 = n2.robust + 1 + 1 / (2 * 0.5);
  const double nu1 = K / (kb1 * kb1 - z1 * z1);
  const double alpha2 =
      x1 + B * x2 + ff +
      m * (yd2 / K - 300 * z2 + n2.out - c * nu1 * (kb2 * kb2 - z2 * z2) * z1 - phi2 * rho2);

  const double z3 = x3 - alpha2, phi3 = z3 / (kb3 * kb3 - z3 * z3);
  const Neuron n3 = neuron<9>(0.91, {0.2, -0.15, 0.1, 0.1, 0.0001, 0.3, -0.002, 0.0002, 0.0002},
                              {xr, yd, yd1, yd2, x2, x1, 12.9, 10.0, 1.0});
  const double rho3 = n3.robust + 1 + 1 / (2 * 0.4);
  const double nu2 = 1 / (m * (kb2 * kb2 - z2 * z2));
  const double v1 = 0.035290 + A1 * 0.05, v2 = 0.026384 - A2 * 0.05;
  const double f3 =
      (beta * (A1 * A1 / v1 + A2 * A2 / v2) * x2 + beta * cip * (A1 / v1 + A2 / v2) * -2.9e6) / 1e3;
  const double rate =
      f3 + yd1 - 400 * z3 + n3.out - c * nu2 * (kb3 * kb3 - z3 * z3) * z2 - phi3 * rho3;
  const double kv = 100.0 / 60000.0 / (10.0 * std::sqrt(3.5e6));
  const double dp1 = rate > 0 ? 21e6 - 10e6 : 10e6 - 1e5;
  const double dp2 = rate > 0 ? 12.9e6 - 1e5 : 21e6 - 12.9e6;
  const double psi = beta * kv * (A1 * std::sqrt(dp1) / v1 + A2 * std::sqrt(dp2) / v2) / 1e3;
  const double u = rate / psi;
  ASSERT_LT(std::abs(u), 10.0) << "the state must leave the valve unsaturated";
  EXPECT_NEAR(out.valve_V, u, 1e-9 * std::max(1.0, std::abs(u)));
}

TEST(AdaptiveNn, OneStepMovesTheWeightsByDtTimesTheContinuousLaws) {
  auto b = build(yaml());
  ASSERT_TRUE(b.controller) << b.errors();
  Fixture f;
  b.controller->reset(f.y);
  ChannelCommand out;
  const double dt = 1e-3;
  ASSERT_EQ(b.controller->step({f.y, f.r, 0.0, dt}, out), StepStatus::ok);
  // Step 1's network, eqs. (20)-(21) with the signs of nn_layer.hpp.
  const double kb1 = 490.0, z1 = 0.5, phi1 = z1 / (kb1 * kb1 - z1 * z1);
  const std::array<double, 2> z{0.01, 70.0};
  const Neuron n1 = neuron<2>(1.16, {0.2, 0.2}, z);
  const double w_dot = -2.5 * (phi1 * (n1.s - n1.ds * n1.a) + 0.35 * 1.16);
  const auto& layer = nn(b).nets().nn1;
  EXPECT_NEAR(layer.w(0), 1.16 + dt * w_dot, 1e-12);
  for (int i = 0; i < 2; ++i) {
    const double v_dot = -1.5 * (phi1 * z[static_cast<std::size_t>(i)] * n1.ds * 1.16 + 0.3 * 0.2);
    EXPECT_NEAR(layer.v(i, 0), 0.2 + dt * v_dot, 1e-12) << i;
  }
}

TEST(AdaptiveNn, WithZeroErrorTheWeightsDecayAsTheSigmaModificationPrescribes) {
  // z1 = 0 (phi1 = 0): W1' = -F o W1 and V1' = -Gamma gamma V1, i.e. exponentials; the discrete
  // forward-Euler update must follow them to O(F o dt) over 2 s.
  auto b = build(yaml());
  ASSERT_TRUE(b.controller) << b.errors();
  Fixture f;
  f.y.force_N = f.r.target.value;
  b.controller->reset(f.y);
  ChannelCommand out;
  const double dt = 1e-3;
  for (int k = 0; k < 2000; ++k) {
    ASSERT_EQ(b.controller->step({f.y, f.r, k * dt, dt}, out), StepStatus::ok);
  }
  const auto& layer = nn(b).nets().nn1;
  EXPECT_NEAR(layer.w(0), 1.16 * std::exp(-2.5 * 0.35 * 2.0), 1.16 * 2.5 * 0.35 * dt);
  EXPECT_NEAR(layer.v(0, 0), 0.2 * std::exp(-1.5 * 0.3 * 2.0), 0.2 * 1.5 * 0.3 * dt);
}

TEST(AdaptiveNn, SigmaModificationKeepsWeightsBoundedUnderAdversarialErrors) {
  // Constant bound k_b1 = 1 kN so phi1 is at most 0.99 / (1 - 0.99^2) = 49.7 (z held at 0.99
  // k_b beyond it). W1' = -F (phi (s - s' a) + o W) then keeps |W1| <= max(|W1(0)|, phi_max S / o),
  // S = sup_a |sigma(a) - sigma'(a) a| (computed here on a grid).
  const std::string bounds =
      "  bounds:\n    kb1: {base: 1}\n    kb2: {base: 1}\n    kb3: {base: 1000}\n";
  auto b = build(yaml(bounds));
  ASSERT_TRUE(b.controller) << b.errors();
  double sup = 0.0;
  for (double a = -5.0; a <= 5.0; a += 1e-4) {
    const double s = sig(a);
    sup = std::max(sup, std::abs(s - 10.0 * s * (1.0 - s) * a));
  }
  const double phi_max = 0.99 / (1.0 - 0.99 * 0.99);
  const double w_bound = std::max(1.16, phi_max * sup / 0.35) * 1.001;
  Fixture f;
  b.controller->reset(f.y);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> err(-5e3, 5e3), rate(-2e5, 2e5);
  ChannelCommand out;
  double w_max = 0.0;
  for (int k = 0; k < 60000; ++k) {
    // Phases: persistent positive error, persistent negative error, random extreme errors.
    const double e = k < 20000 ? 3e3 : (k < 40000 ? -3e3 : err(rng));
    f.y.force_N = f.r.target.value + e;
    f.r.target.d1 = rate(rng);
    f.r.far_end.d1 = 1e-3 * rate(rng) / 2e5;
    ASSERT_EQ(b.controller->step({f.y, f.r, k * 1e-3, 1e-3}, out), StepStatus::ok) << k;
    ASSERT_TRUE(std::isfinite(out.valve_V));
    const auto& nets = nn(b).nets();
    ASSERT_TRUE(nets.finite());
    w_max = std::max(w_max, std::abs(nets.nn1.w(0)));
  }
  EXPECT_LE(w_max, w_bound);
  EXPECT_GT(w_max, 0.0);
  EXPECT_TRUE(nn(b).constraint_violated());  // 3 kN against a 1 kN bound
}

TEST(AdaptiveNn, NonFiniteWeightIsAFaultNotANaNCommand) {
  auto b = build(yaml());
  ASSERT_TRUE(b.controller) << b.errors();
  Fixture f;
  b.controller->reset(f.y);
  AdaptiveNnNets bad = nn(b).nets();
  bad.nn3.w(0) = std::numeric_limits<double>::quiet_NaN();
  nn(b).set_nets(bad);
  ChannelCommand out;
  out.valve_V = 1.25;
  EXPECT_EQ(b.controller->step({f.y, f.r, 0.0, 1e-3}, out), StepStatus::error);
  EXPECT_EQ(out.valve_V, 1.25);
  bad.nn3.w(0) = 0.5;
  bad.nn1.v(1, 0) = std::numeric_limits<double>::infinity();
  nn(b).set_nets(bad);
  EXPECT_EQ(b.controller->step({f.y, f.r, 0.0, 1e-3}, out), StepStatus::error);
}

TEST(AdaptiveNn, BarrierReachedLatchesAndResetRestoresTheInitialWeights) {
  auto b = build(yaml());
  ASSERT_TRUE(b.controller) << b.errors();
  Fixture f;
  b.controller->reset(f.y);
  ChannelCommand out;
  f.y.force_N = f.r.target.value + 600e3;  // far beyond k_b1 = 490 kN
  for (int k = 0; k < 50; ++k) {
    ASSERT_EQ(b.controller->step({f.y, f.r, k * 1e-3, 1e-3}, out), StepStatus::ok);
    ASSERT_TRUE(std::isfinite(out.valve_V));
  }
  EXPECT_TRUE(nn(b).constraint_violated());
  EXPECT_FALSE(b.controller->latched_warning().empty());
  EXPECT_NE(nn(b).nets().nn1.w(0), 1.16);
  b.controller->reset(f.y);
  EXPECT_FALSE(nn(b).constraint_violated());
  EXPECT_TRUE(b.controller->latched_warning().empty());
  const auto& init = nn(b).config().initial;
  EXPECT_EQ(nn(b).nets().nn1.w, init.nn1.w);
  EXPECT_EQ(nn(b).nets().nn2.v, init.nn2.v);
  EXPECT_EQ(nn(b).nets().nn3.w(0), 0.91);
  EXPECT_EQ(nn(b).nets().nn3.v(8, 0), 0.0002);
}

TEST(AdaptiveNn, BoundsFollowTheReconstructedSection4Formulas) {
  SymmetricBound kb{400, 100, 2, {{{10, std::numbers::pi / 4}, {5, std::numbers::pi / 2}}}};
  for (double t : {0.0, 0.3, 1.7, 5.0, 13.0}) {
    const double expected = 400 + 100 * std::exp(-2 * t) -
                            10 * std::exp(std::sin(std::numbers::pi * t / 4)) -
                            5 * std::exp(std::sin(std::numbers::pi * t / 2));
    EXPECT_NEAR(kb.at(t), expected, 1e-9) << t;
    EXPECT_GE(kb.at(t), kb.floor());
  }
}

TEST(AdaptiveNn, YamlErrorsPointAtTheKey) {
  {
    std::string text = yaml();
    text.replace(text.find("v2: [0.2, -0.15,"), 16, "v2: [-0.15,");
    const auto b = build(text);
    EXPECT_FALSE(b.controller);
    EXPECT_NE(b.errors().find("test.yaml:14:9:"), std::string::npos) << b.errors();
    EXPECT_NE(b.errors().find("v2"), std::string::npos) << b.errors();
  }
  {
    const std::string bounds =
        "  bounds:\n    kb1: {base: 20, ripples: [{amplitude: 10, radps: 1}]}\n"
        "    kb2: {base: 1}\n    kb3: {base: 1}\n";
    const auto b = build(yaml(bounds));
    EXPECT_FALSE(b.controller);
    EXPECT_NE(b.errors().find("reaches zero"), std::string::npos) << b.errors();
    EXPECT_NE(b.errors().find("test.yaml:"), std::string::npos) << b.errors();
  }
  {
    const auto b = build(yaml(kBounds, "  gains: 3\n"));
    EXPECT_FALSE(b.controller);
    EXPECT_NE(b.errors().find("gains"), std::string::npos) << b.errors();
  }
  {
    ChannelContext position;
    position.controlled = ControlledVariable::position;
    const auto b = build(yaml(), position);
    EXPECT_FALSE(b.controller);
    EXPECT_NE(b.errors().find("force controller"), std::string::npos) << b.errors();
  }
}

}  // namespace
}  // namespace rig::control
