#pragma once
// Zero-mean sine A sin(2 pi f tau + phi); offset, delay and soft start come from Shaped.

#include <memory>

#include "rig/config.hpp"
#include "rig/trajectory.hpp"

namespace rig::reference {

class Sine final : public Trajectory {
 public:
  Sine(double amplitude, double frequency_Hz, double phase_rad);
  [[nodiscard]] Derivatives at(double t_s) const noexcept override;
  [[nodiscard]] double period_s() const noexcept override { return 1.0 / frequency_Hz_; }

 private:
  double amplitude_;
  double frequency_Hz_;
  double phase_rad_;
};

// Keys: amplitude, frequency_Hz (> 0), phase_rad = 0, plus read_shaping's.
std::unique_ptr<Trajectory> make_sine(config::Reader& r);

}  // namespace rig::reference
