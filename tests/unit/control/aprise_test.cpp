// aprise (paper 001 sec. III): the control law (16) against a hand evaluation, the integral
// adaptation (18) against the differential law integrated by RK4, projection under
// adversarial errors, the RISE sign term, and YAML errors.
#include "control/aprise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "build_controller.hpp"
#include "unit/control/loop_fixture.hpp"

namespace rig::control {
namespace {

using testing::build;
using testing::Built;

constexpr double kOmega = 2.0;  // reference period pi s

std::string yaml(const std::string& extra) {
  return "controller:\n  type: aprise\n  k1: 1.5\n  kr: 3e-4\n  beta: 0.02\n"
         "  period_s: 3.141592653589793\n  harmonics: 2\n" +
         extra;
}

Aprise& as_aprise(Built& b) {
  EXPECT_NE(b.controller, nullptr) << b.errors();
  return dynamic_cast<Aprise&>(*b.controller);
}

// A test trajectory: x1d, y_d and the force error z1 (all analytic).
struct Trajectory {
  static double x1d(double t) { return 1000.0 * std::sin(2.0 * t) + 300.0; }
  static double dx1d(double t) { return 2000.0 * std::cos(2.0 * t); }
  static double ddx1d(double t) { return -4000.0 * std::sin(2.0 * t); }
  static double y(double t) { return 0.01 * std::sin(3.0 * t); }
  static double dy(double t) { return 0.03 * std::cos(3.0 * t); }
  static double ddy(double t) { return -0.09 * std::sin(3.0 * t); }
  static double dddy(double t) { return -0.27 * std::cos(3.0 * t); }
  static double z1(double t) { return 40.0 * std::sin(5.0 * t) + 20.0 * std::cos(0.7 * t); }
  static double dz1(double t) { return 200.0 * std::cos(5.0 * t) - 14.0 * std::sin(0.7 * t); }

