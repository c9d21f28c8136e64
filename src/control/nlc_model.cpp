#include "control/nlc_model.hpp"

#include <algorithm>
#include <cmath>

namespace rig::control {

double NlcModel::inverse_volume_sum(double x_m) const noexcept {
  const double vb = std::max(volume_b_m3 + area_m2 * x_m, kMinVolumeFraction * volume_b_m3);
  const double vt = std::max(volume_t_m3 - area_m2 * x_m, kMinVolumeFraction * volume_t_m3);
  return 1.0 / vb + 1.0 / vt;
}

double NlcModel::f_force(double x_m, double v_mps, double load_Pa) const noexcept {
  // Eq. (9) with A_b = A_t = A_p: the velocity term is A_p v (1/V_b + 1/V_t).
  const double s = inverse_volume_sum(x_m);
  return area_m2 * (-bulk_modulus_Pa * s * (area_m2 * v_mps + leakage_m3_per_s_Pa * load_Pa));
}

double NlcModel::g_force(double x_m, double load_Pa, double direction) const noexcept {
  const double s = inverse_volume_sum(x_m);
  double gain = 0.0;
  if (direction == 0.0) {
    gain = 0.5 * (valve.flow_gain(1.0, load_Pa) + valve.flow_gain(-1.0, load_Pa));
  } else {
    gain = valve.flow_gain(direction, load_Pa);
  }
  return area_m2 * bulk_modulus_Pa * s * gain;
}

NlcModel read_nlc_model(config::Reader& r) {
  using config::Range;
  NlcModel m;
  m.area_m2 = r.number("area_m2", Range::positive());
  m.volume_b_m3 = r.number("volume_b_m3", Range::positive());
  m.volume_t_m3 = r.number("volume_t_m3", Range::positive());
  m.bulk_modulus_Pa = r.number("bulk_modulus_Pa", Range::positive());
  // Fig. 9 runs a "hypothetical negative leakage coefficient", so any sign is accepted.
  m.leakage_m3_per_s_Pa = r.number("leakage_m3_per_s_Pa", Range::any());
  const double cv_paper = r.number("valve_coefficient_cm3_per_s_mA_sqrtMPa", Range::positive());
  const double rated_mA = r.number("rated_current_mA", Range::positive());
  m.valve.rated_V = r.number("rated_V", Range::positive(), 10.0);
  m.valve.supply_Pa = r.number("supply_Pa", Range::positive());
  m.valve.return_Pa = r.number("return_Pa", Range::non_negative(), 1.0e5);
  if (m.valve.return_Pa >= m.valve.supply_Pa) r.error("return_Pa", "must be below supply_Pa");
  // cm^3/(s mA MPa^0.5) -> m^3/(s mA Pa^0.5): 1e-6 / sqrt(1e6) = 1e-9; then mA -> V.
  m.volts_per_mA = m.valve.rated_V / rated_mA;
  m.valve.kv = cv_paper * 1e-9 * rated_mA / m.valve.rated_V;
  return m;
}

}  // namespace rig::control
