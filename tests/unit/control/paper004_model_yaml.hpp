#pragma once
// Paper 004 Table 1's nominal model as controller YAML keys (nlc, lsfi), indented for a
// `controller:` map.

#include <string>

namespace rig::control::testing {

inline const std::string kPaper004ModelYaml =
    "  area_m2: 5.08e-4\n"
    "  volume_b_m3: 40.48e-6\n"
    "  volume_t_m3: 34.42e-6\n"
    "  bulk_modulus_Pa: 8.5e8\n"
    "  leakage_m3_per_s_Pa: 5.0e-13\n"
    "  valve_coefficient_cm3_per_s_mA_sqrtMPa: 2.75\n"
    "  rated_current_mA: 62\n"
    "  supply_Pa: 13.85e6\n"
    "  return_Pa: 0.101e6\n";

}  // namespace rig::control::testing
