#include "sim/cylinder.hpp"

#include <algorithm>

namespace rig::sim {
namespace {

double relief_flow(const ReliefParams& r, double p) noexcept {
  if (p <= r.cracking_Pa || r.override_Pa <= 0.0) return 0.0;
  return r.full_flow_m3ps * (p - r.cracking_Pa) / r.override_Pa;
}

double held_at_floor(double p, double rate, double floor) noexcept {
  return (p <= floor && rate < 0.0) ? 0.0 : rate;
}

}  // namespace

double chamber_volume_a(const CylinderParams& c, double x) noexcept {
  return std::max(c.volume_a_m3 + c.area_a_m2 * x, c.min_volume_fraction * c.volume_a_m3);
}

double chamber_volume_b(const CylinderParams& c, double x) noexcept {
  return std::max(c.volume_b_m3 - c.area_b_m2 * x, c.min_volume_fraction * c.volume_b_m3);
}

ChamberRates chamber_rates(const CylinderParams& c, double x, double v, double pa, double pb,
                           double q_into_a, double q_out_of_b, double extra_load_flow) noexcept {
  const double qi = c.leakage_m3_per_s_Pa * (pa - pb);  // A -> B past the piston seal
  const double net_a =
      q_into_a - c.area_a_m2 * v - qi - relief_flow(c.relief, pa) + extra_load_flow;
  const double net_b =
      -q_out_of_b + c.area_b_m2 * v + qi - relief_flow(c.relief, pb) - extra_load_flow;
  const double beta = c.bulk_modulus_Pa;
  return {held_at_floor(pa, beta / chamber_volume_a(c, x) * net_a, c.cavitation_Pa),
          held_at_floor(pb, beta / chamber_volume_b(c, x) * net_b, c.cavitation_Pa)};
}

double hydraulic_stiffness(const CylinderParams& c, double x) noexcept {
  return c.bulk_modulus_Pa * (c.area_a_m2 * c.area_a_m2 / chamber_volume_a(c, x) +
                              c.area_b_m2 * c.area_b_m2 / chamber_volume_b(c, x));
}

CylinderParams read_cylinder(config::Reader& r, double supply_Pa, double rated_flow_m3ps) {
  using config::Range;
  CylinderParams c;
  c.area_a_m2 = r.number("area_a_m2", Range::positive());
  c.area_b_m2 = r.number("area_b_m2", Range::positive(), c.area_a_m2);
  c.volume_a_m3 = r.number("volume_a_m3", Range::positive());
  c.volume_b_m3 = r.number("volume_b_m3", Range::positive(), c.volume_a_m3);
  c.stroke_m = r.number("stroke_m", Range::positive());
  c.bulk_modulus_Pa = r.number("bulk_modulus_Pa", Range::closed(1.0e7, 1.0e10));
  c.leakage_m3_per_s_Pa = r.number("leakage_m3_per_s_Pa", Range::non_negative(), 0.0);
  c.cavitation_Pa = r.number("cavitation_Pa", Range::closed(0.0, 1.0e5), 2.0e3);
  c.min_volume_fraction = r.number("min_volume_fraction", Range::open_closed(0.0, 1.0), 0.05);
  // Default relief: cracks 10 % above supply, passes 1.5 x the valve's rated flow at 5 % of
  // supply override, so a chamber pumped by the load cannot run far above supply.
  ReliefParams relief{1.10 * supply_Pa, 0.05 * supply_Pa, 1.5 * rated_flow_m3ps};
  if (auto rr = r.optional_child("relief")) {
    relief.cracking_Pa = rr->number("cracking_Pa", Range::positive(), relief.cracking_Pa);
    relief.override_Pa = rr->number("override_Pa", Range::positive(), relief.override_Pa);
    relief.full_flow_m3ps =
        rr->number("full_flow_L_per_min", Range::positive(), relief.full_flow_m3ps * 60000.0) /
        60000.0;
    rr->done();
  }
  c.relief = relief;
  if (c.relief.cracking_Pa <= supply_Pa) {
    r.error("relief", "cracking_Pa must be above the supply pressure");
  }
  // Both chambers must keep oil at either end of the stroke.
  const double half = 0.5 * c.stroke_m;
  if (c.volume_a_m3 - c.area_a_m2 * half <= 0.0 || c.volume_b_m3 - c.area_b_m2 * half <= 0.0) {
    r.error("stroke_m", "a chamber volume at x = 0 is smaller than area * stroke/2");
  }
  r.done();
  return c;
}

}  // namespace rig::sim
