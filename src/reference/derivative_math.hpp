#pragma once
// Chain and product rules to third order, shared by the generators. RT-safe.

#include <cmath>

#include "rig/signals.hpp"

namespace rig::reference::detail {

// sin(theta(t)) and its derivatives from theta's: d/dt sin = cos th1,
// d2 = -sin th1^2 + cos th2, d3 = -cos th1^3 - 3 sin th1 th2 + cos th3.
inline Derivatives sin_of(const Derivatives& th) noexcept {
  const double s = std::sin(th.value);
  const double c = std::cos(th.value);
  return {s, c * th.d1, -s * th.d1 * th.d1 + c * th.d2,
          -c * th.d1 * th.d1 * th.d1 - 3.0 * s * th.d1 * th.d2 + c * th.d3};
}

// Leibniz rule: (ab)^(n) = sum_k C(n,k) a^(k) b^(n-k).
inline Derivatives product(const Derivatives& a, const Derivatives& b) noexcept {
  return {a.value * b.value, a.d1 * b.value + a.value * b.d1,
          a.d2 * b.value + 2.0 * a.d1 * b.d1 + a.value * b.d2,
          a.d3 * b.value + 3.0 * a.d2 * b.d1 + 3.0 * a.d1 * b.d2 + a.value * b.d3};
}

inline Derivatives scaled(const Derivatives& a, double k) noexcept {
  return {k * a.value, k * a.d1, k * a.d2, k * a.d3};
}

inline Derivatives sum(const Derivatives& a, const Derivatives& b) noexcept {
  return {a.value + b.value, a.d1 + b.d1, a.d2 + b.d2, a.d3 + b.d3};
}

}  // namespace rig::reference::detail
