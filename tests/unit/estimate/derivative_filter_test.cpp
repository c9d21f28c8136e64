// The filter is checked against a transfer function computed here from scratch: the ZOH
// discretisation comes from a Taylor-series exponential of the augmented matrix [A B; 0 0], not
// from the closed form the implementation uses.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include "rig/estimate.hpp"

namespace {

using rig::estimate::DerivativeFilter;
using rig::estimate::FilterConfig;
using Complex = std::complex<double>;
using Mat3 = std::array<std::array<double, 3>, 3>;

constexpr double kPi = std::numbers::pi;
constexpr double kDt = 1e-3;

Mat3 multiply(const Mat3& a, const Mat3& b) {
  Mat3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

// exp(M) by scaling and squaring of a 20-term Taylor series.
Mat3 expm(Mat3 m) {
  int squarings = 0;
  double norm = 0.0;
  for (const auto& row : m)
    for (double v : row) norm = std::max(norm, std::abs(v));
  while (norm > 0.1) {
    norm /= 2.0;
    ++squarings;
    for (auto& row : m)
      for (double& v : row) v /= 2.0;
  }
  Mat3 result{};
  Mat3 term{};
  for (int i = 0; i < 3; ++i) result[i][i] = term[i][i] = 1.0;
  for (int n = 1; n < 20; ++n) {
    term = multiply(term, m);
    for (auto& row : term)
      for (double& v : row) v /= n;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) result[i][j] += term[i][j];
  }
  for (int s = 0; s < squarings; ++s) result = multiply(result, result);
  return result;
}

struct Response {
  Complex value;
  Complex derivative;
};

// Discrete response from x_k to the ZOH state after update(x_k), i.e. s_{k+1}:
// S(z) z = Phi S(z) + Gamma X(z)  =>  s_{k+1} = z (zI - Phi)^-1 Gamma x, at any complex z.
Response zoh_response(const FilterConfig& cfg, Complex z) {
  const double w = 2.0 * kPi * cfg.cutoff_Hz;
  Mat3 aug{};
  aug[0][1] = kDt;
  aug[1][0] = -w * w * kDt;
  aug[1][1] = -2.0 * cfg.damping * w * kDt;
  aug[1][2] = w * w * kDt;
  const Mat3 e = expm(aug);
  const Complex m11 = z - e[0][0], m12 = -e[0][1], m21 = -e[1][0], m22 = z - e[1][1];
  const Complex det = m11 * m22 - m12 * m21;
  const Complex s1 = (m22 * e[0][2] - m12 * e[1][2]) / det;
  const Complex s2 = (-m21 * e[0][2] + m11 * e[1][2]) / det;
  return {z * s1, z * s2};
}

// The filter documents that its velocity output is the ZOH state divided by the staircase ramp
// gain g, so that a ramp's velocity is exact. Here g comes from the ramp's final value,
// V = c T H_v'(1) (H_v(1) = 0), with H_v'(1) by a one-sided difference.
Response discrete_response(const FilterConfig& cfg, double f_Hz) {
  const double eps = 1e-7;
  const double g = kDt * zoh_response(cfg, 1.0 + eps).derivative.real() / eps;
  Response r = zoh_response(cfg, std::polar(1.0, 2.0 * kPi * f_Hz * kDt));
  r.derivative /= g;
  return r;
}

// Amplitude and phase of the steady-state response to sin(2 pi f t), fitted by least squares
// over the last whole periods of a long run.
struct Fit {
  Complex value;
  Complex derivative;
};

Fit measure(const FilterConfig& cfg, double f_Hz) {
  DerivativeFilter filter;
  filter.configure(cfg, kDt);
  filter.reset(0.0);
  const int settle = 5000;
  const int window = static_cast<int>(std::round(10.0 / (f_Hz * kDt)));
  double ss = 0, sc = 0, cc = 0, xs = 0, xc = 0, vs = 0, vc = 0;
  for (int k = 0; k < settle + window; ++k) {
    const double phase = 2.0 * kPi * f_Hz * k * kDt;
    filter.update(std::sin(phase));
    if (k < settle) continue;
    const double s = std::sin(phase), c = std::cos(phase);
    ss += s * s;
    sc += s * c;
    cc += c * c;
    xs += filter.value() * s;
    xc += filter.value() * c;
    vs += filter.derivative() * s;
    vc += filter.derivative() * c;
  }
  // y = a sin + b cos = Im((a + j b) e^{j phase}): the phasor is a + j b.
  const double det = ss * cc - sc * sc;
  auto phasor = [&](double ys, double yc) {
    return Complex((ys * cc - yc * sc) / det, (yc * ss - ys * sc) / det);
  };
  return {phasor(xs, xc), phasor(vs, vc)};
}

TEST(DerivativeFilter, SineResponseMatchesIndependentlyComputedTransferFunction) {
  for (const double zeta : {0.5, 1.0, 2.0}) {
    const FilterConfig cfg{30.0, zeta};
    for (const double f : {1.0, 10.0, 45.0}) {
      const Response expected = discrete_response(cfg, f);
      const Fit got = measure(cfg, f);
      EXPECT_NEAR(std::abs(got.value - expected.value), 0.0, 1e-6 * std::abs(expected.value))
          << "zeta " << zeta << " f " << f;
      EXPECT_NEAR(std::abs(got.derivative - expected.derivative), 0.0,
                  1e-5 * std::abs(expected.derivative))
          << "zeta " << zeta << " f " << f;
    }
  }
}

TEST(DerivativeFilter, LagAtOneAndTenHertzIsThatOfTheContinuousCriticallyDampedFilter) {
  // Continuous H = 1/(1 + jW/w)^2; the discrete filter may differ by about half a sample.
  const FilterConfig cfg{30.0, 1.0};
  for (const double f : {1.0, 10.0}) {
    const Fit got = measure(cfg, f);
    const Complex h = 1.0 / std::pow(Complex(1.0, f / cfg.cutoff_Hz), 2);
    const double half_sample_rad = kPi * f * kDt;
    EXPECT_NEAR(std::arg(got.value), std::arg(h), half_sample_rad * 1.05);
    EXPECT_NEAR(std::abs(got.value), std::abs(h), 1e-3);
    // The derivative of sin(W t) is W cos(W t): phasor j W, so the estimate is j W H.
    const Complex dh = Complex(0.0, 2.0 * kPi * f) * h;
    EXPECT_NEAR(std::abs(got.derivative) / std::abs(dh), 1.0, 1e-3);
    EXPECT_NEAR(std::arg(got.derivative / dh), 0.0, half_sample_rad * 1.05);
  }
}

TEST(DerivativeFilter, VelocityOfARampConvergesToItsSlope) {
  DerivativeFilter filter;
  filter.configure({30.0, 1.0}, kDt);
  filter.reset(0.02);
  const double slope = 0.013;  // m/s
  for (int k = 1; k <= 500; ++k) filter.update(0.02 + slope * k * kDt);
  EXPECT_NEAR(filter.derivative(), slope, 1e-9);
  // A type-1 (in velocity) filter: position lags a ramp by slope * 2 zeta / w (+ the half sample
  // lead of the hold).
  const double lag = slope * (2.0 / (2.0 * kPi * 30.0) - 0.5 * kDt);
  EXPECT_NEAR(filter.value(), 0.02 + slope * 500 * kDt - lag, 1e-7);
}

TEST(DerivativeFilter, DcGainIsExactlyOne) {
  for (const double zeta : {0.3, 1.0, 5.0}) {
    DerivativeFilter filter;
    filter.configure({30.0, zeta}, kDt);
    filter.reset(0.0);
    for (int k = 0; k < 20000; ++k) filter.update(3.7);
    EXPECT_NEAR(filter.value(), 3.7, 1e-12) << zeta;
    EXPECT_NEAR(filter.derivative(), 0.0, 1e-9) << zeta;
  }
}

TEST(DerivativeFilter, StaysStableWithCutoffJustBelowNyquist) {
  for (const double zeta : {0.3, 1.0}) {
    DerivativeFilter filter;
    filter.configure({499.0, zeta}, kDt);
    filter.reset(0.0);
    double peak = 0.0;
    for (int k = 0; k < 2000; ++k) {
      filter.update(k % 2 == 0 ? 1.0 : -1.0);  // the worst input: a Nyquist-rate square wave
      peak = std::max(peak, std::abs(filter.value()));
      ASSERT_TRUE(std::isfinite(filter.derivative()));
    }
    EXPECT_LT(peak, 10.0);
    for (int k = 0; k < 2000; ++k) filter.update(1.0);
    EXPECT_NEAR(filter.value(), 1.0, 1e-9) << zeta;
  }
}

TEST(DerivativeFilter, RejectsCutoffAtOrAboveNyquistAndNonPositiveSettings) {
  DerivativeFilter filter;
  EXPECT_THROW(filter.configure({500.0, 1.0}, kDt), std::invalid_argument);
  EXPECT_THROW(filter.configure({0.0, 1.0}, kDt), std::invalid_argument);
  EXPECT_THROW(filter.configure({30.0, 0.0}, kDt), std::invalid_argument);
  EXPECT_THROW(filter.configure({30.0, 1.0}, 0.0), std::invalid_argument);
}

TEST(DerivativeFilter, ResetStartsAtRestOnTheGivenValue) {
  DerivativeFilter filter;
  filter.configure({30.0, 1.0}, kDt);
  filter.reset(0.5);
  filter.update(0.5);
  EXPECT_DOUBLE_EQ(filter.value(), 0.5);
  EXPECT_DOUBLE_EQ(filter.derivative(), 0.0);
}

}  // namespace
