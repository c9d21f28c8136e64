// The device model's arithmetic: comedi-style calibration polynomials and the nominal
// converter, against hand evaluation.
#include <gtest/gtest.h>

#include <cmath>

#include "rig/hal/daq.hpp"
#include "rig/hal/scaling.hpp"

namespace rig::hal::daq {
namespace {

TEST(CalibrationPolynomial, EvaluatesAboutItsExpansionOrigin) {
  // y = 0.5 - 3e-4 (x - 32768) + 2e-10 (x - 32768)^2 + 1e-15 (x - 32768)^3
  Polynomial p;
  p.order = 3;
  p.origin = 32768.0;
  p.c = {0.5, -3e-4, 2e-10, 1e-15};
  const double x = 40000.0;
  const double dx = x - 32768.0;  // 7232
  const double expected = 0.5 - 3e-4 * dx + 2e-10 * dx * dx + 1e-15 * dx * dx * dx;
  EXPECT_NEAR(evaluate(p, x), expected, 1e-12);
}

TEST(CalibrationPolynomial, IgnoresCoefficientsAboveItsOrder) {
  Polynomial p;
  p.order = 1;
  p.c = {1.0, 2.0, 100.0, 100.0};
  EXPECT_DOUBLE_EQ(evaluate(p, 3.0), 7.0);
}

TEST(NominalConverter, MatchesComediToPhysAtBothEndsAndItsInverse) {
  const Range r{-10.0, 10.0, RangeUnit::volt};
  const auto to = nominal_to_physical(r, 65535);
  EXPECT_DOUBLE_EQ(evaluate(to, 0.0), -10.0);
  EXPECT_DOUBLE_EQ(evaluate(to, 65535.0), 10.0);
  EXPECT_NEAR(evaluate(to, 32768.0), 20.0 * 32768.0 / 65535.0 - 10.0, 1e-12);
  const auto from = nominal_from_physical(r, 65535);
  for (double v : {-10.0, -3.3, 0.0, 7.25, 10.0}) {
    EXPECT_NEAR(evaluate(to, evaluate(from, v)), v, 1e-12);
  }
}

TEST(VoltsToSi, NonFiniteVoltsAreANonFiniteFaultNotAValue) {
  InputScaling s;
  s.gain = 2.0;
  const auto r = volts_to_si(std::nan(""), false, s);
  EXPECT_EQ(r.fault, Fault::non_finite);
  const auto ok = volts_to_si(1.5, false, s);
  EXPECT_DOUBLE_EQ(ok.si, 3.0);
  EXPECT_EQ(ok.fault, Fault::none);
  EXPECT_EQ(volts_to_si(1.5, true, s).fault, Fault::saturated);
}

}  // namespace
}  // namespace rig::hal::daq
