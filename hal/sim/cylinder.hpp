#pragma once
// Two-chamber cylinder (double- or single-rod): chamber pressure dynamics of paper 004 eqs.
// (23)-(25) with position-dependent volumes, laminar internal leakage, a cavitation floor and a
// relief valve per chamber.

#include "rig/config.hpp"

namespace rig::sim {

struct ReliefParams {
  double cracking_Pa = 0.0;
  // Linear relief characteristic: full_flow at cracking + override (a direct-acting relief's
  // pressure override). The gradient full_flow / override is the relief's conductance.
  double override_Pa = 0.0;
  double full_flow_m3ps = 0.0;
};

struct CylinderParams {
  double area_a_m2 = 0.0;    // chamber A (cap side of a single-rod cylinder); +x grows it
  double area_b_m2 = 0.0;    // chamber B (rod side)
  double volume_a_m3 = 0.0;  // at x = 0, including lines and valve ports (paper 004's V_b)
  double volume_b_m3 = 0.0;
  double stroke_m = 0.0;  // total; the piston travels +/- stroke/2 about x = 0
  double bulk_modulus_Pa = 0.0;
  double leakage_m3_per_s_Pa = 0.0;  // internal, laminar: q_i = C_L (p_a - p_b), eq. (25)
  double cavitation_Pa = 2.0e3;      // absolute floor (oil vapour / air release)
  // A chamber never shrinks below this fraction of its x = 0 volume (the dead volume of the
  // ports); keeps V > 0 when the piston sits on an end stop.
  double min_volume_fraction = 0.05;
  ReliefParams relief;
};

struct ChamberRates {
  double dpa = 0.0;  // Pa/s
  double dpb = 0.0;
};

double chamber_volume_a(const CylinderParams& c, double x) noexcept;
double chamber_volume_b(const CylinderParams& c, double x) noexcept;

// Eqs. (23)-(24): dp/dt = beta / V(x) * (net inflow). `extra_load_flow` is a flow pushed into A
// and drawn from B (the load-flow disturbance, see Plant). At the cavitation floor a falling
// pressure is held (the void grows instead), so p never goes below cavitation_Pa.
ChamberRates chamber_rates(const CylinderParams& c, double x, double v, double pa, double pb,
                           double q_into_a, double q_out_of_b, double extra_load_flow) noexcept;

// Hydraulic stiffness of the oil columns at x: beta (A_a^2 / V_a + A_b^2 / V_b), N/m.
double hydraulic_stiffness(const CylinderParams& c, double x) noexcept;

// Keys: area_a_m2, area_b_m2 (default = area_a_m2), volume_a_m3, volume_b_m3 (default
// volume_a_m3), stroke_m, bulk_modulus_Pa, leakage_m3_per_s_Pa, cavitation_Pa,
// min_volume_fraction, relief {cracking_Pa, override_Pa, full_flow_L_per_min}. The relief
// defaults need the supply pressure and the valve's rated flow. Calls r.done().
CylinderParams read_cylinder(config::Reader& r, double supply_Pa, double rated_flow_m3ps);

}  // namespace rig::sim
