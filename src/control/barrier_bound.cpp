#include "control/barrier_bound.hpp"

#include <cmath>

namespace rig::control {

Derivatives BarrierBound::at(double t_s, const Derivatives& yd) const noexcept {
  // k_c and its derivatives.
  const double w = kc_ripple_radps;
  const double c = std::cos(w * t_s);
  const double s_wt = std::sin(w * t_s);
  const double kc = kc_N + kc_ripple_N * c;
  const double kc1 = -kc_ripple_N * w * s_wt;
  const double kc2 = -kc_ripple_N * w * w * c;
  const double kc3 = kc_ripple_N * w * w * w * s_wt;

  // s(y) = sqrt(1 + q^2), q = y / L: s' = q / (L s), s'' = 1 / (L^2 s^3), s''' = -3 q / (L^3 s^5)
  // (derivatives in y), then the chain rule in t (Faa di Bruno up to third order).
  const double L = yd_scale_N;
  const double q = yd.value / L;
  const double s = std::sqrt(1.0 + q * q);
  const double s_y1 = q / (L * s);
  const double s_y2 = 1.0 / (L * L * s * s * s);
  const double s_y3 = -3.0 * q / (L * L * L * s * s * s * s * s);
  const double s1 = s_y1 * yd.d1;
  const double s2 = s_y2 * yd.d1 * yd.d1 + s_y1 * yd.d2;
  const double s3 = s_y3 * yd.d1 * yd.d1 * yd.d1 + 3.0 * s_y2 * yd.d1 * yd.d2 + s_y1 * yd.d3;

  // Leibniz rule for the product k_c s.
  return {kc * s, kc1 * s + kc * s1, kc2 * s + 2.0 * kc1 * s1 + kc * s2,
          kc3 * s + 3.0 * kc2 * s1 + 3.0 * kc1 * s2 + kc * s3};
}

BarrierBound read_barrier_bound(config::Reader& r) {
  using config::Range;
  BarrierBound b;
  b.kc_N = r.number("kc_N", Range::positive(), b.kc_N);
  b.kc_ripple_N = r.number("kc_ripple_N", Range::non_negative(), b.kc_ripple_N);
  b.kc_ripple_radps = r.number("kc_ripple_radps", Range::non_negative(), b.kc_ripple_radps);
  b.yd_scale_N = r.number("yd_scale_N", Range::positive(), b.yd_scale_N);
  if (b.kc_ripple_N >= b.kc_N) r.error("kc_ripple_N", "must be below kc_N so k_b stays positive");
  r.done();
  return b;
}

}  // namespace rig::control
