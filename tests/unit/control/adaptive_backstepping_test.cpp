// Paper 002's adaptive backstepping: the law against an independent scalar transcription of
// eqs. (12)-(37), the model identity (22)-(25) against the state equations (7), the boundary
// conditions (39), the smoothed sign, closed loops on the EHA model (7) and the YAML.
#include "control/adaptive_backstepping.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "build_controller.hpp"
#include "rig/control/factory.hpp"
#include "unit/control/loop_fixture.hpp"

namespace rig::control {
namespace {

const AbModel kModel{};  // config/rigs/paper002.yaml's cylinder and pump
const AbGains kGains{};  // sec. IV-B

// ---- Independent transcription, scalar by scalar, of the paper's equations.
struct Paper {
  double z1, z2, z34, x34d_dot, w1, w2, w;
  double ag_dot[3], ah1_dot, ah2_dot[5];
};

Paper paper_eqs(const AbLawInput& s, const AbEstimates& a, double w_applied, double sgn) {
  const double AH = kModel.area_a_m2, AR = kModel.area_b_m2, m = kModel.mass_kg;
  const double D = kModel.displacement_m3_per_rad;
  const double k1 = 10.0, k2 = 2.5 / 0.4, k3 = 4.0, k4 = 5.0, H = 2.5;
  const double x1 = s.x1, x2 = s.x2, x3 = s.x3, x4 = s.x4, d = s.d_hat;
  const double r0 = s.x1d.value, r1 = s.x1d.d1, r2 = s.x1d.d2, r3 = s.x1d.d3;
  Paper p{};
  p.z1 = x1 - r0;                                               // (10)
  const double z1_dot = x2 - r1;                                // (11)
  const double x2d = r1 - k1 * p.z1;                            // (12)
  p.z2 = x2 - x2d;                                              // (13)
  const double x34 = (AH * x3 - AR * x4) / m;                   // (8)
  const double x34d = r2 - p.z1 - k1 * z1_dot - k2 * p.z2 - d;  // (18) (+ d_hat)
  p.z34 = x34 - x34d;                                           // (19)
  const double z1_ddot = x34 + d - r2;                    // x2' - x1d'' with x2' = x34 + d (9)
  const double z2_dot = x34 + d - r2 + k1 * z1_dot;       // (17)
  p.x34d_dot = r3 - k1 * z1_ddot - z1_dot - k2 * z2_dot;  // (28)
  // (30): g_bar = [1, x1, -AH AR x1^2], g_bar' = [0, x2, -2 AH AR x1 x2].
  const double gb[3] = {1.0, x1, -AH * AR * x1 * x1};
  const double gbd[3] = {0.0, x2, -2.0 * AH * AR * x1 * x2};
  const double hb[5] = {-(x3 - x4), -x2, x1, x1 * x2, 1.0};
  const double g_hat = a.g(0) * gb[0] + a.g(1) * gb[1] + a.g(2) * gb[2];
  const double gd_hat = a.g(0) * gbd[0] + a.g(1) * gbd[1] + a.g(2) * gbd[2];
  double h2_hat = 0.0;
  for (int i = 0; i < 5; ++i) h2_hat += a.h2(i) * hb[i];
  p.w1 = g_hat * p.x34d_dot - 0.5 * gd_hat * p.z34 - h2_hat;  // (32)
  p.w2 = -p.z2 - k3 * p.z34 - k4 * H * sgn;
  p.w = (p.w1 + p.w2) / (a.h1 * D);
  const double Tg[3] = {1.0, 1e-2, 0.0};
  const double Th2[5] = {0.0, 10.0, 1e-3, 1e-4, 1e-3};
  for (int i = 0; i < 3; ++i) {
    p.ag_dot[i] = 0.5 * Tg[i] * p.z34 * (gbd[i] * p.z34 - 2.0 * gb[i] * p.x34d_dot);  // (37)
  }
  p.ah1_dot = 0.1 * p.z34 * D * w_applied;
  for (int i = 0; i < 5; ++i) p.ah2_dot[i] = Th2[i] * p.z34 * hb[i];
  return p;
}

AbEstimates some_estimates() {
  // Deliberately off the nominal values so every term of (32) matters.
  AbEstimates a = kModel.nominal_estimates();
  a.g(0) *= 1.3;
  a.g(1) *= -0.7;
  a.h1 *= 0.8;
  a.h2 << 3.0e3, 2.0e5, -4.0e2, 7.0e4, 55.0;
  return a;
}

TEST(AdaptiveBacksteppingLaw, MatchesIndependentEvaluationOfEqs12To37) {
  const AbLawInput states[] = {
      {0.031, -0.012, 4.1e6, 2.9e6, {0.030, 0.010, -0.05, 0.3}, 0.0},
      {-0.082, 0.140, 1.2e6, 5.5e6, {-0.075, 0.155, 1.20, -2.0}, 0.0},
      {0.0, 0.0, 3.0e6, 3.0e6 * 1.9635 / 1.3477, {0.001, 0.0, 0.0, 0.0}, 0.0},
      {0.012, 0.02, 6.0e6, 1.0e6, {0.010, 0.03, 0.5, -0.1}, -120.0},  // with load compensation
  };
  const AbEstimates a = some_estimates();
  AbGains k = kGains;
  k.sign_shape = SignShape::sign;
  for (const auto& s : states) {
    const AbLawTerms t = adaptive_backstepping_law(kModel, k, a, s);
    const double sgn = t.z34 > 0.0 ? 1.0 : -1.0;
    const double w_applied = 0.6 * t.omega_radps;  // as if saturated
    const Paper p = paper_eqs(s, a, w_applied, sgn);
    const auto near = [](double x, double ref) {
      return std::abs(x - ref) <= 1e-9 * (1.0 + std::abs(ref));
    };
    EXPECT_TRUE(near(t.z1, p.z1)) << t.z1 << " vs " << p.z1;
    EXPECT_TRUE(near(t.z2, p.z2)) << t.z2 << " vs " << p.z2;
    EXPECT_TRUE(near(t.z34, p.z34)) << t.z34 << " vs " << p.z34;
    EXPECT_TRUE(near(t.x34d_d, p.x34d_dot)) << t.x34d_d << " vs " << p.x34d_dot;
    EXPECT_TRUE(near(t.omega1, p.w1)) << t.omega1 << " vs " << p.w1;
    EXPECT_TRUE(near(t.omega2, p.w2)) << t.omega2 << " vs " << p.w2;
    EXPECT_TRUE(near(t.omega_radps, p.w)) << t.omega_radps << " vs " << p.w;
    const AbEstimates rate = adaptation_rates(kModel, k, t, w_applied);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(near(rate.g(i), p.ag_dot[i])) << "a_g " << i;
    EXPECT_TRUE(near(rate.h1, p.ah1_dot));
    for (int i = 0; i < 5; ++i) EXPECT_TRUE(near(rate.h2(i), p.ah2_dot[i])) << "a_h2 " << i;
  }
}

// The right-hand side of (7) for x34 = (A_H x3 - A_R x4)/m, straight from the state equations.
double x34_dot_eq7(const AbModel& m, double x1, double x2, double x3, double x4, double w) {
  const double qv1 = m.check_flow_a_m3ps, qv2 = m.check_flow_b_m3ps;
  const double kleak = m.leakage_m3_per_s_Pa, D = m.displacement_m3_per_rad;
  const double be = m.bulk_modulus_Pa;
  const double x3d = be / (m.volume_a_m3 + m.area_a_m2 * x1) *
                     (D * w - kleak * (x3 - x4) + qv1 - m.area_a_m2 * x2);
  const double x4d = be / (m.volume_b_m3 - m.area_b_m2 * x1) *
                     (-(D * w) + kleak * (x3 - x4) - qv2 + m.area_b_m2 * x2);
  return (m.area_a_m2 * x3d - m.area_b_m2 * x4d) / m.mass_kg;
}

TEST(AdaptiveBacksteppingLaw, NominalParametersReproduceStateEquationsThroughEq22) {
  AbModel m = kModel;
  m.check_flow_a_m3ps = 2e-6;
  m.check_flow_b_m3ps = -5e-7;
  const AbEstimates a = m.nominal_estimates();  // alpha of (24) scaled by 1/g0
  for (const double x1 : {-0.12, 0.0, 0.07}) {
    for (const double w : {-150.0, 0.0, 80.0}) {
      const double x2 = 0.05, x3 = 4e6, x4 = 2.5e6;
      const double gb[3] = {1.0, x1, -m.area_a_m2 * m.area_b_m2 * x1 * x1};
      const double g = a.g(0) * gb[0] + a.g(1) * gb[1] + a.g(2) * gb[2];
      EXPECT_NEAR(g * m.g0(),
                  (m.volume_a_m3 + m.area_a_m2 * x1) * (m.volume_b_m3 - m.area_b_m2 * x1),
                  1e-12 * m.g0());
      const double hb[5] = {-(x3 - x4), -x2, x1, x1 * x2, 1.0};
      double h2 = 0.0;
      for (int i = 0; i < 5; ++i) h2 += a.h2(i) * hb[i];
      const double h1 = a.h1 * m.displacement_m3_per_rad;
      const double expected = x34_dot_eq7(m, x1, x2, x3, x4, w);
      EXPECT_NEAR((h1 * w + h2) / g, expected, 1e-9 * (1.0 + std::abs(expected)))
          << "x1 " << x1 << " w " << w;
    }
  }
}

TEST(AdaptiveBacksteppingLaw, BoundaryConditionsHoldAlphaGAndAlphaH1AtTheirBounds) {
  AbBounds b;
  b.g_min << 0.5, -std::numeric_limits<double>::infinity(), 0.1;
  b.h1_min = 10.0;
  AbEstimates est;
  est.g << 0.6, 0.0, 0.2;
  est.h1 = 11.0;
  AbEstimates rate;
  rate.g << -1000.0, -1000.0, -1000.0;
  rate.h1 = -1e4;
  rate.h2 = Vec5::Constant(-1e4);
  AbEstimates next = adapt(est, rate, 1e-3, b);
  EXPECT_EQ(next.g(0), 0.5);
  EXPECT_EQ(next.g(2), 0.1);
  EXPECT_EQ(next.h1, 10.0);
  EXPECT_NEAR(next.g(1), -1.0, 1e-12);  // unbounded component follows the rate
  EXPECT_NEAR(next.h2(0), -10.0, 1e-12);
  // From the bound, an inward rate moves the estimate off it again.
  rate.g << 100.0, 0.0, 100.0;
  rate.h1 = 1000.0;
  next = adapt(next, rate, 1e-3, b);
  EXPECT_NEAR(next.g(0), 0.6, 1e-12);
  EXPECT_NEAR(next.h1, 11.0, 1e-12);
}

TEST(AdaptiveBacksteppingLaw, SmoothedSignIsSatOrTanhOfZOverWidth) {
  EXPECT_EQ(smooth_sign(-3.0, SignShape::sign, 1.0), -1.0);
  EXPECT_EQ(smooth_sign(0.0, SignShape::sign, 1.0), 0.0);
  EXPECT_EQ(smooth_sign(1e-9, SignShape::sign, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(smooth_sign(0.25, SignShape::sat, 0.5), 0.5);
  EXPECT_EQ(smooth_sign(-7.0, SignShape::sat, 0.5), -1.0);
  EXPECT_DOUBLE_EQ(smooth_sign(0.5, SignShape::tanh, 0.5), std::tanh(1.0));
  for (const double z : {-2.0, -0.3, 0.0, 0.3, 2.0}) {
    EXPECT_LE(std::abs(smooth_sign(z, SignShape::tanh, 0.2)), 1.0);
    EXPECT_EQ(smooth_sign(-z, SignShape::sat, 0.2), -smooth_sign(z, SignShape::sat, 0.2));
  }
}

// ---- Closed loop on eq. (7) (Qv = 0, valves closed), ideal drive: the motor speed is the
// command, fine explicit Euler sub-steps inside each 1 ms loop period.
struct EhaPlant {
  double x1 = 0.0, x2 = 0.0, x4 = 2e6, x3 = 2e6 * 1.3477e-3 / 1.9635e-3;
  double load_N = 0.0;
  void advance(double w, double dt) {
    const AbModel& m = kModel;
    const int n = 20;
    const double h = dt / n;
    for (int i = 0; i < n; ++i) {
      const double kleak = m.leakage_m3_per_s_Pa, D = m.displacement_m3_per_rad;
      const double be = m.bulk_modulus_Pa;
      const double x3d =
          be / (m.volume_a_m3 + m.area_a_m2 * x1) * (D * w - kleak * (x3 - x4) - m.area_a_m2 * x2);
      const double x4d = be / (m.volume_b_m3 - m.area_b_m2 * x1) *
                         (-(D * w) + kleak * (x3 - x4) + m.area_b_m2 * x2);
      const double a = (m.area_a_m2 * x3 - m.area_b_m2 * x4 - load_N) / m.mass_kg;  // (1)
      x1 += h * x2;
      x2 += h * a;
      x3 += h * x3d;
      x4 += h * x4d;
    }
  }
};

std::string yaml(const std::string& extra) {
  return "controller:\n  type: adaptive_backstepping\n" + extra +
         "  model: {area_a_m2: 1.9635e-3, area_b_m2: 1.3477e-3, volume_a_m3: 3.945e-4,\n"
         "          volume_b_m3: 3.022e-4, bulk_modulus_Pa: 7.0e8, mass_kg: 50,\n"
         "          leakage_m3_per_s_Pa: 1.9e-12, displacement_m3_per_rad: 1.5915e-6}\n";
}

ChannelContext drive_channel() {
  ChannelContext c;
  c.controlled = ControlledVariable::position;
  c.actuator = Actuator::drive;
  c.drive_speed_limit_radps = 330.0;
  return c;
}

struct RunResult {
  double max_error_after_m = 0.0;
  double rms_error_m = 0.0;
  double max_command = 0.0;
};

RunResult run(Controller& c, double amplitude, double f_Hz, double load_N, double t_end,
              double settle) {
  EhaPlant plant;
  plant.load_N = load_N;
  plant.x3 = (load_N + kModel.area_b_m2 * plant.x4) / kModel.area_a_m2;  // at rest
  testing::Loop loop;
  loop.y.pressure_a_Pa = plant.x3;
  loop.y.pressure_b_Pa = plant.x4;
  c.reset(loop.y);
  RunResult out;
  double sum = 0.0;
  int n = 0;
  const double w = 2.0 * std::numbers::pi * f_Hz;
  while (loop.t_s < t_end) {
    const double t = loop.t_s;
    loop.y.position_m = plant.x1;
    loop.y.velocity_mps = plant.x2;
    loop.y.pressure_a_Pa = plant.x3;
    loop.y.pressure_b_Pa = plant.x4;
    loop.y.force_N = load_N;
    loop.r.target = {amplitude * std::sin(w * t), amplitude * w * std::cos(w * t),
                     -amplitude * w * w * std::sin(w * t),
                     -amplitude * w * w * w * std::cos(w * t)};
    EXPECT_EQ(loop.step(c), StepStatus::ok);
    const double cmd = loop.out.drive_speed_radps;
    out.max_command = std::max(out.max_command, std::abs(cmd));
    plant.advance(cmd, loop.dt_s);
    const double e = plant.x1 - amplitude * std::sin(w * loop.t_s);
    if (loop.t_s > settle) {
      out.max_error_after_m = std::max(out.max_error_after_m, std::abs(e));
      sum += e * e;
      ++n;
    }
  }
  out.rms_error_m = std::sqrt(sum / std::max(n, 1));
  return out;
}

TEST(AdaptiveBackstepping, TracksPaperCase1OnTheEhaModelWithinTheorem1Bound) {
  auto b = testing::build(yaml(""), drive_channel());
  ASSERT_TRUE(b.controller) << b.errors();
  const RunResult r = run(*b.controller, 0.100, 0.05, 0.0, 20.0, 2.0);
  // Theorem 1: lim |z1| <= delta / k1 = 40 mm; on the exact model it does far better; the
  // default boundary layer (1 m/s^2) is what leaves the millimetre.
  EXPECT_LT(r.max_error_after_m, 0.4 / 10.0);
  EXPECT_LT(r.max_error_after_m, 2e-3);
  EXPECT_LE(r.max_command, 330.0);
}

TEST(AdaptiveBackstepping, NarrowerBoundaryLayerTracksTenTimesCloser) {
  auto wide = testing::build(yaml(""), drive_channel());
  auto narrow =
      testing::build(yaml("  sign_smoothing: tanh\n  sign_width_mps2: 0.01\n"), drive_channel());
  ASSERT_TRUE(wide.controller && narrow.controller) << wide.errors() << narrow.errors();
  const RunResult w = run(*wide.controller, 0.100, 0.05, 0.0, 20.0, 2.0);
  const RunResult n = run(*narrow.controller, 0.100, 0.05, 0.0, 20.0, 2.0);
  EXPECT_LT(n.max_error_after_m, 0.1 * w.max_error_after_m);
  EXPECT_LT(n.max_error_after_m, 1e-4);
}

// With d = -F/m unmodelled, every derivative zero at the equilibrium of steps 1-3 (z1' = 0:
// z2 = k1 z1; z2' = 0: z34 = z1 (1 + k1 k2) - d; z34' = 0 with x34d' computed at d = 0:
// 0 = (k1 + k2) d - z2 - (k3 + k4 H / w) z34, the sat linear for |z34| < w).
TEST(AdaptiveBackstepping, UnmodelledLoadLeavesThePredictedOffsetThatForceCompensationRemoves) {
  const std::string frozen = "  Tg: [0, 0, 0]\n  Th1: 0\n  Th2: [0, 0, 0, 0, 0]\n";
  auto plain = testing::build(yaml(frozen), drive_channel());
  auto comp =
      testing::build(yaml(frozen + "  load_compensation: measured_force\n"), drive_channel());
  ASSERT_TRUE(plain.controller && comp.controller) << plain.errors() << comp.errors();
  EXPECT_NE(comp.controller->feedbacks() & signal_bit(Signal::force), 0u);
  const double load = 25.0, d = -load / 50.0;
  const double k1 = 10.0, k2 = 2.5 / 0.4, kz = 4.0 + 5.0 * 2.5 / 1.0;
  const double z1 = d * (k1 + k2 + kz) / (k1 + kz * (1.0 + k1 * k2));
  ASSERT_LT(std::abs(z1 * (1.0 + k1 * k2) - d), 1.0);  // inside the boundary layer
  const RunResult without = run(*plain.controller, 0.0, 0.05, load, 15.0, 12.0);
  const RunResult with = run(*comp.controller, 0.0, 0.05, load, 15.0, 12.0);
  EXPECT_NEAR(without.max_error_after_m, std::abs(z1), 0.02 * std::abs(z1));
  EXPECT_LT(with.max_error_after_m, 1e-6);
}

TEST(AdaptiveBackstepping, TracksUnderTenKilonewtonsWithForceCompensation) {
  auto b = testing::build(yaml("  load_compensation: measured_force\n"), drive_channel());
  ASSERT_TRUE(b.controller) << b.errors();
  const RunResult r = run(*b.controller, 0.050, 0.05, 10e3, 20.0, 2.0);
  EXPECT_LT(r.max_error_after_m, 2e-3);
}

TEST(AdaptiveBackstepping, DeclaresPistonStateFeedbacks) {
  auto b = testing::build(yaml(""), drive_channel());
  ASSERT_TRUE(b.controller) << b.errors();
  EXPECT_EQ(b.controller->feedbacks(), kPistonStateSignals);
}

TEST(AdaptiveBackstepping, RefusesInvalidPressure) {
  auto b = testing::build(yaml(""), drive_channel());
  ASSERT_TRUE(b.controller) << b.errors();
  testing::Loop loop;
  loop.y.pressure_a_Pa = 1e6;
  loop.y.pressure_b_Pa = 1e6;
  b.controller->reset(loop.y);
  loop.y.mark(Signal::pressure_b, Fault::stale);
  EXPECT_EQ(loop.step(*b.controller), StepStatus::error);
}

TEST(AdaptiveBacksteppingConfig, ValveChannelIsRefusedByTheRegistry) {
  ChannelContext valve = drive_channel();
  valve.actuator = Actuator::valve;
  auto b = testing::build(yaml(""), valve);
  EXPECT_FALSE(b.controller);
  EXPECT_NE(b.errors().find("adaptive_backstepping"), std::string::npos) << b.errors();
  EXPECT_NE(b.errors().find("actuator is a valve"), std::string::npos) << b.errors();
}

TEST(AdaptiveBacksteppingConfig, ForceChannelIsRefused) {
  ChannelContext force = drive_channel();
  force.controlled = ControlledVariable::force;
  auto b = testing::build(yaml(""), force);
  EXPECT_FALSE(b.controller);
  EXPECT_NE(b.errors().find("position controller"), std::string::npos) << b.errors();
}

TEST(AdaptiveBacksteppingConfig, DefaultsAreSectionIVBGains) {
  auto b = testing::build(yaml(""), drive_channel());
  ASSERT_TRUE(b.controller) << b.errors();
  const auto& c = dynamic_cast<const AdaptiveBackstepping&>(*b.controller).config();
  EXPECT_EQ(c.gains.k1, 10.0);
  EXPECT_EQ(c.gains.k3, 4.0);
  EXPECT_EQ(c.gains.k4, 5.0);
  EXPECT_EQ(c.gains.H, 2.5);
  EXPECT_EQ(c.gains.delta, 0.4);
  EXPECT_EQ(c.gains.Th1, 0.1);
  EXPECT_EQ(c.gains.Tg(1), 1e-2);
  EXPECT_EQ(c.gains.Th2(1), 10.0);
  EXPECT_EQ(c.output_limit_radps, 330.0);
}

TEST(AdaptiveBacksteppingConfig, RejectsUnknownKeyAndBadSmoothing) {
  auto b = testing::build(yaml("  k2: 3\n  sign_smoothing: cubic\n"), drive_channel());
  EXPECT_FALSE(b.controller);
  EXPECT_NE(b.errors().find("k2"), std::string::npos) << b.errors();
  EXPECT_NE(b.errors().find("cubic"), std::string::npos) << b.errors();
}

}  // namespace
}  // namespace rig::control
