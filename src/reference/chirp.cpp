#include "reference/chirp.hpp"

#include <cmath>

#include "reference/derivative_math.hpp"
#include "reference/shaped.hpp"

namespace rig::reference {

Chirp::Chirp(double amplitude, double f0_Hz, double f1_Hz, double duration_s, Sweep sweep,
             double phase_rad)
    : amplitude_(amplitude),
      f0_(f0_Hz),
      f1_(f1_Hz),
      duration_(duration_s),
      phase_rad_(phase_rad),
      // A log sweep between equal frequencies is a sine; the linear formulas handle it exactly.
      sweep_(f0_Hz == f1_Hz ? Sweep::linear : sweep) {}

Derivatives Chirp::sweep_phase(double tau) const noexcept {
  if (sweep_ == Sweep::linear) {
    const double k = (f1_ - f0_) / duration_;
    return {kTwoPi * (f0_ * tau + 0.5 * k * tau * tau), kTwoPi * (f0_ + k * tau), kTwoPi * k, 0.0};
  }
  const double r = std::log(f1_ / f0_) / duration_;  // f = f0 e^{r tau}
  const double f = f0_ * std::exp(r * tau);
  return {kTwoPi * (f - f0_) / r, kTwoPi * f, kTwoPi * f * r, kTwoPi * f * r * r};
}

Derivatives Chirp::phase(double t_s) const noexcept {
  if (t_s <= duration_) return sweep_phase(t_s);
  const Derivatives end = sweep_phase(duration_);
  return {end.value + kTwoPi * f1_ * (t_s - duration_), kTwoPi * f1_, 0.0, 0.0};
}

Derivatives Chirp::at(double t_s) const noexcept {
  Derivatives th = phase(t_s);
  th.value += phase_rad_;
  return detail::scaled(detail::sin_of(th), amplitude_);
}

std::unique_ptr<Trajectory> make_chirp(config::Reader& r) {
  const double amplitude = r.number("amplitude", config::Range::any());
  const double f0 = r.number("f0_Hz", config::Range::positive());
  const double f1 = r.number("f1_Hz", config::Range::positive());
  const double duration = r.number("duration_s", config::Range::positive());
  const Sweep sweep =
      r.choice<Sweep>("sweep", {{"linear", Sweep::linear}, {"log", Sweep::log}}, Sweep::linear);
  const double phase = r.number("phase_rad", config::Range::any(), 0.0);
  const Shaping shaping = read_shaping(r);
  return std::make_unique<Shaped>(
      std::make_unique<Chirp>(amplitude, f0 > 0 ? f0 : 1.0, f1 > 0 ? f1 : 1.0,
                              duration > 0 ? duration : 1.0, sweep, phase),
      shaping);
}

}  // namespace rig::reference
