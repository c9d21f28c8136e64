#pragma once
// A minimal stand-in for the RT loop: holds one channel's sample and reference, steps a
// controller at a fixed period and reads its internals by name.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string_view>

#include "rig/control/controller.hpp"

namespace rig::control::testing {

struct Loop {
  ChannelSample y;
  ChannelReference r;
  double t_s = 0.0;
  double dt_s = 1e-3;
  ChannelCommand out;

  StepStatus step(Controller& c) {
    const StepInput in{y, r, t_s, dt_s};
    const StepStatus s = c.step(in, out);
    t_s += dt_s;
    return s;
  }
};

inline double internal(const Controller& c, std::string_view name) {
  std::array<double, kMaxInternals> values{};
  c.internals(values);
  const auto names = c.internal_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return values[i];
  }
  ADD_FAILURE() << "no internal named " << name;
  return std::nan("");
}

}  // namespace rig::control::testing
