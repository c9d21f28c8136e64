// Paper 004's near-IO linearising controller against an independent transcription of its
// equations (12)-(18), in the paper's own units (mA, MPa, cm^3), and in closed loop on the
// paper's reduced model (31), (32), (8) integrated here.

#include "control/nlc.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "build_controller.hpp"
#include "paper004_model_yaml.hpp"
#include "rig/control/factory.hpp"
#include "unit/control/loop_fixture.hpp"

namespace rig::control {
namespace {

// Table 1, with the rated current that maps mA to the +/-10 V command.
constexpr double kA = 5.08e-4, kVb = 40.48e-6, kVt = 34.42e-6, kBeta = 8.5e8, kCL = 5e-13;
constexpr double kCvPaper = 2.75, kRatedmA = 62.0, kPs = 13.85e6, kPr = 0.101e6;

std::string nlc_yaml(const std::string& extra) {
  return "controller:\n"
         "  type: nlc\n" +
         testing::kPaper004ModelYaml + extra;
}

using testing::build;
using testing::Built;

// Eq. (18) in the paper's units: x in cm, v in cm/s, p in MPa, areas in cm^2, volumes in cm^3,
// beta in MPa, C_v in cm^3/(s mA MPa^0.5), C_L in cm^3/(s MPa); forces in N = MPa * mm^2, so
// F = A[cm^2] * 100 * p[MPa]. Returns the net current in mA.
double paper_current_mA(double x_m, double v_mps, double pb_Pa, double pt_Pa, double fd_N,
                        double fd_dot_Nps, double k0, double sgn) {
  const double a = kA * 1e4, vb = kVb * 1e6, vt = kVt * 1e6, beta = kBeta * 1e-6;
  const double cl = kCL * 1e6 * 1e6, ps = kPs * 1e-6, pr = kPr * 1e-6;
  const double x = x_m * 100.0, v = v_mps * 100.0, pl = (pb_Pa - pt_Pa) * 1e-6;
  const double inv = 1.0 / (vb + a * x) + 1.0 / (vt - a * x);
  const double f_pl =
      -beta * v * (a / (vb + a * x) + a / (vt - a * x)) - beta * cl * pl * inv;  // (9)
  const double g_pl = beta * kCvPaper * std::sqrt((ps - pr) / 2.0) *
                      std::sqrt(1.0 - pl / (ps - pr) * sgn) * inv;  // (10), MPa/s per mA
  const double to_N = a * 100.0;                                    // N per MPa
  const double f_f = to_N * f_pl, g_f = to_N * g_pl;                // (12), (13)
  const double e = to_N * pl - fd_N;
  return (fd_dot_Nps - k0 * e - f_f) / g_f;  // (18)
}

double mA_to_V(double i_mA) {
  return i_mA * 10.0 / kRatedmA;
}

void set_state(testing::Loop& loop, double x, double v, double pb, double pt) {
  loop.y.position_m = x;
  loop.y.velocity_mps = v;
  loop.y.pressure_a_Pa = pb;  // chamber b = A
  loop.y.pressure_b_Pa = pt;  // chamber t = B
}

TEST(Nlc, LawMatchesAnIndependentEvaluationOfEquations12To18) {
  const Built b = build(nlc_yaml("  k0: 750\n  sign: exact\n"));
  ASSERT_NE(b.controller, nullptr) << b.errors();
  struct Case {
    double x, v, pb, pt, fd, fd_dot;
  };
  const Case cases[] = {
      {0.0, 0.0, 7.0e6, 6.9e6, 1000.0, 0.0},       {2e-3, 0.01, 9.0e6, 4.0e6, 1500.0, 2e4},
      {-5e-3, -0.02, 5.0e6, 9.0e6, -3000.0, -5e4}, {1e-2, 0.05, 10.0e6, 3.0e6, 5000.0, 1e5},
      {-1e-3, 0.03, 6.0e6, 8.0e6, 2000.0, 3e5},
  };
  for (const Case& c : cases) {
    testing::Loop loop;
    set_state(loop, c.x, c.v, c.pb, c.pt);
    b.controller->reset(loop.y);
    loop.r.target = {c.fd, c.fd_dot, 0.0, 0.0};
    ASSERT_EQ(loop.step(*b.controller), StepStatus::ok);
    // With `sign: exact` the branch is the one that solves (18) consistently; find it here by
    // trying both, as the paper's equation demands.
    const double plus = paper_current_mA(c.x, c.v, c.pb, c.pt, c.fd, c.fd_dot, 750.0, 1.0);
    const double minus = paper_current_mA(c.x, c.v, c.pb, c.pt, c.fd, c.fd_dot, 750.0, -1.0);
    const double expected = plus > 0.0 ? plus : minus;
    ASSERT_TRUE((plus > 0.0) == (minus > 0.0)) << "eq. (18) has one consistent branch";
    EXPECT_NEAR(loop.out.valve_V, std::clamp(mA_to_V(expected), -10.0, 10.0),
                1e-9 * std::max(1.0, std::abs(mA_to_V(expected))))
        << "x " << c.x << " v " << c.v;
  }
}

TEST(Nlc, PreviousSignPicksTheBranchOfEquation18UntilTheCommandChangesSign) {
  const Built b = build(nlc_yaml("  k0: 750\n"));  // sign: previous (the paper's) by default
  ASSERT_NE(b.controller, nullptr) << b.errors();
  auto& nlc = static_cast<Nlc&>(*b.controller);
  testing::Loop loop;
  // p_L = 6 MPa: g_F(+) and g_F(-) differ by sqrt((13.75 - 6) / (13.75 + 6)) = 0.63.
  set_state(loop, 0.0, 0.0, 9.9e6, 3.9e6);
  nlc.reset(loop.y);
  const double fp = kA * 6.0e6;
  // First step after reset: no previous sign; the numerator's sign (+) is used.
  loop.r.target = {fp + 100.0, 0.0, 0.0, 0.0};
  ASSERT_EQ(loop.step(nlc), StepStatus::ok);
  EXPECT_NEAR(loop.out.valve_V,
              mA_to_V(paper_current_mA(0, 0, 9.9e6, 3.9e6, fp + 100.0, 0.0, 750.0, 1.0)), 1e-12);
  EXPECT_EQ(nlc.previous_sign(), 1.0);
  // Now the law asks for a negative current but the previous one was positive: the paper's
  // digital implementation evaluates g_F on the + branch for this one step.
  loop.r.target = {fp - 400.0, 0.0, 0.0, 0.0};
  ASSERT_EQ(loop.step(nlc), StepStatus::ok);
  const double on_plus = mA_to_V(paper_current_mA(0, 0, 9.9e6, 3.9e6, fp - 400.0, 0, 750, 1.0));
  const double on_minus = mA_to_V(paper_current_mA(0, 0, 9.9e6, 3.9e6, fp - 400.0, 0, 750, -1.0));
  ASSERT_LT(on_plus, 0.0);
  ASSERT_GT(std::abs(on_minus - on_plus), 0.2 * std::abs(on_plus));
  EXPECT_NEAR(loop.out.valve_V, on_plus, 1e-12);
  EXPECT_EQ(nlc.previous_sign(), -1.0);
  // Next step: the previous command was negative, so the - branch is used.
  ASSERT_EQ(loop.step(nlc), StepStatus::ok);
  EXPECT_NEAR(loop.out.valve_V, on_minus, 1e-12);
}

TEST(Nlc, ExactSignUsesTheConsistentBranchInTheSameStep) {
  const Built b = build(nlc_yaml("  k0: 750\n  sign: exact\n"));
  ASSERT_NE(b.controller, nullptr) << b.errors();
  testing::Loop loop;
  set_state(loop, 0.0, 0.0, 9.9e6, 3.9e6);
  b.controller->reset(loop.y);
  const double fp = kA * 6.0e6;
  loop.r.target = {fp + 100.0, 0.0, 0.0, 0.0};
  ASSERT_EQ(loop.step(*b.controller), StepStatus::ok);
  loop.r.target = {fp - 400.0, 0.0, 0.0, 0.0};
  ASSERT_EQ(loop.step(*b.controller), StepStatus::ok);
  EXPECT_NEAR(loop.out.valve_V,
              mA_to_V(paper_current_mA(0, 0, 9.9e6, 3.9e6, fp - 400.0, 0, 750, -1.0)), 1e-12);
}

TEST(Nlc, OffsetCurrentIsAddedInVoltsOfTheRatedCurrent) {
  const Built zero = build(nlc_yaml("  k0: 300\n"));
  const Built offset = build(nlc_yaml("  k0: 300\n  offset_current_mA: 3.1\n"));
  ASSERT_NE(zero.controller, nullptr) << zero.errors();
  ASSERT_NE(offset.controller, nullptr) << offset.errors();
  testing::Loop a, b;
  set_state(a, 1e-3, 0.01, 7.5e6, 6.5e6);
  set_state(b, 1e-3, 0.01, 7.5e6, 6.5e6);
  a.r.target = b.r.target = {800.0, 1e4, 0.0, 0.0};
  ASSERT_EQ(a.step(*zero.controller), StepStatus::ok);
  ASSERT_EQ(b.step(*offset.controller), StepStatus::ok);
  EXPECT_NEAR(b.out.valve_V - a.out.valve_V, 3.1 * 10.0 / 62.0, 1e-12);  // 0.5 V
}

TEST(Nlc, CommandsTheLimitWhereTheValveCannotMoveTheForce) {
  const Built b = build(nlc_yaml("  k0: 750\n  sign: exact\n"));
  ASSERT_NE(b.controller, nullptr) << b.errors();
  testing::Loop loop;
  // p_L = p_S - p_R: no drop left across the metering lands for positive flow.
  set_state(loop, 0.0, 0.0, kPs, kPr);
  loop.r.target = {kA * (kPs - kPr) + 500.0, 0.0, 0.0, 0.0};
  ASSERT_EQ(loop.step(*b.controller), StepStatus::ok);
  EXPECT_EQ(loop.out.valve_V, 10.0);
}

TEST(Nlc, RejectsNonFiniteOrInvalidSignals) {
  const Built b = build(nlc_yaml("  k0: 750\n"));
  ASSERT_NE(b.controller, nullptr) << b.errors();
  testing::Loop loop;
  set_state(loop, 0.0, 0.0, 7e6, 7e6);
  loop.y.pressure_a_Pa = std::nan("");
  EXPECT_EQ(loop.step(*b.controller), StepStatus::error);
  loop.y.pressure_a_Pa = 7e6;
  loop.y.velocity_mps = INFINITY;
  EXPECT_EQ(loop.step(*b.controller), StepStatus::error);
  loop.y.velocity_mps = 0.0;
  loop.y.mark(Signal::position, Fault::below_range);
  EXPECT_EQ(loop.step(*b.controller), StepStatus::error);
  loop.y.mark(Signal::position, Fault::none);
  EXPECT_EQ(loop.step(*b.controller), StepStatus::ok);
}

// The paper's reduced model, eqs. (31), (32), (8), on a linear specimen k_s x + c x' (far end
// fixed): exactly the model the NLC inverts, so eq. (17) must hold up to the sampling.
struct IdealActuator {
  double x = 0.0, v = 0.0, pl = 0.0;
  double k_s = 5e6, c = 600.0, m = 5.7;

