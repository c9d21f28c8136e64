#pragma once
// Smooth transitions of the reference between a channel's trajectory and a constant: the start of
// a test (from the setpoint held while the hydraulics came on into the trajectory), a program
// hold (from the trajectory to the value it had), a resume, and the stop ramp (to the channel's
// stop target). The reference is
//     r(t) = w(t) traj(tau) + (1 - w(t)) C
// with the weight w moving from w_a to w_b along a raised cosine over T seconds,
//     w(s) = w_a + (w_b - w_a) (1 - cos(pi s / T)) / 2,     0 <= s <= T.
// w'(0) = w'(T) = 0, so r and r' stay continuous at both ends and controllers that use r'
// (velocity feed-forward, backstepping laws) see no kick. The derivatives follow from the product
// rule: (w a)^(n) = sum_k C(n,k) w^(k) a^(n-k) for both terms, with 1 - w in place of w for the
// constant's. The constant C itself moves from the old constant to the new one along the same
// raised cosine (rt/program.hpp), so a transition that changes C while (1 - w) > 0 (a stop
// while held, a hold during the start blend) keeps r continuous too.
// With w_a = 1, w_b = 0, C = 0 this is the end-of-test fade of the first cut.

#include <cmath>
#include <numbers>

#include "rig/signals.hpp"

namespace rig::rt {

struct Weight {
  double w0 = 1.0, w1 = 0.0, w2 = 0.0, w3 = 0.0;  // w and its first three time derivatives
};

// The weight s seconds into a blend of length T from w_a to w_b (T = 0: a jump).
[[nodiscard]] inline Weight blend_weight(double w_a, double w_b, double s, double T) noexcept {
  if (T <= 0.0 || s >= T) return {w_b, 0.0, 0.0, 0.0};
  if (s <= 0.0) return {w_a, 0.0, 0.0, 0.0};
  const double d = w_b - w_a;
  const double k = std::numbers::pi / T;
  const double c = std::cos(k * s);
  const double sn = std::sin(k * s);
  return {w_a + 0.5 * d * (1.0 - c), 0.5 * d * k * sn, 0.5 * d * k * k * c,
          -0.5 * d * k * k * k * sn};
}

// w a + (1 - w) c, with every derivative (a: the trajectory, c: the moving constant).
[[nodiscard]] inline Derivatives blend(const Derivatives& a, const Derivatives& c,
                                       const Weight& w) noexcept {
  const double v0 = 1.0 - w.w0;  // the constant's weight and its derivatives
  return {w.w0 * a.value + v0 * c.value, w.w0 * a.d1 + w.w1 * a.value + v0 * c.d1 - w.w1 * c.value,
          w.w0 * a.d2 + 2.0 * w.w1 * a.d1 + w.w2 * a.value + v0 * c.d2 - 2.0 * w.w1 * c.d1 -
              w.w2 * c.value,
          w.w0 * a.d3 + 3.0 * w.w1 * a.d2 + 3.0 * w.w2 * a.d1 + w.w3 * a.value + v0 * c.d3 -
              3.0 * w.w1 * c.d2 - 3.0 * w.w2 * c.d1 - w.w3 * c.value};
}

// A fixed constant.
[[nodiscard]] inline Derivatives blend(const Derivatives& a, double constant,
                                       const Weight& w) noexcept {
  return blend(a, Derivatives{constant, 0.0, 0.0, 0.0}, w);
}

}  // namespace rig::rt
