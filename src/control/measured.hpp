#pragma once
// The measured value of a channel's controlled variable, and whether it can be used this cycle.

#include "rig/signals.hpp"

namespace rig::control {

[[nodiscard]] inline double controlled_value(const ChannelSample& y,
                                             ControlledVariable controlled) noexcept {
  return controlled == ControlledVariable::force ? y.force_N : y.position_m;
}

[[nodiscard]] inline Signal controlled_signal(ControlledVariable controlled) noexcept {
  return controlled == ControlledVariable::force ? Signal::force : Signal::position;
}

}  // namespace rig::control
