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

#include <array>
#include <cstdint>
#include <vector>

#include "rig/config.hpp"
#include "safety/limit_detector.hpp"
#include "safety/validity.hpp"

namespace rig::safety {

struct ChannelSafety {
  std::vector<LimitSpec> limits;
  std::array<ValiditySpec, kSignalCount> validity{};
  std::uint32_t used_signals = 0;  // bit i set: Signal i is a feedback of the active controller

  [[nodiscard]] bool uses(Signal s) const noexcept {
    return (used_signals >> static_cast<unsigned>(s)) & 1u;
  }
};

// Reads a channel's `limits:` map (calls done()).
std::vector<LimitSpec> read_limit_map(config::Reader& limits);
// Reads a channel's `validity:` map (calls done()).
std::array<ValiditySpec, kSignalCount> read_validity_map(config::Reader& validity);

}  // namespace rig::safety
