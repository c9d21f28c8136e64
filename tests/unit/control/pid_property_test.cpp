// Seeded random property test (ruckig style): random gains, references and measurements with
// NaN/inf dropouts and invalid flags never yield a non-finite or out-of-limit command when step()
// returns ok, and a step whose inputs are all finite and valid always succeeds. The case count
// comes from RIG_PROPERTY_CASES (CI can run millions), the seed from RIG_PROPERTY_SEED.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

#include "control/pid.hpp"
#include "unit/control/loop_fixture.hpp"

namespace rig::control {
namespace {

unsigned long env_or(const char* name, unsigned long fallback) {
  const char* v = std::getenv(name);
  return v ? std::stoul(v) : fallback;
}

TEST(PidProperty, RandomInputsNeverYieldNonFiniteOrOutOfLimitCommand) {
  const auto cases = env_or("RIG_PROPERTY_CASES", 300);
  const auto seed = env_or("RIG_PROPERTY_SEED", 20240611);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  const auto maybe = [&](double gain, double p_zero) { return unit(rng) < p_zero ? 0.0 : gain; };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();

  for (unsigned long c = 0; c < cases; ++c) {
    SCOPED_TRACE("case " + std::to_string(c) + " seed " + std::to_string(seed));
    PidGains g;
    g.kp = maybe(log_uniform(1e-6, 1.0), 0.2);
    g.ki = maybe(log_uniform(1e-6, 10.0), 0.3);
    g.kd = maybe(log_uniform(1e-8, 1e-2), 0.5);
    g.derivative_filter_Hz = log_uniform(1.0, 500.0);
    g.anti_windup_gain = maybe(log_uniform(1.0, 1000.0), 0.2);
    g.output_limit_V = log_uniform(0.1, 10.0);
    g.integrator_limit_V = log_uniform(0.1, 1e3);
    g.kff = maybe(log_uniform(1e-8, 1e-3), 0.5) * (unit(rng) < 0.5 ? -1.0 : 1.0);
    g.velocity_ff = maybe(log_uniform(0.1, 100.0), 0.5) * (unit(rng) < 0.5 ? -1.0 : 1.0);
    g.delta_p_gain = maybe(log_uniform(1e-9, 1e-5), 0.5);
    g.delta_p_highpass_Hz = maybe(log_uniform(0.1, 100.0), 0.5);
    const auto controlled =
        unit(rng) < 0.5 ? ControlledVariable::force : ControlledVariable::position;
    Pid pid(g, controlled);

    testing::Loop loop;
    const double scale = controlled == ControlledVariable::force ? 1e5 : 0.1;
    const auto signal = [&] { return scale * (2.0 * unit(rng) - 1.0); };
    const auto dropout = [&](double v) {
      const double u = unit(rng);
      return u < 0.01 ? nan : u < 0.015 ? (unit(rng) < 0.5 ? inf : -inf) : v;
    };
    pid.reset(loop.y);
    for (int k = 0; k < 400; ++k) {
      loop.y = ChannelSample{};
      loop.y.force_N = dropout(signal());
      loop.y.position_m = dropout(signal());
      loop.y.pressure_a_Pa = dropout(2e7 * unit(rng));
      loop.y.pressure_b_Pa = dropout(2e7 * unit(rng));
      if (unit(rng) < 0.01) loop.y.mark(Signal::force, Fault::stale);
      if (unit(rng) < 0.01) loop.y.mark(Signal::pressure_a, Fault::saturated);
      loop.r.target = {dropout(signal()), dropout(100.0 * signal()), 0.0, 0.0};
      loop.r.far_end = {0.0, dropout(2.0 * unit(rng) - 1.0), 0.0, 0.0};
      if (unit(rng) < 0.002) pid.reset(loop.y);

      const double used[] = {loop.y.force_N,
                             loop.y.position_m,
                             loop.r.target.value,
                             g.kff != 0.0 ? loop.r.target.d1 : 0.0,
                             g.velocity_ff != 0.0 ? loop.r.far_end.d1 : 0.0,
                             g.delta_p_gain != 0.0 ? loop.y.pressure_a_Pa : 0.0,
                             g.delta_p_gain != 0.0 ? loop.y.pressure_b_Pa : 0.0};
      bool clean =
          std::all_of(std::begin(used), std::end(used), [](double v) { return std::isfinite(v); });
      clean = clean && loop.y.valid(Signal::force) &&
              (g.delta_p_gain == 0.0 || loop.y.valid(Signal::pressure_a));

      loop.out.valve_V = nan;
      const StepStatus s = loop.step(pid);
      if (clean) {
        ASSERT_EQ(s, StepStatus::ok) << "step " << k;
      }
      if (s == StepStatus::ok) {
        ASSERT_TRUE(std::isfinite(loop.out.valve_V)) << "step " << k;
        ASSERT_LE(std::abs(loop.out.valve_V), g.output_limit_V) << "step " << k;
        ASSERT_LE(std::abs(pid.integrator_V()), g.integrator_limit_V) << "step " << k;
      }
    }
  }
}

}  // namespace
}  // namespace rig::control
