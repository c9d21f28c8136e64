// arc / flc (paper 001 sec. IV, eqs. (25)-(26)): the law against a hand evaluation including
// h / (4 eps), the projected gradient step, bounds under adversarial errors, and flc = Gamma 0.
#include "control/arc.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "build_controller.hpp"
#include "unit/control/loop_fixture.hpp"

namespace rig::control {
namespace {

using testing::build;
using testing::Built;

const std::string kBody =
    "  k1: 3e-4\n  epsilon: 2000\n  delta_d_V: 0.5\n  theta0: [1e-6, 2e-5, 20, 5e-3]\n"
    "  theta_min: [0, 0, 10, 0]\n  theta_max: [2e-6, 4e-5, 52, 0.01]\n";

std::string arc_yaml(const std::string& gamma = "  gamma: [1e-13, 1e-9, 1e-1, 1e-3]\n") {
  return "controller:\n  type: arc\n" + kBody + gamma;
}

Arc& as_arc(Built& b) {
  EXPECT_NE(b.controller, nullptr) << b.errors();
  return dynamic_cast<Arc&>(*b.controller);
}

void set_state(testing::Loop& loop, double z1) {
  loop.r.target = {4000.0, 3000.0, 0.0, 0.0};
  loop.r.far_end = {0.01, 0.02, -0.3, 0.0};
  loop.y.force_N = 4000.0 + z1;
}

TEST(Arc, CommandIsFeedForwardMinusGainAndRobustTermByHand) {
  Built b = build(arc_yaml());
  Arc& c = as_arc(b);
  testing::Loop loop;
  set_state(loop, 120.0);
  c.reset(loop.y);
  ASSERT_EQ(loop.step(c), StepStatus::ok);
  const double ua = 1e-6 * 3000.0 + 2e-5 * 4000.0 + 20.0 * 0.02 + 5e-3 * -0.3;
  // h = (sum theta_M,i |varphi_i|)^2 + delta_d^2 with theta_M = [2e-6, 4e-5, 42, 0.01].
  const double w = 2e-6 * 3000.0 + 4e-5 * 4000.0 + 42.0 * 0.02 + 0.01 * 0.3;
  const double h = w * w + 0.25;
  EXPECT_NEAR(loop.out.valve_V, ua - (3e-4 + h / 8000.0) * 120.0, 1e-12);
  EXPECT_NEAR(testing::internal(c, "robust_gain_V_per_N"), h / 8000.0, 1e-15);
}

TEST(Arc, AdaptationIsTheGradientStepInsideTheBox) {
  Built b = build(arc_yaml());
  Arc& c = as_arc(b);
  testing::Loop loop;
  set_state(loop, -50.0);
  c.reset(loop.y);
  ASSERT_EQ(loop.step(c), StepStatus::ok);
  // theta^+ = theta^ - T Gamma varphi z1.
  const Eigen::Vector4d reg(3000.0, 4000.0, 0.02, -0.3);
  const Eigen::Vector4d gamma(1e-13, 1e-9, 1e-1, 1e-3);
  const Eigen::Vector4d expected =
      Eigen::Vector4d(1e-6, 2e-5, 20, 5e-3) - 1e-3 * gamma.cwiseProduct(reg) * -50.0;
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(c.theta()(i), expected(i), 1e-9 * std::abs(expected(i)));
}

TEST(Arc, ProjectionKeepsEstimatesInsideBoundsUnderAdversarialErrors) {
  Built b = build(arc_yaml("  gamma: [1e-6, 1e-3, 1e5, 1e3]\n"));
  Arc& c = as_arc(b);
  testing::Loop loop;
  c.reset(loop.y);
  const Eigen::Vector4d lo(0, 0, 10, 0), hi(2e-6, 4e-5, 52, 0.01);
  int at_upper = 0, at_lower = 0;
  for (int k = 0; k < 5000; ++k) {
    const double t = k * 1e-3;
    set_state(loop, ((k / 700) % 2 ? 1e5 : -1e5) * (1.0 + std::sin(11.0 * t)));
    loop.r.far_end.d1 = 0.02 * std::cos(3.0 * t);
    ASSERT_EQ(loop.step(c), StepStatus::ok);
    for (int i = 0; i < 4; ++i) {
      ASSERT_GE(c.theta()(i), lo(i));
      ASSERT_LE(c.theta()(i), hi(i));
      at_upper += c.theta()(i) == hi(i);
      at_lower += c.theta()(i) == lo(i);
    }
  }
  EXPECT_GT(at_upper, 0);
  EXPECT_GT(at_lower, 0);
}

TEST(Flc, IsArcWithoutAdaptation) {
  Built flc = build("controller:\n  type: flc\n" + kBody);
  Built arc = build(arc_yaml("  gamma: [0, 0, 0, 0]\n"));
  ASSERT_NE(flc.controller, nullptr) << flc.errors();
  EXPECT_EQ(flc.controller->type(), "flc");
  Arc& f = as_arc(flc);
  Arc& a = as_arc(arc);
  testing::Loop lf, la;
  f.reset(lf.y);
  a.reset(la.y);
  for (int k = 0; k < 200; ++k) {
    set_state(lf, 300.0 * std::sin(0.05 * k));
    set_state(la, 300.0 * std::sin(0.05 * k));
    ASSERT_EQ(lf.step(f), StepStatus::ok);
    ASSERT_EQ(la.step(a), StepStatus::ok);
    EXPECT_EQ(lf.out.valve_V, la.out.valve_V);
  }
  EXPECT_EQ(f.theta(), Eigen::Vector4d(1e-6, 2e-5, 20, 5e-3));
}

TEST(Flc, RejectsAnAdaptationRate) {
  const Built b = build("controller:\n  type: flc\n" + kBody + "  gamma: [1, 1, 1, 1]\n");
  EXPECT_NE(b.errors().find("test.yaml:9:3"), std::string::npos) << b.errors();
}

TEST(Arc, InitialEstimateOutsideTheBoundsIsAnError) {
  const Built b = build("controller:\n  type: arc\n  theta0: [0, 0, 5, 0]\n");
  EXPECT_EQ(b.controller, nullptr);
  EXPECT_NE(b.errors().find("test.yaml:3:"), std::string::npos) << b.errors();
}

}  // namespace
}  // namespace rig::control
