#include "reference/sine.hpp"

#include <numbers>

#include "reference/derivative_math.hpp"
#include "reference/shaped.hpp"

namespace rig::reference {

Sine::Sine(double amplitude, double frequency_Hz, double phase_rad)
    : amplitude_(amplitude), frequency_Hz_(frequency_Hz), phase_rad_(phase_rad) {}

Derivatives Sine::at(double t_s) const noexcept {
  const double w = 2.0 * std::numbers::pi * frequency_Hz_;
  return detail::scaled(detail::sin_of({w * t_s + phase_rad_, w, 0.0, 0.0}), amplitude_);
}

std::unique_ptr<Trajectory> make_sine(config::Reader& r) {
  const double amplitude = r.number("amplitude", config::Range::any());
  const double f = r.number("frequency_Hz", config::Range::positive());
  const double phase = r.number("phase_rad", config::Range::any(), 0.0);
  const Shaping shaping = read_shaping(r);
  return std::make_unique<Shaped>(std::make_unique<Sine>(amplitude, f > 0.0 ? f : 1.0, phase),
                                  shaping);
}

}  // namespace rig::reference
