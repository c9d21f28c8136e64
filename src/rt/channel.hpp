#pragma once
// Everything the loop owns for one actuator channel, resolved once at configure time: nothing is
// looked up by name per cycle.

#include <memory>
#include <string>

#include "rig/control/controller.hpp"
#include "rig/estimate.hpp"
#include "rig/trajectory.hpp"
#include "safety/interlock.hpp"

namespace rig::rt {

struct Channel {
  std::string name;  // e.g. "force"; telemetry column prefix
  ControlledVariable controlled = ControlledVariable::force;
  std::unique_ptr<control::Controller> controller;
  std::unique_ptr<Trajectory> reference;  // the controlled variable's trajectory
  std::unique_ptr<Trajectory> far_end;    // prescribed far-end motion, m (null = none)
  estimate::FilterConfig velocity_filter;
  safety::ChannelLimits limits;
  double valve_limit_V = 10.0;  // saturation always applied to the valve command
};

}  // namespace rig::rt
