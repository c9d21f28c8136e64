#pragma once
// The end-of-test unload: the reference (and the far-end motion) are multiplied by a smooth
// envelope w(tau) = (1 + cos(pi tau / T)) / 2 that falls from 1 to 0 over T seconds. Because
// w'(0) = w'(T) = 0 the faded reference and its first derivative stay continuous, so controllers
// that use r' (velocity feed-forward, backstepping laws) see no kick. The derivatives follow from
// the product rule: (w r)^(n) = sum_k C(n,k) w^(k) r^(n-k).

#include <cmath>
#include <numbers>

#include "rig/signals.hpp"

namespace rig::rt {

[[nodiscard]] inline Derivatives fade_out(const Derivatives& r, double tau_s,
                                          double length_s) noexcept {
  if (tau_s <= 0.0) return r;
  if (tau_s >= length_s) return {};
  const double k = std::numbers::pi / length_s;
  const double c = std::cos(k * tau_s);
  const double s = std::sin(k * tau_s);
  const double w0 = 0.5 * (1.0 + c);
  const double w1 = -0.5 * k * s;
  const double w2 = -0.5 * k * k * c;
  const double w3 = 0.5 * k * k * k * s;
  return {w0 * r.value, w0 * r.d1 + w1 * r.value, w0 * r.d2 + 2.0 * w1 * r.d1 + w2 * r.value,
          w0 * r.d3 + 3.0 * w1 * r.d2 + 3.0 * w2 * r.d1 + w3 * r.value};
}

}  // namespace rig::rt
