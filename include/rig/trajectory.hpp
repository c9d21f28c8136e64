#pragma once
// A trajectory generator: value and analytic derivatives to 3rd order at any time.

#include "rig/signals.hpp"

namespace rig {

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  // RT. Value and derivatives at time t_s since the test started. Pure: no state changes, so the
  // same t always gives the same answer.
  [[nodiscard]] virtual Derivatives at(double t_s) const noexcept = 0;
  // The period of a periodic reference, s (0 if not periodic); metrics windows count periods.
  [[nodiscard]] virtual double period_s() const noexcept { return 0.0; }
};

}  // namespace rig
