#pragma once
// A named test profile (`tests:` in the rig file, read by app/test_profiles): the references one
// test follows, built off the RT thread at load time so that starting it is a pointer choice.

#include <array>
#include <limits>
#include <memory>
#include <string>

#include "rig/signals.hpp"
#include "rig/trajectory.hpp"

namespace rig::rt {

struct TestProfile {
  std::string name;
  // Program time after which the test stops itself (a normal stop ramp); infinity = until the
  // operator stops it.
  double duration_s = std::numeric_limits<double>::infinity();
  // Indexed like the setup's channels; null = that channel's own (configured) trajectory.
  std::array<std::unique_ptr<Trajectory>, kMaxChannels> reference{};
  std::array<std::unique_ptr<Trajectory>, kMaxChannels> far_end{};
};

}  // namespace rig::rt