  static void apply(testing::Loop& loop, double t) {
    loop.t_s = t;
    loop.r.target = {x1d(t), dx1d(t), ddx1d(t), -8000.0 * std::cos(2.0 * t)};
    loop.r.far_end = {y(t), dy(t), ddy(t), dddy(t)};
    loop.y.force_N = x1d(t) + z1(t);
  }
};

TEST(Aprise, FirstCommandIsFeedForwardMinusRiseFeedbackByHand) {
  Built b =
      build(yaml("  theta0: [1e-6, 2e-5, 20, 5e-3]\n  psi0: [0.1, -0.2, 0.3, 0.05, -0.04]\n"
                 "  theta_min: [0, 0, 0, 0]\n  theta_max: [2e-6, 4e-5, 52, 0.01]\n"));
  Aprise& c = as_aprise(b);
  testing::Loop loop;
  loop.dt_s = 1e-3;
  const double t = 0.4;
  Trajectory::apply(loop, t);
  c.reset(loop.y);
  ASSERT_EQ(loop.step(c), StepStatus::ok);
  // theta^(0) and psi^(0) are the configured values at the first step (boundary term of (18)).
  const double z1 = Trajectory::z1(t);
  const double ua = 1e-6 * Trajectory::dx1d(t) + 2e-5 * Trajectory::x1d(t) +
                    20.0 * Trajectory::dy(t) + 5e-3 * Trajectory::ddy(t) + 0.1 -
                    0.2 * std::cos(kOmega * t) + 0.3 * std::sin(kOmega * t) +
                    0.05 * std::cos(2 * kOmega * t) - 0.04 * std::sin(2 * kOmega * t);
  const double us1 = -3e-4 * z1;
  const double us2 = -1e-3 * (1.5 * 3e-4 * z1 + 0.02 * (z1 > 0 ? 1.0 : -1.0));
  EXPECT_NEAR(loop.out.valve_V, ua + us1 + us2, 1e-12);
  EXPECT_NEAR(testing::internal(c, "ua_V"), ua, 1e-12);
}

TEST(Aprise, IntegralAdaptationEqualsTheDifferentialLawIntegrated) {
  // Rates large enough that every estimate moves by a visible fraction of its start value.
  Built b = build(
      yaml("  gamma_theta: [1e-13, 1e-11, 2, 1e-2]\n  gamma_psi: [1e-4, 2e-4, 3e-4, 1e-4, 2e-4]\n"
           "  theta0: [5e-7, 1e-5, 20, 1e-3]\n  theta_min: [-1, -1, -100, -1]\n"
           "  theta_max: [1, 1, 100, 1]\n  psi_min: [-9, -9, -9, -9, -9]\n"
           "  psi_max: [9, 9, 9, 9, 9]\n"));
  Aprise& c = as_aprise(b);
  testing::Loop loop;
  loop.dt_s = 1e-4;
  Trajectory::apply(loop, 0.0);
  c.reset(loop.y);
  const double t_end = 3.0;
  const int steps = static_cast<int>(std::lround(t_end / loop.dt_s));
  for (int k = 0; k <= steps; ++k) {
    Trajectory::apply(loop, k * loop.dt_s);
    ASSERT_EQ(c.step({loop.y, loop.r, loop.t_s, loop.dt_s}, loop.out), StepStatus::ok);
  }

  // Differential form: theta^' = -Gamma varphi' r, psi^' = -Gamma phi' r, r = z1' + k1 z1.
  using V9 = Eigen::Matrix<double, 9, 1>;
  const Eigen::Vector4d gt(1e-13, 1e-11, 2, 1e-2);
  const Eigen::Matrix<double, 5, 1> gp =
      (Eigen::Matrix<double, 5, 1>() << 1e-4, 2e-4, 3e-4, 1e-4, 2e-4).finished();
  const auto rate = [&](double t) {
    const double r = Trajectory::dz1(t) + 1.5 * Trajectory::z1(t);
    const Eigen::Vector4d w(Trajectory::ddx1d(t), Trajectory::dx1d(t), Trajectory::ddy(t),
                            Trajectory::dddy(t));
    const Eigen::Matrix<double, 5, 1> dphi(0.0, -2 * std::sin(2 * t), 2 * std::cos(2 * t),
                                           -4 * std::sin(4 * t), 4 * std::cos(4 * t));
    V9 d;
    d << -gt.cwiseProduct(w) * r, -gp.cwiseProduct(dphi) * r;
    return d;
  };
  V9 x;
  x << 5e-7, 1e-5, 20, 1e-3, 0, 0, 0, 0, 0;
  const double h = 1e-4;
  for (int k = 0; k < steps; ++k) {
    const double t = k * h;
    const V9 k1 = rate(t), k2 = rate(t + h / 2), k4 = rate(t + h);
    x += h / 6.0 * (k1 + 4.0 * k2 + k4);  // rate is explicit in t: RK4 = Simpson
  }
  for (int i = 0; i < 4; ++i) {
    const double moved = std::abs(x(i) - Eigen::Vector4d(5e-7, 1e-5, 20, 1e-3)(i));
    ASSERT_GT(moved, 1e-3 * std::abs(x(i))) << "theta" << i << " barely moves: weak test";
    // 1e-4 of the change: the y_d fourth derivative is a backward difference, O(T).
    EXPECT_NEAR(c.theta()(i), x(i), 1e-4 * moved) << "theta" << i;
  }
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(c.psi()(i), x(4 + i), 1e-5) << "psi" << i;
  EXPECT_EQ(c.psi()(0), 0.0);  // phi'_1 = 0: psi_1 never moves (the paper's Fig. 6 remark)
  EXPECT_GT(c.psi().cwiseAbs().maxCoeff(), 1e-2) << "psi barely moves: weak test";
}

TEST(Aprise, ProjectionKeepsEstimatesInsideBoundsUnderAdversarialErrors) {
  Built b =
      build(yaml("  gamma_theta: [1e-9, 1e-6, 1e3, 1e2]\n  gamma_psi: [1, 1, 1, 1, 1]\n"
                 "  theta0: [1e-6, 2e-5, 30, 5e-3]\n  theta_min: [0, 0, 10, 0]\n"
                 "  theta_max: [2e-6, 4e-5, 52, 0.01]\n  psi_min: [-1, -2, -3, -4, -5]\n"
                 "  psi_max: [1, 2, 3, 4, 5]\n"));
  Aprise& c = as_aprise(b);
  testing::Loop loop;
  Trajectory::apply(loop, 0.0);
  c.reset(loop.y);
  bool hit_upper = false, hit_lower = false;
  for (int k = 0; k < 20000; ++k) {
    const double t = k * loop.dt_s;
    Trajectory::apply(loop, t);
    // Errors of +/-1e5 N that flip sign in bursts: the unprojected law would leave any box.
    loop.y.force_N += ((k / 3000) % 2 ? 1e5 : -1e5) * (1.0 + 0.5 * std::sin(37.0 * t));
    ASSERT_EQ(loop.step(c), StepStatus::ok);
    const Theta th = c.theta();
    for (int i = 0; i < 4; ++i) {
      ASSERT_GE(th(i), (Eigen::Vector4d(0, 0, 10, 0))(i)) << "theta" << i << " k " << k;
      ASSERT_LE(th(i), (Eigen::Vector4d(2e-6, 4e-5, 52, 0.01))(i)) << "theta" << i;
    }
    for (int i = 0; i < 5; ++i) {
      ASSERT_LE(std::abs(c.psi()(i)), i + 1.0) << "psi" << i;
      hit_upper |= c.psi()(i) == i + 1.0;
      hit_lower |= c.psi()(i) == -(i + 1.0);
    }
    for (int i = 5; i < kFourierSize; ++i) ASSERT_EQ(c.psi()(i), 0.0);
    ASSERT_LE(std::abs(c.rise_integral_V()), 10.0);
    ASSERT_LE(std::abs(loop.out.valve_V), 10.0);
  }
  EXPECT_TRUE(hit_upper && hit_lower) << "the errors were not adversarial enough";
}

TEST(Aprise, RiseSignTermIsOddAndIntegratesBeta) {
  // With zero adaptation, u_s2 after N steps of constant z1 is -N T (k1 kr z1 + beta sgn z1):
  // sgn is odd (eq. 17 as printed would give 0 for z1 < 0).
  for (double z1 : {25.0, -25.0}) {
    Built b = build(yaml(""));
    Aprise& c = as_aprise(b);
    testing::Loop loop;
    loop.y.force_N = z1;
    c.reset(loop.y);
    for (int k = 0; k < 100; ++k) ASSERT_EQ(loop.step(c), StepStatus::ok);
    const double sign = z1 > 0 ? 1.0 : -1.0;
    EXPECT_NEAR(c.rise_integral_V(), 100 * 1e-3 * (1.5 * 3e-4 * z1 + 0.02 * sign), 1e-12);
    EXPECT_NEAR(loop.out.valve_V, -3e-4 * z1 - c.rise_integral_V(), 1e-12);
  }
}

TEST(Aprise, InvalidForceIsAnErrorNotACommand) {
  Built b = build(yaml(""));
  Aprise& c = as_aprise(b);
  testing::Loop loop;
  c.reset(loop.y);
  loop.y.mark(Signal::force, Fault::stale);
  EXPECT_EQ(loop.step(c), StepStatus::error);
  loop.y.mark(Signal::force, Fault::none);
  loop.y.force_N = std::nan("");
  EXPECT_EQ(loop.step(c), StepStatus::error);
}

TEST(Aprise, YamlErrorsPointAtTheKey) {
  {
    const Built b = build(yaml("  gamma_psi: [0, 1e-4, 1e-4]\n"));  // m = 2 needs 5
    EXPECT_EQ(b.controller, nullptr);
    EXPECT_NE(b.errors().find("test.yaml:8:"), std::string::npos) << b.errors();
    EXPECT_NE(b.errors().find("gamma_psi"), std::string::npos) << b.errors();
  }
  {
    const Built b = build(yaml("  theta0: [0, 0, 0, 0]\n  theta_min: [0, 0, 10, 0]\n"));
    EXPECT_EQ(b.controller, nullptr);
    EXPECT_NE(b.errors().find("test.yaml:8:"), std::string::npos) << b.errors();
    EXPECT_NE(b.errors().find("theta0"), std::string::npos) << b.errors();
  }
  {
    std::string text = yaml("");
    text.replace(text.find("harmonics: 2"), 12, "harmonics: 9");  // above kMaxHarmonics
    const Built b = build(text);
    EXPECT_EQ(b.controller, nullptr);
    EXPECT_NE(b.errors().find("test.yaml:7:"), std::string::npos) << b.errors();
  }
  {
    const Built b = build(yaml("  gain: 3\n"));
    EXPECT_NE(b.errors().find("test.yaml:8:3"), std::string::npos) << b.errors();
  }
  {
    const Built b = build("controller:\n  type: aprise\n");  // period_s is required
    EXPECT_NE(b.errors().find("period_s"), std::string::npos) << b.errors();
  }
}

}  // namespace
}  // namespace rig::control
