#pragma once
// The time-varying force-error bound k_b(t) of paper 000's barrier Lyapunov function (eq. (14)
// V_1 = 1/2 log(k_b^2 / (k_b^2 - z_1^2))), with its first three time derivatives: k_b_dot and
// k_b_ddot enter alpha_1_dot and alpha_1_ddot, and k_b''' enters alpha_1_ddot (see tvcrc.hpp).
//
// The paper writes k_b = k_c(t) * ybar_d(t) with k_c = 3000 + 300 cos t and ybar_d of its eq.
// (57) (lambda = 1000 N), a smoothed |y_d| that never falls below a floor. Taken literally that
// product is in N^2 and of order 5e6, which is no force-error bound: the errors it reports are
// 1-1000 N. We keep both factors and their shape but make the product a force:
//
//   k_b(t) = k_c(t) * s(y_d(t)),   k_c(t) = kc_N + kc_ripple_N cos(kc_ripple_radps t)   [N]
//   s(y)   = sqrt(1 + (y / yd_scale_N)^2)                                               [1]
//
// so k_c is the bound where the reference crosses zero (the paper's 3000 +/- 300 N, a bound
// above the worst error its Table 2 reports, 982 N) and s is eq. (57)'s ybar_d / lambda: it is
// 1 at y_d = 0 and grows like |y_d| / lambda away from it, so the bound loosens where the
// demanded force is large (a relative constraint, the point of a trajectory-dependent bound).
// sqrt(1 + q^2) replaces eq. (57)'s piecewise cosine blend because that blend is only C^2 at
// |y_d| = lambda, and k_b''' is needed; both are even, >= their floor and ~|y_d| far out.
// k_b >= kc_N - kc_ripple_N > 0 always (checked at configuration).

#include "rig/config.hpp"
#include "rig/signals.hpp"

namespace rig::control {

struct BarrierBound {
  double kc_N = 3000.0;
  double kc_ripple_N = 300.0;
  double kc_ripple_radps = 1.0;
  double yd_scale_N = 1000.0;

  // RT. k_b and its time derivatives at time t for the reference y_d (value, d1..d3).
  [[nodiscard]] Derivatives at(double t_s, const Derivatives& yd) const noexcept;
  // The smallest value k_b can take, N.
  [[nodiscard]] double floor_N() const noexcept { return kc_N - kc_ripple_N; }
};

// Reads {kc_N: 3000, kc_ripple_N: 300, kc_ripple_radps: 1, yd_scale_N: 1000}; kc_ripple_N must
// be below kc_N so the bound stays positive. Calls r.done().
BarrierBound read_barrier_bound(config::Reader& r);

}  // namespace rig::control
