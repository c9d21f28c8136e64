#include "control/adaptive_nn_law.hpp"

#include <algorithm>
#include <cmath>

namespace rig::control {
namespace {

constexpr double kMinDropPa = 1e3;

// The volumes of eq. (9), floored at 1 % so a position far outside the stroke cannot divide by 0.
struct Volumes {
  double v1, v2;
};
Volumes volumes(const AdaptiveNnModel& m, double x_m) noexcept {
  return {std::max(m.volume_a_m3 + m.area_a_m2 * x_m, 0.01 * m.volume_a_m3),
          std::max(m.volume_b_m3 - m.area_b_m2 * x_m, 0.01 * m.volume_b_m3)};
}

}  // namespace

double adaptive_nn_psi(const AdaptiveNnModel& m, const ValveModel& valve, double direction,
                       double position_m, double p1_Pa, double p2_Pa) noexcept {
  const Volumes v = volumes(m, position_m);
  const double dp1 = direction >= 0.0 ? valve.supply_Pa - p1_Pa : p1_Pa - valve.return_Pa;
  const double dp2 = direction >= 0.0 ? p2_Pa - valve.return_Pa : valve.supply_Pa - p2_Pa;
  const double rate_N = m.bulk_modulus_Pa * valve.kv *
                        (m.area_a_m2 * std::sqrt(std::max(dp1, kMinDropPa)) / v.v1 +
                         m.area_b_m2 * std::sqrt(std::max(dp2, kMinDropPa)) / v.v2);
  return rate_N / m.force_unit_N;
}

AdaptiveNnLawTerms adaptive_nn_law(const AdaptiveNnModel& m, const ValveModel& valve,
                                   const std::array<AdaptiveNnStepGains, 3>& g,
                                   const AdaptiveNnNets& nets,
                                   const AdaptiveNnLawInput& in) noexcept {
  AdaptiveNnLawTerms t;
  const double k_s = m.stiffness;
  const double p1 = in.p1_Pa / m.pressure_unit_Pa;
  const double p2 = in.p2_Pa / m.pressure_unit_Pa;
  t.friction = m.coulomb * std::tanh(in.x2 / m.smoothing_mps);

  // Step 1, eq. (19).
  double z1c = 0.0;
  t.z1 = in.x1 - in.yd.value;
  t.phi1 = blf_term(t.z1, in.kb1, z1c);
  t.zbar1 << in.far.d1, in.yd.d1;
  const auto e1 = nets.nn1.eval(t.zbar1);
  t.nn1 = e1.out;
  const double rho1 = e1.robust + 1.0 + 0.5 / g[0].a;
  t.alpha1 = in.far.d1 + (-g[0].k * t.z1 + in.yd.d1 + t.nn1 - t.phi1 * rho1) / k_s;

  // Step 2, eq. (26).
  double z2c = 0.0;
  t.z2 = in.x2 - t.alpha1;
  t.phi2 = blf_term(t.z2, in.kb2, z2c);
  t.zbar2 << in.far.value, in.yd.value, in.yd.d1, in.x2, in.x1, t.friction, 1.0;
  const auto e2 = nets.nn2.eval(t.zbar2);
  t.nn2 = e2.out;
  const double rho2 = e2.robust + 1.0 + 0.5 / g[1].a;
  const double nu1 = k_s / (in.kb1 * in.kb1 - z1c * z1c);
  const double alpha1_dot_c = in.far.d2 + in.yd.d2 / k_s;
  t.alpha2 = in.x1 + m.viscous * in.x2 + t.friction +
             m.mass * (alpha1_dot_c - g[1].k * t.z2 + t.nn2 -
                       m.coupling * nu1 * (in.kb2 * in.kb2 - z2c * z2c) * z1c - t.phi2 * rho2);

  // Step 3, eq. (34).
  double z3c = 0.0;
  t.z3 = in.x3 - t.alpha2;
  t.phi3 = blf_term(t.z3, in.kb3, z3c);
  t.zbar3 << in.far.value, in.yd.value, in.yd.d1, in.yd.d2, in.x2, in.x1, p2, p1, 1.0;
  const auto e3 = nets.nn3.eval(t.zbar3);
  t.nn3 = e3.out;
  const double rho3 = e3.robust + 1.0 + 0.5 / g[2].a;
  const double nu2 = 1.0 / (m.mass * (in.kb2 * in.kb2 - z2c * z2c));
  const Volumes v = volumes(m, in.position_m);
  t.f3 = (m.bulk_modulus_Pa *
              (m.area_a_m2 * m.area_a_m2 / v.v1 + m.area_b_m2 * m.area_b_m2 / v.v2) * in.x2 +
          m.bulk_modulus_Pa * m.leakage_m3_per_s_Pa * (m.area_a_m2 / v.v1 + m.area_b_m2 / v.v2) *
              (in.p1_Pa - in.p2_Pa)) /
         m.force_unit_N;
  const double alpha2_dot_c = in.yd.d1;
  t.rate_demand = t.f3 + alpha2_dot_c - g[2].k * t.z3 + t.nn3 -
                  m.coupling * nu2 * (in.kb3 * in.kb3 - z3c * z3c) * z2c - t.phi3 * rho3;
  t.psi = adaptive_nn_psi(m, valve, t.rate_demand, in.position_m, in.p1_Pa, in.p2_Pa);
  t.u_V = t.rate_demand / t.psi;

  t.at_barrier = std::abs(t.z1) >= in.kb1 || std::abs(t.z2) >= in.kb2 || std::abs(t.z3) >= in.kb3;

  // Adaptation laws (20)-(21), (27)-(28), (35)-(36) at this state (nn_layer.hpp).
  t.rates1 = nets.nn1.rates(t.zbar1, e1, t.phi1, g[0].f_gain, g[0].o, g[0].gamma_gain, g[0].gamma);
  t.rates2 = nets.nn2.rates(t.zbar2, e2, t.phi2, g[1].f_gain, g[1].o, g[1].gamma_gain, g[1].gamma);
  t.rates3 = nets.nn3.rates(t.zbar3, e3, t.phi3, g[2].f_gain, g[2].o, g[2].gamma_gain, g[2].gamma);
  return t;
}

}  // namespace rig::control
