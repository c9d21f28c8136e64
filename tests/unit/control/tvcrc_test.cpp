// Paper 000's TVCRC: the law against an independent transcription of eqs. (24), (35), (46)
// differentiated by forward-mode automatic differentiation, the derivative terms against
// central differences along a model trajectory, the DOs' promised convergence rate, the
// barrier, and the YAML.
#include "control/tvcrc.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "build_controller.hpp"
#include "rig/control/factory.hpp"
#include "unit/control/loop_fixture.hpp"

namespace rig::control {
namespace {

// ---- A forward-mode dual number; nesting it (Dual<Dual<double>>) gives second derivatives.
template <class T>
struct Dual {
  T v{};
  T d{};
};
template <class T>
Dual<T> operator+(Dual<T> a, Dual<T> b) {
  return {a.v + b.v, a.d + b.d};
}
template <class T>
Dual<T> operator-(Dual<T> a, Dual<T> b) {
  return {a.v - b.v, a.d - b.d};
}
template <class T>
Dual<T> operator*(Dual<T> a, Dual<T> b) {
  return {a.v * b.v, a.v * b.d + a.d * b.v};
}
template <class T>
Dual<T> operator/(Dual<T> a, Dual<T> b) {
  return {a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v)};
}
template <class T>
Dual<T> operator*(double s, Dual<T> a) {
  return {s * a.v, s * a.d};
}
using D1 = Dual<double>;
using D2 = Dual<D1>;

// A signal known with its first two time derivatives, as a D2.
D2 signal2(double v, double d, double dd) {
  return {{v, d}, {d, dd}};
}

const TvcrcModel kModel{};  // paper 000 Table 1 with k_f = 5e5 N/m
const TvcrcGains kGains{190.0, 100.0, 190.0};

// The paper's equations, transcribed as printed (in xi form), for any number type.
// Eq. (24): alpha1 = (1/g1) (-f1 - (kb kappa1 - kb') xi + yd').
template <class N>
N alpha1_eq24(N x1, N yd, N yd_d, N f1, N kb, N kb_d) {
  const N xi = (x1 - yd) / kb;
  return (1.0 / kModel.g1()) * (N{} - f1 - (kGains.kappa1 * kb - kb_d) * xi + yd_d);
}

struct Expected {
  double alpha1, alpha1_d, alpha2, alpha2_d_c, q_L;
};

// Everything at one instant: the inputs and their time derivatives follow from the model
// (x1' = g1 x2 + f1, x2' = g2 x3 + f2 + d1_hat) and the given signal derivatives.
Expected transcribe(const TvcrcLawInput& in) {
  const TvcrcModel& m = kModel;
  const double g1 = m.g1(), g2 = m.g2(), g3 = m.g3();
  const double bm = m.viscous_Ns_per_m / m.mass_kg;
  // The paper's xp = -x_far (F = k_f (x_f + x_p) vs our F = k (x - x_far)).
  const double f1 = -g1 * in.far.d1, f1_d = -g1 * in.far.d2, f1_dd = -g1 * in.far.d3;
  const double x2_d = g2 * in.x3 + (-bm * in.x2 - in.x1 / m.mass_kg) + in.d1_hat;
  const double x1_d = g1 * in.x2 + f1;
  const double x1_dd = g1 * x2_d + f1_d;

  const D2 x1 = signal2(in.x1, x1_d, x1_dd);
  const D2 yd = signal2(in.yd.value, in.yd.d1, in.yd.d2);
  const D2 yd_d = signal2(in.yd.d1, in.yd.d2, in.yd.d3);
  const D2 f1s = signal2(f1, f1_d, f1_dd);
  const D2 kb = signal2(in.kb.value, in.kb.d1, in.kb.d2);
  const D2 kb_d = signal2(in.kb.d1, in.kb.d2, in.kb.d3);
  const D2 a1 = alpha1_eq24(x1, yd, yd_d, f1s, kb, kb_d);

  // Eq. (35) in first-order duals: alpha2 = (1/g2)(-f2 - kappa2 z2 - d1_hat + alpha1'
  //   - g1 xi / (kb (1 - xi^2))); d1_hat is constant here (its derivative is uncertain).
  const D1 x1v{in.x1, x1_d};
  const D1 x2v{in.x2, x2_d};
  const D1 a1v = a1.v;             // alpha1 and alpha1'
  const D1 a1_dv{a1.v.d, a1.d.d};  // alpha1' and alpha1''_c
  const D1 kbv{in.kb.value, in.kb.d1};
  const D1 ydv{in.yd.value, in.yd.d1};
  const D1 f2 = D1{} - bm * x2v - (1.0 / m.mass_kg) * x1v;
  const D1 z2 = x2v - a1v;
  const D1 xi = (x1v - ydv) / kbv;
  const D1 one = D1{1.0, 0.0};
  const D1 barrier = g1 * (xi / (kbv * (one - xi * xi)));
  const D1 a2 =
      (1.0 / g2) * (D1{} - f2 - kGains.kappa2 * z2 - D1{in.d1_hat, 0.0} + a1_dv - barrier);

  // Eq. (46): u = (1/g3)(-f3 - kappa3 z3 - d2_hat + alpha2'_c - g2 z2).
  const double f3 = -g3 * (m.area_m2 * in.x2 + m.leakage_m3_per_s_Pa * in.x3);
  const double z3 = in.x3 - a2.v;
  const double q = (1.0 / g3) * (-f3 - kGains.kappa3 * z3 - in.d2_hat + a2.d - g2 * z2.v);
  return {a1.v.v, a1.v.d, a2.v, a2.d, q};
}

TvcrcLawInput sample_state(double z1) {
  TvcrcLawInput in;
  in.yd = {2000.0, 1.5e4, -6.0e4, -3.0e5};
  in.x1 = in.yd.value + z1;
  in.x2 = 0.021;
  in.x3 = 1.2e6;
  in.far = {0.003, -0.012, 0.05, 0.2};
  in.kb = {3200.0, -150.0, 400.0, 900.0};
  in.d1_hat = 0.7;
  in.d2_hat = 2.0e6;
  return in;
}

TEST(TvcrcLaw, MatchesTheTranscribedEquationsAtGivenStates) {
  for (const double z1 : {-900.0, -35.0, 0.0, 12.0, 1500.0}) {
    const TvcrcLawInput in = sample_state(z1);
    const Expected e = transcribe(in);
    const TvcrcLawTerms t = tvcrc_law(kModel, kGains, in);
    EXPECT_NEAR(t.alpha1, e.alpha1, 1e-12 * (1.0 + std::abs(e.alpha1))) << z1;
    EXPECT_NEAR(t.alpha1_d, e.alpha1_d, 1e-10 * (1.0 + std::abs(e.alpha1_d))) << z1;
    EXPECT_NEAR(t.alpha2, e.alpha2, 1e-9 * std::abs(e.alpha2)) << z1;
    EXPECT_NEAR(t.alpha2_d_c, e.alpha2_d_c, 1e-9 * std::abs(e.alpha2_d_c)) << z1;
    EXPECT_NEAR(t.load_flow_m3ps, e.q_L, 1e-9 * std::abs(e.q_L)) << z1;
    EXPECT_FALSE(t.at_barrier);
  }
}

TEST(TvcrcLaw, WithoutDisturbanceEstimatesTheLawStillMatches) {
  TvcrcLawInput in = sample_state(40.0);
  in.d1_hat = 0.0;
  in.d2_hat = 0.0;
  const Expected e = transcribe(in);
  EXPECT_NEAR(tvcrc_law(kModel, kGains, in).load_flow_m3ps, e.q_L, 1e-9 * std::abs(e.q_L));
}

// ---- Derivative terms against central differences along a trajectory of the model with a
// constant d1 that the estimate knows exactly (d1_tilde = 0, so the certain parts are exact).
struct Trajectory3 {
  double x1, x2;
};

TEST(TvcrcLaw, DerivativeTermsMatchCentralDifferencesAlongAModelTrajectory) {
  const double d1 = 0.9;
  const double w = 2.0 * std::numbers::pi;
  const BarrierBound bound;
  auto yd_at = [&](double t) {
    return Derivatives{3000.0 * std::sin(w * t), 3000.0 * w * std::cos(w * t),
                       -3000.0 * w * w * std::sin(w * t), -3000.0 * w * w * w * std::cos(w * t)};
  };
  const double wf = std::numbers::pi;
  auto far_at = [&](double t) {
    return Derivatives{0.006 * std::sin(wf * t), 0.006 * wf * std::cos(wf * t),
                       -0.006 * wf * wf * std::sin(wf * t),
                       -0.006 * wf * wf * wf * std::cos(wf * t)};
  };
  // x3 is an arbitrary smooth input (the law's derivatives only need x1' and x2').
  auto x3_at = [&](double t) { return 1.6e6 * std::sin(w * t + 0.3) + 2.0e5; };
  auto rate = [&](double t, Trajectory3 s) {
    const double f1 = -kModel.g1() * far_at(t).d1;
    const double f2 = -(kModel.viscous_Ns_per_m * s.x2 + s.x1) / kModel.mass_kg;
    return Trajectory3{kModel.g1() * s.x2 + f1, kModel.g2() * x3_at(t) + f2 + d1};
  };
  auto terms_at = [&](double t, Trajectory3 s) {
    const Derivatives yd = yd_at(t);
    return tvcrc_law(kModel, kGains,
                     {s.x1, s.x2, x3_at(t), yd, far_at(t), bound.at(t, yd), d1, 0.0});
  };
  const double h = 1e-6;
  Trajectory3 s{150.0, 0.01};
  double t = 0.0;
  std::vector<TvcrcLawTerms> series;
  std::vector<double> times;
  for (int k = 0; k <= 400000; ++k) {  // 0.4 s in steps of h, RK4
    series.push_back(terms_at(t, s));
    times.push_back(t);
    const Trajectory3 k1 = rate(t, s);
    const Trajectory3 k2 = rate(t + h / 2, {s.x1 + h / 2 * k1.x1, s.x2 + h / 2 * k1.x2});
    const Trajectory3 k3 = rate(t + h / 2, {s.x1 + h / 2 * k2.x1, s.x2 + h / 2 * k2.x2});
    const Trajectory3 k4 = rate(t + h, {s.x1 + h * k3.x1, s.x2 + h * k3.x2});
    s.x1 += h / 6 * (k1.x1 + 2 * k2.x1 + 2 * k3.x1 + k4.x1);
    s.x2 += h / 6 * (k1.x2 + 2 * k2.x2 + 2 * k3.x2 + k4.x2);
    t += h;
  }
  int checked = 0;
  for (std::size_t k = 1000; k + 1000 < series.size(); k += 37000) {  // +/- 20 us spans
    const auto& a = series[k - 20];
    const auto& b = series[k + 20];
    const double span = times[k + 20] - times[k - 20];
    const auto& c = series[k];
    const double a1_d = (b.alpha1 - a.alpha1) / span;
    const double a1_dd = (b.alpha1_d - a.alpha1_d) / span;
    const double a2_d = (b.alpha2 - a.alpha2) / span;
    EXPECT_NEAR(c.alpha1_d, a1_d, 1e-5 * (std::abs(a1_d) + 1e-3)) << times[k];
    EXPECT_NEAR(c.alpha1_dd_c, a1_dd, 1e-5 * (std::abs(a1_dd) + 1e-1)) << times[k];
    EXPECT_NEAR(c.alpha2_d_c, a2_d, 1e-5 * (std::abs(a2_d) + 1e3)) << times[k];
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

TEST(BarrierBound, DerivativesMatchCentralDifferencesAndStayAboveTheFloor) {
  const BarrierBound b{3000.0, 300.0, 1.0, 1000.0};
  const double w = 2.0 * std::numbers::pi;
  auto yd = [&](double t) {
    return Derivatives{3000.0 * std::sin(w * t), 3000.0 * w * std::cos(w * t),
                       -3000.0 * w * w * std::sin(w * t), -3000.0 * w * w * w * std::cos(w * t)};
  };
  const double h = 1e-5;
  for (double t = 0.05; t < 7.0; t += 0.37) {
    const Derivatives k = b.at(t, yd(t));
    const Derivatives lo = b.at(t - h, yd(t - h));
    const Derivatives hi = b.at(t + h, yd(t + h));
    EXPECT_GE(k.value, b.floor_N());
    EXPECT_NEAR(k.d1, (hi.value - lo.value) / (2 * h), 1e-6 * (std::abs(k.d1) + 1.0)) << t;
    EXPECT_NEAR(k.d2, (hi.d1 - lo.d1) / (2 * h), 1e-6 * (std::abs(k.d2) + 10.0)) << t;
    EXPECT_NEAR(k.d3, (hi.d2 - lo.d2) / (2 * h), 1e-6 * (std::abs(k.d3) + 100.0)) << t;
  }
  // At y_d = 0 and t = 0 the bound is k_c(0) = 3300 N; far out it grows like |y_d|.
  EXPECT_DOUBLE_EQ(b.at(0.0, {}).value, 3300.0);
  EXPECT_NEAR(b.at(0.0, {1e6, 0, 0, 0}).value / (3300.0 * 1000.0), 1.0, 1e-6);
}

// ---- DOs: x' = m(t) + d with d constant; the estimate error must decay as exp(-t / lambda).
void expect_decay_with_time_constant(double lambda, double dt) {
  DisturbanceObserver o(lambda);
  const double d = 3.7;
  auto m = [](double t) { return 2.0 * std::sin(5.0 * t) + 0.5; };
  auto x = [&](double t) { return -0.4 * std::cos(5.0 * t) + 0.5 * t + d * t + 1.0; };
  o.reset(x(0.0));
  EXPECT_DOUBLE_EQ(o.estimate(o.xi(), x(0.0)), 0.0);  // starts at d_hat = 0
  double t = 0.0;
  for (int k = 1; t < 4.0 * lambda; ++k) {
    const double t1 = static_cast<double>(k) * dt;
    const double xi = o.peek(x(t), m(t), x(t1), m(t1), dt);
    o.commit(xi);
    t = t1;
    const double error = o.estimate(xi, x(t)) - d;
    const double promised = -d * std::exp(-t / lambda);
    // Ramp-invariant integration is exact for ramps; m and x curve, so allow a small slack.
    EXPECT_NEAR(error, promised, 0.01 * d) << "lambda " << lambda << " t " << t;
  }
}

TEST(TvcrcObserver, ConvergesToAConstantDisturbanceWithTimeConstantLambda) {
  expect_decay_with_time_constant(0.05, 1e-3);   // paper sec. 4.3's lambda1
  expect_decay_with_time_constant(0.025, 1e-3);  // paper sec. 4.3's lambda2
  expect_decay_with_time_constant(1.0 / 700.0, 1e-4);
  expect_decay_with_time_constant(1e-3, 1e-3);  // lambda = T: stable, unlike forward Euler
}

// ---- The controller in closed loop on the nominal model with constant d1, d2 injected: both
// estimates must converge at the promised rates, the force track, |z1| stay below k_b.
TvcrcConfig nominal_config(bool observers) {
  TvcrcConfig c;
  c.lambda1_s = 0.05;
  c.lambda2_s = 0.025;
  c.disturbance_observers = observers;
  c.valve.kv = 38.0 / 60000.0 / (10.0 * std::sqrt(3.5e6));
  c.valve.supply_Pa = 8e6;
  c.valve.return_Pa = 1e5;
  return c;
}

struct NominalPlant {
  TvcrcModel m;
  double x1 = 0.0, x2 = 0.0, x3 = 0.0;
  double d1 = 0.0, d2 = 0.0;  // m/s^2, Pa/s
  // Euler substeps of the model of eq. (5) with the valve law delivering Q_L.
  void advance(double q, double dt, int substeps) {
    const double h = dt / substeps;
    for (int i = 0; i < substeps; ++i) {
      const double x1_d = m.g1() * x2;
      const double x2_d = m.g2() * x3 - (m.viscous_Ns_per_m * x2 + x1) / m.mass_kg + d1;
      const double x3_d = m.g3() * (q - m.area_m2 * x2 - m.leakage_m3_per_s_Pa * x3) + d2;
      x1 += h * x1_d;
      x2 += h * x2_d;
      x3 += h * x3_d;
    }
  }
};

struct ClosedLoopResult {
  double max_error_N = 0.0;
  double max_z1_over_kb = 0.0;
  double d1_error_at_3lambda = 0.0, d2_error_at_3lambda = 0.0;
  bool violated = false;
  bool finite = true;
};

ClosedLoopResult run_nominal(bool observers, double d1, double d2, double seconds) {
  const TvcrcConfig c = nominal_config(observers);
  Tvcrc ctl(c);
  NominalPlant p{c.model};
  p.d1 = d1;
  p.d2 = d2;
  testing::Loop loop;
  const double w = 2.0 * std::numbers::pi;
  ClosedLoopResult res;
  ctl.reset(loop.y);
  while (loop.t_s < seconds) {
    const double t = loop.t_s;
    loop.y.force_N = p.x1;
    loop.y.velocity_mps = p.x2;
    loop.y.pressure_a_Pa = 4.05e6 + p.x3 / 2;
    loop.y.pressure_b_Pa = 4.05e6 - p.x3 / 2;
    // A sine whose start is smoothed by 1 - exp(-t/0.1)^2 would complicate the analytic
    // derivatives; a sine from zero with a zero initial error is enough here.
    loop.r.target = {3000.0 * std::sin(w * t), 3000.0 * w * std::cos(w * t),
                     -3000.0 * w * w * std::sin(w * t), -3000.0 * w * w * w * std::cos(w * t)};
    if (loop.step(ctl) != StepStatus::ok || !std::isfinite(loop.out.valve_V)) {
      res.finite = false;
      break;
    }
    res.max_z1_over_kb =
        std::max(res.max_z1_over_kb, std::abs(testing::internal(ctl, "z1_over_kb")));
    if (t > 0.5)
      res.max_error_N = std::max(res.max_error_N, std::abs(testing::internal(ctl, "z1_N")));
    if (std::abs(t - 3.0 * c.lambda1_s) < 0.5e-3) res.d1_error_at_3lambda = ctl.d1_hat() - d1;
    if (std::abs(t - 3.0 * c.lambda2_s) < 0.5e-3) res.d2_error_at_3lambda = ctl.d2_hat() - d2;
    p.advance(c.valve.load_flow(loop.out.valve_V, p.x3), loop.dt_s, 20);
  }
  res.violated = ctl.constraint_violated();
  return res;
}

TEST(Tvcrc, ObserversConvergeOnTheNominalModelAtTheirPromisedRate) {
  const double d1 = 800.0 / 500.0, d2 = 5e7;
  const ClosedLoopResult r = run_nominal(true, d1, d2, 2.0);
  ASSERT_TRUE(r.finite);
  // exp(-3) = 5 %; the loop samples at 1 ms and the plant's x2 changes within a period, so
  // allow up to 8 % of the step.
  EXPECT_LT(std::abs(r.d1_error_at_3lambda), 0.08 * d1);
  EXPECT_GT(std::abs(r.d1_error_at_3lambda), 0.02 * d1);  // not faster than promised either
  EXPECT_LT(std::abs(r.d2_error_at_3lambda), 0.08 * d2);
  EXPECT_GT(std::abs(r.d2_error_at_3lambda), 0.02 * d2);
}

TEST(Tvcrc, KeepsErrorInsideTimeVaryingBoundAndObserversReduceIt) {
  const double d1 = 800.0 / 500.0, d2 = 5e7;
  const ClosedLoopResult with = run_nominal(true, d1, d2, 3.0);
  const ClosedLoopResult without = run_nominal(false, d1, d2, 3.0);
  ASSERT_TRUE(with.finite && without.finite);
  EXPECT_FALSE(with.violated);
  EXPECT_FALSE(without.violated);
  EXPECT_LT(with.max_z1_over_kb, 1.0);
  // Without DOs a constant d1 leaves z1 ~ d1 / (g1/kb^2 + kappa1 kappa2 / g1), tens of N.
  EXPECT_GT(without.max_error_N, 10.0);
  EXPECT_LT(with.max_error_N, 0.2 * without.max_error_N);
}

// ---- Barrier and input handling.
TEST(TvcrcLaw, StaysFiniteAtAndBeyondTheBarrier) {
  for (const double ratio : {-3.0, -1.0, -0.995, 0.99, 1.0, 1.0 + 1e-12, 5.0}) {
    TvcrcLawInput in = sample_state(0.0);
    in.x1 = in.yd.value + ratio * in.kb.value;
    const TvcrcLawTerms t = tvcrc_law(kModel, kGains, in);
    EXPECT_TRUE(std::isfinite(t.load_flow_m3ps)) << ratio;
    EXPECT_TRUE(std::isfinite(t.alpha2_d_c)) << ratio;
    EXPECT_EQ(t.at_barrier, std::abs(ratio) >= 1.0) << ratio;
  }
}

TEST(Tvcrc, LatchesTheConstraintViolationUntilReset) {
  Tvcrc ctl(nominal_config(true));
  testing::Loop loop;
  loop.y.pressure_a_Pa = loop.y.pressure_b_Pa = 4e6;
  ctl.reset(loop.y);
  loop.y.force_N = 5000.0;  // z1 = 5000 N > k_b(0) = 3300 N
  ASSERT_EQ(loop.step(ctl), StepStatus::ok);
  EXPECT_TRUE(std::isfinite(loop.out.valve_V));
  EXPECT_LE(std::abs(loop.out.valve_V), 10.0);
  EXPECT_TRUE(ctl.constraint_violated());
  loop.y.force_N = 0.0;
  ASSERT_EQ(loop.step(ctl), StepStatus::ok);
  EXPECT_TRUE(ctl.constraint_violated());
  EXPECT_EQ(testing::internal(ctl, "constraint_violated"), 1.0);
  ctl.reset(loop.y);
  ASSERT_EQ(loop.step(ctl), StepStatus::ok);
  EXPECT_FALSE(ctl.constraint_violated());
}

TEST(Tvcrc, RefusesInvalidPressureAndKeepsItsObserverState) {
  Tvcrc ctl(nominal_config(true));
  testing::Loop loop;
  loop.y.pressure_a_Pa = loop.y.pressure_b_Pa = 4e6;
  ctl.reset(loop.y);
  loop.y.force_N = 20.0;
  ASSERT_EQ(loop.step(ctl), StepStatus::ok);
  const double d2 = ctl.d2_hat();
  loop.y.mark(Signal::pressure_b, Fault::below_range);
  EXPECT_EQ(loop.step(ctl), StepStatus::error);
  loop.y.mark(Signal::pressure_b, Fault::none);
  loop.y.pressure_a_Pa = std::nan("");
  EXPECT_EQ(loop.step(ctl), StepStatus::error);
  EXPECT_EQ(ctl.d2_hat(), d2);
}

// ---- YAML.
constexpr const char* kYaml =
    "controller:\n"
    "  type: tvcrc\n"
    "  kappa1: 190\n"
    "  lambda2: 0.025\n"
    "  disturbance_observers: false\n"
    "  model: {area_m2: 1.88e-3, total_volume_m3: 0.38e-3, bulk_modulus_Pa: 6.9e8,\n"
    "          mass_kg: 500, viscous_Ns_per_m: 7500, sensor_stiffness_N_per_m: 5e5}\n"
    "  valve: {rated_flow_L_per_min: 38, rated_drop_Pa: 7e6, supply_Pa: 8e6}\n"
    "  barrier: {kc_N: 2000, kc_ripple_N: 100}\n";

using testing::build;
using testing::Built;

TEST(TvcrcConfig, FactoryBuildsItFromYaml) {
  const Built b = build(kYaml);
  ASSERT_NE(b.controller, nullptr) << config::report(*b.doc.context);
  ASSERT_EQ(b.controller->type(), "tvcrc");
  const auto& c = dynamic_cast<const Tvcrc&>(*b.controller).config();
  EXPECT_EQ(c.gains.kappa1, 190.0);
  EXPECT_EQ(c.gains.kappa2, 100.0);  // paper default
  EXPECT_EQ(c.lambda2_s, 0.025);
  EXPECT_FALSE(c.disturbance_observers);
  EXPECT_EQ(c.model.sensor_stiffness_N_per_m, 5e5);
  EXPECT_EQ(c.barrier.kc_N, 2000.0);
  EXPECT_EQ(c.barrier.kc_ripple_radps, 1.0);
  EXPECT_EQ(c.output_limit_V, 10.0);
}

TEST(TvcrcConfig, RejectsANegativeGainAtItsPosition) {
  std::string yaml = kYaml;
  yaml.replace(yaml.find("kappa1: 190"), 11, "kappa1: -19");
  const Built b = build(yaml);
  EXPECT_EQ(b.controller, nullptr);
  ASSERT_EQ(b.doc.context->errors.size(), 1U) << config::report(*b.doc.context);
  EXPECT_EQ(b.doc.context->errors.front().where, "test.yaml:3:11");
  EXPECT_EQ(b.doc.context->errors.front().key, "controller.kappa1");
}

TEST(TvcrcConfig, RejectsARippleThatWouldMakeTheBoundNonPositive) {
  std::string yaml = kYaml;
  yaml.replace(yaml.find("kc_ripple_N: 100"), 16, "kc_ripple_N: 2500");
  const Built b = build(yaml);
  EXPECT_EQ(b.controller, nullptr);
  ASSERT_EQ(b.doc.context->errors.size(), 1U) << config::report(*b.doc.context);
  EXPECT_EQ(b.doc.context->errors.front().key, "controller.barrier.kc_ripple_N");
}

TEST(TvcrcConfig, RejectsAMissingModelAndAPositionChannel) {
  std::string yaml = kYaml;
  yaml.erase(yaml.find("  model:"), yaml.find("  valve:") - yaml.find("  model:"));
  EXPECT_EQ(build(yaml).controller, nullptr);
  ChannelContext position;
  position.controlled = ControlledVariable::position;
  const Built b = build(kYaml, position);
  EXPECT_EQ(b.controller, nullptr);
  EXPECT_NE(config::report(*b.doc.context).find("force controller"), std::string::npos);
}

}  // namespace
}  // namespace rig::control