  [[nodiscard]] std::array<double, 3> rate(const std::array<double, 3>& s, double u_V) const {
    const double x_ = s[0], v_ = s[1], pl_ = s[2];
    const double inv = 1.0 / (kVb + kA * x_) + 1.0 / (kVt - kA * x_);
    const double cv = kCvPaper * 1e-9 * kRatedmA / 10.0;  // per V
    const double sgn = u_V > 0.0 ? 1.0 : (u_V < 0.0 ? -1.0 : 0.0);
    const double drop = std::max(0.0, 1.0 - pl_ / (kPs - kPr) * sgn);
    const double f =
        -kBeta * v_ * (kA / (kVb + kA * x_) + kA / (kVt - kA * x_)) - kBeta * kCL * pl_ * inv;
    const double g = kBeta * cv * std::sqrt((kPs - kPr) / 2.0) * std::sqrt(drop) * inv;
    return {v_, (kA * pl_ - k_s * x_ - c * v_) / m, f + g * u_V};
  }
  void advance(double u_V, double dt, int substeps) {
    const double h = dt / substeps;
    for (int i = 0; i < substeps; ++i) {
      const std::array<double, 3> s0{x, v, pl};
      auto add = [](const std::array<double, 3>& a, const std::array<double, 3>& d, double k) {
        return std::array<double, 3>{a[0] + k * d[0], a[1] + k * d[1], a[2] + k * d[2]};
      };
      const auto k1 = rate(s0, u_V);
      const auto k2 = rate(add(s0, k1, h / 2), u_V);
      const auto k3 = rate(add(s0, k2, h / 2), u_V);
      const auto k4 = rate(add(s0, k3, h), u_V);
      x += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
      v += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
      pl += h / 6 * (k1[2] + 2 * k2[2] + 2 * k3[2] + k4[2]);
    }
  }
};

TEST(Nlc, ForceErrorDecaysAtRateK0OnTheIdealModel) {
  for (const double k0 : {100.0, 300.0}) {
    const Built b = build(nlc_yaml("  k0: " + std::to_string(k0) + "\n  sign: exact\n"));
    ASSERT_NE(b.controller, nullptr) << b.errors();
    IdealActuator plant;
    testing::Loop loop;
    // Fine sampling: the discrete decay (1 - k0 T)^n is then exp(-k0 t), and f_F, which swings
    // with the 149 Hz specimen mode, barely changes over one held command (at 10 us the hold
    // error alone shifts the measured rate by 3 %).
    loop.dt_s = 1e-6;
    const double p_mid = 0.5 * (kPs + kPr);
    auto measure = [&] {
      set_state(loop, plant.x, plant.v, p_mid + 0.5 * plant.pl, p_mid - 0.5 * plant.pl);
    };
    measure();
    b.controller->reset(loop.y);
    // A constant 2 kN demand from rest: e(0) = -2 kN, and the piston moves as the force rises,
    // so the velocity and compliance terms of f_F are exercised.
    loop.r.target = {2000.0, 0.0, 0.0, 0.0};
    const double e0 = -2000.0;
    const int n_check = static_cast<int>(std::round(5.0 / k0 / loop.dt_s));  // 5 time constants
    double e_check = 0.0;
    for (int k = 0; k < n_check; ++k) {
      measure();
      ASSERT_EQ(loop.step(*b.controller), StepStatus::ok);
      plant.advance(loop.out.valve_V, loop.dt_s, 1);
      if (k == n_check / 5 - 1 || k == n_check - 1) {
        const double e = kA * plant.pl - 2000.0;
        const double t = (k + 1) * loop.dt_s;
        // e(t) = e0 exp(-k0 t): the measured decay rate -ln(e/e0)/t within 1 % of k0.
        EXPECT_NEAR(-std::log(e / e0) / t, k0, 0.01 * k0) << "k0 " << k0 << " t " << t;
        e_check = e;
      }
    }
    EXPECT_LT(std::abs(e_check), 0.01 * std::abs(e0));
    EXPECT_GT(std::abs(plant.x), 1e-4);  // the piston really moved (compliance terms active)
  }
}

TEST(Nlc, LoadForceVariantCancelsFrictionAndInertiaRatesOfTheDesiredMotion) {
  const std::string extra =
      "  k0: 80\n"
      "  sign: exact\n"
      "  variant: load_force\n"
      "  mass_kg: 5.7\n"
      "  specimen_stiffness_N_per_m: 5e6\n"
      "  friction: {viscous_Ns_per_m: 300, coulomb_N: 30, smoothing_velocity_mps: 0.002}\n";
  const Built b = build(nlc_yaml(extra));
  ASSERT_NE(b.controller, nullptr) << b.errors();
  testing::Loop loop;
  set_state(loop, 1e-3, 0.004, 8.0e6, 5.5e6);
  loop.y.force_N = 1200.0;
  loop.r.target = {1500.0, 2e4, 3e6, -4e8};
  loop.r.far_end = {0.0, 0.001, 0.5, 20.0};
  ASSERT_EQ(loop.step(*b.controller), StepStatus::ok);
  // Eq. (21) with the signs of (20), by hand.
  const double v_d = 0.001 + 2e4 / 5e6, a_d = 0.5 + 3e6 / 5e6, j_d = 20.0 + -4e8 / 5e6;
  const double sech2 = 1.0 / std::pow(std::cosh(v_d / 0.002), 2);
  const double ff_dot = (300.0 + 30.0 / 0.002 * sech2) * a_d;
  const double a = kA, inv = 1.0 / (kVb + a * 1e-3) + 1.0 / (kVt - a * 1e-3);
  const double pl = 2.5e6;
  const double f_f = a * (-kBeta * 0.004 * a * inv - kBeta * kCL * pl * inv);
  const double num = 2e4 - 80.0 * (1200.0 - 1500.0) - f_f + ff_dot + 5.7 * j_d;
  const double sgn = num > 0 ? 1.0 : -1.0;
  const double cv = kCvPaper * 1e-9 * kRatedmA / 10.0;
  const double g_f = a * kBeta * cv * std::sqrt((kPs - kPr - sgn * pl) / 2.0) * inv;
  EXPECT_NEAR(loop.out.valve_V, std::clamp(num / g_f, -10.0, 10.0), 1e-9);
}

TEST(Nlc, FactoryRejectsBadGainsAtTheirPosition) {
  {
    const Built b = build(nlc_yaml("  k0: -5\n"));
    EXPECT_EQ(b.controller, nullptr);
    ASSERT_EQ(b.doc.context->errors.size(), 1U) << b.errors();
    EXPECT_EQ(b.doc.context->errors.front().where, "test.yaml:12:7");
    EXPECT_EQ(b.doc.context->errors.front().key, "controller.k0");
  }
  {  // k0 T >= 2 is unstable even on the ideal sampled model
    const Built b = build(nlc_yaml("  k0: 2500\n"));
    EXPECT_EQ(b.controller, nullptr);
    EXPECT_EQ(b.doc.context->errors.size(), 1U) << b.errors();
  }
  {
    const Built b = build(nlc_yaml("  k0: 750\n  variant: load_force\n"));  // no mass, k_s
    EXPECT_EQ(b.controller, nullptr);
    EXPECT_EQ(b.doc.context->errors.size(), 2U) << b.errors();
  }
  {
    const Built b = build(nlc_yaml("  k0: 750\n  sign: later\n"));
    EXPECT_EQ(b.controller, nullptr);
    ASSERT_EQ(b.doc.context->errors.size(), 1U) << b.errors();
    EXPECT_EQ(b.doc.context->errors.front().where, "test.yaml:13:9");
  }
}

}  // namespace
}  // namespace rig::control
