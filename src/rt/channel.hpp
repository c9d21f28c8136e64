#pragma once
// Everything the loop owns for one actuator channel, resolved once at configure time: nothing is
// looked up by name per cycle.

#include <limits>
#include <memory>
#include <string>

#include "rig/control/controller.hpp"
#include "rig/estimate.hpp"
#include "rig/trajectory.hpp"
#include "safety/channel_safety.hpp"

namespace rig::rt {

struct Channel {
  std::string name;  // e.g. "force"; telemetry column prefix
  ControlledVariable controlled = ControlledVariable::force;
  std::unique_ptr<control::Controller> controller;
  std::unique_ptr<Trajectory> reference;  // the controlled variable's trajectory
  std::unique_ptr<Trajectory> far_end;    // prescribed far-end motion, m (null = none)
  estimate::FilterConfig velocity_filter;
  safety::ChannelSafety safety;  // limit detectors, validity checks, the controller's feedbacks
  double valve_limit_V = 10.0;   // saturation always applied to the valve command
  Actuator actuator = Actuator::valve;
  double drive_speed_limit_radps = 0.0;  // saturation always applied to a drive's speed command
  // Where a stop ramps the reference to, in the controlled variable's unit, and how fast
  // (unit/s; infinity = over run.fade_s).
  double stop_target = 0.0;
  double stop_rate = std::numeric_limits<double>::infinity();
};

}  // namespace rig::rt
