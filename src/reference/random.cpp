#include "reference/random.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>

#include "reference/constant.hpp"

namespace rig::reference {

namespace {

constexpr std::size_t kMinSamples = 3;  // the B-spline reads 4 neighbours of a circular table
constexpr std::size_t kMaxSamples = 10'000'000;
constexpr double kSettled = 1e-16;  // start-up transient left when a circular pass begins

// y = b0 x + b1 x[-1] + b2 x[-2] - a1 y[-1] - a2 y[-2].
struct Biquad {
  double b0, b1, b2, a1, a2;
};

// Largest pole magnitude of z^2 + a1 z + a2.
double pole_radius(const Biquad& f) {
  const double disc = f.a1 * f.a1 - 4.0 * f.a2;
  if (disc < 0.0) return std::sqrt(f.a2);
  const double s = std::sqrt(disc);
  return std::max(std::abs(-f.a1 + s), std::abs(-f.a1 - s)) / 2.0;
}

// One pass of f over x taken as one period of a periodic signal. The pass first runs over the
// tail of the (wrapped) table until the zero initial state's transient, which decays as r^k, is
// below kSettled; what it then writes is the periodic steady state.
void run_circular(const Biquad& f, std::vector<double>& x, bool backward) {
  if (backward) std::reverse(x.begin(), x.end());
  const std::size_t n = x.size();
  const double r = pole_radius(f);
  const double warm = r > 0.0 ? std::ceil(std::log(kSettled) / std::log(r)) : 2.0;
  const auto warm_up = static_cast<std::size_t>(std::min(warm, 100.0 * static_cast<double>(n)));
  double s1 = 0.0, s2 = 0.0;  // transposed direct form II state
  auto step = [&](double in) {
    const double out = f.b0 * in + s1;
    s1 = f.b1 * in - f.a1 * out + s2;
    s2 = f.b2 * in - f.a2 * out;
    return out;
  };
  for (std::size_t k = 0; k < warm_up; ++k) step(x[(n - warm_up % n + k) % n]);
  std::vector<double> y(n);
  for (std::size_t k = 0; k < n; ++k) y[k] = step(x[k]);
  x = std::move(y);
  if (backward) std::reverse(x.begin(), x.end());
}

void run_zero_phase(const Biquad& f, std::vector<double>& x) {
  run_circular(f, x, false);
  run_circular(f, x, true);
}

// 4th-order Butterworth = two 2nd-order sections with Q_k = 1 / (2 cos theta_k), theta_k = pi/8,
// 3 pi/8 (the prototype's pole angles). Bilinear transform of s^2 / (s^2 + s/Q + 1) (high-pass)
// or 1 / (s^2 + s/Q + 1) (low-pass) with s = (1/K)(1 - z^-1)/(1 + z^-1), K = tan(pi fc / fs)
// (prewarped, so the digital gain is exactly the analog one at tan(pi f / fs) / K).
std::array<Biquad, 2> butterworth4(double fc_Hz, double fs_Hz, bool high_pass) {
  const double k = std::tan(std::numbers::pi * fc_Hz / fs_Hz);
  std::array<Biquad, 2> sections{};
  for (int i = 0; i < 2; ++i) {
    const double q = 1.0 / (2.0 * std::cos(std::numbers::pi * (2 * i + 1) / 8.0));
    const double norm = 1.0 / (1.0 + k / q + k * k);
    const double b0 = high_pass ? norm : k * k * norm;
    sections[static_cast<std::size_t>(i)] = {b0, high_pass ? -2.0 * b0 : 2.0 * b0, b0,
                                             2.0 * (k * k - 1.0) * norm,
                                             (1.0 - k / q + k * k) * norm};
  }
  return sections;
}

}  // namespace

std::vector<double> uniform_noise(std::uint64_t seed, std::size_t n, double amplitude) {
  std::mt19937_64 gen(seed);
  std::vector<double> x(n);
  for (auto& v : x) {
    const double u = static_cast<double>(gen() >> 11) * 0x1.0p-53;  // [0, 1), 53 bits
    v = amplitude * (2.0 * u - 1.0);
  }
  return x;
}

void zero_phase_band_pass(std::vector<double>& x, double f_lo_Hz, double f_hi_Hz,
                          double sample_rate_Hz) {
  for (const auto& f : butterworth4(f_lo_Hz, sample_rate_Hz, true)) run_zero_phase(f, x);
  for (const auto& f : butterworth4(f_hi_Hz, sample_rate_Hz, false)) run_zero_phase(f, x);
}

LoopedSamples::LoopedSamples(const std::vector<double>& samples, double sample_rate_Hz,
                             double offset)
    : coefficients_(samples),
      rate_(sample_rate_Hz),
      period_(static_cast<double>(samples.size()) / sample_rate_Hz),
      offset_(offset) {
  // Interpolating B-spline coefficients: c = 6 / (z + 4 + z^-1) y (see the header).
  const double z1 = std::sqrt(3.0) - 2.0;
  run_zero_phase({1.0, 0.0, 0.0, -z1, 0.0}, coefficients_);
  for (auto& c : coefficients_) c *= -6.0 * z1;
}

Derivatives LoopedSamples::at(double t_s) const noexcept {
  const std::size_t n = coefficients_.size();
  const double size = static_cast<double>(n);
  double x = t_s * rate_;
  x -= size * std::floor(x / size);
  const auto i = std::min(static_cast<std::size_t>(x), n - 1);
  const double u = x - static_cast<double>(i);
  const double p = coefficients_[(i + n - 1) % n], q = coefficients_[i],
               r = coefficients_[(i + 1) % n], s = coefficients_[(i + 2) % n];
  // The four cubic B-spline pieces summed into y = a + b u + c u^2 + d u^3 on [t_i, t_i+1].
  const double a = (p + 4.0 * q + r) / 6.0, b = (r - p) / 2.0, c = (p - 2.0 * q + r) / 2.0,
               d = (-p + 3.0 * q - 3.0 * r + s) / 6.0;
  const double h = rate_;  // du/dt
  return {offset_ + a + u * (b + u * (c + u * d)), h * (b + u * (2.0 * c + 3.0 * d * u)),
          h * h * (2.0 * c + 6.0 * d * u), h * h * h * 6.0 * d};
}

std::unique_ptr<Trajectory> make_random(config::Reader& r) {
  const std::size_t errors_before = r.context()->errors.size();
  const double amplitude = r.number("amplitude", config::Range::non_negative());
  const double f_lo = r.number("f_lo_Hz", config::Range::positive());
  const double f_hi = r.number("f_hi_Hz", config::Range::positive());
  const auto seed = r.integer("seed", 0, std::numeric_limits<std::int64_t>::max(), 1);
  const double duration = r.number("duration_s", config::Range::positive(), 60.0);
  const double rate = r.number("sample_rate_Hz", config::Range::positive(), 1000.0);
  const double offset = r.number("offset", config::Range::any(), 0.0);
  if (r.context()->errors.size() != errors_before) return std::make_unique<Constant>(0.0);

  auto text = [](double v) {
    std::ostringstream s;
    s.precision(10);
    s << v;
    return s.str();
  };
  const double samples = std::round(duration * rate);
  bool ok = true;
  if (!(f_lo < f_hi)) {
    r.error("f_lo_Hz", "must be below f_hi_Hz (" + text(f_hi) + ")");
    ok = false;
  }
  if (!(f_hi < rate / 2.0)) {
    r.error("f_hi_Hz",
            "must be below the Nyquist frequency sample_rate_Hz / 2 = " + text(rate / 2.0) + " Hz");
    ok = false;
  }
  if (!(samples >= static_cast<double>(kMinSamples) &&
        samples <= static_cast<double>(kMaxSamples))) {
    r.error("duration_s", "duration_s * sample_rate_Hz must be " + std::to_string(kMinSamples) +
                              ".." + std::to_string(kMaxSamples) + " samples (got " +
                              text(samples) + ")");
    ok = false;
  }
  // The loop's spectrum has lines at multiples of 1 / duration_s only; a band starting below the
  // first line would be partly unrepresentable (and the high-pass would take ~forever to settle).
  if (f_lo * duration < 1.0) {
    r.error("f_lo_Hz",
            "must be at least 1 / duration_s = " + text(1.0 / duration) +
                " Hz (the table must hold a full period of the band's lowest frequency)");
    ok = false;
  }
  if (!ok) return std::make_unique<Constant>(0.0);

  auto x =
      uniform_noise(static_cast<std::uint64_t>(seed), static_cast<std::size_t>(samples), amplitude);
  zero_phase_band_pass(x, f_lo, f_hi, rate);
  return std::make_unique<LoopedSamples>(x, rate, offset);
}

}  // namespace rig::reference
