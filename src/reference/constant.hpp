#pragma once

#include "rig/trajectory.hpp"

namespace rig::reference {

class Constant final : public Trajectory {
 public:
  explicit Constant(double value) : value_(value) {}
  [[nodiscard]] Derivatives at(double) const noexcept override { return {value_, 0.0, 0.0, 0.0}; }

 private:
  double value_;
};

}  // namespace rig::reference
