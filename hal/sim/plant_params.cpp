#include "sim/plant_params.hpp"

#include <algorithm>
#include <cmath>

namespace rig::sim {

double total_stiffness(const PlantParams& p) noexcept {
  return hydraulic_stiffness(p.cylinder, 0.0) + p.mechanics.specimen.stiffness_N_per_m;
}

double natural_frequency_radps(const PlantParams& p) noexcept {
  return std::sqrt(total_stiffness(p) / p.mechanics.mass_kg);
}

double suggested_step_s(const PlantParams& p) noexcept {
  const auto& c = p.cylinder;
  const auto& m = p.mechanics;
  const auto& v = p.valve;
  const double omega_spool = 2.0 * M_PI * v.bandwidth_Hz;
  const double omega_stop = std::sqrt(m.end_stop_N_per_m / m.mass_kg);
  const double omega = std::max({natural_frequency_radps(p), omega_spool, omega_stop});

  const double v_min = std::min(c.volume_a_m3, c.volume_b_m3);
  const double k_max = *std::max_element(v.k.begin(), v.k.end());
  const double lap_max = *std::max_element(v.lap.begin(), v.lap.end());
  // d q / d p of a fully open land in its laminar region, see orifice_flow().
  const double orifice =
      k_max * (1.0 + std::max(lap_max, 0.0)) / std::sqrt(v.laminar_transition_Pa);
  const double relief = c.relief.full_flow_m3ps / c.relief.override_Pa;
  const double lambda_oil = c.bulk_modulus_Pa / v_min * (orifice + relief + c.leakage_m3_per_s_Pa);
  const auto& f = m.friction;
  const double lambda_mech = (f.static_N / f.smoothing_velocity_mps + f.viscous_Ns_per_m +
                              m.specimen.damping_Ns_per_m + m.end_stop_Ns_per_m) /
                             m.mass_kg;
  const double lambda = std::max({lambda_oil, lambda_mech, 2.0 * v.damping * omega_spool});
  return std::min(0.05 / omega, 0.5 / lambda);
}

PlantParams read_plant(config::Reader& r) {
  using config::Range;
  PlantParams p;
  p.supply_Pa = r.number("supply_Pa", Range::positive());
  p.return_Pa = r.number("return_Pa", Range::non_negative(), 1.0e5);
  if (p.return_Pa >= p.supply_Pa) r.error("return_Pa", "must be below supply_Pa");
  auto valve = r.child("valve");
  p.valve = read_valve(valve);
  // The relief's default flow scales with the valve's full-open flow at the rated drop.
  const double rated_flow = p.valve.k[0] * std::sqrt(0.5 * 70.0e5);
  auto cylinder = r.child("cylinder");
  p.cylinder = read_cylinder(cylinder, p.supply_Pa, rated_flow);
  auto mechanics = r.child("mechanics");
  p.mechanics = read_mechanics(mechanics);
  mechanics.done();
  r.done();
  auto& m = p.mechanics;
  if (!(m.mass_kg > 0.0)) m.mass_kg = 1.0;  // already reported; keeps the derived values finite
  // Default end stops: ten times the stiffest spring already acting (so a stop is clearly a
  // stop) with damping ratio 0.5 against the moving mass.
  if (m.end_stop_N_per_m <= 0.0) m.end_stop_N_per_m = 10.0 * total_stiffness(p);
  if (m.end_stop_Ns_per_m <= 0.0) m.end_stop_Ns_per_m = std::sqrt(m.end_stop_N_per_m * m.mass_kg);
  return p;
}

}  // namespace rig::sim
