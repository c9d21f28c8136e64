// Paper 004's linear state feedback with integral: the gains place the closed-loop poles of the
// Jacobian linearisation (derived by hand here, independently of the controller's numerical
// Jacobian) where the configuration says.

#include "control/lsfi.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "build_controller.hpp"
#include "paper004_model_yaml.hpp"
#include "rig/control/factory.hpp"
#include "unit/control/loop_fixture.hpp"

namespace rig::control {
namespace {

constexpr double kA = 5.08e-4, kVb = 40.48e-6, kVt = 34.42e-6, kBeta = 8.5e8, kCL = 5e-13;
constexpr double kPs = 13.85e6, kPr = 0.101e6, kKs = 5e6, kCs = 300.0, kB = 300.0, kM = 5.7;
const double kKv = 2.75e-9 * 62.0 / 10.0;  // C_v per volt

std::string lsfi_yaml(const std::string& extra) {
  return "controller:\n"
         "  type: lsfi\n"
         "  mass_kg: 5.7\n"
         "  specimen_stiffness_N_per_m: 5e6\n"
         "  specimen_damping_Ns_per_m: 300\n"
         "  viscous_Ns_per_m: 300\n" +
         testing::kPaper004ModelYaml + extra;
}

using testing::build;
using testing::Built;

// Hand Jacobian of (31), (32), (11) and z' = F - F_d at rest under F0 (x0 = F0/k_s, u0 holds
// p_L0 = F0/A against leakage). With inv = 1/V_b(x) + 1/V_t(x) and D = p_S - p_R:
//   F_p' = A beta inv(x) [-(A v + C_L p_L) + u K_v sqrt((D - s p_L)/2)]
// the bracket vanishes at the operating point, so dF_p'/dx = 0; dF_p'/dv = -A^2 beta inv;
// dF_p'/dF_p = beta inv [-C_L - u0 K_v s / (4 sqrt((D - s p_L0)/2))]; B = A beta inv K_v
// sqrt((D - s p_L0)/2).
struct Linear {
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  Eigen::Vector4d b = Eigen::Vector4d::Zero();
};

Linear hand_jacobian(double f0, bool load_integral) {
  const double x0 = f0 / kKs, pl0 = f0 / kA;
  const double inv = 1.0 / (kVb + kA * x0) + 1.0 / (kVt - kA * x0);
  const double s = pl0 > 0 ? 1.0 : (pl0 < 0 ? -1.0 : 0.0);
  const double root = std::sqrt((kPs - kPr - s * pl0) / 2.0);
  const double u0 = kCL * pl0 / (kKv * root);
  Linear l;
  l.a(0, 1) = 1.0;
  l.a(1, 0) = -kKs / kM;
  l.a(1, 1) = -(kCs + kB) / kM;
  l.a(1, 2) = 1.0 / kM;
  l.a(2, 1) = -kA * kA * kBeta * inv;
  l.a(2, 2) = kBeta * inv * (-kCL - u0 * kKv * s / (4.0 * root));
  if (load_integral) {
    l.a(3, 0) = kKs;
    l.a(3, 1) = kCs;
  } else {
    l.a(3, 2) = 1.0;
  }
  // s = 0 (F0 = 0): the controller takes the mean of both branches, which at p_L = 0 is root.
  l.b(2) = kA * kBeta * inv * kKv * root;
  return l;
}

std::vector<std::complex<double>> sorted(std::vector<std::complex<double>> v) {
  std::sort(v.begin(), v.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return v;
}

void expect_poles(const std::string& extra, double f0, bool load_integral,
                  std::vector<std::complex<double>> poles) {
  const Built b = build(lsfi_yaml(extra));
  ASSERT_NE(b.controller, nullptr) << b.errors();
  const auto& lsfi = static_cast<const Lsfi&>(*b.controller);
  const Linear l = hand_jacobian(f0, load_integral);
  const Eigen::Matrix4d closed = l.a - l.b * lsfi.design().k;
  const Eigen::EigenSolver<Eigen::Matrix4d> eig(closed);
  std::vector<std::complex<double>> got(eig.eigenvalues().data(), eig.eigenvalues().data() + 4);
  got = sorted(got);
  poles = sorted(poles);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(got[i].real(), poles[i].real(), 1e-4 * std::abs(poles[i])) << i;
    EXPECT_NEAR(got[i].imag(), poles[i].imag(), 1e-4 * std::abs(poles[i])) << i;
  }
}

TEST(Lsfi, ClosedLoopEigenvaluesOfTheLinearisedModelAreTheConfiguredPoles) {
  expect_poles("  poles: [{re: -40}, {re: -60}, {re: -400, im: 1700}]\n", 0.0, false,
               {{-40, 0}, {-60, 0}, {-400, 1700}, {-400, -1700}});
}

TEST(Lsfi, PlacesPolesAtALoadedOperatingPointWithTheLoadForceIntegral) {
  expect_poles(
      "  integral_of: load_force\n"
      "  operating_force_N: 3000\n"
      "  poles: [{re: -30, im: 20}, {re: -250, im: 1500}]\n",
      3000.0, true, {{-30, 20}, {-30, -20}, {-250, 1500}, {-250, -1500}});
}

TEST(Lsfi, IntegralActionRemovesTheSteadyForceError) {
  const Built b = build(lsfi_yaml("  poles: [{re: -40}, {re: -60}, {re: -400, im: 1700}]\n"));
  ASSERT_NE(b.controller, nullptr) << b.errors();
  // A plant held still at a force 100 N below the reference: the command ramps at -k_z e per s.
  testing::Loop loop;
  loop.y.pressure_a_Pa = 7e6;
  loop.y.pressure_b_Pa = 7e6;
  loop.r.target.value = 100.0;
  b.controller->reset(loop.y);
  const auto& lsfi = static_cast<const Lsfi&>(*b.controller);
  ASSERT_EQ(loop.step(*b.controller), StepStatus::ok);
  const double first = loop.out.valve_V;
  for (int k = 0; k < 99; ++k) ASSERT_EQ(loop.step(*b.controller), StepStatus::ok);
  // u = -K xi with only z = -100 N * t nonzero: u(t) = k_z * 100 * t, linear in t.
  EXPECT_NEAR(first, lsfi.design().k(3) * 100.0 * 1e-3, 1e-12);
  EXPECT_NEAR(loop.out.valve_V, lsfi.design().k(3) * 100.0 * 0.1, 1e-9);
  EXPECT_GT(loop.out.valve_V, 0.0);  // pushes the force up, towards the reference
}

TEST(Lsfi, RejectsNonFiniteSignals) {
  const Built b = build(lsfi_yaml("  poles: [{re: -40}, {re: -60}, {re: -400, im: 1700}]\n"));
  ASSERT_NE(b.controller, nullptr) << b.errors();
  testing::Loop loop;
  loop.y.position_m = std::nan("");
  EXPECT_EQ(loop.step(*b.controller), StepStatus::error);
}

TEST(Lsfi, FactoryRejectsUnstablePolesAndWrongCountsAtTheirPosition) {
  {
    const Built b = build(lsfi_yaml("  poles: [{re: -40}, {re: 60}, {re: -400, im: 1700}]\n"));
    EXPECT_EQ(b.controller, nullptr);
    ASSERT_EQ(b.doc.context->errors.size(), 1U) << b.errors();
    EXPECT_EQ(b.doc.context->errors.front().where, "test.yaml:16:27");
    EXPECT_EQ(b.doc.context->errors.front().key, "controller.poles[1].re");
  }
  {
    const Built b = build(lsfi_yaml("  poles: [{re: -40}, {re: -400, im: 1700}]\n"));
    EXPECT_EQ(b.controller, nullptr);
    ASSERT_EQ(b.doc.context->errors.size(), 1U) << b.errors();
    EXPECT_NE(b.doc.context->errors.front().message.find("exactly 4"), std::string::npos);
  }
}

}  // namespace
}  // namespace rig::control
