#include "sim/eha_params.hpp"

#include <algorithm>
#include <cmath>

namespace rig::sim {
namespace {

double half_stroke(const EhaParams& p) noexcept {
  return 0.5 * p.cylinder.stroke_m;
}

double smallest_chamber_m3(const CylinderParams& c) noexcept {
  const double h = 0.5 * c.stroke_m;
  return std::min({chamber_volume_a(c, -h), chamber_volume_a(c, 0.0), chamber_volume_b(c, 0.0),
                   chamber_volume_b(c, h)});
}

}  // namespace

double natural_frequency_radps(const EhaParams& p) noexcept {
  const double h = half_stroke(p);
  const auto& c = p.cylinder;
  const double k = std::max(
      {hydraulic_stiffness(c, -h), hydraulic_stiffness(c, 0.0), hydraulic_stiffness(c, h)});
  return std::sqrt(k / p.mechanics.mass_kg);
}

double suggested_step_s(const EhaParams& p) noexcept {
  const auto& c = p.cylinder;
  const auto& m = p.mechanics;
  const auto& cv = p.check_valves;
  const double omega_stop = std::sqrt(m.end_stop_N_per_m / m.mass_kg);
  const double omega = std::max(natural_frequency_radps(p), omega_stop);
  // An open shuttle path conducts K instead of the check valve, never on top of it.
  const double relief =
      c.relief.override_Pa > 0.0 ? c.relief.full_flow_m3ps / c.relief.override_Pa : 0.0;
  const double conductance =
      p.pump.leakage_m3_per_s_Pa + c.leakage_m3_per_s_Pa + cv.gain_m3_per_s_Pa + relief;
  const double lambda_oil = c.bulk_modulus_Pa / smallest_chamber_m3(c) * conductance;
  const auto& f = m.friction;
  const double lambda_mech =
      (f.static_N / f.smoothing_velocity_mps + f.viscous_Ns_per_m + m.end_stop_Ns_per_m) /
      m.mass_kg;
  const double step = std::min(0.05 / omega, 0.5 / std::max(lambda_oil, lambda_mech));
  return std::min(step, ServoDriveModel(p.drive).suggested_step_s());
}

EhaParams read_eha(config::Reader& r) {
  using config::Range;
  EhaParams p;
  p.reservoir_Pa = r.number("reservoir_Pa", Range::positive());
  {
    auto pump = r.child("pump");
    p.pump.displacement_m3_per_rad = pump.number("displacement_m3_per_rad", Range::positive());
    p.pump.leakage_m3_per_s_Pa = pump.number("leakage_m3_per_s_Pa", Range::non_negative(), 0.0);
    pump.done();
  }
  {
    auto drive = r.child("drive");
    p.drive = read_servo_drive(drive);
  }
  {
    auto cv = r.child("check_valves");
    auto& v = p.check_valves;
    v.cracking_Pa = cv.number("cracking_Pa", Range::non_negative(), v.cracking_Pa);
    v.gain_m3_per_s_Pa = cv.number("gain_m3_per_s_Pa", Range::non_negative());
    v.shuttle = cv.boolean("shuttle", false);
    v.shuttle_span_Pa = cv.number("shuttle_span_Pa", Range::positive(), v.shuttle_span_Pa);
    cv.done();
  }
  {
    auto cyl = r.child("cylinder");
    // v3/v4 have no sensible default here (read_cylinder's is relative to a valve's supply).
    if (!cyl.has("relief")) cyl.error("relief", "required: relief valves v3/v4 at P_set");
    const double max_flow = p.pump.displacement_m3_per_rad * p.drive.speed_limit_radps;
    p.cylinder = read_cylinder(cyl, p.reservoir_Pa, max_flow);
  }
  {
    auto mech = r.child("mechanics");
    p.mechanics = read_mechanics(mech);
    mech.done();
    if (p.mechanics.specimen.stiffness_N_per_m != 0.0 ||
        p.mechanics.specimen.damping_Ns_per_m != 0.0) {
      mech.error("specimen", "an EHA's load is its external force, not a specimen");
    }
  }
  r.done();
  auto& m = p.mechanics;
  if (!(m.mass_kg > 0.0)) m.mass_kg = 1.0;  // already reported; keeps derived values finite
  // Default end stops as for the valve plants: ten times the oil-column stiffness at x = 0,
  // damping ratio 0.5 against the moving mass.
  if (m.end_stop_N_per_m <= 0.0) m.end_stop_N_per_m = 10.0 * hydraulic_stiffness(p.cylinder, 0.0);
  if (m.end_stop_Ns_per_m <= 0.0) m.end_stop_Ns_per_m = std::sqrt(m.end_stop_N_per_m * m.mass_kg);
  return p;
}

}  // namespace rig::sim
