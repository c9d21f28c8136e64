#include "reference/tanh_step.hpp"

#include <cmath>

#include "reference/derivative_math.hpp"

namespace rig::reference {

TanhStep::TanhStep(double amplitude, double offset, double start_s, double tau_s, double end_s)
    : amplitude_(amplitude), offset_(offset), start_s_(start_s), tau_s_(tau_s), end_s_(end_s) {}

// (amplitude/2) tanh((t - centre)/tau) and its derivatives.
Derivatives TanhStep::edge(double t_s, double centre_s) const noexcept {
  const double th = std::tanh((t_s - centre_s) / tau_s_);
  const double sech2 = 1.0 - th * th;
  const double k = 0.5 * amplitude_;
  return {k * th, k * sech2 / tau_s_, k * -2.0 * th * sech2 / (tau_s_ * tau_s_),
          k * sech2 * (6.0 * th * th - 2.0) / (tau_s_ * tau_s_ * tau_s_)};
}

Derivatives TanhStep::at(double t_s) const noexcept {
  Derivatives y = edge(t_s, start_s_);
  if (end_s_ > start_s_) {
    y = detail::sum(y, detail::scaled(edge(t_s, end_s_), -1.0));
  } else {
    y.value += 0.5 * amplitude_;
  }
  y.value += offset_;
  return y;
}

std::unique_ptr<Trajectory> make_tanh_step(config::Reader& r) {
  const double amplitude = r.number("amplitude", config::Range::any());
  const double tau = r.number("tau_s", config::Range::positive());
  const double start = r.number("start_s", config::Range::non_negative());
  const double offset = r.number("offset", config::Range::any(), 0.0);
  double end = 0.0;
  if (r.has("end_s")) {
    end = r.number("end_s", config::Range::non_negative());
    if (!(end > start)) r.error("end_s", "must be after start_s");
  }
  return std::make_unique<TanhStep>(amplitude, offset, start, tau > 0.0 ? tau : 1.0, end);
}

}  // namespace rig::reference
