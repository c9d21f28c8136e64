// Step figures against closed-form responses.
#include "telemetry/step_response.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace rig::telemetry {
namespace {

struct Record {
  std::vector<double> t, r, y;
};

// A step of `height` from 100 at t = 0.1 s, measured through `response(tau)`, tau = t - 0.1.
template <class F>
Record step_record(double height, F response) {
  Record rec;
  for (int k = 0; k <= 20000; ++k) {
    const double t = k * 1e-4;
    const double tau = t - 0.1;
    rec.t.push_back(t);
    rec.r.push_back(tau < 0 ? 100.0 : 100.0 + height);
    rec.y.push_back(tau < 0 ? 100.0 : 100.0 + height * response(tau));
  }
  return rec;
}

TEST(StepResponse, FirstOrderRiseTimeIsTauTimesLn9WithoutOvershoot) {
  const double tau = 0.02;
  const auto rec = step_record(3000.0, [&](double x) { return 1.0 - std::exp(-x / tau); });
  const auto s = analyse_step(rec.t, rec.r, rec.y);
  ASSERT_TRUE(s.valid);
  EXPECT_NEAR(s.step_start_s, 0.1, 1e-9);
  EXPECT_NEAR(s.rise_s, tau * std::log(9.0), 2e-4);
  EXPECT_DOUBLE_EQ(s.overshoot_pct, 0.0);
  // Within 2 % after tau ln 50.
  EXPECT_NEAR(s.settling_s, tau * std::log(50.0), 2e-4);
}

TEST(StepResponse, SecondOrderOvershootMatchesTheDampingFormula) {
  const double zeta = 0.4;
  const double wn = 200.0;
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  const auto rec = step_record(-2000.0, [&](double x) {
    return 1.0 - std::exp(-zeta * wn * x) *
                     (std::cos(wd * x) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * x));
  });
  const auto s = analyse_step(rec.t, rec.r, rec.y);
  ASSERT_TRUE(s.valid);
  const double expected = 100.0 * std::exp(-std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta));
  EXPECT_NEAR(s.overshoot_pct, expected, 0.05);  // a downward step works the same way
  EXPECT_NEAR(s.final_error, 0.0, 1e-3);
}

TEST(StepResponse, PulseIsAnalysedUpToWhereTheReferenceLeavesItsTop) {
  const double tau = 0.02;
  auto rec = step_record(3000.0, [&](double x) { return 1.0 - std::exp(-x / tau); });
  for (std::size_t i = 0; i < rec.t.size(); ++i) {
    if (rec.t[i] > 1.5) {
      rec.r[i] = 100.0;  // back down: the fall must not count as overshoot or settling
      rec.y[i] = 100.0 - 500.0;
    }
  }
  const auto s = analyse_step(rec.t, rec.r, rec.y);
  ASSERT_TRUE(s.valid);
  EXPECT_NEAR(s.rise_s, tau * std::log(9.0), 2e-4);
  EXPECT_DOUBLE_EQ(s.overshoot_pct, 0.0);
  EXPECT_NEAR(s.settling_s, tau * std::log(50.0), 2e-4);
}

TEST(StepResponse, NoStepNoFigures) {
  const auto rec = step_record(0.0, [](double) { return 0.0; });
  EXPECT_FALSE(analyse_step(rec.t, rec.r, rec.y).valid);
}

TEST(StepResponse, SteadyStateErrorIsReported) {
  const auto rec = step_record(1000.0, [](double x) { return 0.95 * (1.0 - std::exp(-x / 0.01)); });
  const auto s = analyse_step(rec.t, rec.r, rec.y);
  ASSERT_TRUE(s.valid);
  EXPECT_NEAR(s.final_error, 50.0, 0.01);
}

}  // namespace
}  // namespace rig::telemetry
