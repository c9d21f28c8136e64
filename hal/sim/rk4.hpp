#pragma once
// The integrator every simulated plant shares: one classic Runge-Kutta 4 step of ds/dt = f(t, s)
// on a fixed-size state, and the split of a read interval into equal substeps. RT-safe.

#include <array>
#include <cmath>
#include <cstddef>
#include <optional>

namespace rig::sim {

template <std::size_t N, class Rates>
[[nodiscard]] std::array<double, N> rk4_step(const Rates& f, double t,
                                             const std::array<double, N>& s, double h) noexcept {
  const auto axpy = [](const std::array<double, N>& a, double k, const std::array<double, N>& b) {
    std::array<double, N> r;
    for (std::size_t i = 0; i < N; ++i) r[i] = a[i] + k * b[i];
    return r;
  };
  const auto k1 = f(t, s);
  const auto k2 = f(t + 0.5 * h, axpy(s, 0.5 * h, k1));
  const auto k3 = f(t + 0.5 * h, axpy(s, 0.5 * h, k2));
  const auto k4 = f(t + h, axpy(s, h, k3));
  std::array<double, N> out = s;
  for (std::size_t i = 0; i < N; ++i) out[i] += h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
  return out;
}

struct Substeps {
  long n = 0;  // 0: nothing to integrate
  double h = 0.0;
};

// Equal substeps no longer than max_step_s covering `span_s`; the tolerance keeps e.g.
// 1 ms / 25 us at 40 steps despite the rounding of the loop's time. Empty when the span is not
// finite, runs backwards, the step is not positive, or the span is a clock jump, not a cycle.
[[nodiscard]] inline std::optional<Substeps> substeps(double span_s, double max_step_s) noexcept {
  if (!std::isfinite(span_s) || span_s < -1e-12 || !(max_step_s > 0.0)) return std::nullopt;
  if (span_s <= 0.0) return Substeps{};
  const double steps = std::ceil(span_s / max_step_s - 1e-9);
  if (steps > 1.0e8) return std::nullopt;
  const auto n = static_cast<long>(steps);
  return Substeps{n, span_s / static_cast<double>(n)};
}

}  // namespace rig::sim
