#pragma once
// A channel's safety configuration, resolved once at configure time: its limit detectors, its
// signal validity checks and the signals its active controller closes the loop on.
//
// YAML, per channel:
//   limits:                      # any of the keys of safety::limit_key(), each a map or a list
//     force_N: {lower: -12000, upper: 12000, action: interlock}
//     supply_Pa: {lower: 5.0e6, action: stop, persistence: 20}
//     tracking_error: [{lower: -500, upper: 500, action: indicate},
//                      {lower: -2000, upper: 2000, action: interlock, persistence: 5}]
//   validity:                    # per measured signal (limit_key names)
//     force_N: {stuck_cycles: 200, max_rate: 5.0e6}
//     force_vs_pressure: {area_a_m2: 1.88e-3, area_b_m2: 1.88e-3, tolerance_N: 1500,
//                         persistence: 20}

#include <array>
#include <cstdint>
#include <vector>

#include "rig/config.hpp"
#include "safety/limit_detector.hpp"
#include "safety/validity.hpp"

namespace rig::safety {

// Analytical redundancy for the load cell: the hydraulic force A_a p_a - A_b p_b and the
// load-cell force differ only by the piston's inertia, friction and any external force on the
// piston (paper 000 eq. (5): m dv/dt = A p_L - F_L - friction + d1). A load cell that drifts,
// or a mis-scaled one, makes the two disagree by more than those can explain: the load cell is
// then marked Fault::disagrees (an interlock while its force loop is closed). The tolerance must
// cover m |a|max + the friction + the external forces of the test; the check needs both chamber
// pressures valid.
struct ForceCrossCheck {
  bool enabled = false;
  double area_a_m2 = 0.0;
  double area_b_m2 = 0.0;
  double tolerance_N = 0.0;
  std::uint32_t persistence = 1;
};

struct ChannelSafety {
  std::vector<LimitSpec> limits;
  std::array<ValiditySpec, kSignalCount> validity{};
  ForceCrossCheck force_cross_check;
  std::uint32_t used_signals = 0;  // bit i set: Signal i is a feedback of the active controller

  [[nodiscard]] bool uses(Signal s) const noexcept {
    return (used_signals >> static_cast<unsigned>(s)) & 1u;
  }
};

// Reads a channel's `limits:` map (calls done()).
std::vector<LimitSpec> read_limit_map(config::Reader& limits);
// Reads a channel's `validity:` map into `out` (calls done()).
void read_validity_map(config::Reader& validity, ChannelSafety& out);

}  // namespace rig::safety
