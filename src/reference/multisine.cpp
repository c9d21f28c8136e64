#include "reference/multisine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <optional>
#include <utility>

#include "reference/derivative_math.hpp"
#include "reference/shaped.hpp"

namespace rig::reference {

namespace {

constexpr std::int64_t kMaxDenominator = 1000;
constexpr double kRatioTolerance = 1e-9;
constexpr double kMaxPeriod_s = 1e6;

// Best rational approximation p/q of x >= 1 with q <= kMaxDenominator, if it is within the
// relative tolerance (continued-fraction convergents).
std::optional<std::pair<std::int64_t, std::int64_t>> rationalise(double x) {
  std::int64_t p0 = 0, q0 = 1, p1 = 1, q1 = 0;
  double rest = x;
  for (int i = 0; i < 40; ++i) {
    const double a = std::floor(rest);
    const auto ai = static_cast<std::int64_t>(a);
    const std::int64_t p2 = ai * p1 + p0, q2 = ai * q1 + q0;
    if (q2 > kMaxDenominator) break;
    p0 = p1, q0 = q1, p1 = p2, q1 = q2;
    if (std::abs(static_cast<double>(p1) / static_cast<double>(q1) - x) <= kRatioTolerance * x) {
      return std::make_pair(p1, q1);
    }
    if (rest - a < 1e-15) break;
    rest = 1.0 / (rest - a);
  }
  return std::nullopt;
}

}  // namespace

double common_period_s(const std::vector<SineComponent>& components) {
  if (components.empty()) return 0.0;
  double f_min = components.front().frequency_Hz;
  for (const auto& c : components) f_min = std::min(f_min, c.frequency_Hz);
  if (!(f_min > 0.0)) return 0.0;
  // f_i = f_min p_i / q_i. With L = lcm(q_i), f_i = (f_min / L) n_i, n_i = p_i L / q_i integers,
  // and the fundamental is F = (f_min / L) gcd(n_i).
  std::vector<std::pair<std::int64_t, std::int64_t>> ratios;
  std::int64_t lcm = 1;
  for (const auto& c : components) {
    const auto pq = rationalise(c.frequency_Hz / f_min);
    if (!pq) return 0.0;
    ratios.push_back(*pq);
    lcm = std::lcm(lcm, pq->second);
    if (lcm > kMaxDenominator * kMaxDenominator) return 0.0;
  }
  std::int64_t g = 0;
  for (const auto& [p, q] : ratios) g = std::gcd(g, p * (lcm / q));
  const double fundamental = f_min / static_cast<double>(lcm) * static_cast<double>(g);
  const double period = 1.0 / fundamental;
  return period <= kMaxPeriod_s ? period : 0.0;
}

Multisine::Multisine(std::vector<SineComponent> components)
    : components_(std::move(components)), period_s_(common_period_s(components_)) {}

Derivatives Multisine::at(double t_s) const noexcept {
  Derivatives y;
  for (const auto& c : components_) {
    const double w = 2.0 * std::numbers::pi * c.frequency_Hz;
    y = detail::sum(
        y, detail::scaled(detail::sin_of({w * t_s + c.phase_rad, w, 0.0, 0.0}), c.amplitude));
  }
  return y;
}

std::unique_ptr<Trajectory> make_multisine(config::Reader& r) {
  std::vector<SineComponent> components;
  for (auto& c : r.list("components", 1, 64)) {
    SineComponent s;
    s.amplitude = c.number("amplitude", config::Range::any());
    s.frequency_Hz = c.number("frequency_Hz", config::Range::positive());
    if (!(s.frequency_Hz > 0.0)) s.frequency_Hz = 1.0;
    s.phase_rad = c.number("phase_rad", config::Range::any(), 0.0);
    c.done();
    components.push_back(s);
  }
  const Shaping shaping = read_shaping(r);
  return std::make_unique<Shaped>(std::make_unique<Multisine>(std::move(components)), shaping);
}

}  // namespace rig::reference
