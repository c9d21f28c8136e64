#include "control/tvcrc_law.hpp"

#include <cmath>

namespace rig::control {

TvcrcLawTerms tvcrc_law(const TvcrcModel& m, const TvcrcGains& k,
                        const TvcrcLawInput& in) noexcept {
  const double g1 = m.g1();
  const double g2 = m.g2();
  const double g3 = m.g3();
  const double b = m.viscous_Ns_per_m / m.mass_kg;
  const double x1 = in.x1;
  const double x2 = in.x2;
  const double x3 = in.x3;
  const Derivatives& yd = in.yd;
  const Derivatives& kb = in.kb;

  // f1 and its derivatives from the far-end motion (x_p = -x_far, see tvcrc_law.hpp).
  const double f1 = -g1 * in.far.d1;
  const double f1_d = -g1 * in.far.d2;
  const double f1_dd = -g1 * in.far.d3;
  const double f2 = -b * x2 - x1 / m.mass_kg;
  const double f3 = -g3 * (m.area_m2 * x2 + m.leakage_m3_per_s_Pa * x3);

  const double rho = kb.d1 / kb.value;
  const double rho_d = kb.d2 / kb.value - rho * rho;
  const double rho_dd = kb.d3 / kb.value - 3.0 * rho * kb.d2 / kb.value + 2.0 * rho * rho * rho;
  const double gamma = k.kappa1 - rho;

  TvcrcLawTerms t;
  // Step 1 (eqs. 14-24, 30-33).
  t.z1 = x1 - yd.value;
  t.xi = t.z1 / kb.value;
  t.alpha1 = (yd.d1 - f1 - gamma * t.z1) / g1;
  const double z1_d = g1 * x2 + f1 - yd.d1;
  t.alpha1_d = (yd.d2 - f1_d - gamma * z1_d + rho_d * t.z1) / g1;
  const double x2_d_c = g2 * x3 + f2 + in.d1_hat;
  const double z1_dd_c = g1 * x2_d_c + f1_d - yd.d2;
  t.alpha1_dd_c = (yd.d3 - f1_dd - gamma * z1_dd_c + 2.0 * rho_d * z1_d + rho_dd * t.z1) / g1;

  // Step 2 (eqs. 26-44). h = z1 / (kb^2 - z1^2), held at |xi| = kXiMax beyond it.
  t.z2 = x2 - t.alpha1;
  t.at_barrier = !(std::abs(t.z1) < kb.value);
  const double kb2 = kb.value * kb.value;
  if (std::abs(t.xi) < kXiMax) {
    const double gap = kb2 - t.z1 * t.z1;
    t.h = t.z1 / gap;
    t.h_d = (z1_d * (kb2 + t.z1 * t.z1) - 2.0 * t.z1 * kb.value * kb.d1) / (gap * gap);
  } else {
    const double z1_held = std::copysign(kXiMax * kb.value, t.z1);
    t.h = z1_held / (kb2 * (1.0 - kXiMax * kXiMax));
    t.h_d = 0.0;
  }
  t.alpha2 = (-f2 - k.kappa2 * t.z2 - in.d1_hat + t.alpha1_d - g1 * t.h) / g2;
  const double f2_d_c = -b * x2_d_c - (g1 * x2 + f1) / m.mass_kg;
  const double z2_d_c = x2_d_c - t.alpha1_d;
  t.alpha2_d_c = (-f2_d_c - k.kappa2 * z2_d_c + t.alpha1_dd_c - g1 * t.h_d) / g2;

  // Step 3 (eqs. 37-46).
  t.z3 = x3 - t.alpha2;
  t.load_flow_m3ps = (-f3 - k.kappa3 * t.z3 - in.d2_hat + t.alpha2_d_c - g2 * t.z2) / g3;
  return t;
}

}  // namespace rig::control
