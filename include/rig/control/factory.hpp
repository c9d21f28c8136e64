#pragma once
// Builds a controller from its YAML map (`type:` plus that type's gains). Each controller type
// registers itself in src/control/factory.cpp by its YAML `type` name.

#include <memory>
#include <string>
#include <vector>

#include "rig/config.hpp"
#include "rig/control/controller.hpp"

namespace rig::control {

// What a controller is told about its channel at construction.
struct ChannelContext {
  ControlledVariable controlled = ControlledVariable::force;
  double period_s = 1e-3;
  double valve_limit_V = 10.0;  // the command saturation the loop applies after step()
  Actuator actuator = Actuator::valve;
  double drive_speed_limit_radps = 0.0;  // the same for a drive channel

  // The saturation of this channel's command, in the actuator's unit (V or rad/s).
  [[nodiscard]] double command_limit() const noexcept {
    return actuator == Actuator::valve ? valve_limit_V : drive_speed_limit_radps;
  }
};

// Reads `type:` and the type's keys (calls r.done()). Errors go to r's context; returns nullptr
// when the type is unknown or the gains are invalid.
std::unique_ptr<Controller> make(config::Reader& r, const ChannelContext& channel);

// The registered type names, for error messages and `rigd --help`.
std::vector<std::string> types();

}  // namespace rig::control
