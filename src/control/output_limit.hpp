#pragma once
// The `output_limit_V` key every valve-command controller shares, and the saturation it sets.

#include <algorithm>
#include <string>
#include <string_view>

#include "rig/config.hpp"
#include "rig/control/factory.hpp"

namespace rig::control {

// `stem` with the unit of the channel's command: "output_limit_V" on a valve channel,
// "output_limit_radps" on a drive channel.
std::string command_key(std::string_view stem, const ChannelContext& channel);

// Reads `output_limit_V` / `output_limit_radps` (default: the channel's command limit). A limit
// above the channel's valve limit is an error: the loop would clip the command further without the
// controller knowing, and an anti-windup that believes the command is unsaturated winds up anyway.
double read_output_limit(config::Reader& r, const ChannelContext& channel);

// RT. Clamps to [-limit, limit]; +/-inf clamp to the limit, NaN passes through (callers check).
[[nodiscard]] inline double saturate(double u, double limit) noexcept {
  return std::clamp(u, -limit, limit);
}

}  // namespace rig::control
