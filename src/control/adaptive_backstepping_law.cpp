#include "control/adaptive_backstepping_law.hpp"

#include <algorithm>
#include <cmath>

namespace rig::control {

Eigen::Matrix<double, 8, 1> AbModel::alpha() const noexcept {
  const double ah = area_a_m2, ar = area_b_m2, v1 = volume_a_m3, v2 = volume_b_m3;
  const double beta = ah * bulk_modulus_Pa / mass_kg;  // (8)
  const double ka = ar / ah;
  const double q1 = check_flow_a_m3ps, q2 = check_flow_b_m3ps;
  Eigen::Matrix<double, 8, 1> a;
  a << v1 * v2, v2 * ah - v1 * ar, beta * v2 + ka * beta * v1,
      (v2 + ka * v1) * leakage_m3_per_s_Pa * beta, (v2 * ah + ka * v1 * ar) * beta,
      (q2 - q1) * ar * beta, beta * ar * (ah - ar), beta * (v2 * q1 + ka * v1 * q2);
  return a;
}

AbEstimates AbModel::nominal_estimates() const noexcept {
  const Eigen::Matrix<double, 8, 1> a = alpha() / g0();
  AbEstimates e;
  e.g << a(0), a(1), 1.0 / g0();
  e.h1 = a(2);
  e.h2 << a(3), a(4), a(5), a(6), a(7);
  return e;
}

double smooth_sign(double z, SignShape shape, double width) noexcept {
  switch (shape) {
    case SignShape::sat:
      return std::clamp(z / width, -1.0, 1.0);
    case SignShape::tanh:
      return std::tanh(z / width);
    case SignShape::sign:
      break;
  }
  return z > 0.0 ? 1.0 : (z < 0.0 ? -1.0 : 0.0);
}

AbLawTerms adaptive_backstepping_law(const AbModel& m, const AbGains& k, const AbEstimates& est,
                                     const AbLawInput& in) noexcept {
  const double ahar = m.area_a_m2 * m.area_b_m2;
  const double k1 = k.k1, k2 = k.k2();
  const Derivatives& r = in.x1d;
  AbLawTerms t;
  // Step 1, (10)-(14).
  t.z1 = in.x1 - r.value;
  t.z1_d = in.x2 - r.d1;
  t.x2d = r.d1 - k1 * t.z1;
  t.z2 = in.x2 - t.x2d;
  // Step 2, (8), (18), (19).
  t.x34 = (m.area_a_m2 * in.x3 - m.area_b_m2 * in.x4) / m.mass_kg;
  t.x34d = r.d2 - t.z1 - k1 * t.z1_d - k2 * t.z2 - in.d_hat;
  t.z34 = t.x34 - t.x34d;
  // (28) at d = d_hat: z1'' = x2' - x1d'', z2' = z1'' + k1 z1'.
  t.z1_dd = t.x34 + in.d_hat - r.d2;
  t.z2_d = t.z1_dd + k1 * t.z1_d;
  t.x34d_d = r.d3 - k1 * t.z1_dd - t.z1_d - k2 * t.z2_d;
  // (30) with the square restored; g_bar' along x1' = x2.
  t.g_bar << 1.0, in.x1, -ahar * in.x1 * in.x1;
  t.g_bar_d << 0.0, in.x2, -2.0 * ahar * in.x1 * in.x2;
  t.h2_bar << -(in.x3 - in.x4), -in.x2, in.x1, in.x1 * in.x2, 1.0;
  t.g_hat = est.g.dot(t.g_bar);
  // (32).
  t.omega1 =
      est.g.dot(t.g_bar) * t.x34d_d - 0.5 * est.g.dot(t.g_bar_d) * t.z34 - est.h2.dot(t.h2_bar);
  t.omega2 = -t.z2 - k.k3 * t.z34 - k.k4 * k.H * smooth_sign(t.z34, k.sign_shape, k.sign_width);
  t.omega_radps = (t.omega1 + t.omega2) / (est.h1 * m.displacement_m3_per_rad);
  return t;
}

AbEstimates adaptation_rates(const AbModel& m, const AbGains& k, const AbLawTerms& t,
                             double omega_applied) noexcept {
  AbEstimates rate;
  rate.g = 0.5 * t.z34 * k.Tg.cwiseProduct(t.g_bar_d * t.z34 - 2.0 * t.g_bar * t.x34d_d);
  rate.h1 = k.Th1 * t.z34 * m.displacement_m3_per_rad * omega_applied;
  rate.h2 = t.z34 * k.Th2.cwiseProduct(t.h2_bar);
  return rate;
}

AbEstimates adapt(const AbEstimates& est, const AbEstimates& rates, double dt,
                  const AbBounds& bounds) noexcept {
  AbEstimates next;
  next.g = (est.g + dt * rates.g).cwiseMax(bounds.g_min);
  next.h1 = std::max(est.h1 + dt * rates.h1, bounds.h1_min);
  next.h2 = est.h2 + dt * rates.h2;
  return next;
}

}  // namespace rig::control
