#include "reference/shaped.hpp"

#include <cmath>
#include <utility>

#include "reference/derivative_math.hpp"

namespace rig::reference {

Derivatives soft_start_envelope(double tau_s) noexcept {
  if (!(tau_s > 0.0)) return {};
  // g = exp(-tau^3/2): g' = -1.5 tau^2 g, g'' = (-3 tau + 2.25 tau^4) g,
  // g''' = (-3 + 13.5 tau^3 - 3.375 tau^6) g; e = 1 - g.
  const double t3 = tau_s * tau_s * tau_s;
  const double g = std::exp(-0.5 * t3);
  return {1.0 - g, 1.5 * tau_s * tau_s * g, (3.0 * tau_s - 2.25 * t3 * tau_s) * g,
          (3.0 - 13.5 * t3 + 3.375 * t3 * t3) * g};
}

Shaping read_shaping(config::Reader& r) {
  Shaping s;
  s.offset = r.number("offset", config::Range::any(), 0.0);
  s.start_s = r.number("start_s", config::Range::non_negative(), 0.0);
  s.soft_start = r.boolean("soft_start", false);
  return s;
}

Shaped::Shaped(std::unique_ptr<Trajectory> waveform, Shaping shaping)
    : waveform_(std::move(waveform)), shaping_(shaping) {}

Derivatives Shaped::at(double t_s) const noexcept {
  const double tau = t_s - shaping_.start_s;
  if (!(tau > 0.0)) {
    const double held = shaping_.soft_start ? 0.0 : waveform_->at(0.0).value;
    return {shaping_.offset + held, 0.0, 0.0, 0.0};
  }
  Derivatives y = waveform_->at(tau);
  if (shaping_.soft_start) y = detail::product(soft_start_envelope(tau), y);
  y.value += shaping_.offset;
  return y;
}

}  // namespace rig::reference
